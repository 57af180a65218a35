// A 5x7 bitmap font for the labels of the swatch sheet (upper case, digits, a few marks).
#pragma once
#include <string>
#include <vector>

namespace plbcli {

// Draws text into a grey image (values in [0,1], row-major) with its top-left at (x, y),
// `scale` pixels per font dot, in `ink`. Characters outside the font draw as blanks.
void draw_text(std::vector<float>& img, int width, int height, int x, int y,
               const std::string& text, int scale = 1, float ink = 0.f);
// Returns the width in pixels that draw_text uses for text.
int text_width(const std::string& text, int scale = 1);

}  // namespace plbcli
