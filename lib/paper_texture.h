// Paper height fields (3.3): procedural presets in the spirit of Curtis et al. 1997 (noise at
// several scales plus fibres), flat paper, and heights from an image's luminance.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace plb {

// Returns width*height heights in [0,1] for "flat", "smooth", "semi-rough" or "rough".
// The same (preset, seed, size) gives the same heights on every machine.
std::vector<float> procedural_heights(const std::string& preset, int width, int height,
                                      uint32_t seed);

// Returns heights from the luminance of an image, tiled to width x height (throws plb::Error).
std::vector<float> image_heights(const std::string& path, int width, int height);

// Counter-based hash of (seed, a, b, c): the project's one source of randomness.
uint32_t hash4(uint32_t seed, uint32_t a, uint32_t b, uint32_t c);
// Returns hash4 mapped to [0, 1).
inline double unit_hash(uint32_t seed, uint32_t a, uint32_t b, uint32_t c) {
  return double(hash4(seed, a, b, c)) * (1.0 / 4294967296.0);
}

// The height of every cell of "flat" paper.
inline float flat_paper_height() { return 0.5f; }

}  // namespace plb
