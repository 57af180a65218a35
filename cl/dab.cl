#ifndef PLB_RASTER /* the visibility program (cl/raster.cl) leaves the dab kernels out */
/*
 * Ordered dab batches on the paper (3.4). The host (lib/scheduler.cpp) splits a batch into
 * levels of lanes: a lane is a list of dabs that run in order; the lanes of one launch never
 * share a cell of their footprints grown by one cell, so they run concurrently, one work-group
 * each, and launches run level after level.
 *
 * Inside a work-group, one dab is three phases over its grown bounding box, all work-items
 * looping the same number of times (no barrier sits in a loop whose trip count differs between
 * work-items: pocl#1167):
 *   0. pressure ps at every cell centre of the box (3.4.2)              -> scratch ps
 *   1. every grain of the box bites the lead (3.4.3-3.4.5): its corners' shares of L, B and
 *      the damage E, from the heights as they were before the dab      -> scratch grains
 *   2. every cell sums its four grains, takes the deposit with saturation into G, C, W, S and
 *      is lowered by the largest damage (3.4.4, 3.4.5). Only this work-item touches this cell.
 * The barrier after phase 0 of the next dab also separates its phase 1 from this phase 2.
 * A blender or eraser dab skips phase 1 and in phase 2 exchanges lead between each covered
 * cell and that cell's own entry of the tool's buffer (4.3.4), so its cells stay independent.
 * The prelude defines PLB_LOCAL (the fixed work-group size), PLB_DAMAGE (0: heights are
 * read-only and damage is compiled out) and PLB_TOOLS (0: no blender or eraser code).
 */

__kernel __attribute__((reqd_work_group_size(PLB_LOCAL, 1, 1)))
void plb_apply_dabs(__global float* restrict hgt, __global float* restrict G,
                    __global float* restrict C, __global float* restrict W,
                    __global float* restrict S, const int width, const int height,
                    __global const int* restrict dab_i, __global const float* restrict dab_f,
                    __global const int* restrict vert_xy, __global const float* restrict vert_v,
                    __global const int* restrict lane_start, __global const int* restrict lane_count,
                    __global const int* restrict order, __global float* restrict scratch,
                    const int scratch_stride, const float Fs, const float Fv, const float wgt,
                    __global float* restrict tools, const int lane_base) {
  const int lane = lane_base + get_group_id(0);
  const int lid = get_local_id(0);
  /* per work-group: ps (one per cell), then 12 per grain: L[4], B[4], E[4] */
  __global float* sps = scratch + (size_t)get_group_id(0) * 13 * (size_t)scratch_stride;
  __global float* sg = sps + scratch_stride;
  const int first = lane_start[lane];
  const int count = lane_count[lane];

  for (int n = 0; n < count; ++n) {
    const int d = order[first + n];
    __global const int* di = dab_i + (size_t)d * PLB_DAB_INTS;
    __global const float* df = dab_f + (size_t)d * PLB_DAB_REALS;
    const int bx0 = di[PLB_DI_BX0], by0 = di[PLB_DI_BY0];
    const int bw = di[PLB_DI_BX1] - bx0, bh = di[PLB_DI_BY1] - by0;
    const int area = (bw > 0 && bh > 0) ? bw * bh : 0;
    const int trips = (area + PLB_LOCAL - 1) / PLB_LOCAL;
    /* grains with all four corners in the box: origins [bx0, bx0+bw-1) x [by0, by0+bh-1);
       no other grain can be touched (the box is the tip's cells grown by one) */
    const int kind = di[PLB_DI_KIND];
    const int gw = bw - 1, gh = bh - 1;
    /* blenders and erasers have no grain phase: they work cell by cell (4.3.4) */
    const int garea = (gw > 0 && gh > 0 && kind == 0) ? gw * gh : 0;
    const int gtrips = (garea + PLB_LOCAL - 1) / PLB_LOCAL;
    const int nv = di[PLB_DI_NVERTS];
    __global const int* vx = vert_xy + 2 * (size_t)di[PLB_DI_VFIRST];
    __global const float* vv = vert_v + di[PLB_DI_VFIRST];
    const long cx = di[PLB_DI_CX], cy = di[PLB_DI_CY];
    const float cval = df[PLB_DF_CVAL];

    /* phase 0: pressure distribution over the tip (3.4.2) */
    for (int t = 0; t < trips; ++t) {
      int idx = t * PLB_LOCAL + lid;
      if (idx < area) {
        int x = bx0 + idx % bw, y = by0 + idx / bw;
        long px = (long)x * PLB_FIXED_ONE + PLB_FIXED_ONE / 2;
        long py = (long)y * PLB_FIXED_ONE + PLB_FIXED_ONE / 2;
        sps[idx] = plb_tip_pressure(px, py, cx, cy, cval, vx, vv, nv);
      }
    }
    barrier(CLK_GLOBAL_MEM_FENCE);

    /* phase 1: grains bite the lead (3.4.3-3.4.5) */
    const float ba = df[PLB_DF_BA], da = df[PLB_DF_DA], msat = df[PLB_DF_MSAT];
    const float gp = df[PLB_DF_GP], cp = df[PLB_DF_CP], wp = df[PLB_DF_WP];
    for (int t = 0; t < gtrips; ++t) {
      int gi = t * PLB_LOCAL + lid;
      if (gi < garea) {
        int lx = gi % gw, ly = gi / gw;
        int gx = bx0 + lx, gy = by0 + ly;
        /* corners h1=(x,y) h2=(x,y+1) h3=(x+1,y+1) h4=(x+1,y) */
        float pp[4], hh[4];
        pp[0] = sps[ly * bw + lx];
        pp[1] = sps[(ly + 1) * bw + lx];
        pp[2] = sps[(ly + 1) * bw + lx + 1];
        pp[3] = sps[ly * bw + lx + 1];
        __global float* out = sg + (size_t)gi * 12;
        if (pp[0] > 0.0f || pp[1] > 0.0f || pp[2] > 0.0f || pp[3] > 0.0f) {
          size_t r0 = (size_t)gy * width + gx, r1 = r0 + width;
          hh[0] = hgt[r0];
          hh[1] = hgt[r1];
          hh[2] = hgt[r1 + 1];
          hh[3] = hgt[r0 + 1];
          float L4[4], B4[4], E4[4];
          plb_grain(hh, pp, Fs, Fv, ba, da, wgt, L4, B4, E4);
          for (int k = 0; k < 4; ++k) {
            out[k] = L4[k];
            out[4 + k] = B4[k];
            out[8 + k] = E4[k];
          }
        } else {
          for (int k = 0; k < 12; ++k) out[k] = 0.0f;
        }
      }
    }
    barrier(CLK_GLOBAL_MEM_FENCE);

    /* phase 2: cells take the deposit (3.4.4) and the damage (3.4.5) */
    for (int t = 0; t < trips; ++t) {
      int idx = t * PLB_LOCAL + lid;
#if PLB_TOOLS
      if (idx < area && kind != 0) {
        float ps = sps[idx];
        int x = bx0 + idx % bw, y = by0 + idx / bw;
        int e = (ps > 0.0f) ? plb_tool_entry(x - di[PLB_DI_BASEX], y - di[PLB_DI_BASEY],
                                             di[PLB_DI_SHA], di[PLB_DI_SHB], di[PLB_DI_FLIP],
                                             di[PLB_DI_BUFR])
                            : -1;
        if (e >= 0) {
          size_t c = (size_t)y * width + x;
          __global float* bp = tools + di[PLB_DI_BUF] + 3 * (size_t)e;
          float paper[3] = {G[c], C[c], W[c]};
          float buf[3] = {bp[0], bp[1], bp[2]};
          plb_tool_transfer(ps, df[PLB_DF_LIFT], df[PLB_DF_DEPOSIT], df[PLB_DF_T], kind == 3,
                            paper, buf);
          G[c] = paper[0];
          C[c] = paper[1];
          W[c] = paper[2];
          bp[0] = buf[0];
          bp[1] = buf[1];
          bp[2] = buf[2];
        }
      } else
#endif
      if (idx < area) {
        int lx = idx % bw, ly = idx / bw;
        float Lsum = 0.0f, Bsum = 0.0f, Emax = 0.0f;
        /* the grains with this cell as corner k: (lx-1,ly-1) k=2, (lx-1,ly) k=3,
           (lx,ly-1) k=1, (lx,ly) k=0, in the order the reference adds them */
        for (int q = 0; q < 4; ++q) {
          int ox = lx - ((q < 2) ? 1 : 0);
          int oy = ly - ((q == 0 || q == 2) ? 1 : 0);
          if (ox < 0 || oy < 0 || ox >= gw || oy >= gh) continue;
          int k = (q == 0) ? 2 : (q == 1) ? 3 : (q == 2) ? 1 : 0;
          __global const float* g = sg + (size_t)(oy * gw + ox) * 12;
          Lsum += g[k];
          Bsum += g[4 + k];
          Emax = max(Emax, g[8 + k]);
        }
        if (Lsum > 0.0f || Bsum > 0.0f) {
          size_t c = (size_t)(by0 + ly) * width + (bx0 + lx);
          float gg = G[c], cl = C[c], wx = W[c], s = S[c];
          plb_cell_deposit(Lsum, Bsum, msat, gp, cp, wp, &gg, &cl, &wx, &s);
          G[c] = gg;
          C[c] = cl;
          W[c] = wx;
          S[c] = s;
        }
#if PLB_DAMAGE
        if (Emax > 0.0f) {
          size_t c = (size_t)(by0 + ly) * width + (bx0 + lx);
          hgt[c] = clamp(hgt[c] - Emax, 0.0f, 1.0f);
        }
#endif
      }
    }
    /* no barrier here: the next dab's phase 0 writes only ps, and its barrier comes before
       anything reads what this phase wrote */
  }
}

#endif
