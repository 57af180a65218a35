// The swatch sheet of `plumbago swatch`: the thesis's swatch experiments (3.5) on one page.
#pragma once
#include <string>
#include <vector>

#include "plumbago/plumbago.hpp"

namespace plbcli {

struct SwatchOptions {
  std::string output = "swatch.png";
  unsigned seed = 1;
  float dpi = 100;
  int size = 40;  // swatch side in cells
  bool quiet = false;
  bool labels = true;  // false: the patches alone, for measuring them (the speck metric sees glyphs)
};

// Renders the sheet and writes it; returns the number of dabs drawn. Throws on failure.
long render_swatch_sheet(const plumbago::Device& device, const SwatchOptions& opt);

// Appends dabs that rub a square (x0, y0, side) with parallel back-and-forth lines at
// `angle` degrees, `spacing` cells apart, one dab per cell along each line.
void rub_square(plumbago::Batch& batch, const plumbago::Pencil& pencil, float x0, float y0,
                float side, float angle, float pressure, float spacing, float slant);

}  // namespace plbcli
