// The procedural paper heights are a specification per cell (lib/model/paper_texture.cpp):
// the fast version (lattice hashed once per point, rows and fibres on threads) must give the
// same bits as the cell-by-cell definition written out here, so renders, the reference and the
// device see the same paper as before.
#include <catch2/catch.hpp>

#include <iomanip>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "core/random.h"
#include "model/paper_texture.h"

namespace {
struct Preset {
  double lo, hi, octave[7], fibre_density, fibre_height, fibre_length;
  int cluster_period;
  double cluster_gain, cluster_floor, cluster_least;
};
Preset preset_of(const std::string& name) {
  if (name == "smooth") return {0.55, 0.90, {0.30, 0.25, 0.15, 0.10, 0.05, 0.00, 0.00}, 0.004, 0.2, 14, 0, 0, 0, 0};
  if (name == "semi-rough") return {0.10, 1.00, {0.15, 0.30, 0.25, 0.12, 0.08, 0.05, 0.05}, 0.010, 0.1, 20, 4, 6.0, 0.32, 0.15};
  return {0.00, 1.00, {0.25, 0.20, 0.15, 0.15, 0.15, 0.10, 0.10}, 0.016, 0.15, 28, 4, 6.0, 0.32, 0.15};
}
double smooth(double t) { return t * t * (3 - 2 * t); }
// Lattice value: the octave's weight times the hash's top 24 bits over 2^24.
float lattice(uint32_t seed, uint32_t octave, int i, int j, float scale) {
  return float(int32_t(plb::hash4(seed, uint32_t(i), uint32_t(j), octave) >> 8)) * scale;
}
// Value noise, interpolated down the lattice's columns first, then across.
float value_noise(uint32_t seed, uint32_t octave, int x, int y, int p, float scale) {
  int ix = x / p, iy = y / p;
  float fx = float(smooth(double(x % p) / p)), fy = float(smooth(double(y % p) / p));
  auto v = [&](int i, int j) { return lattice(seed, octave, i, j, scale); };
  float c0 = v(ix, iy) + (v(ix, iy + 1) - v(ix, iy)) * fy;
  float c1 = v(ix + 1, iy) + (v(ix + 1, iy + 1) - v(ix + 1, iy)) * fy;
  return c0 + (c1 - c0) * fx;
}
using plb::soft_tanh;
// Whether the library's heights are the definition's, bit for bit.
bool same_bits(const plb::Heights& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}
// The definition, one cell at a time.
std::vector<float> heights_by_cell(const std::string& name, int width, int height, uint32_t seed) {
  const size_t n = size_t(width) * size_t(height);
  const Preset pr = preset_of(name);
  std::vector<float> f(n, 0.f);
  static const int periods[7] = {1, 2, 4, 8, 16, 32, 64};
  double shift = 0, tooth = 0;
  const auto add_octave = [&](int o) {
    const float scale = float(pr.octave[o] / 16777216.0);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        f[size_t(y) * width + x] += value_noise(seed, uint32_t(o), x, y, periods[o], scale);
  };
  // the tooth (periods 1, 2, 4), scaled about its mean by its clusters, then the coarse octaves
  for (int o = 0; o < 3; ++o)
    if (pr.octave[o] != 0) add_octave(o), tooth += 0.5 * pr.octave[o];
  if (pr.cluster_gain > 0) {
    // the clusters: isotropic noise (three turned lattices, lib/core/random.h) at P and 4P cells
    const double q1 = pr.cluster_period, q2 = 4.0 * pr.cluster_period;
    const uint32_t s1 = plb::hash4(seed, 7, 0, 900), s2 = plb::hash4(seed, 8, 0, 900);
    const float tm = float(tooth), fl = float(pr.cluster_floor), g = float(pr.cluster_gain), least = float(pr.cluster_least);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        const double n1 = 0.5 + 0.5 * plb::isotropic_noise(cx / q1, cy / q1, s1);
        const double n2 = 0.5 + 0.5 * plb::isotropic_noise(cx / q2, cy / q2, s2);
        const float m = float(0.6 * n1 + 0.4 * n2);
        float& v = f[size_t(y) * width + x];
        v = (v - tm) * std::min(1.5f, std::max(least, (m - fl) * g));
      }
  } else {
    shift += tooth;
  }
  for (int o = 3; o < 7; ++o)
    if (pr.octave[o] != 0) add_octave(o), shift += 0.5 * pr.octave[o];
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
    // the fibre in floats, relative to its box's first cell
    const float ox = float(x0 + 0.5 - (cx - dx)), oy = float(y0 + 0.5 - (cy - dy));
    const float ux = float(2 * dx), uy = float(2 * dy);
    const float tx = l2 > 0 ? float(2 * dx / l2) : 0.f, ty = l2 > 0 ? float(2 * dy / l2) : 0.f;
    const float ir2 = float(1 / (r * r)), a = float(amp);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        float px = float(x - x0) + ox, py = float(y - y0) + oy;
        float t = std::clamp(px * tx + py * ty, 0.f, 1.f);
        float ex = px - t * ux, ey = py - t * uy;
        float d2 = (ex * ex + ey * ey) * ir2;
        if (d2 < 1) f[size_t(y) * width + x] += a * (1 - d2);
      }
  }
  // sums of d = f - shift and d^2: per row in 8 lanes (lane k: the cells x = k mod 8 in order,
  // lanes added 0 to 7), rows added in order
  double s = 0, s2 = 0;
  for (int y = 0; y < height; ++y) {
    double lane[8] = {}, lane2[8] = {};
    for (int x = 0; x < width; ++x) {
      const double d = double(f[size_t(y) * width + x]) - shift;
      lane[x % 8] += d;
      lane2[x % 8] += d * d;
    }
    double a = 0, b = 0;
    for (int k = 0; k < 8; ++k) a += lane[k], b += lane2[k];
    s += a, s2 += b;
  }
  const double m = s / double(n), sigma = std::sqrt(std::max(0.0, s2 / double(n) - m * m));
  const double mean = shift + m, kk = sigma > 0 ? 1 / (2 * sigma) : 0;
  std::vector<float> h(n);
  for (size_t i = 0; i < n; ++i) {
    double t = 0.5 + 0.5 * soft_tanh((double(f[i]) - mean) * kk);
    h[i] = float(std::clamp(pr.lo + (pr.hi - pr.lo) * t, 0.0, 1.0));
  }
  return h;
}
}  // namespace

TEST_CASE("procedural heights equal their per-cell definition bit for bit", "[texture]") {
  // sizes not multiples of any period, tall, wide and tiny papers (5 x 2100 has 66 bands of 32
  // rows, so its rows run on several threads); every preset; two seeds
  const int sizes[][2] = {{97, 61}, {130, 257}, {300, 7}, {1, 1}, {2, 129}, {5, 2100}};
  for (const char* preset : {"smooth", "semi-rough", "rough"})
    for (const auto& s : sizes)
      for (uint32_t seed : {1u, 912367u}) {
        INFO(preset << " " << s[0] << "x" << s[1] << " seed " << seed);
        const auto& fast = *plb::procedural_heights(preset, s[0], s[1], seed);
        const auto slow = heights_by_cell(preset, s[0], s[1], seed);
        REQUIRE(fast.size() == slow.size());
        // exact: the same operations in the same order per cell (tolerance 0 bits)
        CHECK(same_bits(fast, slow));
      }
}

TEST_CASE("the last procedural field is reused only for the same preset, size and seed", "[texture]") {
  const auto a = plb::procedural_heights("rough", 64, 48, 5);
  const auto b = plb::procedural_heights("rough", 64, 48, 5);  // from the cache: the same field
  const auto c = plb::procedural_heights("rough", 64, 48, 6);  // another seed: computed
  const auto d = plb::procedural_heights("rough", 48, 64, 5);  // another size: computed
  CHECK(a == b);
  CHECK(same_bits(*a, heights_by_cell("rough", 64, 48, 5)));
  CHECK(*a != *c);
  CHECK(same_bits(*d, heights_by_cell("rough", 48, 64, 5)));
}

TEST_CASE("a row of hashes equals hash4 point by point", "[texture]") {
  // lengths around the vector widths, and a row that wraps past 2^32
  for (uint32_t a0 : {0u, 7u, 4294967290u})
    for (uint32_t count : {1u, 7u, 8u, 9u, 33u, 1000u}) {
      std::vector<uint32_t> row(count);
      plb::hash4_row(912367u, a0, count, 41u, 3u, row.data());
      for (uint32_t i = 0; i < count; ++i) REQUIRE(row[i] == plb::hash4(912367u, a0 + i, 41u, 3u));
    }
}

TEST_CASE("the soft limit's tanh is tanh", "[texture]") {
  // the fit's error is 1.9e-8 (minimax on [0, 9]; tanh(9) = 1 - 3e-8); 3e-8 leaves room for
  // rounding, far below a float height's resolution (6e-8 near 1)
  double worst = 0, last = -2;
  bool monotonic = true;
  for (int i = -240000; i <= 240000; ++i) {
    const double u = i * 5e-5, t = soft_tanh(u);
    worst = std::max(worst, std::fabs(t - std::tanh(u)));
    monotonic = monotonic && t >= last;
    last = t;
  }
  CHECK(worst < 3e-8);
  CHECK(monotonic);
  CHECK(std::fabs(soft_tanh(1e6)) < 1);
  CHECK(soft_tanh(-1e6) == -soft_tanh(1e6));
}

TEST_CASE("the presets keep their statistics", "[texture]") {
  // mean, standard deviation, lowest and highest height of each preset at 256² (seed 7), as
  // the double-precision definition before the float one gave them (the two agree within 1e-6
  // per cell): 1e-5 holds them to the look, not to the bits (semi-rough measured again when
  // issue 22 made it toothier: floor 0.10, more weight at periods 2 and 4; semi-rough and rough
  // measured by this float definition when issue 22 gathered their tooth into clusters)
  struct Stats {
    const char* preset;
    double mean, sd, lo, hi;
  };
  const Stats want[] = {{"smooth", 0.7250072, 0.0742550, 0.5631100, 0.8891916},
                        {"semi-rough", 0.5501276, 0.1804592, 0.1087519, 0.9928458},
                        {"rough", 0.4998333, 0.2048122, 0.0163809, 0.9880951}};
  for (const Stats& w : want) {
    INFO(w.preset);
    const auto& h = *plb::procedural_heights(w.preset, 256, 256, 7);
    double s = 0, s2 = 0;
    for (float v : h) s += v, s2 += double(v) * v;
    const double mean = s / double(h.size()), sd = std::sqrt(s2 / double(h.size()) - mean * mean);
    INFO("measured " << std::setprecision(7) << mean << ", " << sd << ", " << *std::min_element(h.begin(), h.end()) << ", "
                     << *std::max_element(h.begin(), h.end()));
    CHECK(std::fabs(mean - w.mean) < 1e-5);
    CHECK(std::fabs(sd - w.sd) < 1e-5);
    CHECK(std::fabs(*std::min_element(h.begin(), h.end()) - w.lo) < 1e-5);
    CHECK(std::fabs(*std::max_element(h.begin(), h.end()) - w.hi) < 1e-5);
  }
}

TEST_CASE("a texture's bits are the same on every machine", "[texture]") {
  // FNV-1a of the heights' bytes, recorded on the machine that made this definition (x86-64,
  // AVX2 path): another instruction set, vector width or thread count must give the same bytes.
  // A failure here means the texture depends on the machine (e.g. a library's cos and sin).
  const auto& h = *plb::procedural_heights("semi-rough", 97, 61, 912367u);
  uint64_t fnv = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(h.data());
  for (size_t i = 0; i < h.size() * sizeof(float); ++i) fnv = (fnv ^ bytes[i]) * 1099511628211ull;
  INFO("FNV-1a 0x" << std::hex << fnv);
  CHECK(fnv == 0xa11b6df0cba5d965ull);
}
