// The first stage of image-based rendering calibrated on the paper (3.5.3): the tone each target
// reaches is measured on a swatch of the same paper with the same pencils and passes, and the
// drawing presses for the target that reaches the image's tone. Where the pencil cannot reach
// the image's dark end, a softer pencil is layered first into the darks, as an artist would.
#pragma once
#include <cstdint>
#include <vector>

#include "device/paper.h"
#include "model/dab.h"

namespace plb {

struct ImageToneOptions {
  double extra_pressure = 4;  // pa of p = (now - t) pa
  int passes = 16;            // passes of each pencil
  double tooth = 0.7;         // share of the paper's tooth in the heights: h = (1 - a) i + a tooth
  bool calibrate = true;      // false: the targets are the image's tones (uncalibrated)
  bool drawn = false;         // true: edge lines and hatching layers (image_drawn.h), not the one-cell pencil
};

// Measured tone against target: achieved[k] is the mean tone a swatch drawn for target[k]
// reaches; targets rise from 0 to 1 and achieved never falls as they rise.
struct ToneCurve {
  std::vector<double> target, achieved;
  // The darkest tone reached (for target 0).
  double darkest() const { return achieved.empty() ? 1.0 : achieved.front(); }
  // The target whose swatch reached tone i (0 where i is darker than the darkest reached).
  double target_for(double i) const;
};

// The drawing with targets t per cell: `dark` (if not null) where t is below dark_below, and
// `pencil` everywhere else (everywhere without `dark`), each `passes` passes of p = (now - t) pa with its one-cell point.
void draw_tone_layers(Paper& p, const PencilState& pencil, uint64_t version, const PencilState* dark,
                      uint64_t dark_version, const std::vector<float>& targets, double dark_below, const ImageToneOptions& opt);

// Measures the curve of draw_tone_layers on a swatch of the paper (its parameters, a tooth like
// its own, heights mixed as the options say), for `steps` targets evenly from 0 to 1.
ToneCurve measure_tone_curve(const Paper& p, const PencilState& pencil, uint64_t version,
                             const PencilState* dark, uint64_t dark_version, double dark_below, const ImageToneOptions& opt, int steps = 17);

// What the calibrated first stage found and did.
struct ImageToneReport {
  double darkest_pencil = 1;  // darkest tone the pencil alone reaches on this paper
  double darkest = 1;         // darkest tone reached with the dark layer (= darkest_pencil without)
  bool dark_layer = false;    // the softer pencil was layered into the darks
};

// The whole first stage on a paper whose heights the caller set: calibrated targets (unless
// opt.calibrate is false) and a dark layer of `dark` (may be null) where the image is darker
// than `pencil` alone reaches. img holds the paper's cells in [0, 1].
ImageToneReport draw_image_calibrated(Paper& p, const PencilState& pencil, uint64_t version,
                                      const PencilState* dark, uint64_t dark_version,
                                      const std::vector<float>& img,
                                      const ImageToneOptions& opt);

}  // namespace plb
