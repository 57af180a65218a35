#include "device/host/host_loop.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "model/paper_relief.h"

// The chapter-3 equations of cl/model.cl in float, in a namespace of their own so that they
// stand beside the double precision ones (lib/model/model_host.h) without meeting them.
namespace plb {
namespace hostf {
inline float plb_hostf_fmin(float a, float b) { return b < a ? b : a; }
inline float plb_hostf_fmax(float a, float b) { return a < b ? b : a; }
#define PLB_REAL float
#define PLB_LONG int64_t
#define PLB_INLINE inline
#define PLB_FMIN plb_hostf_fmin
#define PLB_FMAX plb_hostf_fmax
#include "cl/shared.h"
#include "cl/model.cl"
#undef PLB_REAL
#undef PLB_LONG
#undef PLB_INLINE
#undef PLB_FMIN
#undef PLB_FMAX
}  // namespace hostf
}  // namespace plb

// The row functions get a second body for AVX2 and FMA (x86-64-v3) where GCC can make one,
// chosen when the library loads: the loop is a bound only when it uses the vector width the
// kernel gets from PoCL.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__SANITIZE_THREAD__)
#define PLB_LOOP_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define PLB_LOOP_CLONES
#endif
// The loops below store to planes of one array that never overlap; GCC is told so (clang, which
// builds the fuzzers here, is left to its own analysis).
#if defined(__GNUC__) && !defined(__clang__)
#define PLB_NO_OVERLAP _Pragma("GCC ivdep")
#else
#define PLB_NO_OVERLAP
#endif

namespace plb {

namespace {

using namespace hostf;

// One dab as the loop reads it: its record and its box (W x H cells from (x0, y0)).
struct Dab {
  const int32_t* di;
  const float* df;
  const int32_t* vx;
  const float* vv;
  int x0, y0, W, H;
  bool narrow;  // every vertex and box cell centre within 64 cells of the main point
};

int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// plb_tip_pressure at the cell centres of the box, out[j W + i] (zero where no triangle holds
// the cell): the fan's triangles in reverse order, each over the box cells its bounding box
// covers, so that the first triangle holding a cell is the last to write it (the reference's
// choice). The integers are the reference's (E: 32 bits where the dab is narrow, else 64); the
// float expression is its own.
template <class E>
PLB_LOOP_CLONES void box_pressure(const Dab& d, float* __restrict__ out) {
  std::fill(out, out + size_t(d.W) * size_t(d.H), 0.f);
  const int n = d.di[PLB_DI_NVERTS];
  const int64_t cx = d.di[PLB_DI_CX], cy = d.di[PLB_DI_CY], one = PLB_FIXED_ONE;
  const float cval = d.df[PLB_DF_CVAL];
  // the box's first cell centre relative to the main point
  const int64_t dpx0 = int64_t(d.x0) * one + one / 2 - cx, dpy0 = int64_t(d.y0) * one + one / 2 - cy;
  for (int t = n - 1; t >= 0; --t) {
    const int j = (t + 1 == n) ? 0 : t + 1;
    const int64_t ax = d.vx[2 * t] - cx, ay = d.vx[2 * t + 1] - cy;
    const int64_t bx = d.vx[2 * j] - cx, by = d.vx[2 * j + 1] - cy;
    const int64_t area = ax * by - ay * bx;
    if (area == 0) continue;
    // the cells whose centres lie in the triangle's box (the tests below are exact in any case)
    const int64_t c0 = std::max<int64_t>(0, -floor_div(dpx0 - std::min({ax, bx, int64_t(0)}), one));
    const int64_t c1 = std::min<int64_t>(d.W - 1, floor_div(std::max({ax, bx, int64_t(0)}) - dpx0, one));
    const int64_t r0 = std::max<int64_t>(0, -floor_div(dpy0 - std::min({ay, by, int64_t(0)}), one));
    const int64_t r1 = std::min<int64_t>(d.H - 1, floor_div(std::max({ay, by, int64_t(0)}) - dpy0, one));
    const float inv = 1.0f / float(area), va = d.vv[t], vb = d.vv[j];
    const E eax = E(ax), eay = E(ay), ebx = E(bx), eby = E(by), ex = E(bx - ax), ey = E(by - ay);
    const bool ccw = area > 0;
    for (int64_t r = r0; r <= r1; ++r) {
      const E dpy = E(dpy0 + one * r);
      const E X0 = eax * dpy, Y0 = ebx * dpy, Z0 = ex * (dpy - eay);
      float* o = out + size_t(r) * size_t(d.W);
      // chunks of 8 cells from a multiple of 8, so that each is one AVX2 vector with no scalar
      // tail; a lane past the row (i >= W) stores the value it loaded (the next row's, or the
      // padding after the box)
      for (int cs = int(c0) & ~7; cs <= int(c1); cs += 8) {
        const E dpxc = E(dpx0 + one * cs);
        for (int l = 0; l < 8; ++l) {
          const E dpx = dpxc + E(one) * E(l);
          const E e2 = X0 - eay * dpx, e1 = eby * dpx - Y0, e0 = Z0 - ey * (dpx - eax);
          const bool in = (ccw ? ((e1 >= 0) & (e2 >= 0) & (e0 >= 0)) : ((e1 <= 0) & (e2 <= 0) & (e0 <= 0))) &
                          (cs + l < d.W);
          const float v = (float(e0) * cval + float(e1) * va + float(e2) * vb) * inv;
          o[cs + l] = in ? plb_hostf_fmax(v, 0.f) : o[cs + l];
        }
      }
    }
  }
}

void dab_pressure(const Dab& d, float* out) {
  if (d.narrow)
    box_pressure<int32_t>(d, out);
  else
    box_pressure<int64_t>(d, out);
}

// The grains of the box with origins f = j W + i, f < count ((W - 1) columns of real grains per
// row of W: column W - 1 is cleared by the caller), from the pressures p and the heights hb
// before the dab, both box-sized (stride W, one float of padding): plb_grain, zero where no
// corner is pressed. g holds 12 planes s floats apart (L, B, E of corners 0-3).
PLB_LOOP_CLONES void grain_span(const float* __restrict__ hb, const float* __restrict__ p, int count, int W,
                                const float* df, const PaperConstants& k, float* __restrict__ g, size_t s) {
  const float Fs = float(k.Fs), Fv = float(k.Fv), wgt = float(k.weight);
  const float ba = df[PLB_DF_BA], da = df[PLB_DF_DA];
PLB_NO_OVERLAP
  for (int f = 0; f < count; ++f) {
    const float pp[4] = {p[f], p[f + W], p[f + W + 1], p[f + 1]};
    const float hh[4] = {hb[f], hb[f + W], hb[f + W + 1], hb[f + 1]};
    const bool touched = (pp[0] > 0.f) | (pp[1] > 0.f) | (pp[2] > 0.f) | (pp[3] > 0.f);
    float L[4], B[4], E[4];
    plb_grain(hh, pp, Fs, Fv, ba, da, wgt, L, B, E);
    for (int q = 0; q < 4; ++q) {
      g[size_t(q) * s + f] = touched ? L[q] : 0.f;
      g[size_t(4 + q) * s + f] = touched ? B[q] : 0.f;
      g[size_t(8 + q) * s + f] = touched ? E[q] : 0.f;
    }
  }
}

// Row j's cells take the deposit and the damage (3.4.4-3.4.5) from the grain rows above (up)
// and below (dn), in the kernel's order: (x-1,y-1) corner 2, (x-1,y) 3, (x,y-1) 1, (x,y) 0.
struct CellRow {
  float *G, *C, *W, *S, *h;
  const float* relief;  // null: the thesis's F_t in every cell
};
template <bool kHold>
PLB_LOOP_CLONES void cell_row(const CellRow& row, int W, const float* __restrict__ up, const float* __restrict__ dn,
                              size_t s, const float* df, const PaperConstants& k) {
  struct {
    float* __restrict__ G;
    float* __restrict__ C;
    float* __restrict__ W;
    float* __restrict__ S;
    float* __restrict__ h;
    const float* __restrict__ relief;
  } r{row.G, row.C, row.W, row.S, row.h, row.relief};
  const float inv_ft = 1.0f / float(k.Fs + k.Fv), hold = float(k.hold);
  const float msat = df[PLB_DF_MSAT], gp = df[PLB_DF_GP], cp = df[PLB_DF_CP], wp = df[PLB_DF_WP];
PLB_NO_OVERLAP
  for (int i = 0; i < W; ++i) {
    const float L = ((up[2 * s + i] + dn[3 * s + i]) + up[1 * s + i + 1]) + dn[0 * s + i + 1];
    const float B = ((up[6 * s + i] + dn[7 * s + i]) + up[5 * s + i + 1]) + dn[4 * s + i + 1];
    const float E = plb_hostf_fmax(plb_hostf_fmax(plb_hostf_fmax(up[10 * s + i], dn[11 * s + i]), up[9 * s + i + 1]),
                                   dn[8 * s + i + 1]);
    float g = r.G[i], c = r.C[i], w = r.W[i], sv = r.S[i];
    const float inv_cap = kHold ? inv_ft / plb_capacity(r.relief[i], hold) : inv_ft;
    plb_cell_deposit(L, B, msat, gp, cp, wp, inv_cap, &g, &c, &w, &sv);
    const bool dep = (L > 0.f) | (B > 0.f);
    r.G[i] = dep ? g : r.G[i];
    r.C[i] = dep ? c : r.C[i];
    r.W[i] = dep ? w : r.W[i];
    r.S[i] = dep ? sv : r.S[i];
    const float h0 = r.h[i];
    r.h[i] = E > 0.f ? plb_hostf_fmin(plb_hostf_fmax(h0 - E, 0.f), 1.f) : h0;
  }
}

}  // namespace

HostLoopPaper::HostLoopPaper(int w, int hgt) : width(w), height(hgt) {
  const size_t n = size_t(w) * size_t(hgt);
  h.assign(n, 0.f);
  G.assign(n, 0.f);
  C.assign(n, 0.f);
  W.assign(n, 0.f);
  S.assign(n, 1.f);
}

void HostLoopPaper::reset(const Heights& heights) {
  h.assign(heights.begin(), heights.end());
  set_relief(heights);
  for (auto* f : {&G, &C, &W}) std::fill(f->begin(), f->end(), 0.f);
  std::fill(S.begin(), S.end(), 1.f);
}

void HostLoopPaper::set_relief(const Heights& heights) { relief = paper_relief(heights, width, height); }

namespace {
// A blender or eraser over row y of its box with the pressures ps (4.3.4), cell by cell.
void tool_row(HostLoopPaper& p, const Dab& d, int y, const float* ps) {
  const int32_t* di = d.di;
  for (int i = 0; i < d.W; ++i) {
    if (!(ps[i] > 0.f)) continue;
    const int x = d.x0 + i;
    const int e = plb_tool_entry(x - di[PLB_DI_BASEX], y - di[PLB_DI_BASEY], di[PLB_DI_SHA], di[PLB_DI_SHB],
                                 di[PLB_DI_FLIP], di[PLB_DI_BUFR]);
    if (e < 0) continue;
    const size_t c = size_t(y) * size_t(p.width) + size_t(x);
    float* buf = &p.tools.data[size_t(di[PLB_DI_BUF]) + PLB_TOOL_ENTRY_FLOATS * size_t(e)];
    float paper[3] = {p.G[c], p.C[c], p.W[c]};
    plb_tool_transfer(ps[i], d.df[PLB_DF_LIFT], d.df[PLB_DF_DEPOSIT], d.df[PLB_DF_T],
                      di[PLB_DI_KIND] == PLB_TOOL_ERASER, paper, buf);
    p.G[c] = paper[0];
    p.C[c] = paper[1];
    p.W[c] = paper[2];
  }
}
}  // namespace

void HostLoopPaper::apply(const PreparedBatch& b, const PaperConstants& k) {
  const bool hold = k.hold > 0 && !relief.empty();
  for (size_t q = 0; q < b.count; ++q) {
    if (!b.area(q)) continue;
    const int32_t* di = &b.di[q * PLB_DAB_INTS];
    Dab d{di, &b.df[q * PLB_DAB_REALS], &b.vxy[2 * size_t(di[PLB_DI_VFIRST])], &b.vv[size_t(di[PLB_DI_VFIRST])],
          di[PLB_DI_BX0], di[PLB_DI_BY0], di[PLB_DI_BX1] - di[PLB_DI_BX0], di[PLB_DI_BY1] - di[PLB_DI_BY0], false};
    // the 32-bit fan integers where every vertex and every cell centre box_pressure evaluates (its
    // chunks reach up to 7 cells past the box's last column) is within 64 cells of the main point
    d.narrow = fan_reach(b, q, d.x0, d.y0, d.x0 + d.W - 1 + 7, d.y0 + d.H - 1) < 16384;
    const size_t cols = size_t(d.W), n = cols * size_t(d.H), pad = cols + 1, gs = pad + n;
    // the box's pressures and heights (8 floats of padding each) and 12 grain planes of the box
    // with W + 1 zeros before them (the grains above and left of the box)
    if (rows_.size() < 2 * (n + 8) + 12 * gs) rows_.resize(2 * (n + 8) + 12 * gs);
    float* P = rows_.data();
    float* hb = P + n + 8;
    float* g = hb + n + 8;
    std::fill_n(P + n, 8, 0.f);
    hb[n] = 0.f;
    for (int pl = 0; pl < 12; ++pl) {  // what grain_span leaves: the zeros before and the last row
      std::fill_n(g + size_t(pl) * gs, pad, 0.f);
      std::fill_n(g + size_t(pl) * gs + pad + n - cols, cols, 0.f);
    }
    dab_pressure(d, P);
    if (di[PLB_DI_KIND] != PLB_TOOL_PENCIL) {
      for (int j = 0; j < d.H; ++j) tool_row(*this, d, d.y0 + j, P + size_t(j) * cols);
      continue;
    }
    for (int j = 0; j < d.H; ++j)
      std::memcpy(hb + size_t(j) * cols, &h[size_t(d.y0 + j) * size_t(width) + size_t(d.x0)], cols * sizeof(float));
    grain_span(hb, P, (d.H - 1) * d.W, d.W, d.df, k, g + pad, gs);
    // column W - 1 holds no grain (its corners would wrap to the next row); the last row none
    for (int pl = 0; pl < 12; ++pl)
      for (int j = 0; j + 1 < d.H; ++j) g[size_t(pl) * gs + pad + size_t(j) * cols + cols - 1] = 0.f;
    // cell (i, j) gathers the grains (i - 1, j - 1), (i - 1, j), (i, j - 1), (i, j): up[i],
    // dn[i], up[i + 1], dn[i + 1] (a grain outside the box reads a zero)
    for (int j = 0; j < d.H; ++j) {
      const size_t row = size_t(d.y0 + j) * size_t(width) + size_t(d.x0);
      const CellRow r{&G[row], &C[row], &W[row], &S[row], &h[row], hold ? &relief[row] : nullptr};
      const float* up = g + size_t(j) * cols;
      if (hold)
        cell_row<true>(r, d.W, up, up + cols, gs, d.df, k);
      else
        cell_row<false>(r, d.W, up, up + cols, gs, d.df, k);
    }
  }
}

}  // namespace plb
