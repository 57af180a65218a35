// The procedural paper heights are a specification per cell (lib/model/paper_texture.cpp):
// the fast version (lattice hashed once per point, rows and fibres on threads) must give the
// same bits as the cell-by-cell definition written out here, so renders, the reference and the
// device see the same paper as before.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "core/random.h"
#include "model/paper_texture.h"

namespace {
struct Preset {
  double lo, hi, octave[7], fibre_density, fibre_height, fibre_length;
};
Preset preset_of(const std::string& name) {
  if (name == "smooth") return {0.55, 0.90, {0.30, 0.25, 0.15, 0.10, 0.05, 0.00, 0.00}, 0.004, 0.2, 14};
  if (name == "semi-rough") return {0.25, 1.00, {0.30, 0.25, 0.15, 0.10, 0.10, 0.05, 0.05}, 0.010, 0.3, 20};
  return {0.00, 1.00, {0.25, 0.20, 0.15, 0.15, 0.15, 0.10, 0.10}, 0.016, 0.4, 28};
}
double smooth(double t) { return t * t * (3 - 2 * t); }
double value_noise(uint32_t seed, uint32_t octave, int x, int y, int p) {
  int ix = x / p, iy = y / p;
  double fx = smooth(double(x % p) / p), fy = smooth(double(y % p) / p);
  auto v = [&](int i, int j) { return plb::unit_hash(seed, uint32_t(i), uint32_t(j), octave); };
  double a = v(ix, iy) + (v(ix + 1, iy) - v(ix, iy)) * fx;
  double b = v(ix, iy + 1) + (v(ix + 1, iy + 1) - v(ix, iy + 1)) * fx;
  return a + (b - a) * fy;
}
// The definition, one cell at a time.
std::vector<float> heights_by_cell(const std::string& name, int width, int height, uint32_t seed) {
  const size_t n = size_t(width) * size_t(height);
  const Preset pr = preset_of(name);
  std::vector<double> f(n, 0.0);
  static const int periods[7] = {1, 2, 4, 8, 16, 32, 64};
  for (int o = 0; o < 7; ++o) {
    if (pr.octave[o] == 0) continue;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        f[size_t(y) * width + x] += pr.octave[o] * value_noise(seed, uint32_t(o), x, y, periods[o]);
  }
  const size_t fibres = size_t(pr.fibre_density * double(n)) + 1;
  for (size_t i = 0; i < fibres; ++i) {
    uint32_t k = uint32_t(i);
    double cx = plb::unit_hash(seed, k, 1, 100) * width, cy = plb::unit_hash(seed, k, 2, 100) * height;
    double ang = plb::unit_hash(seed, k, 3, 100) * 3.14159265358979;
    double len = pr.fibre_length * (0.5 + plb::unit_hash(seed, k, 4, 100));
    double r = 0.8 + 1.2 * plb::unit_hash(seed, k, 5, 100);
    double amp = pr.fibre_height * (0.1 + 0.15 * plb::unit_hash(seed, k, 6, 100));
    double dx = std::cos(ang) * len / 2, dy = std::sin(ang) * len / 2;
    int x0 = std::max(0, int(std::floor(cx - std::fabs(dx) - r)));
    int x1 = std::min(width - 1, int(std::ceil(cx + std::fabs(dx) + r)));
    int y0 = std::max(0, int(std::floor(cy - std::fabs(dy) - r)));
    int y1 = std::min(height - 1, int(std::ceil(cy + std::fabs(dy) + r)));
    double l2 = 4 * (dx * dx + dy * dy);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        double px = x + 0.5 - (cx - dx), py = y + 0.5 - (cy - dy);
        double t = l2 > 0 ? std::clamp((px * 2 * dx + py * 2 * dy) / l2, 0.0, 1.0) : 0.0;
        double ex = px - t * 2 * dx, ey = py - t * 2 * dy;
        double d2 = (ex * ex + ey * ey) / (r * r);
        if (d2 < 1) f[size_t(y) * width + x] += amp * (1 - d2);
      }
  }
  double mean = 0, var = 0;
  for (double v : f) mean += v / double(n);
  for (double v : f) var += (v - mean) * (v - mean) / double(n);
  const double sigma = std::sqrt(var);
  std::vector<float> h(n);
  for (size_t i = 0; i < n; ++i) {
    double t = sigma > 0 ? 0.5 + 0.5 * std::tanh((f[i] - mean) / (2 * sigma)) : 0.5;
    h[i] = float(std::clamp(pr.lo + (pr.hi - pr.lo) * t, 0.0, 1.0));
  }
  return h;
}
}  // namespace

TEST_CASE("procedural heights equal their per-cell definition bit for bit", "[texture]") {
  // sizes not multiples of any period, tall, wide and tiny papers; every preset; two seeds
  const int sizes[][2] = {{97, 61}, {130, 257}, {300, 7}, {1, 1}, {2, 129}};
  for (const char* preset : {"smooth", "semi-rough", "rough"})
    for (const auto& s : sizes)
      for (uint32_t seed : {1u, 912367u}) {
        INFO(preset << " " << s[0] << "x" << s[1] << " seed " << seed);
        const auto fast = plb::procedural_heights(preset, s[0], s[1], seed);
        const auto slow = heights_by_cell(preset, s[0], s[1], seed);
        REQUIRE(fast.size() == slow.size());
        // exact: the same operations in the same order per cell (tolerance 0 bits)
        CHECK(std::memcmp(fast.data(), slow.data(), fast.size() * sizeof(float)) == 0);
      }
}

TEST_CASE("the last procedural field is reused only for the same preset, size and seed", "[texture]") {
  const auto a = plb::procedural_heights("rough", 64, 48, 5);
  const auto b = plb::procedural_heights("rough", 64, 48, 5);  // from the cache
  const auto c = plb::procedural_heights("rough", 64, 48, 6);  // another seed: computed
  const auto d = plb::procedural_heights("rough", 48, 64, 5);  // another size: computed
  CHECK(a == b);
  CHECK(a != c);
  CHECK(d == heights_by_cell("rough", 48, 64, 5));
}
