// `plumbago render` (3D models in pencil, chapter 6), `plumbago chart` and `plumbago models`.
#pragma once
#include <string>

#include "output_options.h"
#include "plumbago/plumbago.hpp"

namespace plbcli {

struct RenderOptions {
  std::string input;          // scene (.json) or model (.obj)
  std::string output = "drawing.png";
  std::string frames;         // folder for one frame per step, or empty
  std::string report;         // JSON file for the render report, or empty
  int size = 0;               // longest side of the output in pixels; 0 = the scene's
  double paper_mm = 0;        // longest side of the paper in mm; 0 = the scene's
  float dpi = 0;              // 0 = the scene's
  long long seed = -1;        // < 0 = the scene's
  std::string up;             // the model's up axis (x, y, z, auto); empty = the scene's
  bool quiet = false;
  OutputOptions out;          // image depth, alpha, tint, fields, strokes as SVG
};

// Renders and writes the image; prints a progress bar on stderr and a summary line.
void run_render(const plumbago::Device& dev, const RenderOptions& o);
// Prints a scene step's tone value chart and writes its image (fig. 6.8); `step` counts from 1
// as the frames do (step02_...), 0: the first step that shades. A step the scene lacks, or one
// that does no shading, throws UsageError (--step).
void run_chart(const plumbago::Device& dev, const std::string& scene, int step, const std::string& image, bool quiet);

}  // namespace plbcli
