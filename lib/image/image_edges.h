// The main edges of an image as an artist copying a photograph draws them: edges of the smoothed
// image (gradient magnitude, non-maximum suppression, hysteresis: Canny's detector), linked into
// polylines, simplified (Douglas-Peucker) and the short ones dropped.
#pragma once
#include <vector>

#include "core/geometry.h"

namespace plb {

struct EdgeOptions {
  double sigma = 1.5;        // smoothing before the gradient (cells)
  double high = 0.045;       // hysteresis: an edge starts where |grad| (per cell) reaches this
  double low = 0.02;         //   and continues while it stays above this
  double simplify = 0.7;     // Douglas-Peucker tolerance (cells)
  double min_length = 10;    // shorter polylines are dropped (cells)
};

struct EdgeLine {
  std::vector<Vec2> points;  // cell coordinates (cell centres at +0.5)
  double strength = 0;       // mean |grad| of the smoothed image along the line (per cell)
  double length = 0;         // cells
};

// The gradient (per cell, central differences) of img smoothed by sigma, and its magnitude.
void smoothed_gradient(const std::vector<float>& img, int w, int h, double sigma, std::vector<float>& gx,
                       std::vector<float>& gy, std::vector<float>& mag);

// The edge polylines of img (w x h, intensities in [0, 1]), longest first.
std::vector<EdgeLine> edge_lines(const std::vector<float>& img, int w, int h, const EdgeOptions& opt = {});

}  // namespace plb
