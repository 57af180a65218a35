#include "model/paper_texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include "core/errors.h"
#include "core/image_io.h"
#include "core/memory.h"
#include "core/parallel.h"
#include "core/random.h"
#include "core/vector_clones.h"

namespace plb {

const std::vector<PaperTexture>& paper_textures() {
  // The grain of the thesis is the cell: the tooth that makes light pressure skid over the tops
  // (D_l above h_min, eq. 3.7) is the height difference between neighbouring cells, so every
  // preset keeps strong noise at periods 1 and 2, and roughness adds larger clusters of peaks and
  // valleys (fig. 3.7) and fibres on top. The tooth of semi-rough and rough paper comes in
  // clusters about a millimetre across (period 4 at 127 dpi): a grain bites in proportion to its
  // own roughness (V_g, eq. 3.4), so rough patches among smooth ones give the tone the patchy
  // tooth of a scanned graphite tone (docs/model.md, "Clusters of tooth").
  static const std::vector<PaperTexture> table = {
      {"flat", TextureSource::Flat, {}},
      {"smooth", TextureSource::Procedural, {0.55, 0.90, {0.30, 0.25, 0.15, 0.10, 0.05, 0.00, 0.00}, 0.004, 0.2, 14}},
      {"semi-rough", TextureSource::Procedural, {0.10, 1.00, {0.15, 0.30, 0.25, 0.12, 0.08, 0.05, 0.05}, 0.010, 0.1, 20, 4, 6.0, 0.32, 0.15}},
      {"rough", TextureSource::Procedural, {0.00, 1.00, {0.25, 0.20, 0.15, 0.15, 0.15, 0.10, 0.10}, 0.016, 0.15, 28, 4, 6.0, 0.32, 0.15}},
      {"image", TextureSource::Image, {}},
  };
  return table;
}

NameList paper_texture_names() { return row_names(paper_textures()); }

NameList paper_preset_names() {
  return row_names(paper_textures(), [](const PaperTexture& t) { return t.source == TextureSource::Procedural; });
}

const PaperTexture* find_paper_texture(const std::string& name) { return find_row(paper_textures(), name); }

namespace {
const PresetShape& preset_of(const std::string& name) {
  const PaperTexture* t = find_paper_texture(name);
  if (!t || t->source != TextureSource::Procedural)
    fail(PLB_ERROR_OUT_OF_RANGE, "unknown paper texture '" + name + "' (" + name_list(paper_texture_names()) + ")");
  return t->shape;
}

double smooth(double t) { return t * t * (3 - 2 * t); }

// parallel_bands (core/parallel.h): every caller's results here depend only on the item, never
// on the band that holds it.

// The definition per cell, in float (the heights are floats; the mean and variance are summed
// in double). Lattice values: L_o(i, j) = float(hash4(seed, i, j, o) >> 8) * float(w_o / 2^24),
// the octave's weight times a uniform value in [0, 1). Octave o of period p at cell (x, y):
// with fy = float(smooth((y % p) / p)) and fx likewise, the lattice column is interpolated down
// first, c(i) = L(i, y/p) + (L(i, y/p + 1) - L(i, y/p)) * fy, then across,
// c(x/p) + (c(x/p + 1) - c(x/p)) * fx. A cell sums its octaves in order from 0, then its fibres
// in fibre order; tests/test_paper_texture.cpp writes this out cell by cell.

// out[i] = float(hashes[i] >> 8) * scale: the top 24 bits, which a float holds exactly.
PLB_VECTOR_CLONES void lattice_values(const uint32_t* hashes, int n, float scale, float* out) {
  for (int i = 0; i < n; ++i) out[i] = float(int32_t(hashes[i] >> 8)) * scale;
}

// c[i] = r0[i] + (r1[i] - r0[i]) * fy: two lattice rows interpolated down to a cell row.
PLB_VECTOR_CLONES void column_values(const float* r0, const float* r1, float fy, int n, float* c) {
  for (int i = 0; i < n; ++i) c[i] = r0[i] + (r1[i] - r0[i]) * fy;
}

// f[x] += c[x/P] + (c[x/P + 1] - c[x/P]) * s[x % P] for x < width: one lattice interval at a
// time, P cells of one difference (whole vectors for P >= 8).
template <int P>
inline void add_intervals(const float* c, const float* s, int width, float* f) {
  const int whole = width / P;
  for (int ix = 0; ix < whole; ++ix) {
    const float a = c[ix], d = c[ix + 1] - c[ix];
    float* fx = f + ix * P;
    for (int k = 0; k < P; ++k) fx[k] += a + d * s[k];
  }
  if (whole * P == width) return;  // no part interval (c[whole + 1] would be past the lattice)
  const float a = c[whole], d = c[whole + 1] - c[whole];
  for (int x = whole * P; x < width; ++x) f[x] += a + d * s[x - whole * P];
}

PLB_VECTOR_CLONES void add_octave_row(int p, const float* c, const float* s, int width, float* f) {
  switch (p) {
    case 2: add_intervals<2>(c, s, width, f); break;
    case 4: add_intervals<4>(c, s, width, f); break;
    case 8: add_intervals<8>(c, s, width, f); break;
    case 16: add_intervals<16>(c, s, width, f); break;
    case 32: add_intervals<32>(c, s, width, f); break;
    default: add_intervals<64>(c, s, width, f); break;
  }
}

// f[x] = (f[x] - mean) * clamp((m[x] - floor) * gain, least, 1.5): the tooth scaled by its cluster.
PLB_VECTOR_CLONES void scale_tooth(float* f, const float* m, int width, float mean, float floor, float gain, float least) {
  for (int x = 0; x < width; ++x) f[x] = (f[x] - mean) * std::min(1.5f, std::max(least, (m[x] - floor) * gain));
}

// The mean and variance are summed per row in 8 lanes (lane k takes the cells x = k mod 8 in
// order, then the lanes are added 0 to 7), of d = f - shift and d * d, shift being near the
// mean so that the variance E[d^2] - E[d]^2 keeps its digits. Fixed lanes, not a reduction the
// compiler may reorder: the same bits at any vector width.
constexpr int kSumLanes = 8;
PLB_VECTOR_CLONES void row_sums(const float* f, int width, double shift, double* sum, double* sum2) {
  double s[kSumLanes] = {}, s2[kSumLanes] = {};
  int x = 0;
  for (; x + kSumLanes <= width; x += kSumLanes)
    for (int k = 0; k < kSumLanes; ++k) {
      const double d = double(f[x + k]) - shift;
      s[k] += d;
      s2[k] += d * d;
    }
  for (int k = 0; x < width; ++x, ++k) {
    const double d = double(f[x]) - shift;
    s[k] += d;
    s2[k] += d * d;
  }
  double a = 0, b = 0;
  for (int k = 0; k < kSumLanes; ++k) a += s[k], b += s2[k];
  *sum = a, *sum2 = b;
}

// The soft limit, in place: f = float(clamp(lo + (hi - lo) (0.5 + 0.5 tanh((f - mean) k)), 0, 1)),
// k = 1 / (2 sigma). A soft limit, not a clamp: clamped extremes would be plateaus of exactly
// equal heights, i.e. flat grains, which take the jump to F_s (docs/model.md, step 2).
PLB_VECTOR_CLONES void soft_limit(float* f, size_t n, double mean, double k, double lo, double hi) {
  for (size_t i = 0; i < n; ++i) {
    const double t = 0.5 + 0.5 * soft_tanh((double(f[i]) - mean) * k);
    f[i] = float(std::min(1.0, std::max(0.0, lo + (hi - lo) * t)));
  }
}

// A fibre in the terms its cells use: floats, relative to the cell (x0, y0) so they stay small.
// One cache line: the bands read their fibres in fibre order, scattered over memory.
struct alignas(64) Fibre {
  int x0, x1, y0, y1;  // box of cells
  float ox, oy;        // (x0, y0) + 0.5 - the fibre's start
  float ux, uy;        // the segment, start to end
  float tx, ty;        // the segment / its squared length
  float ir2, amp;      // 1 / r^2, ridge height
  float a0, ay, ib, reach;  // the rows' reach: A = a0 - (y - y0) ay, cells x0 + (+-reach - A) ib
};

// A fibre's ridge at cell x of a row: with px = float(x - x0) + ox and py likewise,
// t = clamp(px tx + py ty, 0, 1), e = p - t u, d2 = (ex ex + ey ey) ir2, the cell takes
// amp (1 - d2) where d2 < 1. Adding 0 elsewhere changes nothing (heights are never -0), and lets
// the cells run in vector registers.
inline void fibre_cell(const Fibre& b, int x, float py, float pyt, float* row) {
  const float px = float(x - b.x0) + b.ox;
  const float t = std::min(1.f, std::max(0.f, px * b.tx + pyt));
  const float ex = px - t * b.ux, ey = py - t * b.uy;
  const float d2 = (ex * ex + ey * ey) * b.ir2, v = b.amp * (1.f - d2);
  row[x] += d2 < 1.f ? v : 0.f;
}

// Draws the fibres list[0, count) into rows [y0, y1) of f (width cells a row), in list order.
constexpr int kChunk = 8;
PLB_VECTOR_CLONES void draw_fibres(const Fibre* fib, const uint32_t* list, size_t count, int y0, int y1,
                                   float* f, int width) {
  const size_t W = size_t(width);
  for (size_t j = 0; j < count; ++j) {
    if (j + 4 < count) __builtin_prefetch(&fib[list[j + 4]]);
    const Fibre& b = fib[list[j]];
    const int ya = std::max(b.y0, y0), yb = std::min(b.y1, y1 - 1), last = b.x1 - b.x0;
    for (int y = ya; y <= yb; ++y) {
      // The ridge only reaches cells within r of the fibre's line: per row, the cells whose
      // centres lie within r + 0.01 of it (with a cell to spare each side); the others have
      // d2 >= ((r + 0.01) / r)^2 > 1.005, far beyond rounding (the slack of 0.01 / r in the
      // reach is 500 times a float's error in the range), so they are skipped, not changed.
      int xa = 0, xb = last;
      if (b.ib != 0) {
        const float A = b.a0 - float(y - b.y0) * b.ay, u = (-b.reach - A) * b.ib, v = (b.reach - A) * b.ib;
        const float lo = -2.f, hi = float(last + 2);  // clamped before they become ints
        xa = std::max(xa, int(std::floor(std::min(hi, std::max(lo, std::min(u, v))))) - 1);
        xb = std::min(xb, int(std::ceil(std::min(hi, std::max(lo, std::max(u, v))))) + 1);
      }
      xa += b.x0, xb += b.x0;
      if (xa > xb) continue;
      float* row = f + size_t(y) * W;
      const float py = float(y - b.y0) + b.oy, pyt = py * b.ty;
      // whole chunks of kChunk cells, shifted left to stay in the row, unless the row is too
      // short for them: any cell of the row may be computed, as those beyond the reach, or
      // beyond the box (at least r + 0.5 from the fibre), take 0
      const int chunks = (xb - xa) / kChunk + 1, x_first = std::min(xa, width - chunks * kChunk);
      if (x_first >= 0) {
        for (int c = 0; c < chunks; ++c) {
          const int x0 = x_first + c * kChunk;
          for (int i = 0; i < kChunk; ++i) fibre_cell(b, x0 + i, py, pyt, row);
        }
      } else {
        for (int x = xa; x <= xb; ++x) fibre_cell(b, x, py, pyt, row);
      }
    }
  }
}

Heights compute_heights(const std::string& name, int width, int height, uint32_t seed);
}  // namespace

// The last procedural field made is kept (one entry, keyed by preset, size and seed): papers
// committed again with the same texture, as every mode of a benchmark or a re-render does,
// share it instead of computing it again.
std::shared_ptr<const Heights> procedural_heights(const std::string& name, int width, int height, uint32_t seed) {
  const PaperTexture* t = find_paper_texture(name);
  if (t && t->source == TextureSource::Flat) return std::make_shared<const Heights>(size_t(width) * size_t(height), flat_paper_height());
  struct Cached {
    std::string name;
    int width = 0, height = 0;
    uint32_t seed = 0;
    std::shared_ptr<const Heights> heights;
  };
  static std::mutex mutex;
  static Cached last;
  {
    std::lock_guard<std::mutex> g(mutex);
    if (last.heights && last.name == name && last.width == width && last.height == height && last.seed == seed)
      return last.heights;
  }
  auto h = std::make_shared<const Heights>(compute_heights(name, width, height, seed));
  std::lock_guard<std::mutex> g(mutex);
  last = Cached{name, width, height, seed, h};
  return h;
}

namespace {
struct Octave {
  int p;
  uint32_t o;
  int role;              // kTooth or kCoarse
  float scale;           // weight / 2^24
  std::vector<float> s;  // float(smooth(k / p)), k < p
};

constexpr int kTooth = 0, kCoarse = 1;

bool has_clusters(const PresetShape& pr) { return pr.cluster_gain > 0 && pr.cluster_period > 0; }
constexpr int kToothOctaves = 3;  // periods 1, 2 and 4

// The preset's octaves of non-zero weight in the order a cell sums them: the tooth's, then the
// coarse ones. `shift` gets the noise's mean, near the field's; `tooth_mean` the tooth octaves'
// mean, about which the clusters scale them (a preset with clusters centres its tooth).
std::vector<Octave> make_octaves(const PresetShape& pr, double& shift, float& tooth_mean) {
  std::vector<Octave> octaves;
  static const int periods[7] = {1, 2, 4, 8, 16, 32, 64};
  const auto add = [&](int o, int role) {
    Octave oc{periods[o], uint32_t(o), role, float(pr.octave[o] / 16777216.0), {}};
    for (int k = 0; k < oc.p; ++k) oc.s.push_back(float(smooth(double(k) / oc.p)));
    octaves.push_back(std::move(oc));
  };
  shift = 0;
  double tooth = 0;
  for (int o = 0; o < 7; ++o)
    if (pr.octave[o] != 0) add(o, o < kToothOctaves ? kTooth : kCoarse), (o < kToothOctaves ? tooth : shift) += 0.5 * pr.octave[o];
  tooth_mean = float(tooth);
  if (!has_clusters(pr)) shift += tooth;
  return octaves;
}

// The clusters' noise of row y: m = float(0.6 n(P) + 0.4 n(4P)) with n(q) = 0.5 + 0.5
// isotropic_noise((x + 0.5) / q, (y + 0.5) / q, seed_q) (turned lattices: no axis of the paper
// stands out), seed_P = hash4(seed, 7, 0, 900), seed_4P = hash4(seed, 8, 0, 900). In double
// without vector clones: the same bits on every machine. Each lattice square is hashed once
// along the row (LatticeCorners): the same values as cell by cell, 4-7 times fewer hashes.
void cluster_row(uint32_t seed, int period, int y, int width, float* m) {
  const uint32_t s1 = hash4(seed, 7, 0, 900), s2 = hash4(seed, 8, 0, 900);
  const double q1 = period, q2 = 4.0 * period, cy = y + 0.5;
  LatticeCorners c1[3], c2[3];  // along the row each lattice square is hashed once
  for (int x = 0; x < width; ++x) {
    const double cx = x + 0.5;
    const double n1 = 0.5 + 0.5 * isotropic_noise(cx / q1, cy / q1, s1, c1);
    const double n2 = 0.5 + 0.5 * isotropic_noise(cx / q2, cy / q2, s2, c2);
    m[x] = float(0.6 * n1 + 0.4 * n2);
  }
}

using Fibres = std::vector<Fibre, ZeroedAllocator<Fibre>>;

// Fibres: thin ridges along random segments, the structure that paper's felted fibres give.
Fibres make_fibres(const PresetShape& pr, int width, int height, uint32_t seed) {
  const size_t fibres = size_t(pr.fibre_density * double(size_t(width) * size_t(height))) + 1;
  Fibres fib(fibres);  // written by the threads, not before
  parallel_bands(fibres, [&](size_t i0, size_t i1) {
    for (size_t i = i0; i < i1; ++i) {
      uint32_t k = uint32_t(i);
      Fibre& b = fib[i];
      const double cx = unit_hash(seed, k, 1, 100) * width, cy = unit_hash(seed, k, 2, 100) * height;
      const double ang = unit_hash(seed, k, 3, 100) * 3.14159265358979;
      const double len = pr.fibre_length * (0.5 + unit_hash(seed, k, 4, 100));
      const double r = 0.8 + 1.2 * unit_hash(seed, k, 5, 100);
      const double amp = pr.fibre_height * (0.1 + 0.15 * unit_hash(seed, k, 6, 100));
      const double dx = std::cos(ang) * len / 2, dy = std::sin(ang) * len / 2;
      b.x0 = std::max(0, int(std::floor(cx - std::fabs(dx) - r)));
      b.x1 = std::min(width - 1, int(std::ceil(cx + std::fabs(dx) + r)));
      b.y0 = std::max(0, int(std::floor(cy - std::fabs(dy) - r)));
      b.y1 = std::min(height - 1, int(std::ceil(cy + std::fabs(dy) + r)));
      const double l2 = 4 * (dx * dx + dy * dy);
      b.ox = float(b.x0 + 0.5 - (cx - dx)), b.oy = float(b.y0 + 0.5 - (cy - dy));
      b.ux = float(2 * dx), b.uy = float(2 * dy);
      b.tx = l2 > 0 ? float(2 * dx / l2) : 0.f, b.ty = l2 > 0 ? float(2 * dy / l2) : 0.f;
      b.ir2 = float(1 / (r * r)), b.amp = float(amp);
      // the centre of cell (x0 + i, y0 + j) lies on the fibre's line where a0 - j ay + i B = 0
      const double B = 2 * dy;
      b.a0 = float((b.x0 + 0.5 - (cx - dx)) * B - (b.y0 + 0.5 - (cy - dy)) * 2 * dx), b.ay = float(2 * dx);
      b.ib = std::fabs(B) > 1e-6 ? float(1 / B) : 0.f, b.reach = float((r + 0.01) * std::sqrt(l2));
    }
  });
  return fib;
}

// The rows go in bands of kBand: a band's cells take their octaves, then the fibres that reach
// the band (listed in fibre order, so a cell adds its fibres in the same order whichever band
// holds it), then give their sums, all while the band is in cache.
constexpr int kBand = 32;

// Every band's list of the fibres that reach it, in fibre order, one after another: band k's are
// reach[first[k], first[k + 1]).
struct BandFibres {
  std::vector<uint32_t> first, reach;
};
BandFibres band_fibres(const Fibres& fib, size_t bands) {
  BandFibres l;
  l.first.assign(bands + 1, 0);
  for (const Fibre& b : fib)
    for (int k = b.y0 / kBand; k <= b.y1 / kBand && b.y0 <= b.y1; ++k) ++l.first[size_t(k) + 1];
  for (size_t k = 0; k < bands; ++k) l.first[k + 1] += l.first[k];
  l.reach.resize(l.first[bands]);
  std::vector<uint32_t> fill_at(l.first.begin(), l.first.end() - 1);
  for (size_t i = 0; i < fib.size(); ++i)
    for (int k = fib[i].y0 / kBand; k <= fib[i].y1 / kBand && fib[i].y0 <= fib[i].y1; ++k)
      l.reach[fill_at[size_t(k)]++] = uint32_t(i);
  return l;
}

// A thread's scratch: a row of hashes, each octave's lattice rows for a band and the
// interpolated column values of one row.
struct BandScratch {
  std::vector<uint32_t> hashes;
  std::vector<std::vector<float>> lattice, column;
  std::vector<float> cluster;  // one row of the clusters' noise
  BandScratch(size_t width, size_t octaves) : hashes(width + 2), lattice(octaves), column(octaves), cluster(width) {}
};

// How the tooth octaves are scaled (PresetShape's clusters): about `mean`, by the clusters'
// noise; `on` false for a preset without clusters.
struct ToothScale {
  bool on;
  int period;
  float mean, floor, gain, least;
};

// The octaves of the rows [y0, y1) of f.
void band_octaves(const std::vector<Octave>& octaves, const ToothScale& ts, uint32_t seed, int width, int y0, int y1,
                  BandScratch& t, float* f) {
  const size_t W = size_t(width);
  for (size_t o = 0; o < octaves.size(); ++o) {
    const Octave& oc = octaves[o];
    if (oc.p == 1) continue;  // white noise: hashed straight into the row
    const int lw = (width - 1) / oc.p + 2, j0 = y0 / oc.p, j1 = (y1 - 1) / oc.p + 1;
    t.lattice[o].resize(size_t(j1 - j0 + 1) * size_t(lw));
    t.column[o].resize(size_t(lw));
    for (int j = j0; j <= j1; ++j) {
      hash4_row(seed, 0, uint32_t(lw), uint32_t(j), oc.o, t.hashes.data());
      lattice_values(t.hashes.data(), lw, oc.scale, &t.lattice[o][size_t(j - j0) * size_t(lw)]);
    }
  }
  for (int y = y0; y < y1; ++y) {
    float* row = &f[size_t(y) * W];
    // A period-1 octave (white noise) has fx = fy = 0: its value is the lattice's, and as the
    // first octave it is the row's start (0 + v = v).
    if (octaves.empty() || octaves[0].p != 1) std::fill(row, row + W, 0.f);
    if (ts.on) cluster_row(seed, ts.period, y, width, t.cluster.data());
    bool scaled = !ts.on;
    for (size_t o = 0; o < octaves.size(); ++o) {
      const Octave& oc = octaves[o];
      if (oc.role == kCoarse && !scaled) scale_tooth(row, t.cluster.data(), width, ts.mean, ts.floor, ts.gain, ts.least), scaled = true;
      if (oc.p == 1) {
        hash4_row(seed, 0, uint32_t(width), uint32_t(y), oc.o, t.hashes.data());
        lattice_values(t.hashes.data(), width, oc.scale, row);
        continue;
      }
      const int lw = (width - 1) / oc.p + 2, j0 = y0 / oc.p, iy = y / oc.p;
      const float* r0 = &t.lattice[o][size_t(iy - j0) * size_t(lw)];
      column_values(r0, r0 + lw, oc.s[size_t(y % oc.p)], lw, t.column[o].data());
      add_octave_row(oc.p, t.column[o].data(), oc.s.data(), width, row);
    }
    if (!scaled) scale_tooth(row, t.cluster.data(), width, ts.mean, ts.floor, ts.gain, ts.least);
  }
}

Heights compute_heights(const std::string& name, int width, int height, uint32_t seed) {
  const size_t n = size_t(width) * size_t(height), W = size_t(width);
  const PresetShape& pr = preset_of(name);
  Heights f;
  f.resize(n);  // zeros not yet touched: the bands' threads touch their rows first
  double shift = 0;  // the noise's mean, near the field's
  float tooth_mean = 0;
  const std::vector<Octave> octaves = make_octaves(pr, shift, tooth_mean);
  const ToothScale ts{has_clusters(pr), pr.cluster_period, tooth_mean,
                      float(pr.cluster_floor), float(pr.cluster_gain), float(pr.cluster_least)};
  const Fibres fib = make_fibres(pr, width, height, seed);
  const size_t bands = size_t((height + kBand - 1) / kBand);
  const BandFibres lists = band_fibres(fib, bands);
  std::vector<double> sums(2 * size_t(height));
  parallel_bands(bands, [&](size_t k0, size_t k1) {
    BandScratch scratch(W, octaves.size());
    for (size_t k = k0; k < k1; ++k) {
      const int y0 = int(k) * kBand, y1 = std::min(height, y0 + kBand);
      band_octaves(octaves, ts, seed, width, y0, y1, scratch, f.data());
      draw_fibres(fib.data(), &lists.reach[lists.first[k]], lists.first[k + 1] - lists.first[k], y0, y1, f.data(),
                  width);
      for (int y = y0; y < y1; ++y) row_sums(&f[size_t(y) * W], width, shift, &sums[2 * size_t(y)], &sums[2 * size_t(y) + 1]);
    }
  });
  // the rows' sums in row order: the same bits whatever the threads
  double s = 0, s2 = 0;
  for (int y = 0; y < height; ++y) s += sums[2 * size_t(y)], s2 += sums[2 * size_t(y) + 1];
  const double m = s / double(n), var = std::max(0.0, s2 / double(n) - m * m), sigma = std::sqrt(var);
  const double k = sigma > 0 ? 1 / (2 * sigma) : 0;  // no spread: every cell at the middle
  parallel_bands(n, [&](size_t i0, size_t i1) { soft_limit(&f[i0], i1 - i0, shift + m, k, pr.lo, pr.hi); });
  return f;
}
}  // namespace

Heights image_heights(const std::string& path, int width, int height) {
  GreyImage img = read_luminance(path);
  Heights h;
  h.resize(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      h[size_t(y) * width + x] =
          std::clamp(img.pixels[size_t(y % img.height) * img.width + size_t(x % img.width)], 0.f, 1.f);
  return h;
}

}  // namespace plb
