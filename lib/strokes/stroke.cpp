#include "strokes/stroke.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/random.h"
#include "core/geometry.h"

namespace plb {

namespace {

// Smooth 1D value noise in [-1, 1] with unit period, from the hash (seeded, counter-based).
double noise1(double u, uint32_t seed, uint32_t salt) {
  const double f = std::floor(u);
  const double t = u - f, s = t * t * (3 - 2 * t);
  const uint32_t i = uint32_t(int64_t(f) & 0xffffffff);
  const double a = unit_hash(seed, i, salt, 501), b = unit_hash(seed, i + 1, salt, 501);
  return 2 * (a + (b - a) * s) - 1;
}
// Turbulence: |noise| summed over four octaves, in [0, 1).
double turbulence1(double u, uint32_t seed, uint32_t salt) {
  double sum = 0, amp = 0.5;
  for (int o = 0; o < 4; ++o, amp *= 0.5) sum += amp * std::fabs(noise1(u * double(1 << o), seed, salt + 17 * uint32_t(o)));
  return sum;
}

// The pressure's scale at arc length d of a stroke of this length tapered over `taper` cells at
// each end: 0.3 at the ends rising smoothly to 1 (a stroke shorter than two tapers peaks at its
// middle below 1).
double taper_scale(double d, double length, double taper) {
  if (!(taper > 0)) return 1;
  const double u = std::min(1.0, std::min(d, length - d) / taper), s = u * u * (3 - 2 * u);
  return 0.3 + 0.7 * s;
}

Vec2 lerp(const Vec2& a, const Vec2& b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; }
}  // namespace

void stroke_randoms(uint32_t seed, double& a, double& b, double& c) {
  a = unit_hash(seed, 1, 2, 503);
  b = unit_hash(seed, 3, 4, 503);
  c = unit_hash(seed, 5, 6, 503);
}

double waviness(int which, double t, double a, double b, double c) {
  // Table 6.1; b and c divide in w1, so they are kept away from 0.
  const double bb = std::max(b, 0.25), cc = std::max(c, 0.25);
  switch (which) {
    case 1: return std::sin(t) + std::sin(a + t) / bb + std::sin(b + t) / cc;
    case 2: return a + std::sin(t) + std::sin(a + t);
    case 3: return std::cos(a + t) - std::cos(b + t) + std::sin(a + t);
    default: return std::sin(t);
  }
}

double Curve::eval(double t, double a, double b, double c, uint32_t seed, uint32_t salt) const {
  double v = value;
  if (kind == Kind::Linear && !knots.empty()) {
    if (t <= knots.front().first) v = knots.front().second;
    else if (t >= knots.back().first) v = knots.back().second;
    else
      for (size_t i = 0; i + 1 < knots.size(); ++i)
        if (t <= knots[i + 1].first) {
          double span = knots[i + 1].first - knots[i].first;
          double u = span > 0 ? (t - knots[i].first) / span : 1.0;
          v = knots[i].second + (knots[i + 1].second - knots[i].second) * u;
          break;
        }
  } else if (kind == Kind::Wave) {
    const double phase = 2 * kPi * t / std::max(wavelength, 1e-3);
    if (wave == 4) v = value + amplitude * std::sin(phase);  // w4: p + A sin(2 pi t / w)
    else v = value + amplitude * waviness(wave, phase, a, b, c) / 3.0;
  }
  if (noise > 0) v += noise * noise1(t * 8, seed, salt);
  if (turbulence > 0) v += turbulence * (turbulence1(t * 8, seed, salt + 1000) - 0.3);
  return v;
}

std::vector<Vec2> path_polyline(const std::vector<Vec2>& in, PathKind kind) {
  std::vector<Vec2> p;
  for (const auto& v : in) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      fail(PLB_ERROR_OUT_OF_RANGE, "a path point is NaN or infinite");
    if (!p.empty() && p.back().x == v.x && p.back().y == v.y) continue;  // repeated point
    p.push_back(v);
  }
  if (p.size() <= 2 || kind == PathKind::Polyline) return p;
  std::vector<Vec2> out;
  const size_t n = p.size();
  constexpr int kSteps = 32;  // per segment; the arc length is measured on this polyline
  if (kind == PathKind::Bezier) {
    // piecewise cubic Bezier through every point, control points from Catmull-Rom tangents
    for (size_t i = 0; i + 1 < n; ++i) {
      const Vec2& p0 = p[i == 0 ? 0 : i - 1];
      const Vec2& p1 = p[i];
      const Vec2& p2 = p[i + 1];
      const Vec2& p3 = p[i + 2 < n ? i + 2 : n - 1];
      Vec2 c1{p1.x + (p2.x - p0.x) / 6, p1.y + (p2.y - p0.y) / 6};
      Vec2 c2{p2.x - (p3.x - p1.x) / 6, p2.y - (p3.y - p1.y) / 6};
      for (int k = (i == 0 ? 0 : 1); k <= kSteps; ++k) {
        double t = double(k) / kSteps, u = 1 - t;
        out.push_back({u * u * u * p1.x + 3 * u * u * t * c1.x + 3 * u * t * t * c2.x + t * t * t * p2.x,
                       u * u * u * p1.y + 3 * u * u * t * c1.y + 3 * u * t * t * c2.y + t * t * t * p2.y});
      }
    }
  } else {
    // uniform cubic B-spline, end points tripled so the curve starts and ends on them
    std::vector<Vec2> q;
    q.push_back(p.front());
    q.push_back(p.front());
    q.insert(q.end(), p.begin(), p.end());
    q.push_back(p.back());
    q.push_back(p.back());
    for (size_t i = 0; i + 3 < q.size(); ++i)
      for (int k = (i == 0 ? 0 : 1); k <= kSteps; ++k) {
        double t = double(k) / kSteps, t2 = t * t, t3 = t2 * t;
        double b0 = (1 - 3 * t + 3 * t2 - t3) / 6, b1 = (4 - 6 * t2 + 3 * t3) / 6;
        double b2 = (1 + 3 * t + 3 * t2 - 3 * t3) / 6, b3 = t3 / 6;
        out.push_back({b0 * q[i].x + b1 * q[i + 1].x + b2 * q[i + 2].x + b3 * q[i + 3].x,
                       b0 * q[i].y + b1 * q[i + 1].y + b2 * q[i + 2].y + b3 * q[i + 3].y});
      }
  }
  return out;
}

size_t expand_stroke(const StrokeSpec& s, const std::function<void(const float*, size_t)>& emit,
                     size_t chunk) {
  if (!(s.spacing >= 0.05) || !std::isfinite(s.spacing))
    fail(PLB_ERROR_OUT_OF_RANGE, "stroke spacing must be at least 0.05 cells");
  if (s.points.size() > kMaxStrokePoints)
    fail(PLB_ERROR_OUT_OF_RANGE, "a stroke of " + std::to_string(s.points.size()) + " points is more than " +
                                     std::to_string(kMaxStrokePoints) + " (docs/strokes.md, limits)");
  std::vector<Vec2> poly = path_polyline(s.points, s.path);
  if (poly.empty()) return 0;
  std::vector<double> cum(poly.size(), 0.0);
  for (size_t i = 1; i < poly.size(); ++i)
    cum[i] = cum[i - 1] + std::hypot(poly[i].x - poly[i - 1].x, poly[i].y - poly[i - 1].y);
  const double length = cum.back();
  double a, b, c;
  stroke_randoms(s.seed, a, b, c);
  const Character& ch = s.character;
  std::vector<float> rec;
  rec.reserve(std::min<size_t>(chunk, 1 << 16) * 7);
  size_t count = 0, seg = 0;
  // refused before any dab is made: a stroke of 2 points 1e7 cells apart at spacing 0.05 would
  // be 5.7e8 dabs (gigabytes)
  const double dabs = length > 0 ? std::floor(length / s.spacing) + 1 : 1;
  if (!(dabs <= double(kMaxStrokeDabs)))
    fail(PLB_ERROR_OUT_OF_RANGE, "a stroke of " + std::to_string(int64_t(std::min(dabs, 9e18))) +
                                     " dabs is more than " + std::to_string(kMaxStrokeDabs) +
                                     " (its length over its spacing; docs/strokes.md, limits)");
  const size_t n = size_t(dabs);
  for (size_t k = 0; k < n; ++k) {
    const double d = std::min(double(k) * s.spacing, length);
    while (seg + 2 < poly.size() && cum[seg + 1] < d) ++seg;
    Vec2 pos = poly[seg], dir{1, 0};
    if (poly.size() > 1) {
      const double span = cum[seg + 1] - cum[seg];
      pos = lerp(poly[seg], poly[seg + 1], span > 0 ? (d - cum[seg]) / span : 0);
      const double dx = poly[seg + 1].x - poly[seg].x, dy = poly[seg + 1].y - poly[seg].y;
      const double dn = std::hypot(dx, dy);
      if (dn > 0) dir = {dx / dn, dy / dn};
    }
    const double t = length > 0 ? d / length : 0.0;
    // finger distance, read as looseness: more waviness, lighter and less even pressure
    const double fd = std::clamp(ch.finger.eval(t, a, b, c, s.seed, 60), 0.0, 1.0);
    double amp = ch.waviness.eval(t, a, b, c, s.seed, 40) * (0.5 + fd);
    const double phase = 2 * kPi * d / std::max(ch.waviness_wavelength, 1.0);
    const double off = amp * waviness(ch.waviness_function, phase, a, b, c) / 3.0;
    const Vec2 at{pos.x - dir.y * off, pos.y + dir.x * off};  // displaced along the normal
    double p = ch.pressure.eval(t, a, b, c, s.seed, 10) * (1 - 0.3 * fd) * taper_scale(d, length, ch.taper);
    p += 0.15 * fd * noise1(d / 7.0, s.seed, 11);
    const double size = std::clamp(ch.point.eval(t, a, b, c, s.seed, 20), 0.0, 8.0);
    const double coef = std::clamp(ch.coefficients.eval(t, a, b, c, s.seed, 30), 0.0, 4.0);
    const double slant = std::clamp(ch.slant.eval(t, a, b, c, s.seed, 50), 0.0, 75.0);
    // a slanted point spreads the same hand pressure over a contact 1/cos(alpha) larger
    // (fig. 3.11), so the stroke comes out wider and lighter
    p *= std::cos(slant * kPi / 180);
    const double rot = std::atan2(dir.y, dir.x) * 180 / kPi + ch.rotation.eval(t, a, b, c, s.seed, 70);
    rec.insert(rec.end(), {float(at.x), float(at.y), float(std::clamp(p, 0.0, 1.0)), float(slant),
                           float(rot), float(size), float(coef)});
    ++count;
    if (rec.size() >= chunk * 7) {
      emit(rec.data(), rec.size() / 7);
      rec.clear();
    }
  }
  if (!rec.empty()) emit(rec.data(), rec.size() / 7);
  return count;
}

}  // namespace plb
