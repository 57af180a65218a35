#include "model/paper_texture.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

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

// Runs body(first, last) over [0, n) in contiguous bands, one per thread.
template <class F>
void parallel_bands(size_t n, const F& body) {
  const size_t threads = std::max<size_t>(1, std::min<size_t>({8, std::thread::hardware_concurrency(), n / 64 + 1}));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back([&, t] { body(n * t / threads, n * (t + 1) / threads); });
  body(0, n / threads);
  for (auto& th : pool) th.join();
}

// One octave of value noise with period p cells (lattice values from the hash): the lattice is
// hashed once per point and the smoothstep weights once per offset. Per cell the arithmetic is
// a + (b - a) fy with a, b interpolated along x, as one would write it per cell.
struct Octave {
  int p = 1, lw = 0;
  double weight = 0;
  std::vector<double> lattice, smooth_of;  // (lw x lh) values; smooth(k / p) for k < p
  Octave(uint32_t seed, uint32_t o, int period, double w, int width, int height) : p(period), weight(w) {
    lw = (width - 1) / p + 2;
    const int lh = (height - 1) / p + 2;
    lattice.resize(size_t(lw) * size_t(lh));
    parallel_bands(size_t(lh), [&](size_t j0, size_t j1) {
      for (size_t j = j0; j < j1; ++j)
        for (int i = 0; i < lw; ++i) lattice[j * size_t(lw) + size_t(i)] = unit_hash(seed, uint32_t(i), uint32_t(j), o);
    });
    smooth_of.resize(size_t(p));
    for (int k = 0; k < p; ++k) smooth_of[size_t(k)] = smooth(double(k) / p);
  }
  // Adds weight * noise(x, y) to row y of f, x in [0, width).
  void add_row(int y, int width, double* f) const {
    const int iy = y / p;
    const double fy = smooth_of[size_t(y % p)];
    const double* r0 = &lattice[size_t(iy) * size_t(lw)];
    const double* r1 = r0 + lw;
    // ix = x / p and k = x % p, counted along the row instead of divided per cell
    for (int x = 0, ix = 0, k = 0; x < width; ++x) {
      const double fx = smooth_of[size_t(k)];
      const double a = r0[ix] + (r0[ix + 1] - r0[ix]) * fx;
      const double b = r1[ix] + (r1[ix + 1] - r1[ix]) * fx;
      f[x] += weight * (a + (b - a) * fy);
      if (++k == p) k = 0, ++ix;
    }
  }
};

struct Fibre {
  double cx, cy, dx, dy, r, amp, l2;
  int x0, x1, y0, y1;
};
}  // namespace

namespace {
std::vector<float> compute_heights(const std::string& name, int width, int height, uint32_t seed);
}

// The last procedural field made is kept (one entry, keyed by preset, size and seed): papers
// committed again with the same texture, as every mode of a benchmark or a re-render does, copy
// it instead of computing it again.
std::vector<float> procedural_heights(const std::string& name, int width, int height,
                                      uint32_t seed) {
  if (name == "flat") return std::vector<float>(size_t(width) * size_t(height), flat_paper_height());
  struct Cached {
    std::string name;
    int width = 0, height = 0;
    uint32_t seed = 0;
    std::shared_ptr<const std::vector<float>> heights;
  };
  static std::mutex mutex;
  static Cached last;
  {
    std::lock_guard<std::mutex> g(mutex);
    if (last.heights && last.name == name && last.width == width && last.height == height && last.seed == seed)
      return *last.heights;
  }
  auto h = std::make_shared<const std::vector<float>>(compute_heights(name, width, height, seed));
  std::lock_guard<std::mutex> g(mutex);
  last = Cached{name, width, height, seed, h};
  return *h;
}

namespace {
std::vector<float> compute_heights(const std::string& name, int width, int height, uint32_t seed) {
  const size_t n = size_t(width) * size_t(height);
  const Preset pr = preset_of(name);
  std::vector<double> f(n, 0.0);
  static const int periods[7] = {1, 2, 4, 8, 16, 32, 64};
  std::vector<Octave> octaves;
  for (int o = 0; o < 7; ++o)
    if (pr.octave[o] != 0) octaves.emplace_back(seed, uint32_t(o), periods[o], pr.octave[o], width, height);
  // Every cell sums its octaves in order, so rows can run on any thread.
  parallel_bands(size_t(height), [&](size_t y0, size_t y1) {
    for (size_t y = y0; y < y1; ++y)
      for (const Octave& oc : octaves) oc.add_row(int(y), width, &f[y * size_t(width)]);
  });
  // Fibres: thin ridges along random segments, the structure that paper's felted fibres give.
  const size_t fibres = size_t(pr.fibre_density * double(n)) + 1;
  std::vector<Fibre> fib(fibres);
  parallel_bands(fibres, [&](size_t i0, size_t i1) {
    for (size_t i = i0; i < i1; ++i) {
      uint32_t k = uint32_t(i);
      Fibre& b = fib[i];
      b.cx = unit_hash(seed, k, 1, 100) * width, b.cy = unit_hash(seed, k, 2, 100) * height;
      double ang = unit_hash(seed, k, 3, 100) * 3.14159265358979;
      double len = pr.fibre_length * (0.5 + unit_hash(seed, k, 4, 100));
      b.r = 0.8 + 1.2 * unit_hash(seed, k, 5, 100);
      b.amp = pr.fibre_height * (0.1 + 0.15 * unit_hash(seed, k, 6, 100));
      b.dx = std::cos(ang) * len / 2, b.dy = std::sin(ang) * len / 2;
      b.x0 = std::max(0, int(std::floor(b.cx - std::fabs(b.dx) - b.r)));
      b.x1 = std::min(width - 1, int(std::ceil(b.cx + std::fabs(b.dx) + b.r)));
      b.y0 = std::max(0, int(std::floor(b.cy - std::fabs(b.dy) - b.r)));
      b.y1 = std::min(height - 1, int(std::ceil(b.cy + std::fabs(b.dy) + b.r)));
      b.l2 = 4 * (b.dx * b.dx + b.dy * b.dy);
    }
  });
  // A cell takes its fibres in fibre order whichever band of rows holds it. The rows go in
  // bands of kFibreBand (the band's cells stay in cache while its fibres are drawn), each with
  // the list of the fibres that reach it, in fibre order.
  constexpr int kFibreBand = 32;
  const size_t bands = size_t((height + kFibreBand - 1) / kFibreBand);
  std::vector<std::vector<uint32_t>> reach_band(bands);
  for (size_t i = 0; i < fibres; ++i)
    for (int k = fib[i].y0 / kFibreBand; k <= fib[i].y1 / kFibreBand && fib[i].y0 <= fib[i].y1; ++k)
      reach_band[size_t(k)].push_back(uint32_t(i));
  parallel_bands(bands, [&](size_t k0, size_t k1) {
    for (size_t k = k0; k < k1; ++k)
    for (uint32_t fi : reach_band[k]) {
      const Fibre& b = fib[fi];
      const int band0 = int(k) * kFibreBand, band1 = std::min(height, band0 + kFibreBand);
      const int y0 = std::max(b.y0, band0), y1 = std::min(b.y1, band1 - 1);
      // The ridge only reaches cells within r of the fibre's line: per row, the cells whose
      // centres lie within r + 0.01 of it (with a cell to spare each side); the others have
      // d2 >= ((r + 0.01) / r)^2 > 1.005, far beyond rounding, so they are skipped, not changed.
      const double B = 2 * b.dy, reach = (b.r + 0.01) * std::sqrt(b.l2);
      for (int y = y0; y <= y1; ++y) {
        int xa = b.x0, xb = b.x1;
        if (std::fabs(B) > 1e-6) {
          const double A = (0.5 - (b.cx - b.dx)) * B - (y + 0.5 - (b.cy - b.dy)) * 2 * b.dx;
          const double u = (-reach - A) / B, v = (reach - A) / B;
          xa = std::max(xa, int(std::floor(std::min(u, v))) - 1);
          xb = std::min(xb, int(std::ceil(std::max(u, v))) + 1);
        }
        for (int x = xa; x <= xb; ++x) {
          double px = x + 0.5 - (b.cx - b.dx), py = y + 0.5 - (b.cy - b.dy);
          double t = b.l2 > 0 ? std::clamp((px * 2 * b.dx + py * 2 * b.dy) / b.l2, 0.0, 1.0) : 0.0;
          double ex = px - t * 2 * b.dx, ey = py - t * 2 * b.dy;
          double d2 = (ex * ex + ey * ey) / (b.r * b.r);
          if (d2 < 1) f[size_t(y) * width + x] += b.amp * (1 - d2);
        }
      }
    }
  });
  std::vector<std::vector<uint32_t>>().swap(reach_band);
  // The sums in sequence, cell by cell (their order fixes the bits). The terms' divisions do not
  // wait on the sum, so the loop runs at the additions' latency; no array of terms is needed.
  double mean = 0, var = 0;
  for (size_t i = 0; i < n; ++i) mean += f[i] / double(n);
  for (size_t i = 0; i < n; ++i) var += (f[i] - mean) * (f[i] - mean) / double(n);
  const double sigma = std::sqrt(var);
  std::vector<float> h(n);
  parallel_bands(n, [&](size_t i0, size_t i1) {
    for (size_t i = i0; i < i1; ++i) {
      // a soft limit, not a clamp: clamped extremes would be plateaus of exactly equal heights,
      // i.e. flat grains, which take the jump to F_s (docs/model.md, step 2)
      double t = sigma > 0 ? 0.5 + 0.5 * std::tanh((f[i] - mean) / (2 * sigma)) : 0.5;
      h[i] = float(std::clamp(pr.lo + (pr.hi - pr.lo) * t, 0.0, 1.0));
    }
  });
  return h;
}
}  // namespace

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
