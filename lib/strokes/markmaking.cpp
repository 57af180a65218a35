#include "strokes/markmaking.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/budget.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/random.h"
#include "core/geometry.h"

namespace plb {

namespace {

struct PathSampler {
  std::vector<Vec2> p;
  std::vector<double> cum;
  explicit PathSampler(const std::vector<Vec2>& pts) : p(path_polyline(pts, PathKind::Polyline)) {
    cum.assign(p.size(), 0);
    for (size_t i = 1; i < p.size(); ++i) cum[i] = cum[i - 1] + std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  }
  double length() const { return cum.empty() ? 0 : cum.back(); }
  // position and unit direction at arc length s
  void at(double s, Vec2& pos, Vec2& dir) const {
    size_t i = 0;
    while (i + 2 < p.size() && cum[i + 1] < s) ++i;
    const double span = cum[i + 1] - cum[i], u = span > 0 ? std::clamp((s - cum[i]) / span, 0.0, 1.0) : 0;
    pos = {p[i].x + (p[i + 1].x - p[i].x) * u, p[i].y + (p[i + 1].y - p[i].y) * u};
    dir = {(p[i + 1].x - p[i].x) / std::max(span, 1e-12), (p[i + 1].y - p[i].y) / std::max(span, 1e-12)};
  }
};

// A mark parameter for stroke k: white noise (independent per stroke) and turbulence (|value
// noise| over four octaves of the stroke index, so neighbouring strokes vary together).
double jitter(const MarkSpec& m, double v, uint32_t k, uint32_t which) {
  double f = 1;
  if (m.noise > 0) f += m.noise * (2 * unit_hash(m.seed, k, which, 601) - 1);
  if (m.turbulence > 0) {
    double t = 0, amp = 0.5;
    for (int o = 0; o < 4; ++o, amp *= 0.5) {
      const double u = double(k) / double(16 >> o), fl = std::floor(u), s = (u - fl) * (u - fl) * (3 - 2 * (u - fl));
      const double a = unit_hash(m.seed, uint32_t(fl), which * 8 + uint32_t(o), 607);
      const double b = unit_hash(m.seed, uint32_t(fl) + 1, which * 8 + uint32_t(o), 607);
      t += amp * std::fabs(2 * (a + (b - a) * s) - 1);
    }
    f += m.turbulence * (t - 0.3);
  }
  return v * f;
}
}  // namespace

std::vector<std::vector<Vec2>> mark_strokes(const MarkSpec& m) {
  for (double v : {m.l, m.d, m.t1, m.t2, m.a, m.b, m.c})
    if (!std::isfinite(v) || v < 0 || v > 1)
      fail(PLB_ERROR_OUT_OF_RANGE, "mark parameters l, d, t1, t2, a, b, c must be in [0, 1]");
  if (!std::isfinite(m.theta) || !std::isfinite(m.extent) || m.extent < 0 || !(m.noise >= 0 && m.noise <= 1) ||
      !(m.turbulence >= 0 && m.turbulence <= 1))
    fail(PLB_ERROR_OUT_OF_RANGE, "mark theta and extent must be finite, noise and turbulence in [0, 1]");
  if (m.d < 1e-4) fail(PLB_ERROR_OUT_OF_RANGE, "mark spacing d must be at least 1e-4");
  if (m.path.size() < 2) fail(PLB_ERROR_INVALID_ARGUMENT, "a mark's path needs at least 2 points");
  PathSampler path(m.path);
  const double L = path.length();
  std::vector<std::vector<Vec2>> out;
  if (L <= 0) return out;
  // the strokes' lines: centred on P(s_k), across the path (the shading direction) turned by theta
  struct Line {
    Vec2 a, b;
    Vec2 at(double u) const { return {a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u}; }
  };
  std::vector<Line> lines;
  uint32_t k = 0;
  // noise may shrink a step, never below a tenth of d (so the loop always advances)
  for (double s = 0.5 * m.d * L; s <= L; s += std::max(jitter(m, m.d, k, 1), 0.1 * m.d) * L, ++k) {
    Vec2 pos, dir;
    path.at(s, pos, dir);
    const double th = (jitter(m, 1.0, k, 2) - 1) * 45 + m.theta;  // noise turns up to 45 deg x noise
    const double ang = std::atan2(dir.y, dir.x) + kPi / 2 + th * kPi / 180;
    const double len = std::clamp(jitter(m, m.l, k, 3), 0.0, 1.0) * m.extent;
    const Vec2 h{std::cos(ang) * len / 2, std::sin(ang) * len / 2};
    lines.push_back({{pos.x - h.x, pos.y - h.y}, {pos.x + h.x, pos.y + h.y}});
    if (lines.size() > 1000000) fail(PLB_ERROR_OUT_OF_RANGE, "a mark of more than a million strokes");
  }
  switch (m.kind) {
    case MarkSpec::Kind::Hatching:  // parallel strokes, each drawn the same way (5.2 a)
      for (const auto& ln : lines) out.push_back({ln.a, ln.b});
      break;
    case MarkSpec::Kind::Zigzag: {  // one back-and-forth stroke turning at t1 and t2 (5.2 b)
      std::vector<Vec2> zz;
      for (size_t i = 0; i < lines.size(); ++i) {
        double u = (i % 2 == 0) ? jitter(m, m.t1, uint32_t(i), 4) : jitter(m, m.t2, uint32_t(i), 5);
        zz.push_back(lines[i].at(std::clamp(u, 0.0, 1.0)));
      }
      if (zz.size() == 1) zz.push_back(lines[0].at(std::clamp(m.t2, 0.0, 1.0)));
      out.push_back(zz);
      break;
    }
    case MarkSpec::Kind::Feathering:  // zigzag turning at a and b, each leg broken at c (5.2 c)
      for (size_t i = 0; i + 1 < lines.size(); ++i) {
        double ua = std::clamp(jitter(m, (i % 2 == 0) ? m.b : m.a, uint32_t(i), 6), 0.0, 1.0);
        double ub = std::clamp(jitter(m, (i % 2 == 0) ? m.a : m.b, uint32_t(i + 1), 6), 0.0, 1.0);
        Vec2 from = lines[i].at(ua), to = lines[i + 1].at(ub);
        double keep = 1 - std::clamp(jitter(m, m.c, uint32_t(i), 7), 0.0, 1.0);  // lifted after 1 - c
        out.push_back({from, {from.x + (to.x - from.x) * keep, from.y + (to.y - from.y) * keep}});
      }
      break;
  }
  return out;
}

bool inside_clip(const MarkSpec& m, double x, double y) {
  if (!m.clip_mask.empty()) {
    int ix = int(std::floor(x)) - m.mask_x0, iy = int(std::floor(y)) - m.mask_y0;
    if (ix < 0 || iy < 0 || ix >= m.mask_width || iy >= m.mask_height) return false;
    if (!m.clip_mask[size_t(iy) * m.mask_width + ix]) return false;
  }
  if (m.clip_polygon.size() >= 6) {
    bool in = false;
    const auto& p = m.clip_polygon;
    size_t n = p.size() / 2;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      double xi = p[2 * i], yi = p[2 * i + 1], xj = p[2 * j], yj = p[2 * j + 1];
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
    if (!in) return false;
  }
  return true;
}

size_t expand_mark(const MarkSpec& m, const std::function<void(const float*, size_t)>& emit, size_t chunk,
                   const std::function<void()>& piece) {
  if (!m.clip_mask.empty() && m.clip_mask.size() != size_t(m.mask_width) * size_t(m.mask_height))
    fail(PLB_ERROR_INVALID_ARGUMENT, "the clip mask must hold mask_width x mask_height cells");
  const auto strokes = mark_strokes(m);
  // Strokes expand in parallel, a block at a time, and are emitted in order: each stroke's
  // randoms come from its own seed, so the dabs do not depend on the threads.
  const size_t threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  constexpr size_t kBlock = 256;
  const uint64_t budget = max_batch_dabs();  // the mark's dabs, against the batch's budget
  size_t total = 0;
  std::vector<std::vector<float>> out(kBlock);
  std::vector<std::vector<size_t>> starts(kBlock);  // per stroke: the floats where its pieces start
  for (size_t first = 0; first < strokes.size(); first += kBlock) {
    const size_t n = std::min(kBlock, strokes.size() - first);
    std::atomic<size_t> next{0}, expanded{0};
    auto work = [&](const std::function<bool()>& stop) {
      for (size_t i; !stop() && (i = next.fetch_add(1)) < n;) {
        StrokeSpec s;
        s.points = strokes[first + i];
        s.path = PathKind::Polyline;
        s.spacing = m.spacing;
        s.character = m.character;
        s.seed = hash4(m.seed, uint32_t(first + i), 7, 603);  // each stroke its own a, b, c
        out[i].clear();
        starts[i].clear();
        bool inside = false;  // the previous dab was kept
        expand_stroke(s, [&](const float* r, size_t k) {
          // the mark's total against the batch's budget, before its dabs are stored: one
          // hatching item of 10^4 strokes grew to 7.3 GB before bad_alloc
          const uint64_t so_far = total + expanded.fetch_add(k) + k;
          if (so_far > budget) over_budget("the mark's " + std::to_string(strokes.size()) + " strokes", so_far, budget,
                                           "dabs", "PLUMBAGO_MAX_DABS");
          for (size_t j = 0; j < k; ++j) {
            const bool in = inside_clip(m, r[7 * j], r[7 * j + 1]);
            if (in && !inside) starts[i].push_back(out[i].size());
            if (in) out[i].insert(out[i].end(), r + 7 * j, r + 7 * j + 7);
            inside = in;
          }
        }, chunk);
      }
    };
    run_workers(std::min(threads, n), work);  // an exception on any thread comes back here
    for (size_t i = 0; i < n; ++i)
      for (size_t p = 0; p < starts[i].size(); ++p) {
        if (piece) piece();
        const size_t end = p + 1 < starts[i].size() ? starts[i][p + 1] : out[i].size();
        for (size_t j = starts[i][p]; j < end; j += chunk * 7) {
          const size_t k = std::min(end - j, chunk * 7) / 7;
          emit(out[i].data() + j, k);
          total += k;
        }
      }
  }
  return total;
}

}  // namespace plb
