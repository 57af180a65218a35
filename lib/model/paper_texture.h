// Paper height fields (3.3): procedural presets in the spirit of Curtis et al. 1997 (noise at
// several scales plus fibres), flat paper, and heights from an image's luminance.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/memory.h"

namespace plb {

// A paper's heights, row-major. Zeroed memory from the system: a fresh field resized to its
// cells is touched first by whoever writes it (the texture's threads), not by a fill.
using Heights = ZeroedVector<float>;

// Returns width*height heights in [0,1] for "flat", "smooth", "semi-rough" or "rough".
// The same (preset, seed, size) gives the same heights on every machine and any number of
// threads. The field is shared, read-only, with the last one made (kept for the next call with
// the same preset, size and seed).
std::shared_ptr<const Heights> procedural_heights(const std::string& preset, int width, int height,
                                                 uint32_t seed);

// Returns heights from the luminance of an image, tiled to width x height (throws plb::Error).
Heights image_heights(const std::string& path, int width, int height);

// The height of every cell of "flat" paper.
inline float flat_paper_height() { return 0.5f; }

}  // namespace plb
