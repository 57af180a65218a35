// The labels of the swatch sheet, drawn by OpenImageIO's text rendering (FreeType) in DejaVu
// Sans (Debian's fonts-dejavu-core).
#pragma once
#include <string>
#include <vector>

namespace plbcli {

// The font the labels are drawn in: DejaVu Sans where fonts-dejavu-core puts it
// (/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf), else "DejaVuSans" as OpenImageIO's font
// search finds it (its folders and $OPENIMAGEIO_FONTS). Throws std::runtime_error saying what
// to install (or to give --no-labels) when neither renders.
std::string label_font();
// Draws text in black into a grey image (values in [0,1], row-major), anti-aliased, its left at
// x and the top of its capitals at y, at `size` pixels; a text wider than max_width pixels is
// drawn smaller to fit, down to 8 pixels, past that on more lines, word by word, and a word
// that still has no room smaller still, down to 6 pixels (max_width <= 0: to the image's right
// edge).
void draw_label(std::vector<float>& img, int width, int height, int x, int y, const std::string& text,
                int max_width = 0, int size = 10);

}  // namespace plbcli
