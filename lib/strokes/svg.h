// Strokes as SVG (docs/strokes.md, "Strokes as data"): one path per stroke through its dabs, in
// Inkscape layers by render step and kind, sized in mm for a plotter.
#pragma once
#include <cstddef>
#include <string>

#include "plumbago/plumbago.h"

namespace plb {

// The paper the strokes lie on: width x height cells at dpi cells per inch.
struct SvgPaper {
  int width = 0, height = 0;
  double dpi = 150;
};

// The SVG text of the strokes (each must have dabs within dabs[0, dab_count)). Throws
// PLB_ERROR_INVALID_ARGUMENT or PLB_ERROR_OUT_OF_RANGE for bad input.
std::string strokes_svg(const SvgPaper& paper, const PlbStroke* strokes, size_t stroke_count, const PlbDab* dabs,
                        size_t dab_count, const PlbSvgOptions& options);
// Writes strokes_svg to a file (through a checked temporary, as images are).
void write_strokes_svg(const std::string& path, const SvgPaper& paper, const PlbStroke* strokes,
                       size_t stroke_count, const PlbDab* dabs, size_t dab_count, const PlbSvgOptions& options);

}  // namespace plb
