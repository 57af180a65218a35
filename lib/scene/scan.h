// A render's output image: the paper's intensity read as a scanner reads it, at the output's
// pixels (the paper's cells are its grains; the output's pixels are the scan's).
#pragma once
#include <vector>

namespace plb {

// The output's size for a paper of width x height cells: `size` pixels on the longest side
// (0: the paper's cells), the other side in the paper's proportion (at least 1).
void output_size(int size, int width, int height, int& out_width, int& out_height);

// The intensity of a width x height paper resampled to out_width x out_height. Along each axis
// that shrinks, each pixel is the exact mean of the cells it covers (a box filter, with the
// cells at its ends weighted by the fraction of them it covers); along an axis that grows, the
// cells are interpolated linearly at the pixel centres (edges clamped). Sizes must be >= 1 and
// `cells` width * height values.
std::vector<float> scan_intensity(const std::vector<float>& cells, int width, int height, int out_width,
                                  int out_height);

}  // namespace plb
