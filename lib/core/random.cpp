#include "core/random.h"

namespace plb {

uint32_t hash4(uint32_t seed, uint32_t a, uint32_t b, uint32_t c) {
  // Four rounds of a 32-bit integer mix (xorshift-multiply), each folding in one input.
  auto mix = [](uint32_t h) {
    h ^= h >> 16;
    h *= 0x7feb352dU;
    h ^= h >> 15;
    h *= 0x846ca68bU;
    h ^= h >> 16;
    return h;
  };
  uint32_t h = mix(seed ^ 0x9e3779b9U);
  h = mix(h ^ a);
  h = mix((h + 0x632be5abU) ^ b);
  h = mix(h ^ (c * 0x85ebca6bU));
  return h;
}

}  // namespace plb
