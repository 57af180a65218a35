// The project's one source of randomness: a counter-based hash, the same on every machine.
#pragma once
#include <cstdint>

namespace plb {

// Counter-based hash of (seed, a, b, c): the project's one source of randomness.
uint32_t hash4(uint32_t seed, uint32_t a, uint32_t b, uint32_t c);
// Returns hash4 mapped to [0, 1).
inline double unit_hash(uint32_t seed, uint32_t a, uint32_t b, uint32_t c) {
  return double(hash4(seed, a, b, c)) * (1.0 / 4294967296.0);
}
// Sets out[i] = hash4(seed, a0 + i, b, c) for i < count (a0 + i wraps modulo 2^32): a row of a
// lattice at once, in vector registers where the machine has them (integers: the same bits).
void hash4_row(uint32_t seed, uint32_t a0, uint32_t count, uint32_t b, uint32_t c, uint32_t* out);

// The corners of the lattice square a value noise was last taken in, so that points taken in
// order along a line hash each square once (the values are the same as without).
struct LatticeCorners {
  uint32_t ix = 0, iy = 0;
  bool valid = false;
  double v00 = 0, v10 = 0, v01 = 0, v11 = 0;
};
// Smooth value noise in [-1, 1] with unit period: smoothstep between hashed lattice values.
double value_noise(double x, double y, uint32_t seed);
// Value noise without a lattice's axes: three lattices turned 15, 75 and 135 degrees, summed and
// scaled back to one lattice's spread (about [-1, 1], mean 0), so no direction stands out.
// `corners` (three, one a lattice), kept by the caller between points taken in order, saves
// hashes; null, each call hashes its own.
double isotropic_noise(double x, double y, uint32_t seed, LatticeCorners* corners = nullptr);

}  // namespace plb
