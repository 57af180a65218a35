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

}  // namespace plb
