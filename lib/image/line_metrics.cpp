#include "image/line_metrics.h"

#include <algorithm>
#include <cmath>

namespace plb {

namespace {

// Bilinear sample at (x, y) in pixel coordinates (centres at i + 0.5); false outside.
bool sample(const GreyView& img, double x, double y, double& v) {
  const double fx = x - 0.5, fy = y - 0.5;
  if (!(fx >= 0 && fy >= 0 && fx <= img.width - 1 && fy <= img.height - 1)) return false;
  const int x0 = std::max(0, std::min(int(fx), img.width - 2)), y0 = std::max(0, std::min(int(fy), img.height - 2));
  const int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
  const double ax = fx - x0, ay = fy - y0;
  v = (img.at(x0, y0) * (1 - ax) + img.at(x1, y0) * ax) * (1 - ay) + (img.at(x0, y1) * (1 - ax) + img.at(x1, y1) * ax) * ay;
  return true;
}

struct Sample {
  bool valid = false;
  double width = 0, depth = 0, tone = 1;
};

// The profile across the line at c (direction u, normal n), averaged along it.
Sample profile_at(const GreyView& img, Vec2 c, Vec2 u, const LineOptions& o) {
  constexpr double kStep = 0.5;
  const int half = int(std::ceil(o.reach / kStep));
  std::vector<double> prof(size_t(2 * half + 1), 0.0);
  const Vec2 n{-u.y, u.x};
  int rows = 0;
  for (double a = -o.along; a <= o.along + 1e-9; a += 0.5, ++rows)
    for (int k = -half; k <= half; ++k) {
      double v = 0;
      const double s = k * kStep;
      if (!sample(img, c.x + n.x * s + u.x * a, c.y + n.y * s + u.y * a, v)) return {};
      prof[size_t(k + half)] += v;
    }
  for (double& v : prof) v /= rows;
  std::vector<float> left, right;
  size_t im = size_t(half);
  for (int k = -half; k <= half; ++k) {
    const double s = k * kStep, v = prof[size_t(k + half)];
    if (s <= -o.beside) left.push_back(float(v));
    if (s >= o.beside) right.push_back(float(v));
    if (std::fabs(s) <= o.core && v < prof[im]) im = size_t(k + half);
  }
  Sample r;
  r.valid = !left.empty() && !right.empty();
  if (!r.valid) return r;
  const double beside = std::min(percentile(left, 0.5), percentile(right, 0.5));
  r.tone = prof[im];
  r.depth = std::max(0.0, beside - r.tone);
  if (r.depth <= 0) return r;
  // the run of the profile below half depth around the darkest point, with its ends interpolated
  const double level = r.tone + 0.5 * r.depth;
  size_t lo = im, hi = im;
  while (lo > 0 && prof[lo - 1] < level) --lo;
  while (hi + 1 < prof.size() && prof[hi + 1] < level) ++hi;
  const auto frac = [&](size_t in, size_t out) {  // where the profile crosses level between them
    const double d = prof[out] - prof[in];
    return d > 1e-12 ? (level - prof[in]) / d : 0.0;
  };
  double w = double(hi - lo) * kStep;
  if (lo > 0) w += frac(lo, lo - 1) * kStep;
  if (hi + 1 < prof.size()) w += frac(hi, hi + 1) * kStep;
  r.width = w;
  return r;
}

}  // namespace

LineFigures line_figures(const GreyView& img, const std::vector<std::vector<Vec2>>& lines, const LineOptions& o) {
  std::vector<float> widths, depths, tones;
  std::vector<std::vector<float>> runs;  // per line, its samples' tones in order (NaN: skipped)
  for (const auto& line : lines) {
    std::vector<double> at{0};
    for (size_t i = 1; i < line.size(); ++i)
      at.push_back(at.back() + std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y));
    if (line.size() < 2 || at.back() < 2 * o.end_margin) continue;
    runs.emplace_back();
    size_t seg = 0;
    for (double d = o.end_margin; d <= at.back() - o.end_margin + 1e-9; d += o.step) {
      while (seg + 2 < line.size() && at[seg + 1] < d) ++seg;
      const double len = at[seg + 1] - at[seg];
      if (len < 1e-9) continue;
      const Vec2 u{(line[seg + 1].x - line[seg].x) / len, (line[seg + 1].y - line[seg].y) / len};
      const double t = (d - at[seg]) / len;
      const Vec2 c{line[seg].x + (line[seg + 1].x - line[seg].x) * t, line[seg].y + (line[seg + 1].y - line[seg].y) * t};
      const Sample s = profile_at(img, c, u, o);
      runs.back().push_back(s.valid ? float(s.tone) : std::nanf(""));
      if (!s.valid) continue;
      depths.push_back(float(s.depth)), tones.push_back(float(s.tone));
      if (s.depth > 0) widths.push_back(float(s.width));
    }
  }
  LineFigures f;
  f.samples = depths.size();
  if (depths.empty()) return f;
  f.width = widths.empty() ? 0 : percentile(widths, 0.5);
  f.depth = percentile(depths, 0.5);
  f.line_tone = percentile(tones, 0.5);
  f.knot = f.line_tone - percentile(tones, 0.01);
  // a gap: the line fades by gap_fade of the median depth against its own tone along the
  // neighbouring gap_window pixels each side (a line whose weight follows the light is lighter
  // on the lit side by design: that is not a gap, a hole in it is)
  const int win = std::max(1, int(std::lround(o.gap_window / o.step)));
  std::vector<float> near;
  for (const auto& run : runs) {
    double gap = 0;
    for (size_t i = 0; i < run.size(); ++i) {
      const float t = run[i];
      if (std::isnan(t)) {
        gap = 0;
        continue;
      }
      near.clear();
      for (size_t j = i > size_t(win) ? i - size_t(win) : 0; j < std::min(run.size(), i + size_t(win) + 1); ++j)
        if (!std::isnan(run[j])) near.push_back(run[j]);
      gap = t > percentile(near, 0.5) + o.gap_fade * f.depth ? gap + o.step : 0;
      f.longest_gap = std::max(f.longest_gap, gap);
    }
  }
  return f;
}

}  // namespace plb
