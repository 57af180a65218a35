// `plumbago image` (image-based rendering, 3.5.3 and 4.4.2) and `plumbago testimage`.
#pragma once
#include <string>

#include "output_options.h"
#include "plumbago/plumbago.hpp"

namespace plbcli {

struct ImageOptions {
  std::string input;        // reference image (may be empty with paper_from)
  std::string method = "drawn";  // drawn: edge lines and hatching; cells: the one-cell pencil (3.5.3, 4.4.2)
  std::string output = "pencil.png";
  std::string first_stage;  // also write the first stage here
  std::string paper_from;   // frottage: heights from this image
  std::string strokes;      // scripted tool strokes (JSON)
  std::string grade = "6B", blender = "stump";  // a soft lead reaches the dark end
  std::string dark_grade = "8B";  // layered into darks the grade cannot reach ("none": never)
  bool calibrate = true;          // targets calibrated on swatches of the paper
  float pressure = 4.f;     // pa: the gain of p = (now - i) pa on the tone still missing
  float tooth = 0.7f;       // share of the paper's own tooth in the heights (0: h = i exactly)
  int passes = 16;          // first-stage passes of the one-cell pencil
  std::string texture = "semi-rough";  // the tooth's preset
  float dpi = 150.f;
  float blend_width_mm = 1.f, erase_width_mm = 3.f;
  bool smudge = true, erase = true, quiet = false;
  double max_megapixels = 64;
  unsigned seed = 1;
  OutputOptions out;        // the output's depth, alpha, tint and fields
};

// Checks the inputs before a device opens: the stroke file parses, the images' headers read,
// and their sizes are within --max-megapixels and at least 2x2. Throws on failure.
void check_image_inputs(const ImageOptions& opt);
// Runs the pipeline and writes the output (after check_image_inputs). Throws on failure.
void run_image(const plumbago::Device& dev, const ImageOptions& opt);

// Writes a test image of `size` pixels: "sphere" (a lit sphere and its shadow),
// "hatched-sphere" (the same in pen-and-ink hatching), "ramp" (black to white, left to right), or
// "still-life" / "dark-still-life" (the image tests' still lifes, size wide and 2/3 as high).
void write_test_image(const std::string& kind, int size, const std::string& path);

}  // namespace plbcli
