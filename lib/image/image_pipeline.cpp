#include "image/image_pipeline.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/random.h"
#include "core/geometry.h"

namespace plb {

namespace {

float at(const std::vector<float>& img, int w, int h, int x, int y) {
  x = std::clamp(x, 0, w - 1);
  y = std::clamp(y, 0, h - 1);
  return img[size_t(y) * w + x];
}

// The image smoothed by a 5x5 binomial filter, then its gradient by central differences.
struct Structure {
  int w, h;
  std::vector<float> smooth, gx, gy;
  Structure(const std::vector<float>& img, int w_, int h_) : w(w_), h(h_) {
    const float k[5] = {1, 4, 6, 4, 1};
    std::vector<float> tmp(img.size());
    smooth.resize(img.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float s = 0;
        for (int i = -2; i <= 2; ++i) s += k[i + 2] * at(img, w, h, x + i, y);
        tmp[size_t(y) * w + x] = s / 16;
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float s = 0;
        for (int i = -2; i <= 2; ++i) s += k[i + 2] * at(tmp, w, h, x, y + i);
        smooth[size_t(y) * w + x] = s / 16;
      }
    gx.resize(img.size());
    gy.resize(img.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        gx[size_t(y) * w + x] = 0.5f * (at(smooth, w, h, x + 1, y) - at(smooth, w, h, x - 1, y));
        gy[size_t(y) * w + x] = 0.5f * (at(smooth, w, h, x, y + 1) - at(smooth, w, h, x, y - 1));
      }
  }
  // The isophote direction at (x, y): across the gradient; where the image is flat, the
  // fallback angle keeps strokes parallel.
  void tangent(double x, double y, double fallback, double& tx, double& ty) const {
    int ix = std::clamp(int(x), 0, w - 1), iy = std::clamp(int(y), 0, h - 1);
    double ux = -gy[size_t(iy) * w + ix], uy = gx[size_t(iy) * w + ix];
    double n = std::hypot(ux, uy);
    if (n < 1e-4) {
      tx = std::cos(fallback);
      ty = std::sin(fallback);
    } else {
      tx = ux / n;
      ty = uy / n;
    }
  }
  float value(double x, double y) const { return at(smooth, w, h, int(x), int(y)); }
};

// One streamline of `length` cells through (x, y), half each way, appended as one stroke of
// dab records (x, y, pressure, slant 0, rotation along the stroke). It stops at the paper's
// edge and where the image is darker than min_value.
void streamline(const Structure& s, double x, double y, double length, double fallback,
                std::vector<float>& rec, double pressure_scale, double min_value) {
  struct Dab {
    float v[5];
  };
  std::vector<Dab> half[2];
  for (int side = 0; side < 2; ++side) {
    double px = x, py = y, ptx = 0, pty = 0;
    for (int step = 0; step < int(length / 2); ++step) {
      double tx, ty;
      s.tangent(px, py, fallback, tx, ty);
      if (step == 0 && side == 1) {  // the second half leaves the seed the other way
        tx = -tx;
        ty = -ty;
      }
      if (step > 0 && tx * ptx + ty * pty < 0) {  // the field has no sign: keep the heading
        tx = -tx;
        ty = -ty;
      }
      ptx = tx;
      pty = ty;
      px += tx;
      py += ty;
      if (px < 0 || py < 0 || px >= s.w || py >= s.h) break;
      double v = s.value(px, py);
      if (v < min_value) break;
      float p = float(std::clamp(v * pressure_scale, 0.0, 1.0));
      half[side].push_back(Dab{{float(px), float(py), p, 0.f, float(std::atan2(ty, tx) * 180 / kPi)}});
    }
  }
  // the second half backwards, then the first: one continuous stroke through the seed
  for (auto it = half[1].rbegin(); it != half[1].rend(); ++it) rec.insert(rec.end(), it->v, it->v + 5);
  for (const Dab& d : half[0]) rec.insert(rec.end(), d.v, d.v + 5);
}
}  // namespace

void check_image_size(int width, int height) {
  if (width < 2 || height < 2)
    fail(PLB_ERROR_INVALID_ARGUMENT, "the image is " + std::to_string(width) + "x" +
                                         std::to_string(height) +
                                         ": pencil rendering needs at least 2x2 pixels (one grain)");
}

PencilState one_cell_pencil(const PencilState& pencil, double dpi) {
  PencilState s = pencil;
  const double scale = tip_scale_cells(pencil, dpi, 1.0);
  const double h = scale > 0 ? 0.45 / scale : 0.0;  // a square 0.9 cells wide
  s.polygon = {-h, -h, h, -h, h, h, -h, h};
  s.ci.assign(4, pencil.ci.empty() ? 1.0 : pencil.ci[0]);
  s.cx = s.cy = 0;
  s.c = pencil.c;
  s.zero_area = scale <= 0;
  return s;
}

void image_tone_dabs(DabBatch& batch, const PencilState& one_cell, const std::vector<float>& img,
                     const std::vector<float>& now, int w, int h, double pa, uint64_t version) {
  check_image_size(w, h);
  std::vector<float> rec;
  rec.reserve(size_t(w) * 5);
  for (int y = 0; y < h; ++y) {
    rec.clear();
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * w + x;
      const double i = std::clamp(double(img[c]), 0.0, 1.0);
      // 3.5.3's p = (1 - i) pa, applied to the tone still missing: on white paper (now = 1) it
      // is the thesis's law; later passes press as hard as the cell is still too light
      const float p = float(std::clamp((double(now[c]) - i) * pa, 0.0, 1.0));
      // a dab of no pressure touches nothing (and changes no saturation): left out
      if (p > 0.f) rec.insert(rec.end(), {float(x) + 0.5f, float(y) + 0.5f, p, 0.f, 0.f});
    }
    if (!rec.empty()) batch.add(one_cell, version, rec.data(), rec.size() / 5, 5);
  }
}

namespace {
// The darkest value within r cells (a square), so a footprint of reach r centred on a cell
// where this is light covers only light cells.
std::vector<float> darkest_within(const std::vector<float>& img, int w, int h, int r) {
  std::vector<float> tmp(img.size()), out(img.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float m = 1;
      for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i) m = std::min(m, img[size_t(y) * w + i]);
      tmp[size_t(y) * w + x] = m;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float m = 1;
      for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j) m = std::min(m, tmp[size_t(j) * w + x]);
      out[size_t(y) * w + x] = m;
    }
  return out;
}
}  // namespace

void image_smudge_dabs(DabBatch& batch, const PencilState& blender, const PencilState* eraser,
                       const std::vector<float>& img, int w, int h, const SmudgeOptions& opt,
                       uint64_t version) {
  check_image_size(w, h);
  // a length beyond the paper's reach made the streamlines' step count an int overflow (1e20:
  // undefined, found by fuzz_capi) or a walk of billions of dabs: both are bounded
  if (!(opt.spacing >= 1 && opt.spacing <= kMaxSmudgeSpacing) || !(opt.length >= 1 && opt.length <= kMaxSmudgeLength) ||
      !std::isfinite(opt.blend_pressure) || !std::isfinite(opt.highlight) || !std::isfinite(opt.erase_pressure))
    fail(PLB_ERROR_OUT_OF_RANGE, "smudge options: spacing must be in [1, " + std::to_string(int(kMaxSmudgeSpacing)) +
                                     "] cells, length in [1, " + std::to_string(int(kMaxSmudgeLength)) +
                                     "], pressures and highlight finite");
  Structure s(img, w, h);
  std::vector<float> rec;
  const double fallback = kPi / 4;
  // blender strokes: seeds on a jittered grid, skipping blank paper
  uint32_t k = 0;
  for (double y = opt.spacing / 2; y < h; y += opt.spacing)
    for (double x = opt.spacing / 2; x < w; x += opt.spacing, ++k) {
      double jx = x + (unit_hash(opt.seed, k, 1, 77) - 0.5) * opt.spacing;
      double jy = y + (unit_hash(opt.seed, k, 2, 77) - 0.5) * opt.spacing;
      if (jx < 0 || jy < 0 || jx >= w || jy >= h || s.value(jx, jy) > 0.97) continue;
      rec.clear();
      streamline(s, jx, jy, opt.length, fallback, rec, opt.blend_pressure, -1.0);
      if (!rec.empty()) batch.add(blender, version, rec.data(), rec.size() / 5, 5);
    }
  if (!eraser) return;
  // eraser strokes: denser seeds, only where the whole footprint lies in the highlights, so the
  // eraser lifts no lead from a cell whose reference is darker than `highlight`
  const Structure light(darkest_within(img, w, h, std::max(opt.eraser_reach, 0)), w, h);
  const double es = std::max(1.0, opt.spacing / 2);
  for (double y = es / 2; y < h; y += es)
    for (double x = es / 2; x < w; x += es, ++k) {
      if (light.value(x, y) < opt.highlight) continue;
      rec.clear();
      streamline(light, x, y, opt.length / 2, fallback, rec, opt.erase_pressure, opt.highlight);
      if (!rec.empty()) batch.add(*eraser, version, rec.data(), rec.size() / 5, 5);
    }
}

void rubbing_dabs(DabBatch& batch, const PencilState& pencil, int w, int h, double pressure,
                  uint64_t version) {
  const double a = 30 * kPi / 180, dx = std::cos(a), dy = std::sin(a), nx = -dy, ny = dx;
  const double cx = w / 2.0, cy = h / 2.0, reach = std::hypot(w, h) / 2 + 2;
  std::vector<float> rec;
  int line = 0;
  for (double o = -reach; o <= reach; o += 2, ++line) {
    rec.clear();
    for (double t = -reach; t <= reach; t += 1) {
      double tt = (line % 2) ? -t : t;
      double x = cx + o * nx + tt * dx, y = cy + o * ny + tt * dy;
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      rec.insert(rec.end(), {float(x), float(y), float(pressure), 30.f, 30.f});
    }
    if (!rec.empty()) batch.add(pencil, version, rec.data(), rec.size() / 5, 5);
  }
}

}  // namespace plb
