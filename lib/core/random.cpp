#include "core/random.h"

#include <cmath>

#include "core/vector_clones.h"

namespace plb {

namespace {
// One round of a 32-bit integer mix (xorshift-multiply).
inline uint32_t mix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}
}  // namespace

uint32_t hash4(uint32_t seed, uint32_t a, uint32_t b, uint32_t c) {
  // Four rounds, each folding in one input.
  uint32_t h = mix(seed ^ 0x9e3779b9U);
  h = mix(h ^ a);
  h = mix((h + 0x632be5abU) ^ b);
  h = mix(h ^ (c * 0x85ebca6bU));
  return h;
}

// hash4 with the rounds that do not depend on a taken once for the row.
PLB_VECTOR_CLONES void hash4_row(uint32_t seed, uint32_t a0, uint32_t count, uint32_t b, uint32_t c,
                                 uint32_t* out) {
  const uint32_t h0 = mix(seed ^ 0x9e3779b9U), cc = c * 0x85ebca6bU;
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t h = mix(h0 ^ (a0 + i));
    h = mix((h + 0x632be5abU) ^ b);
    out[i] = mix(h ^ cc);
  }
}

namespace {
// floor(x), exactly, without the library call that the baseline x86-64 instruction set (no
// SSE4.1 round) makes of std::floor: truncation, one down for negative non-integers.
inline double floor_exact(double x) {
  if (!(std::fabs(x) < 4.0e15)) return std::floor(x);  // huge (already whole), infinite or NaN
  const double t = double(int64_t(x));
  return t > x ? t - 1 : t;
}

// Value noise at (x, y) from the lattice square's corners, hashed into `c` unless it holds them
// already (the same square as the last call): the one definition of value_noise.
inline double value_noise_at(double x, double y, uint32_t seed, LatticeCorners& c) {
  const double fx = floor_exact(x), fy = floor_exact(y), tx = x - fx, ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const uint32_t ix = uint32_t(int64_t(fx) & 0xffffffff), iy = uint32_t(int64_t(fy) & 0xffffffff);
  if (!c.valid || c.ix != ix || c.iy != iy) {
    c.v00 = unit_hash(seed, ix, iy, 831), c.v10 = unit_hash(seed, ix + 1, iy, 831);
    c.v01 = unit_hash(seed, ix, iy + 1, 831), c.v11 = unit_hash(seed, ix + 1, iy + 1, 831);
    c.ix = ix, c.iy = iy, c.valid = true;
  }
  const double top = c.v00 + (c.v10 - c.v00) * sx;
  const double bottom = c.v01 + (c.v11 - c.v01) * sx;
  return 2 * (top + (bottom - top) * sy) - 1;
}

// The three turns of isotropic_noise: 15, 75 and 135 degrees (off the paper's axes and 60
// degrees apart).
constexpr double kTurns[3][2] = {{0.9659258262890683, 0.25881904510252074},   // cos, sin 15
                                 {0.25881904510252074, 0.9659258262890683},   // 75
                                 {-0.7071067811865476, 0.7071067811865476}};  // 135
}  // namespace

double value_noise(double x, double y, uint32_t seed) {
  LatticeCorners c;
  return value_noise_at(x, y, seed, c);
}

// A lattice's power gathers along its two axes, so three turned lattices are summed and scaled
// back to one lattice's spread, so that no direction stands out of the spectrum (mass shading
// has none; the paper's clusters of tooth neither).
double isotropic_noise(double x, double y, uint32_t seed, LatticeCorners* corners) {
  if (!corners) {
    LatticeCorners local[3];
    return isotropic_noise(x, y, seed, local);
  }
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double cs = kTurns[k][0], sn = kTurns[k][1];
    sum += value_noise_at(cs * x - sn * y, sn * x + cs * y, seed + 7 * uint32_t(k), corners[k]);
  }
  return sum / 1.7320508075688772;
}

}  // namespace plb
