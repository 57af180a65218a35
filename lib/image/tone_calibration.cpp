#include "image/tone_calibration.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "image/image_pipeline.h"
#include "image/metrics.h"

namespace plb {

namespace {
// A cell counts as dark (gets the softer layer) when its target is below what the pencil alone
// reaches plus this margin: near its darkest the pencil converges slowly.
constexpr double kDarkMargin = 0.03;
// The band above it in which the softer layer fades out (docs/model.md, "Photographs").
constexpr double kBlend = 0.12;
// Swatch patches: side in cells, and the border left out of the measure (the one-cell blur of
// the tone law and the neighbouring patch reach 2 cells in).
constexpr int kPatch = 20, kBorder = 4;

void check_options(const ImageToneOptions& o) {
  if (!std::isfinite(o.extra_pressure) || o.extra_pressure < 0 || o.extra_pressure > 10)
    fail(PLB_ERROR_OUT_OF_RANGE, "extra pressure must be in [0, 10]");
  if (o.passes < 1 || o.passes > 1000) fail(PLB_ERROR_OUT_OF_RANGE, "passes must be in 1..1000");
  if (!(o.tooth >= 0 && o.tooth <= 1)) fail(PLB_ERROR_OUT_OF_RANGE, "tooth must be in [0, 1]");
}

void tone_passes(Paper& p, const PencilState& one_cell, uint64_t version, const std::vector<float>& targets,
                 double pa, int passes) {
  std::vector<float> now(targets.size());
  for (int k = 0; k < passes; ++k) {
    // the tone the paper has now, blurred over the grain (sigma 1 cell): what is still missing
    p.read(PLB_FIELD_INTENSITY, now.data());
    now = gaussian_blur(GreyView{p.width(), p.height(), now.data()}, 1.0);
    DabBatch batch;
    image_tone_dabs(batch, one_cell, targets, now, p.width(), p.height(), pa, version);
    if (batch.dabs.empty()) break;  // every cell is as dark as its target
    p.apply(batch);
  }
}
}  // namespace

double ToneCurve::target_for(double i) const {
  if (target.empty()) return i;
  if (i <= achieved.front()) return 0.0;
  for (size_t k = 1; k < target.size(); ++k)
    if (i <= achieved[k]) {
      const double a0 = achieved[k - 1], a1 = achieved[k];
      const double f = a1 > a0 ? (i - a0) / (a1 - a0) : 0.0;
      return target[k - 1] + f * (target[k] - target[k - 1]);
    }
  return target.back();
}

void draw_tone_layers(Paper& p, const PencilState& pencil, uint64_t version, const PencilState* dark,
                      uint64_t dark_version, const std::vector<float>& t, double dark_below,
                      const ImageToneOptions& opt) {
  check_options(opt);
  const double dpi = p.committed().get_float("dpi");
  if (!dark) {
    tone_passes(p, one_cell_pencil(pencil, dpi), version, t, opt.extra_pressure, opt.passes);
    return;
  }
  // the softer lead into the darks, the pencil elsewhere: a target of 1 presses nowhere. (The
  // pencil drawn over the softer lead's darks too reached 0.187 instead of 0.201, at twice the
  // first stage's time on a dark photograph.)
  // Between the two a band of kBlend hands over: the softer lead's target fades from the cell's
  // to white across it while the pencil presses on what is still missing, so the change of
  // lead leaves no contour where the image crosses dark_below.
  std::vector<float> dt(t.size()), pt(t.size());
  bool any = false;
  for (size_t c = 0; c < t.size(); ++c) {
    const bool d = t[c] < dark_below;
    const double s = std::clamp((t[c] - dark_below) / kBlend, 0.0, 1.0);
    dt[c] = d ? t[c] : float(t[c] + (1.0 - t[c]) * s * s * (3 - 2 * s));
    pt[c] = d ? 1.f : t[c];
    any = any || d;
  }
  // (twice the passes in the darks reached 0.184 instead of 0.201, at 1.7 times the time)
  if (any) tone_passes(p, one_cell_pencil(*dark, dpi), dark_version, dt, opt.extra_pressure, opt.passes);
  tone_passes(p, one_cell_pencil(pencil, dpi), version, pt, opt.extra_pressure, opt.passes);
}

ToneCurve measure_tone_curve(const Paper& p, const PencilState& pencil, uint64_t version, const PencilState* dark,
                             uint64_t dark_version, double dark_below, const ImageToneOptions& opt, int steps) {
  check_options(opt);
  if (steps < 2) fail(PLB_ERROR_OUT_OF_RANGE, "a tone curve needs at least 2 targets");
  const int W = kPatch * steps, H = kPatch;
  Paper swatch(p.device(), W, H);
  swatch.pending = p.committed();
  // a paper whose heights come from a file has no tooth of its own to repeat: semi-rough stands in
  if (swatch.pending.get_string("texture") == "image") swatch.pending.set_string("texture", "semi-rough");
  swatch.commit();
  std::vector<float> t(size_t(W) * H), hgt(t.size());
  swatch.read(PLB_FIELD_HEIGHT, hgt.data());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t c = size_t(y) * W + x;
      t[c] = float(double(x / kPatch) / (steps - 1));
      hgt[c] = float(std::clamp((1 - opt.tooth) * t[c] + opt.tooth * hgt[c], 0.0, 1.0));
    }
  swatch.set_heights(hgt);
  draw_tone_layers(swatch, pencil, version, dark, dark_version, t, dark_below, opt);
  std::vector<float> I(t.size());
  swatch.read(PLB_FIELD_INTENSITY, I.data());
  ToneCurve curve;
  for (int k = 0; k < steps; ++k) {
    double sum = 0;
    int n = 0;
    for (int y = kBorder; y < H - kBorder; ++y)
      for (int x = k * kPatch + kBorder; x < (k + 1) * kPatch - kBorder; ++x, ++n) sum += I[size_t(y) * W + x];
    curve.target.push_back(double(k) / (steps - 1));
    curve.achieved.push_back(sum / n);
  }
  // monotone: a lighter target never reaches a darker tone than a darker target (the tooth's
  // noise and the dark layer's edge can break this by a little)
  for (int k = steps - 2; k >= 0; --k) curve.achieved[k] = std::min(curve.achieved[k], curve.achieved[k + 1]);
  return curve;
}

ImageToneReport draw_image_calibrated(Paper& p, const PencilState& pencil, uint64_t version, const PencilState* dark,
                                      uint64_t dark_version, const std::vector<float>& img,
                                      const ImageToneOptions& opt) {
  check_options(opt);
  ImageToneReport r;
  // what the pencil alone reaches here, and whether the image asks for darker
  const ToneCurve alone = measure_tone_curve(p, pencil, version, nullptr, 0, 0, opt);
  r.darkest = r.darkest_pencil = alone.darkest();
  const double dark_below = alone.darkest() + kDarkMargin;
  const float darkest_input = img.empty() ? 1.f : *std::min_element(img.begin(), img.end());
  r.dark_layer = dark && darkest_input < dark_below;
  const ToneCurve curve = r.dark_layer ? measure_tone_curve(p, pencil, version, dark, dark_version, dark_below, opt)
                                       : alone;
  r.darkest = curve.darkest();
  std::vector<float> t(img.size());
  for (size_t c = 0; c < img.size(); ++c)
    t[c] = opt.calibrate ? float(curve.target_for(std::clamp(double(img[c]), 0.0, 1.0))) : img[c];
  draw_tone_layers(p, pencil, version, r.dark_layer ? dark : nullptr, dark_version, t, dark_below, opt);
  return r;
}

}  // namespace plb
