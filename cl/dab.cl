/* PLB_VW: the lanes of the fused kernel's rows (1, 2, 4, 8 or 16; the host picks the device's
   preferred float width). The prelude defines PLB_GREAL as the matching float type, so the
   model's grain and deposit (cl/model.cl) compute a row of lanes at once. */
#ifndef PLB_VW
#define PLB_VW 1
#endif
/* Effects the prelude may switch off (lib/device/opencl/cl_paper.cpp): PLB_CONST_H 1 reads every
   height as PLB_HCONST (flat paper that takes no damage holds no heights buffer);
   PLB_SATURATION 0 reads S as 1 and never writes it (M = 1: S cannot change). */
#ifndef PLB_CONST_H
#define PLB_CONST_H 0
#endif
#ifndef PLB_SATURATION
#define PLB_SATURATION 1
#endif
/*
 * Ordered dab batches on the paper (3.4). The host (lib/model/scheduler.cpp) splits a batch into
 * levels of lanes: a lane is a list of dabs that run in order; the lanes of one launch never
 * share a cell of their footprints grown by one cell, so they run concurrently, one work-group
 * each, and launches run level after level. A blender's or eraser's dabs share its buffer, so
 * the scheduler keeps them in order as well. One kernel runs every kind of dab:
 * plb_apply_fused below (pencils: pressure, grains, cells; blenders and erasers: pressure and the
 * exchange with the buffer, cell by cell). The prelude defines PLB_LOCAL (the fixed work-group
 * size), PLB_DAMAGE (0: heights are read-only and damage is compiled out) and PLB_TOOLS (0: no
 * blender or eraser code).
 */

#if PLB_TOOLS
/* A blender or eraser over the cell (x, y) with pressure ps: lead moves between the cell and the
   cell's own entry of the tool's buffer (4.3.4). */
static inline void plb_tool_cell(__global float* G, __global float* C, __global float* W,
                                 __global float* tools, __global const int* di, __global const float* df,
                                 const float ps, const int x, const int y, const int width) {
  int e = (ps > 0.0f) ? plb_tool_entry(x - di[PLB_DI_BASEX], y - di[PLB_DI_BASEY],
                                       di[PLB_DI_SHA], di[PLB_DI_SHB], di[PLB_DI_FLIP],
                                       di[PLB_DI_BUFR])
                      : -1;
  if (e < 0) return;
  size_t c = (size_t)y * width + x;
  __global float* bp = tools + di[PLB_DI_BUF] + PLB_TOOL_ENTRY_FLOATS * (size_t)e;
  float paper[3] = {G[c], C[c], W[c]};
  float buf[3] = {bp[0], bp[1], bp[2]};
  plb_tool_transfer(ps, df[PLB_DF_LIFT], df[PLB_DF_DEPOSIT], df[PLB_DF_T], di[PLB_DI_KIND] == PLB_TOOL_ERASER,
                    paper, buf);
  G[c] = paper[0];
  C[c] = paper[1];
  W[c] = paper[2];
  bp[0] = buf[0];
  bp[1] = buf[1];
  bp[2] = buf[2];
}
#endif

/* The arguments every dab kernel begin with: the paper, the batch and its schedule (the host
   sets them in one call, lib/device/opencl/cl_paper.cpp). */
#define PLB_DAB_ARGS                                                                            \
  __global float* restrict hgt, __global float* restrict G, __global float* restrict C,          \
      __global float* restrict W, __global float* restrict S, const int width, const int height, \
      __global const int* restrict dab_i, __global const float* restrict dab_f,                  \
      __global const int* restrict vert_xy, __global const float* restrict vert_v,               \
      __global const int* restrict lane_start, __global const int* restrict lane_count,          \
      __global const int* restrict order


/*
 * The fused exact kernel. Same equations and the same float operations, in the same order, as
 * the three-phase kernel it replaced (pressure at every cell of the box, grains, cells: a
 * work-group per lane, its work-items sharing each phase); only the work is laid out
 * differently: a dab's rows are cut into chunks of PLB_VW cells starting at each phase's first
 * column, and each phase computes a chunk at once in vector lanes, with no branch on values
 * (lanes outside a region are computed and masked; a lane's value does not depend on where its
 * chunk starts, so the bits do not either):
 *   P. the pressure at the chunk's cell centres (plb_row_pressure: the fan's triangles tested
 *      for all lanes at once, the first triangle holding a lane kept for it, as in
 *      plb_tip_pressure)                                     -> scratch plane 0
 *   G. the grains with these origins (plb_grain)             -> scratch planes 1-12 (L, B, E)
 *   C. the cells gather their four grains in plb_cell_gather's order, take the deposit and the
 *      damage, and are stored lane by lane where a chunk leaves the dab's cells.
 * A blender or eraser dab (4.3.4) has no grains: in P each chunk of its cells takes the pressure
 * and then, lane by lane, every covered cell exchanges lead with its own entry of the tool's
 * buffer (plb_tool_cell; the buffer's rotation is a bijection, so no two cells share an entry
 * and the cells stay independent); G and C have no items.
 * Each lane (work-group) also has a clip rectangle: it updates only the cells of the dab's box
 * inside it, computing the grains and pressures one cell beyond it that those cells need. A
 * lane of the level schedule clips to the whole paper; a tile of paper that takes no damage
 * (heights never change, so cells are independent given the ordered dabs) clips to the tile,
 * and all tiles run in one launch.
 * Scratch per work-group: 13 planes of plane floats; a dab's region has rows of stride SW.
 */
#if PLB_VW == 1
#define PLB_VLOAD(p) (*(p))
#define PLB_TO_F(x) ((float)(x))
#define PLB_L2I(m) ((int)(m))
#define PLB_I2L(m) ((long)(m))
#define PLB_IOTA 0
#define plb_vi int
#define plb_vl long
#else
#define PLB_CAT_(a, b) a##b
#define PLB_CAT(a, b) PLB_CAT_(a, b)
#define PLB_VLOAD(p) PLB_CAT(vload, PLB_VW)(0, p)
#define PLB_TO_F(x) PLB_CAT(convert_float, PLB_VW)(x)
#define PLB_L2I(m) PLB_CAT(convert_int, PLB_VW)(m)
#define PLB_I2L(m) PLB_CAT(convert_long, PLB_VW)(m)
#define plb_vi PLB_CAT(int, PLB_VW)
#define plb_vl PLB_CAT(long, PLB_VW)
#if PLB_VW == 2
#define PLB_IOTA ((int2)(0, 1))
#elif PLB_VW == 4
#define PLB_IOTA ((int4)(0, 1, 2, 3))
#elif PLB_VW == 8
#define PLB_IOTA ((int8)(0, 1, 2, 3, 4, 5, 6, 7))
#elif PLB_VW == 16
#define PLB_IOTA ((int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))
#else
#error "PLB_VW must be 1, 2, 4, 8 or 16"
#endif
#endif
#define plb_vf PLB_GREAL

#if PLB_CONST_H
#define PLB_HVLOAD(i) ((plb_vf)PLB_HCONST)
#else
#define PLB_HVLOAD(i) PLB_VLOAD(hgt + (i))
#endif
#if PLB_SATURATION
#define PLB_SVLOAD(i) PLB_VLOAD(S + (i))
#else
#define PLB_SVLOAD(i) ((plb_vf)1.0f)
#endif

/* The integers of the fan's tests: 64-bit, or 32-bit where the host has proven that every value
   fits (PLB_NARROW 1: every vertex and box cell centre of the batch within 64 cells of its dab's
   main point, so cross products stay below 8 * (64 * 256)^2 = 2^31). */
#ifndef PLB_NARROW
#define PLB_NARROW 0
#endif
#if PLB_NARROW
#define plb_es int
#define plb_ev plb_vi
#define PLB_E2I(m) (m)
#define PLB_EFROMI(v) (v)
#else
#define plb_es long
#define plb_ev plb_vl
#define PLB_E2I(m) PLB_L2I(m)
#define PLB_EFROMI(v) PLB_I2L(v)
#endif

/* plb_tip_pressure at the cell centres (x0 + k, y), k < PLB_VW: the same integers (spoke cross
   products X_i, polygon edge e0, area; all taken relative to the main point c, which changes no
   value of these translation-invariant expressions) and the same float expression, for all lanes
   at once. A lane takes the first fan triangle holding it; a lane no triangle holds is 0. */
static inline plb_vf plb_row_pressure(const int x0, const int y, const long cx, const long cy, const float cval,
                                      __global const int* vx, __global const float* vv, const int n) {
  const plb_vf zero = (plb_vf)0.0f;
  if (n <= 0) return zero;
  const plb_es dpy = (plb_es)((long)y * PLB_FIXED_ONE + PLB_FIXED_ONE / 2 - cy);
  const plb_ev dpx = (plb_ev)(plb_es)((long)x0 * PLB_FIXED_ONE + PLB_FIXED_ONE / 2 - cx) +
                     PLB_EFROMI(PLB_IOTA) * (plb_es)PLB_FIXED_ONE;
  const long dpx_lo = (long)x0 * PLB_FIXED_ONE + PLB_FIXED_ONE / 2 - cx;
  const long dpx_hi = dpx_lo + (long)(PLB_VW - 1) * PLB_FIXED_ONE;
  const plb_es a0 = (plb_es)(vx[0] - cx), b0 = (plb_es)(vx[1] - cy);
  const plb_ev X0 = a0 * dpy - b0 * dpx;
  /* Xi: the spoke cross product of v_i, computed only for the triangles the boxes below keep
     (xi_ok 0: the last triangle was skipped, so v_i's has not been computed yet) */
  plb_ev Xi = X0;
  int xi_ok = 1;
  plb_es ax = a0, ay = b0;
  plb_ev found = (plb_ev)0, s0 = (plb_ev)0, s1 = (plb_ev)0, s2 = (plb_ev)0;
  plb_vf sa = zero, sb = zero, sinv = zero;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1 == n) ? 0 : i + 1;
    const plb_es bx = (plb_es)(vx[2 * j] - cx), by = (plb_es)(vx[2 * j + 1] - cy);
    const long area = (long)ax * (long)by - (long)ay * (long)bx; /* plb_edge(c, a, b) */
    const plb_es eax = ax, eay = ay;
    ax = bx;
    ay = by;
    /* a point of the closed triangle (c, a, b) lies in its bounding box: a triangle whose box
       misses the row, or this chunk's lanes, holds none of them (exact, like the tests) */
    if (area == 0 || dpy < min(min(eay, by), (plb_es)0) || dpy > max(max(eay, by), (plb_es)0) ||
        dpx_hi < min(min(eax, bx), (plb_es)0) || dpx_lo > max(max(eax, bx), (plb_es)0)) {
      xi_ok = 0;
      continue;
    }
    if (!xi_ok) Xi = eax * dpy - eay * dpx;
    const plb_ev Xj = (j == 0) ? X0 : bx * dpy - by * dpx;
    const plb_ev e2 = Xi, e1 = -Xj; /* weights of v_j and v_i, times the area */
    Xi = Xj;
    xi_ok = 1;
    const plb_ev e0 = (bx - eax) * (dpy - eay) - (by - eay) * (dpx - eax); /* plb_edge(a, b, p) */
    plb_ev in;
    if (area > 0) in = (e1 >= 0) & (e2 >= 0) & (e0 >= 0);
    else in = (e1 <= 0) & (e2 <= 0) & (e0 <= 0);
    const plb_ev take = in & (found == (plb_ev)0);
    found = found | in;
    s0 = select(s0, e0, take);
    s1 = select(s1, e1, take);
    s2 = select(s2, e2, take);
    const plb_vi t = PLB_E2I(take);
    sa = select(sa, (plb_vf)vv[i], t);
    sb = select(sb, (plb_vf)vv[j], t);
    sinv = select(sinv, (plb_vf)((float)1 / (float)area), t);
  }
  const plb_vf v = (PLB_TO_F(s0) * cval + PLB_TO_F(s1) * sa + PLB_TO_F(s2) * sb) * sinv;
  return select(zero, max(v, zero), PLB_E2I(found));
}

/* Stores lanes [lo, hi) of v at p[lo..hi). */
static inline void plb_vstore_part(const plb_vf v, __global float* p, const int lo, const int hi) {
#if PLB_VW == 1
  if (lo < hi) *p = v;
#else
  if (lo == 0 && hi == PLB_VW) {
    PLB_CAT(vstore, PLB_VW)(v, 0, p);
    return;
  }
  float t[PLB_VW];
  PLB_CAT(vstore, PLB_VW)(v, 0, t);
  for (int k = lo; k < hi; ++k) p[k] = t[k];
#endif
}

/* Whether some lane of a comparison's result is true (a scalar comparison gives 1, a vector
   one all bits). */
#if PLB_VW == 1
#define PLB_ANY(m) ((m) != 0)
#else
#define PLB_ANY(m) any(m)
#endif

/* 1 (all bits) in the lanes k with lo <= x0 + k < hi. */
#define PLB_LANES_IN(x0, lo, hi) (((x0) + PLB_IOTA >= (lo)) & ((x0) + PLB_IOTA < (hi)))

/* The pressures of plb_row_pressure over a region of rows chunks (pch chunks of PLB_VW cells from
   column x0, rows y0 .. y0 + rows - 1; out[r * stride + k * PLB_VW] is the chunk's first lane), for
   one work-item: the region is zeroed, then the fan's triangles run in reverse order, each over
   the chunks of the rows its bounding box covers, and a lane the triangle holds takes its value,
   so the first triangle holding a lane writes it last. The integers and the float expression
   are plb_row_pressure's, so are the values; lanes outside the box columns [bx0, bx1) stay 0. */
static inline void plb_box_pressure(__global float* out, const int stride, const int x0, const int y0,
                                    const int pch, const int rows, const int bx0, const int bx1, const long cx,
                                    const long cy, const float cval, __global const int* vx,
                                    __global const float* vv, const int n) {
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < pch; ++k) {
#if PLB_VW == 1
      out[r * stride + k] = 0.0f;
#else
      PLB_CAT(vstore, PLB_VW)((plb_vf)0.0f, 0, out + r * stride + k * PLB_VW);
#endif
    }
  const long hc = PLB_FIXED_ONE / 2; /* a cell centre's offset */
  for (int t = n - 1; t >= 0; --t) {
    const int j = (t + 1 == n) ? 0 : t + 1;
    const plb_es ax = (plb_es)(vx[2 * t] - cx), ay = (plb_es)(vx[2 * t + 1] - cy);
    const plb_es bx = (plb_es)(vx[2 * j] - cx), by = (plb_es)(vx[2 * j + 1] - cy);
    const long area = (long)ax * (long)by - (long)ay * (long)bx;
    if (area == 0) continue;
    /* the cells whose centres lie in the triangle's box: centre x * ONE + ONE / 2 within
       [c + min, c + max] (>> 8 is floor division by PLB_FIXED_ONE) */
    const long mx = min(min((long)ax, (long)bx), 0L), Mx = max(max((long)ax, (long)bx), 0L);
    const long my = min(min((long)ay, (long)by), 0L), My = max(max((long)ay, (long)by), 0L);
    const int ylo = max(y0, (int)(-((hc - cy - my) >> 8))), yhi = min(y0 + rows - 1, (int)((cy + My - hc) >> 8));
    const int xlo = (int)(-((hc - cx - mx) >> 8)), xhi = (int)((cx + Mx - hc) >> 8);
    const int k0 = max(0, (xlo - x0) / PLB_VW), k1 = min(pch - 1, (xhi - x0) < 0 ? -1 : (xhi - x0) / PLB_VW);
    const float inv = (float)1 / (float)area, va = vv[t], vb = vv[j];
    for (int y = ylo; y <= yhi; ++y) {
      const plb_es dpy = (plb_es)((long)y * PLB_FIXED_ONE + hc - cy);
      for (int k = k0; k <= k1; ++k) {
        const int xc = x0 + k * PLB_VW;
        const plb_ev dpx = (plb_ev)(plb_es)((long)xc * PLB_FIXED_ONE + hc - cx) +
                           PLB_EFROMI(PLB_IOTA) * (plb_es)PLB_FIXED_ONE;
        const plb_ev e2 = ax * dpy - ay * dpx, e1 = -(bx * dpy - by * dpx);
        const plb_ev e0 = (bx - ax) * (dpy - ay) - (by - ay) * (dpx - ax);
        plb_ev in;
        if (area > 0) in = (e1 >= 0) & (e2 >= 0) & (e0 >= 0);
        else in = (e1 <= 0) & (e2 <= 0) & (e0 <= 0);
        const plb_vi m = PLB_E2I(in) & PLB_LANES_IN(xc, bx0, bx1);
        const plb_vf v = (PLB_TO_F(e0) * cval + PLB_TO_F(e1) * (plb_vf)va + PLB_TO_F(e2) * (plb_vf)vb) * (plb_vf)inv;
        __global float* o = out + (y - y0) * stride + k * PLB_VW;
        const plb_vf old = PLB_VLOAD(o);
#if PLB_VW == 1
        *o = m ? max(v, 0.0f) : old;
#else
        PLB_CAT(vstore, PLB_VW)(select(old, max(v, (plb_vf)0.0f), m), 0, o);
#endif
      }
    }
  }
}

__kernel __attribute__((reqd_work_group_size(PLB_LOCAL, 1, 1)))
void plb_apply_fused(PLB_DAB_ARGS, __global float* restrict scratch, const int plane,
                     __global const int* restrict lane_clip, const float Fs, const float Fv, const float wgt,
                     __global const float* restrict relief, const float hold,
                     __global float* restrict tools, const int lane_base) {
  const float inv_ft = 1.0f / (Fs + Fv); /* 1/F_t: the cells' capacity (plb_cell_deposit) */
  const int lane = lane_base + get_group_id(0);
  const int lid = get_local_id(0);
  __global float* sps = scratch + (size_t)get_group_id(0) * PLB_SCRATCH_FLOATS * (size_t)plane;
  __global float* sg = sps + plane;
  const int first = lane_start[lane];
  const int count = lane_count[lane];
  const int kx0 = lane_clip[4 * lane], ky0 = lane_clip[4 * lane + 1];
  const int kx1 = lane_clip[4 * lane + 2], ky1 = lane_clip[4 * lane + 3];

  for (int n = 0; n < count; ++n) {
    const int d = order[first + n];
    __global const int* di = dab_i + (size_t)d * PLB_DAB_INTS;
    __global const float* df = dab_f + (size_t)d * PLB_DAB_REALS;
    const int bx0 = di[PLB_DI_BX0], by0 = di[PLB_DI_BY0], bx1 = di[PLB_DI_BX1], by1 = di[PLB_DI_BY1];
    /* the cells this lane updates, the grains they gather (origins in the grain box
       [b0, b1 - 1)) and the pressures those grains read */
    const int cx0 = max(bx0, kx0), cy0 = max(by0, ky0), cx1 = min(bx1, kx1), cy1 = min(by1, ky1);
    const int gx0 = max(cx0 - 1, bx0), gy0 = max(cy0 - 1, by0), gx1 = min(cx1, bx1 - 1), gy1 = min(cy1, by1 - 1);
    /* uniform across the work-group: no cell, or no grain, leaves the dab without effect */
    const int kind = di[PLB_DI_KIND];
    const int pencil = (kind == PLB_TOOL_PENCIL) ? 1 : 0;
    const int live = (cx0 < cx1 && cy0 < cy1 && gx0 < gx1 && gy0 < gy1 && pencil) ? 1 : 0;
    /* a blender or eraser (4.3.4): no grains; each of its cells takes its pressure and exchanges
       lead with its own buffer entry, in P (cells are independent; G and C have nothing to do) */
    const int tlive = (cx0 < cx1 && cy0 < cy1 && !pencil) ? 1 : 0;
    const int px0 = gx0, py0 = gy0, px1 = gx1 + 1, py1 = gy1 + 1;
    /* Each phase's chunks start at its region's first column (not on the paper's multiples of
       PLB_VW: a tip 12 cells wide is one chunk of 16, not two), so a row's last chunk may reach
       past the region: those lanes are masked, and the scratch region, one chunk wider on
       either side, holds them. Region origin: one chunk left of the pressures, one row above. */
    const int pw = (px1 - px0 + PLB_VW - 1) / PLB_VW;
    const int ax = px0 - PLB_VW, ay = py0 - 1;
    const int SW = pw * PLB_VW + 2 * PLB_VW;
    const int pa = px0, pch = live ? pw : 0;
    const int ga = gx0, gch = live ? (gx1 - ga + PLB_VW - 1) / PLB_VW : 0;
    const int ca = cx0, cch = live ? (cx1 - ca + PLB_VW - 1) / PLB_VW : 0;
    const int nv = di[PLB_DI_NVERTS];
    __global const int* vx = vert_xy + 2 * (size_t)di[PLB_DI_VFIRST];
    __global const float* vv = vert_v + di[PLB_DI_VFIRST];
    const long ccx = di[PLB_DI_CX], ccy = di[PLB_DI_CY];
    const float cval = df[PLB_DF_CVAL];

    /* P: pressure distribution over the tip (3.4.2) */
#if PLB_TOOLS
    const int tch = tlive ? (cx1 - ca + PLB_VW - 1) / PLB_VW : 0;
    const int titems = tch * (cy1 - cy0);
    for (int it = lid; it < titems; it += PLB_LOCAL) {
      const int y = cy0 + it / tch, x0 = ca + (it % tch) * PLB_VW;
      const plb_vf v = plb_row_pressure(x0, y, ccx, ccy, cval, vx, vv, nv);
      float pv[PLB_VW];
#if PLB_VW == 1
      pv[0] = v;
#else
      PLB_CAT(vstore, PLB_VW)(v, 0, pv);
#endif
      const int lo = max(cx0, x0) - x0, hi = min(cx1, x0 + PLB_VW) - x0;
      for (int k = lo; k < hi; ++k) plb_tool_cell(G, C, W, tools, di, df, pv[k], x0 + k, y, width);
    }
#endif
#if PLB_LOCAL == 1
    /* one work-item: the fan's triangles one after another over the chunks their boxes cover */
    plb_box_pressure(sps + (py0 - ay) * SW + (pa - ax), SW, pa, py0, pch, py1 - py0, bx0, bx1, ccx, ccy, cval, vx,
                     vv, live ? nv : 0);
#else
    const int pitems = pch * (py1 - py0);
    for (int it = lid; it < pitems; it += PLB_LOCAL) {
      const int y = py0 + it / pch, x0 = pa + (it % pch) * PLB_VW;
      const plb_vf v = plb_row_pressure(x0, y, ccx, ccy, cval, vx, vv, nv);
      const plb_vf m = select((plb_vf)0.0f, v, PLB_LANES_IN(x0, bx0, bx1));
#if PLB_VW == 1
      sps[(y - ay) * SW + (x0 - ax)] = m;
#else
      PLB_CAT(vstore, PLB_VW)(m, 0, sps + (y - ay) * SW + (x0 - ax));
#endif
    }
#endif
    barrier(CLK_GLOBAL_MEM_FENCE);

    /* G: grains bite the lead (3.4.3-3.4.5), from the heights before the dab */
    const float ba = df[PLB_DF_BA], da = df[PLB_DF_DA];
    const int gitems = gch * (gy1 - gy0);
    for (int it = lid; it < gitems; it += PLB_LOCAL) {
      const int gy = gy0 + it / gch, x0 = ga + (it % gch) * PLB_VW;
      const int r = (gy - ay) * SW + (x0 - ax);
      plb_vf pp[4], hh[4], L4[4], B4[4], E4[4];
      pp[0] = PLB_VLOAD(sps + r);
      pp[1] = PLB_VLOAD(sps + r + SW);
      pp[2] = PLB_VLOAD(sps + r + SW + 1);
      pp[3] = PLB_VLOAD(sps + r + 1);
      const plb_vi touched = ((pp[0] > 0.0f) | (pp[1] > 0.0f) | (pp[2] > 0.0f) | (pp[3] > 0.0f)) &
                             PLB_LANES_IN(x0, gx0, gx1);
      if (!PLB_ANY(touched)) { /* no lane pressed (the rows and corners the tip misses): zeros */
        for (int k = 0; k < PLB_GRAIN_FLOATS; ++k) {
#if PLB_VW == 1
          sg[(size_t)k * plane + r] = 0.0f;
#else
          PLB_CAT(vstore, PLB_VW)((plb_vf)0.0f, 0, sg + (size_t)k * plane + r);
#endif
        }
        continue;
      }
      const size_t r0 = (size_t)gy * width + x0, r1 = r0 + width;
      hh[0] = PLB_HVLOAD(r0);
      hh[1] = PLB_HVLOAD(r1);
      hh[2] = PLB_HVLOAD(r1 + 1);
      hh[3] = PLB_HVLOAD(r0 + 1);
      plb_grain(hh, pp, Fs, Fv, ba, da, wgt, L4, B4, E4);
      for (int k = 0; k < 4; ++k) {
        const plb_vf l = select((plb_vf)0.0f, L4[k], touched), b = select((plb_vf)0.0f, B4[k], touched);
        const plb_vf e = select((plb_vf)0.0f, E4[k], touched);
#if PLB_VW == 1
        sg[(size_t)k * plane + r] = l;
        sg[(size_t)(4 + k) * plane + r] = b;
        sg[(size_t)(8 + k) * plane + r] = e;
#else
        PLB_CAT(vstore, PLB_VW)(l, 0, sg + (size_t)k * plane + r);
        PLB_CAT(vstore, PLB_VW)(b, 0, sg + (size_t)(4 + k) * plane + r);
        PLB_CAT(vstore, PLB_VW)(e, 0, sg + (size_t)(8 + k) * plane + r);
#endif
      }
    }
    barrier(CLK_GLOBAL_MEM_FENCE);

    /* C: cells take the deposit (3.4.4) and the damage (3.4.5); the four grains with the cell as
       a corner in plb_cell_gather's order: (x-1,y-1) k=2, (x-1,y) k=3, (x,y-1) k=1, (x,y) k=0 */
    const float msat = df[PLB_DF_MSAT], gp = df[PLB_DF_GP], cp = df[PLB_DF_CP], wp = df[PLB_DF_WP];
    const int citems = cch * (cy1 - cy0);
    for (int it = lid; it < citems; it += PLB_LOCAL) {
      const int y = cy0 + it / cch, x0 = ca + (it % cch) * PLB_VW;
      const int r = (y - ay) * SW + (x0 - ax);
      const plb_vi left = PLB_LANES_IN(x0 - 1, gx0, gx1), here = PLB_LANES_IN(x0, gx0, gx1);
      const int up = (y - 1 >= gy0 && y - 1 < gy1) ? 1 : 0, row = (y >= gy0 && y < gy1) ? 1 : 0;
      plb_vf Lsum = (plb_vf)0.0f, Bsum = (plb_vf)0.0f, Emax = (plb_vf)0.0f;
      const plb_vf z = (plb_vf)0.0f;
      for (int q = 0; q < 4; ++q) {
        const int k = (q == 0) ? 2 : (q == 1) ? 3 : (q == 2) ? 1 : 0;
        const int o = r - ((q < 2) ? 1 : 0) - ((q == 0 || q == 2) ? SW : 0);
        if (!((q == 0 || q == 2) ? up : row)) continue;
        const plb_vi m = (q < 2) ? left : here;
        Lsum += select(z, PLB_VLOAD(sg + (size_t)k * plane + o), m);
        Bsum += select(z, PLB_VLOAD(sg + (size_t)(4 + k) * plane + o), m);
        Emax = max(Emax, select(z, PLB_VLOAD(sg + (size_t)(8 + k) * plane + o), m));
      }
      const plb_vi dep = (Lsum > 0.0f) | (Bsum > 0.0f);
#if PLB_DAMAGE
      if (!PLB_ANY(dep) && !PLB_ANY(Emax > 0.0f)) continue; /* no lane changes */
#else
      if (!PLB_ANY(dep)) continue;
#endif
      const size_t c = (size_t)y * width + x0;
      const plb_vf g0 = PLB_VLOAD(G + c), c0 = PLB_VLOAD(C + c), w0 = PLB_VLOAD(W + c), s0 = PLB_SVLOAD(c);
      plb_vf gg = g0, cl = c0, wx = w0, sv = s0;
#if PLB_HOLD
      const plb_vf inv_cap = inv_ft / plb_capacity(PLB_VLOAD(relief + c), hold);
#else
      const plb_vf inv_cap = (plb_vf)inv_ft; /* the thesis's F_t in every cell */
#endif
      plb_cell_deposit(Lsum, Bsum, msat, gp, cp, wp, inv_cap, &gg, &cl, &wx, &sv);
      const int lo = max(cx0, x0) - x0, hi = min(cx1, x0 + PLB_VW) - x0;
      plb_vstore_part(select(g0, gg, dep), G + c, lo, hi);
      plb_vstore_part(select(c0, cl, dep), C + c, lo, hi);
      plb_vstore_part(select(w0, wx, dep), W + c, lo, hi);
#if PLB_SATURATION
      plb_vstore_part(select(s0, sv, dep), S + c, lo, hi);
#endif
#if PLB_DAMAGE
      const plb_vf h0 = PLB_VLOAD(hgt + c);
      plb_vstore_part(select(h0, clamp(h0 - Emax, 0.0f, 1.0f), Emax > 0.0f), hgt + c, lo, hi);
#endif
    }
    /* no barrier here: the next dab's P writes only plane 0, and its barrier comes before
       anything reads what C wrote or writes what C read */
  }
}
