// Paper height fields (3.3): procedural presets in the spirit of Curtis et al. 1997 (noise at
// several scales plus fibres), flat paper, and heights from an image's luminance.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/memory.h"
#include "core/names.h"

namespace plb {

// A paper's heights, row-major. Zeroed memory from the system: a fresh field resized to its
// cells is touched first by whoever writes it (the texture's threads), not by a fill.
using Heights = ZeroedVector<float>;

// Where a texture's heights come from.
enum class TextureSource { Flat, Procedural, Image };

// A procedural preset's recipe.
struct PresetShape {
  double lo, hi;          // height range after normalisation (a soft limit around mean +- 3 sigma)
  double octave[7];       // weights of noise at periods 1 (white, per cell), 2, 4, ..., 64 cells
  double fibre_density;   // fibres per cell
  double fibre_height;    // ridge height, relative to the noise's unit amplitude
  double fibre_length;    // mean length in cells
  // Clusters of tooth (issue 22): the octaves of periods 1-4 (the tooth) scaled about their mean
  // by m = clamp((0.6 n(P) + 0.4 n(4P) - floor) gain, least, 1.5), n isotropic noise in [0, 1],
  // so that rough patches (where the lead bites) lie among smoother ones (where it slides).
  // gain 0: none.
  int cluster_period = 0;
  double cluster_gain = 0, cluster_floor = 0, cluster_least = 0;
};

// One paper texture, a value of the paper's "texture" parameter.
struct PaperTexture {
  const char* name;
  TextureSource source;
  PresetShape shape;  // procedural presets
};

// The paper textures, in the order the parameter's choices list them: the one table that the
// parameter's choices, the C API's name sets (the CLI's choices, Python), the fuzz dictionaries
// and docs/parameters.md follow. A new procedural preset is one row of it (paper_texture.cpp).
const std::vector<PaperTexture>& paper_textures();
// Every texture's name; the procedural presets' alone.
NameList paper_texture_names();
NameList paper_preset_names();
// The texture of that name, or nullptr.
const PaperTexture* find_paper_texture(const std::string& name);

// Returns width*height heights in [0,1] for "flat" or a procedural preset.
// The same (preset, seed, size) gives the same heights on every machine and any number of
// threads. The field is shared, read-only, with the last one made (kept for the next call with
// the same preset, size and seed).
std::shared_ptr<const Heights> procedural_heights(const std::string& preset, int width, int height,
                                                 uint32_t seed);

// Returns heights from the luminance of an image, tiled to width x height (throws plb::Error).
Heights image_heights(const std::string& path, int width, int height);

// The soft limit's tanh (procedural_heights): tanh(u) within 2e-8 (and monotonic, |value| < 1),
// an odd rational x P(x^2) / Q(x^2) of degrees 9 and 8 on [-9, 9], fitted (minimax, Lawson's
// iteration) to tanh; beyond 9 tanh is 1 to within 3e-8, so u is clamped there. Plain
// arithmetic: the same bits on every machine, which a library's tanh does not promise.
inline double soft_tanh(double u) {
  const double x = std::min(9.0, std::max(-9.0, u)), z = x * x;
  const double p = (((1.318426417874538e-08 * z + 2.047186845583341e-05) * z + 0.003486584594359809) * z +
                    0.13373200114568154) * z + 0.9999999063686724;
  const double q = (((7.702682587547614e-07 * z + 0.00032713895202700555) * z + 0.025841989906157267) * z +
                    0.46706496985432033) * z + 1.0;
  return x * p / q;
}

// The height of every cell of "flat" paper.
inline float flat_paper_height() { return 0.5f; }

}  // namespace plb
