#include "core/random.h"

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

}  // namespace plb
