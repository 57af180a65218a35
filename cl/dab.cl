/*
 * Ordered dab batches on the paper (3.4). The host splits a batch into lanes: the dabs of one
 * lane overlap (transitively) and must run in order; dabs of different lanes never share a cell
 * of their footprints grown by one cell, so lanes run concurrently, one work-group each.
 *
 * Inside a work-group, one dab is three phases over its grown bounding box, all work-items
 * looping the same number of times (no barrier sits in a loop whose trip count differs between
 * work-items: pocl#1167):
 *   0. pressure ps at every cell centre of the box           -> scratch_ps
 *   1. per cell: gather its (up to) four grains, sum L, B and the largest damage E, deposit
 *      lead into G, C, W with saturation S (only this work-item touches this cell's lead)
 *                                                              -> scratch_e
 *   2. lower the heights by E (after every grain has read the heights from before the dab)
 * The prelude defines PLB_LOCAL (the fixed work-group size) and PLB_DAMAGE (0: heights are
 * read-only, phase 2 is compiled out).
 */

__kernel __attribute__((reqd_work_group_size(PLB_LOCAL, 1, 1)))
void plb_apply_dabs(__global float* restrict hgt, __global float* restrict G,
                    __global float* restrict C, __global float* restrict W,
                    __global float* restrict S, const int width, const int height,
                    __global const int* restrict dab_i, __global const float* restrict dab_f,
                    __global const int* restrict vert_xy, __global const float* restrict vert_v,
                    __global const int* restrict lane_start, __global const int* restrict lane_count,
                    __global const int* restrict order, __global float* restrict scratch,
                    const int scratch_stride, const float Fs, const float Fv, const float wgt) {
  const int lane = get_group_id(0);
  const int lid = get_local_id(0);
  __global float* sps = scratch + (size_t)lane * 2 * (size_t)scratch_stride;
  __global float* se = sps + scratch_stride;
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

    /* phase 1: grains bite the lead, cells take the deposit (3.4.3, 3.4.4) */
    const float ba = df[PLB_DF_BA], da = df[PLB_DF_DA], msat = df[PLB_DF_MSAT];
    const float gp = df[PLB_DF_GP], cp = df[PLB_DF_CP], wp = df[PLB_DF_WP];
    for (int t = 0; t < trips; ++t) {
      int idx = t * PLB_LOCAL + lid;
      if (idx < area) {
        int x = bx0 + idx % bw, y = by0 + idx / bw;
        float Lsum = 0.0f, Bsum = 0.0f, Emax = 0.0f;
        int touched_any = 0;
        /* the four grains that have this cell as a corner; k is the corner's index */
        for (int q = 0; q < 4; ++q) {
          int gx = x - ((q == 0 || q == 1) ? 1 : 0);
          int gy = y - ((q == 0 || q == 2) ? 1 : 0);
          if (gx < 0 || gy < 0 || gx >= width - 1 || gy >= height - 1) continue;
          /* corners h1=(gx,gy) h2=(gx,gy+1) h3=(gx+1,gy+1) h4=(gx+1,gy) */
          int kx[4] = {gx, gx, gx + 1, gx + 1};
          int ky[4] = {gy, gy + 1, gy + 1, gy};
          float hh[4], pp[4];
          int touched = 0, me = 0;
          for (int k = 0; k < 4; ++k) {
            int lx = kx[k] - bx0, ly = ky[k] - by0;
            pp[k] = (lx >= 0 && ly >= 0 && lx < bw && ly < bh) ? sps[ly * bw + lx] : 0.0f;
            touched |= (pp[k] > 0.0f);
            hh[k] = hgt[(size_t)ky[k] * width + kx[k]];
            if (kx[k] == x && ky[k] == y) me = k;
          }
          if (!touched) continue;
          float L4[4], B4[4], E4[4];
          plb_grain(hh, pp, Fs, Fv, ba, da, wgt, L4, B4, E4);
          Lsum += L4[me];
          Bsum += B4[me];
          Emax = fmax(Emax, E4[me]);
          touched_any = 1;
        }
        if (touched_any) {
          size_t c = (size_t)y * width + x;
          float g = G[c], cl = C[c], wx = W[c], s = S[c];
          plb_cell_deposit(Lsum, Bsum, msat, gp, cp, wp, &g, &cl, &wx, &s);
          G[c] = g;
          C[c] = cl;
          W[c] = wx;
          S[c] = s;
        }
        se[idx] = Emax;
      }
    }
    barrier(CLK_GLOBAL_MEM_FENCE);

#if PLB_DAMAGE
    /* phase 2: paper damage (3.4.5, eq. 3.17) */
    for (int t = 0; t < trips; ++t) {
      int idx = t * PLB_LOCAL + lid;
      if (idx < area) {
        float e = se[idx];
        if (e > 0.0f) {
          size_t c = (size_t)(by0 + idx / bw) * width + (bx0 + idx % bw);
          hgt[c] = clamp(hgt[c] - e, 0.0f, 1.0f);
        }
      }
    }
    barrier(CLK_GLOBAL_MEM_FENCE);
#endif
  }
}
