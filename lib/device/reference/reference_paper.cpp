#include "device/reference/reference_paper.h"

#include <algorithm>
#include <cmath>

#include "model/model_host.h"
#include "model/paper_relief.h"

namespace plb {

namespace {
// Distance from a threshold within which float and double may disagree (heights are floats on
// the device, ~6e-8 per rounding, accumulated over damage; sums of lead to ~1e-6 relative).
constexpr double kHeightMargin = 5e-6;
constexpr double kLeadMargin = 1e-4;
constexpr double kDivergedMargin = 0.05;
}  // namespace

namespace {
// Makes v n zeros in fresh memory (the old block is given back, the new one untouched).
template <class T>
void zeroed_field(HostField<T>& v, size_t n) {
  HostField<T>().swap(v);
  v.resize(n);
}
}  // namespace

ReferencePaper::ReferencePaper(int w, int hgt) : width(w), height(hgt) {
  const size_t n = size_t(w) * size_t(hgt);
  zeroed_field(h, n);
  zeroed_field(relief, n);
  clear_fields(n);
}

void ReferencePaper::reset(const Heights& heights) {
  h.assign(heights.begin(), heights.end());
  const std::vector<float> r = paper_relief(heights, width, height);
  relief.assign(r.begin(), r.end());
  clear_fields(size_t(width) * size_t(height));
}

void ReferencePaper::clear_fields(size_t n) {
  zeroed_field(G, n);
  zeroed_field(C, n);
  zeroed_field(W, n);
  S.assign(n, 1);
  zeroed_field(near_flat, n);
  zeroed_field(near_saturation, n);
}

namespace {
// One dab's prepared record and box, as apply's steps read them.
struct DabBox {
  const int32_t* di;
  const float* df;
  int bx0, by0, bw, bh;
};

// Per-dab scratch over the dab's box, reused from dab to dab.
struct DabScratch {
  std::vector<double> ps, L, B, E;
  std::vector<uint8_t> touched_cell;
};

// 3.4.2: pressure at every cell centre of the box
void box_pressure(const PreparedBatch& b, const DabBox& d, std::vector<double>& ps) {
  const int32_t* di = d.di;
  const int32_t* vx = &b.vxy[2 * size_t(di[PLB_DI_VFIRST])];
  const float* vv = &b.vv[size_t(di[PLB_DI_VFIRST])];
  for (int j = 0; j < d.bh; ++j)
    for (int i = 0; i < d.bw; ++i) {
      int64_t px = int64_t(d.bx0 + i) * PLB_FIXED_ONE + PLB_FIXED_ONE / 2;
      int64_t py = int64_t(d.by0 + j) * PLB_FIXED_ONE + PLB_FIXED_ONE / 2;
      ps[size_t(j) * d.bw + i] = plb_tip_pressure(px, py, di[PLB_DI_CX], di[PLB_DI_CY],
                                                  double(d.df[PLB_DF_CVAL]), vx, vv,
                                                  di[PLB_DI_NVERTS]);
    }
}

// A blender or eraser: cell by cell with its buffer (4.3.4)
void apply_tool_dab(ReferencePaper& p, const DabBox& d, const std::vector<double>& ps) {
  const int32_t* di = d.di;
  const float* df = d.df;
  const int R = di[PLB_DI_BUFR];
  for (int j = 0; j < d.bh; ++j)
    for (int i = 0; i < d.bw; ++i) {
      double pr = ps[size_t(j) * d.bw + i];
      if (!(pr > 0)) continue;
      int x = d.bx0 + i, y = d.by0 + j;
      int e = plb_tool_entry(x - di[PLB_DI_BASEX], y - di[PLB_DI_BASEY], di[PLB_DI_SHA],
                             di[PLB_DI_SHB], di[PLB_DI_FLIP], R);
      if (e < 0) continue;
      size_t c = size_t(y) * p.width + size_t(x);
      double* buf = &p.tools.data[size_t(di[PLB_DI_BUF]) + PLB_TOOL_ENTRY_FLOATS * size_t(e)];
      double paper[3] = {p.G[c], p.C[c], p.W[c]};
      plb_tool_transfer(pr, double(df[PLB_DF_LIFT]), double(df[PLB_DF_DEPOSIT]),
                        double(df[PLB_DF_T]), di[PLB_DI_KIND] == PLB_TOOL_ERASER, paper, buf);
      p.G[c] = paper[0];
      p.C[c] = paper[1];
      p.W[c] = paper[2];
    }
}

// 3.4.3-3.4.5 per touched grain, scattered to its four corners
void scatter_grains(ReferencePaper& p, const DabBox& d, const PaperConstants& k, DabScratch& s) {
  const float* df = d.df;
  const int bx0 = d.bx0, by0 = d.by0, bw = d.bw, bh = d.bh;
  const int width = p.width;
  for (int gy = by0 - 1; gy < by0 + bh; ++gy)
    for (int gx = bx0 - 1; gx < bx0 + bw; ++gx) {
      if (gx < 0 || gy < 0 || gx >= width - 1 || gy >= p.height - 1) continue;
      const int kx[4] = {gx, gx, gx + 1, gx + 1};
      const int ky[4] = {gy, gy + 1, gy + 1, gy};
      double hh[4], pp[4];
      int local[4];
      bool touched = false;
      for (int q = 0; q < 4; ++q) {
        int lx = kx[q] - bx0, ly = ky[q] - by0;
        bool in = lx >= 0 && ly >= 0 && lx < bw && ly < bh;
        local[q] = in ? ly * bw + lx : -1;
        pp[q] = in ? s.ps[size_t(local[q])] : 0.0;
        hh[q] = p.h[size_t(ky[q]) * width + kx[q]];
        touched |= pp[q] > 0;
      }
      if (!touched) continue;
      double L4[4], B4[4], E4[4];
      plb_grain(hh, pp, k.Fs, k.Fv, double(df[PLB_DF_BA]), double(df[PLB_DF_DA]), k.weight,
                L4, B4, E4);
      // Heights summing to exactly zero decide the same way in float; only a sum that is not
      // zero but close to the threshold of eq. 3.6 is ambiguous (T_v is continuous in the span).
      const double sum = hh[0] + hh[1] + hh[2] + hh[3];
      const bool near = sum > 0 && std::fabs(sum - PLB_SUM_EPS) <= kHeightMargin;
      for (int q = 0; q < 4; ++q) {
        // every corner of a grain lies inside the grown box by construction
        if (local[q] < 0) continue;
        size_t c = size_t(local[q]);
        s.L[c] += L4[q];
        s.B[c] += B4[q];
        s.E[c] = std::max(s.E[c], E4[q]);
        s.touched_cell[c] = 1;
        if (near) p.near_flat[size_t(ky[q]) * width + kx[q]] = 1;
      }
    }
}

// per cell: saturation, deposit (3.4.4), damage (3.4.5)
void deposit_cells(ReferencePaper& p, const DabBox& d, const DabScratch& s, const PaperConstants& k) {
  const double inv_ft = 1.0 / (k.Fs + k.Fv);  // over plb_capacity, exactly 1 at hold 0
  const float* df = d.df;
  for (int j = 0; j < d.bh; ++j)
    for (int i = 0; i < d.bw; ++i) {
      size_t l = size_t(j) * d.bw + i;
      if (!s.touched_cell[l]) continue;
      size_t c = size_t(d.by0 + j) * p.width + size_t(d.bx0 + i);
      double T = p.G[c] + p.C[c] + p.W[c];
      const double margin = p.near_saturation[c] ? kDivergedMargin : kLeadMargin;
      if (s.L[l] > 0 && std::fabs(T - s.L[l]) <= margin * std::max({T, s.L[l], 1.0}) &&
          p.near_saturation[c] < 65535)
        p.near_saturation[c]++;
      plb_cell_deposit(s.L[l], s.B[l], double(df[PLB_DF_MSAT]), double(df[PLB_DF_GP]),
                       double(df[PLB_DF_CP]), double(df[PLB_DF_WP]),
                       inv_ft / plb_capacity(p.relief[c], k.hold), &p.G[c], &p.C[c], &p.W[c], &p.S[c]);
      if (s.E[l] > 0) p.h[c] = std::min(std::max(p.h[c] - s.E[l], 0.0), 1.0);
    }
}
}  // namespace

void ReferencePaper::apply(const PreparedBatch& b, const PaperConstants& k) {
  DabScratch s;
  for (size_t d = 0; d < b.count; ++d) {
    const int area = b.area(d);
    if (!area) continue;
    const int32_t* di = &b.di[d * PLB_DAB_INTS];
    const int bx0 = di[PLB_DI_BX0], by0 = di[PLB_DI_BY0];
    const DabBox box{di, &b.df[d * PLB_DAB_REALS], bx0, by0, di[PLB_DI_BX1] - bx0,
                     di[PLB_DI_BY1] - by0};
    s.ps.assign(size_t(area), 0);
    s.L.assign(size_t(area), 0);
    s.B.assign(size_t(area), 0);
    s.E.assign(size_t(area), 0);
    s.touched_cell.assign(size_t(area), 0);
    box_pressure(b, box, s.ps);
    if (di[PLB_DI_KIND] != PLB_TOOL_PENCIL) {
      apply_tool_dab(*this, box, s.ps);
      continue;
    }
    scatter_grains(*this, box, k, s);
    deposit_cells(*this, box, s, k);
  }
}

}  // namespace plb
