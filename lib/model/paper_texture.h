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

// The height of every cell of "flat" paper.
inline float flat_paper_height() { return 0.5f; }

}  // namespace plb
