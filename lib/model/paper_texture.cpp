#include "model/paper_texture.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/image_io.h"
#include "core/random.h"

namespace plb {

namespace {
struct Preset {
  double lo, hi;          // height range after normalisation (a soft limit around mean +- 3 sigma)
  double octave[7];       // weights of noise at periods 1 (white, per cell), 2, 4, ..., 64 cells
  double fibre_density;   // fibres per cell
  double fibre_height;    // ridge height, relative to the noise's unit amplitude
  double fibre_length;    // mean length in cells
};

// The grain of the thesis is the cell: the tooth that makes light pressure skid over the tops
// (D_l above h_min, eq. 3.7) is the height difference between neighbouring cells, so every
// preset keeps strong noise at periods 1 and 2, and roughness adds larger clusters of peaks and
// valleys (fig. 3.7) and fibres on top.
Preset preset_of(const std::string& name) {
  if (name == "smooth")
    return {0.55, 0.90, {0.30, 0.25, 0.15, 0.10, 0.05, 0.00, 0.00}, 0.004, 0.2, 14};
  if (name == "semi-rough")
    return {0.25, 1.00, {0.30, 0.25, 0.15, 0.10, 0.10, 0.05, 0.05}, 0.010, 0.3, 20};
  if (name == "rough")
    return {0.00, 1.00, {0.25, 0.20, 0.15, 0.15, 0.15, 0.10, 0.10}, 0.016, 0.4, 28};
  fail(PLB_ERROR_OUT_OF_RANGE, "unknown paper texture '" + name +
                                   "' (flat, smooth, semi-rough, rough or image)");
}

double smooth(double t) { return t * t * (3 - 2 * t); }

// Value noise with period `p` cells, lattice values from the hash.
double value_noise(uint32_t seed, uint32_t octave, int x, int y, int p) {
  int ix = x / p, iy = y / p;
  double fx = smooth(double(x % p) / p), fy = smooth(double(y % p) / p);
  auto v = [&](int i, int j) { return unit_hash(seed, uint32_t(i), uint32_t(j), octave); };
  double a = v(ix, iy) + (v(ix + 1, iy) - v(ix, iy)) * fx;
  double b = v(ix, iy + 1) + (v(ix + 1, iy + 1) - v(ix, iy + 1)) * fx;
  return a + (b - a) * fy;
}
}  // namespace

std::vector<float> procedural_heights(const std::string& name, int width, int height,
                                      uint32_t seed) {
  const size_t n = size_t(width) * size_t(height);
  if (name == "flat") return std::vector<float>(n, flat_paper_height());
  const Preset pr = preset_of(name);
  std::vector<double> f(n, 0.0);
  static const int periods[7] = {1, 2, 4, 8, 16, 32, 64};
  for (int o = 0; o < 7; ++o) {
    if (pr.octave[o] == 0) continue;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        f[size_t(y) * width + x] += pr.octave[o] * value_noise(seed, uint32_t(o), x, y, periods[o]);
  }
  // Fibres: thin ridges along random segments, the structure that paper's felted fibres give.
  const size_t fibres = size_t(pr.fibre_density * double(n)) + 1;
  for (size_t i = 0; i < fibres; ++i) {
    uint32_t k = uint32_t(i);
    double cx = unit_hash(seed, k, 1, 100) * width, cy = unit_hash(seed, k, 2, 100) * height;
    double ang = unit_hash(seed, k, 3, 100) * 3.14159265358979;
    double len = pr.fibre_length * (0.5 + unit_hash(seed, k, 4, 100));
    double r = 0.8 + 1.2 * unit_hash(seed, k, 5, 100);
    double amp = pr.fibre_height * (0.1 + 0.15 * unit_hash(seed, k, 6, 100));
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
    // a soft limit, not a clamp: clamped extremes would be plateaus of exactly equal heights,
    // i.e. flat grains, which take the jump to F_s (docs/model.md, step 2)
    double t = sigma > 0 ? 0.5 + 0.5 * std::tanh((f[i] - mean) / (2 * sigma)) : 0.5;
    h[i] = float(std::clamp(pr.lo + (pr.hi - pr.lo) * t, 0.0, 1.0));
  }
  return h;
}

std::vector<float> image_heights(const std::string& path, int width, int height) {
  GreyImage img = read_luminance(path);
  std::vector<float> h(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      h[size_t(y) * width + x] =
          std::clamp(img.pixels[size_t(y % img.height) * img.width + size_t(x % img.width)], 0.f, 1.f);
  return h;
}

}  // namespace plb
