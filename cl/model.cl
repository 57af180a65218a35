/*
 * The pencil-and-paper equations of chapter 3, written once in the subset of C that is both
 * OpenCL C 1.2 and C++17. The OpenCL kernels include this text with PLB_REAL = float; the host
 * reference (lib/device/reference/reference_paper.cpp) includes it with PLB_REAL = double.
 * Keeping one text means the device and the reference cannot drift apart in the equations; they
 * differ only in precision and in how the work is scheduled (gather per cell on the device,
 * scatter per grain on the host).
 *
 * The includer defines PLB_REAL, PLB_LONG, PLB_INLINE, PLB_FMIN/FMAX and includes cl/shared.h first.
 * plb_grain and plb_cell_deposit compute in PLB_GREAL, which defaults to PLB_REAL; the device's
 * fused dab kernel sets it to a float vector (cl/dab.cl: one lane per cell of a row), so the
 * same text runs per cell on the host and per row of cells on the device. They are written
 * without branches on values (?: selects per lane) so that they mean the same in both.
 */
#ifndef PLB_GREAL
#define PLB_GREAL PLB_REAL
#endif
#ifndef PLB_COMMON_CL
#define PLB_COMMON_CL

/* Heights summing to no more than this distribute lead evenly, D_k = 1/4 (eq. 3.6). */
#define PLB_SUM_EPS 1e-6
/* Floor of the saturation factor S: it stays positive and a normal float however many
 * saturated passes a cell takes (0.97^10000 would underflow to zero). */
#define PLB_SAT_FLOOR 1e-20
/* PLB_FIXED_ONE (cl/shared.h): tip vertices in 1/256 of a cell. */

/* Blender buffers and paper lead below this (lpu) are flushed to zero, so a buffer that decays
   over millions of dabs never reaches subnormal floats (which are slow on many CPUs); the lead
   dropped is below the float resolution of any cell that holds visible lead. */
#define PLB_FLUSH 1e-30

/* The dab record layout is in cl/shared.h, included before this file. */

/* Twice the signed area of (a, b, p), exact in 64-bit integers (fixed-point inputs). */
PLB_INLINE PLB_LONG plb_edge(PLB_LONG ax, PLB_LONG ay, PLB_LONG bx, PLB_LONG by,
                             PLB_LONG px, PLB_LONG py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/*
 * Pressure distribution (3.4.2, eq. 3.1): the tip polygon is fan-triangulated from the main
 * coefficient point c; the pressure at a point is the barycentric interpolation of
 * (p*c, p*c_i, p*c_{i+1}) over the fan triangle that holds it, 0 outside the polygon.
 * (px, py): the point in fixed point. Vertices are (vx[2i], vx[2i+1]) with value vv[i].
 * Triangles of zero area are skipped; the first triangle holding the point wins (the
 * interpolation agrees on shared edges, so the choice does not change the value).
 */
#ifdef __OPENCL_VERSION__
#define PLB_VERTS_INT __global const int*
#define PLB_VERTS_REAL __global const float*
#else
#define PLB_VERTS_INT const int32_t*
#define PLB_VERTS_REAL const float*
#endif
PLB_INLINE PLB_REAL plb_tip_pressure(PLB_LONG px, PLB_LONG py, PLB_LONG cx, PLB_LONG cy,
                                     PLB_REAL cval, PLB_VERTS_INT vx, PLB_VERTS_REAL vv,
                                     int n) {
  /* X_i = cross(v_i - c, p - c): the point's side of the spoke from c to v_i. In triangle
     (c, v_i, v_j) the weights of v_j and v_i are X_i and -X_j (over the area), so the spokes
     alone rule most triangles out; the area and the polygon edge are only computed for the
     candidates. Same integers as the three-edge test, so the same answer. */
  if (n <= 0) return (PLB_REAL)0;
  const PLB_LONG dpx = px - cx, dpy = py - cy;
  const PLB_LONG X0 = (PLB_LONG)(vx[0] - cx) * dpy - (PLB_LONG)(vx[1] - cy) * dpx;
  PLB_LONG Xi = X0;
  for (int i = 0; i < n; ++i) {
    int j = (i + 1 == n) ? 0 : i + 1;
    PLB_LONG Xj = (j == 0) ? X0 : (PLB_LONG)(vx[2 * j] - cx) * dpy - (PLB_LONG)(vx[2 * j + 1] - cy) * dpx;
    PLB_LONG e2 = Xi, e1 = -Xj; /* weights of v_j and v_i, times the area */
    Xi = Xj;
    int ccw_candidate = (e1 >= 0 && e2 >= 0), cw_candidate = (e1 <= 0 && e2 <= 0);
    if (!ccw_candidate && !cw_candidate) continue;
    PLB_LONG ax = vx[2 * i], ay = vx[2 * i + 1];
    PLB_LONG bx = vx[2 * j], by = vx[2 * j + 1];
    PLB_LONG area = plb_edge(cx, cy, ax, ay, bx, by);
    if (area == 0) continue;
    if ((area > 0) ? !ccw_candidate : !cw_candidate) continue;
    PLB_LONG e0 = plb_edge(ax, ay, bx, by, px, py); /* weight of c */
    if ((area > 0) ? (e0 < 0) : (e0 > 0)) continue;
    PLB_REAL inv = (PLB_REAL)1 / (PLB_REAL)area;
    PLB_REAL v = ((PLB_REAL)e0 * cval + (PLB_REAL)e1 * (PLB_REAL)vv[i] +
                  (PLB_REAL)e2 * (PLB_REAL)vv[j]) * inv;
    return PLB_FMAX(v, (PLB_REAL)0);
  }
  return (PLB_REAL)0;
}

/*
 * One grain biting the lead (3.4.3-3.4.5, as docs/model.md reads them). Inputs: the four
 * corner heights h[k] and pressures ps[k] in the order h1=(x,y), h2=(x,y+1), h3=(x+1,y+1),
 * h4=(x+1,y). Outputs per corner: the lead threshold share L[k] = D_k T_v (eq. 3.5), the bitten
 * share B[k] = B_v ba D_k (eqs. 3.8-3.12) and the damage E[k] (3.4.5 by penetration).
 * The caller only calls this for a touched grain (some ps[k] > 0).
 */
PLB_INLINE void plb_grain(const PLB_GREAL* h, const PLB_GREAL* ps, PLB_REAL Fs, PLB_REAL Fv,
                          PLB_REAL ba, PLB_REAL da, PLB_REAL w, PLB_GREAL* L, PLB_GREAL* B,
                          PLB_GREAL* E) {
  PLB_GREAL hmax = PLB_FMAX(PLB_FMAX(h[0], h[1]), PLB_FMAX(h[2], h[3]));
  PLB_GREAL hmin = PLB_FMIN(PLB_FMIN(h[0], h[1]), PLB_FMIN(h[2], h[3]));
  PLB_GREAL span = hmax - hmin;
  PLB_GREAL sum = h[0] + h[1] + h[2] + h[3];
  /* eqs. 3.2-3.4, read continuously: a grain holds the surface layer F_s of a flat grain plus
     its volume V_g = mean(h_max - h_k) times F_v, so T_v goes smoothly to F_s as damage
     flattens it, and T_v = F_t (eq. 3.18) for a grain of full volume */
  PLB_GREAL Tv = Fs + (hmax - (PLB_GREAL)0.25 * sum) * Fv;
  PLB_GREAL Pa = (PLB_GREAL)0.25 * (ps[0] + ps[1] + ps[2] + ps[3]);
  /* eq. 3.7 with the clamp to h_min */
  PLB_GREAL Dl = PLB_FMAX(hmin, hmax * ((PLB_GREAL)1 - Pa));
  /* eqs. 3.8-3.10: the fraction of the grain's height span above the depth plane */
  PLB_GREAL frac = (span > (PLB_GREAL)0) ? (hmax - Dl) / span : (PLB_GREAL)1;
  frac = PLB_FMIN(PLB_FMAX(frac, (PLB_GREAL)0), (PLB_GREAL)1);
  /* eqs. 3.8-3.11: the surface layer is bitten as hard as the lead presses (P_a), the volume by
     the depth fraction, so a flat or flattened grain takes a layer that grows with pressure */
  PLB_GREAL Bv = (Fs * Pa + (Tv - Fs) * frac) * ba;
  for (int k = 0; k < 4; ++k) {
    PLB_GREAL Dk = (sum <= (PLB_GREAL)PLB_SUM_EPS) ? (PLB_GREAL)0.25 : h[k] / sum; /* eq. 3.6 */
    L[k] = Dk * Tv;  /* eq. 3.5 */
    B[k] = Bv * Dk;  /* eq. 3.12 */
    E[k] = (h[k] > Dl) ? (h[k] - Dl) * da * w : (PLB_GREAL)0;
  }
}

/* Lowest share of F_t a cell may hold (plb_capacity), so that the deepest hollow of a paper
   with a strong hold still takes some lead and 1/F_t over the share (the caller's inv_cap of
   plb_cell_deposit) stays finite. */
#define PLB_CAP_FLOOR 0.05

/*
 * The share of F_t a cell can hold (docs/model.md, step 9, "hold"): 1 + hold r, between
 * PLB_CAP_FLOOR and 1, where r is the paper's relief at the cell (paper_relief in
 * lib/model/paper_relief.h: the heights as made, smoothed over about two grains, relative to
 * their mean). A cell in a hollow of the paper holds less lead than one on a rise, which holds
 * F_t, the most any cell holds; so a tone drawn near the capacity keeps its tooth. hold = 0 is
 * the thesis's F_t in every cell: the share is exactly 1.
 */
PLB_INLINE PLB_GREAL plb_capacity(PLB_GREAL relief, PLB_REAL hold) {
  return PLB_FMIN(PLB_FMAX((PLB_GREAL)1 + relief * hold, (PLB_GREAL)PLB_CAP_FLOOR), (PLB_GREAL)1);
}

/*
 * The per-cell end of a dab (3.4.4 steps "paper grain is full" and 5): L and B are the sums over
 * the cell's touched grains. The saturation factor S shrinks by M^p when the lead already there
 * reaches the threshold (eq. 3.13). The deposit is B*S, limited by the room the cell has left
 * below F_t, the maximum amount of lead material (table 3.1): a cell nears this
 * capacity smoothly and never passes it, however many dabs and passes it takes. It is split by
 * the lead's composition (eq. 3.14). inv_cap is 1/F_t over the cell's share of that capacity
 * (plb_capacity), so exactly inv_ft in the thesis's reading (the same arithmetic, the same bits).
 * Returns through the pointers.
 */
PLB_INLINE void plb_cell_deposit(PLB_GREAL L, PLB_GREAL B, PLB_REAL msat, PLB_REAL gp,
                                 PLB_REAL cp, PLB_REAL wp, PLB_GREAL inv_cap,
                                 PLB_GREAL* G, PLB_GREAL* C, PLB_GREAL* W, PLB_GREAL* S) {
  PLB_GREAL T = *G + *C + *W; /* eq. 3.15 */
  *S = ((T >= L) & (L > (PLB_GREAL)0)) ? PLB_FMAX(*S * msat, (PLB_GREAL)PLB_SAT_FLOOR) : *S;
  PLB_GREAL room = PLB_FMAX((PLB_GREAL)1 - T * inv_cap, (PLB_GREAL)0);
  PLB_GREAL dep = B * *S * room;
  *G += gp * dep;
  *C += cp * dep;
  *W += wp * dep;
}

/* round(a * y / 2^16), exact in integers (floor division, so negative values round alike). */
PLB_INLINE int plb_shear(int a, int y) {
  PLB_LONG v = (PLB_LONG)a * (PLB_LONG)y + 32768;
  return (int)((v >= 0) ? (v / 65536) : -((-v + 65535) / 65536));
}

/*
 * The blender buffer entry of paper offset (dx, dy) from the tool's base cell (4.3.2): the
 * buffer is in tool-local coordinates, so lead turns with the tool. The rotation is three
 * shears (x, y, x), each a bijection of the integer grid, so every paper cell of a dab has its
 * own entry and no two cells share one. Returns the entry index, or -1 outside the buffer.
 */
PLB_INLINE int plb_tool_entry(int dx, int dy, int sha, int shb, int flip, int R) {
  if (flip) {
    dx = -dx;
    dy = -dy;
  }
  int x1 = dx - plb_shear(sha, dy);
  int v = dy - plb_shear(shb, x1);
  int u = x1 - plb_shear(sha, v);
  if (u < -R || u > R || v < -R || v > R) return -1;
  return (v + R) * (2 * R + 1) + (u + R);
}

PLB_INLINE PLB_REAL plb_flush(PLB_REAL v) { return (v < (PLB_REAL)PLB_FLUSH) ? (PLB_REAL)0 : v; }

/*
 * A blender or eraser over one cell with pressure ps (4.3.4). paper[3] and buf[3] are G, C, W
 * of the cell and of its buffer entry. Lead moves in the same proportion for all three.
 * Paper to tool: lmr = lm ps plr_lift (eqs. 4.2-4.4); then, for blenders, tool to paper:
 * lmr = lm_b ps plr_deposit, of which lmr t moves (eqs. 4.5-4.7). Both directions move an amount
 * from one side to the other, so paper + buffer is conserved; neither can go negative.
 */
PLB_INLINE void plb_tool_transfer(PLB_REAL ps, PLB_REAL lift, PLB_REAL deposit, PLB_REAL t,
                                  int erase, PLB_REAL* paper, PLB_REAL* buf) {
  PLB_REAL f = PLB_FMIN(ps * lift, (PLB_REAL)1);
  PLB_REAL g = PLB_FMIN(ps * deposit, (PLB_REAL)1) * t;
  for (int k = 0; k < 3; ++k) {
    PLB_REAL lmr = paper[k] * f;
    paper[k] -= lmr;
    buf[k] += lmr;
    if (!erase) {
      PLB_REAL back = buf[k] * g;
      buf[k] -= back;
      paper[k] += back;
    }
    paper[k] = plb_flush(paper[k]);
    buf[k] = plb_flush(buf[k]);
  }
}

/* eqs. 3.18-3.19 */
PLB_INLINE PLB_REAL plb_intensity(PLB_REAL G, PLB_REAL Ft) {
  PLB_REAL I = (PLB_REAL)1 - G / Ft;
  return PLB_FMIN(PLB_FMAX(I, (PLB_REAL)0), (PLB_REAL)1);
}

#endif
