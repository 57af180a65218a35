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

// Smooth value noise in [-1, 1] with unit period (smoothstep between hashed lattice values).
double value_noise(double x, double y, uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y), tx = x - fx, ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const uint32_t ix = uint32_t(int64_t(fx) & 0xffffffff), iy = uint32_t(int64_t(fy) & 0xffffffff);
  const auto v = [&](uint32_t a, uint32_t b) { return unit_hash(seed, a, b, 831); };
  const double top = v(ix, iy) + (v(ix + 1, iy) - v(ix, iy)) * sx;
  const double bottom = v(ix, iy + 1) + (v(ix + 1, iy + 1) - v(ix, iy + 1)) * sx;
  return 2 * (top + (bottom - top) * sy) - 1;
}

// Value noise without the lattice's axes: a lattice's power gathers along its two axes, so three
// lattices turned 15, 75 and 135 degrees (off the paper's axes and 60 degrees apart) are summed
// and scaled back to one lattice's spread, so that no direction stands out of the spectrum
// (mass shading has none).
double isotropic_noise(double x, double y, uint32_t seed) {
  constexpr double kTurns[3][2] = {{0.9659258262890683, 0.25881904510252074},   // cos, sin 15
                                   {0.25881904510252074, 0.9659258262890683},   // 75
                                   {-0.7071067811865476, 0.7071067811865476}};  // 135
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double c = kTurns[k][0], s = kTurns[k][1];
    sum += value_noise(c * x - s * y, s * x + c * y, seed + 7 * uint32_t(k));
  }
  return sum / 1.7320508075688772;
}

}  // namespace plb
