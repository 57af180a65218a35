#include "scene/scan.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/errors.h"

namespace plb {

namespace {

// One output sample along an axis: the source cells it reads and their weights (summing to 1).
struct Tap {
  int first = 0;
  std::vector<double> w;
};

// The taps of n_out samples over n_in cells: box (area) weights when shrinking, linear ones
// when growing.
std::vector<Tap> axis_taps(int n_in, int n_out) {
  std::vector<Tap> taps(static_cast<size_t>(n_out));
  const double scale = double(n_in) / double(n_out);  // cells per output sample
  for (int i = 0; i < n_out; ++i) {
    Tap& t = taps[size_t(i)];
    if (scale >= 1) {
      const double a = i * scale, b = (i + 1) * scale;
      const int c0 = int(std::floor(a)), c1 = std::min(n_in, int(std::ceil(b)));
      t.first = c0;
      for (int c = c0; c < c1; ++c) t.w.push_back((std::min(b, c + 1.0) - std::max(a, double(c))) / scale);
    } else {
      const double x = std::clamp((i + 0.5) * scale - 0.5, 0.0, double(n_in - 1));
      const int c0 = std::min(int(std::floor(x)), std::max(n_in - 2, 0));
      const double f = x - c0;
      t.first = c0;
      t.w = {1 - f};
      if (c0 + 1 < n_in) t.w.push_back(f);
    }
  }
  return taps;
}

}  // namespace

void output_size(int size, int width, int height, int& out_width, int& out_height) {
  if (size <= 0) {
    out_width = width, out_height = height;
    return;
  }
  const double s = double(size) / double(std::max(width, height));
  out_width = width >= height ? size : std::max(1, int(std::lround(width * s)));
  out_height = height > width ? size : std::max(1, int(std::lround(height * s)));
}

std::vector<float> scan_intensity(const std::vector<float>& cells, int width, int height, int out_width,
                                  int out_height) {
  if (width < 1 || height < 1 || out_width < 1 || out_height < 1 || cells.size() != size_t(width) * size_t(height))
    fail(PLB_ERROR_INVALID_ARGUMENT, "scan: the sizes must be at least 1 and the cells width x height values");
  if (out_width == width && out_height == height) return cells;
  const std::vector<Tap> tx = axis_taps(width, out_width), ty = axis_taps(height, out_height);
  // rows first (each source row to out_width samples), then columns
  std::vector<double> rows(size_t(out_width) * size_t(height));
  for (int y = 0; y < height; ++y) {
    const float* src = cells.data() + size_t(y) * size_t(width);
    for (int i = 0; i < out_width; ++i) {
      const Tap& t = tx[size_t(i)];
      double v = 0;
      for (size_t k = 0; k < t.w.size(); ++k) v += t.w[k] * src[size_t(t.first) + k];
      rows[size_t(y) * size_t(out_width) + size_t(i)] = v;
    }
  }
  std::vector<float> out(size_t(out_width) * size_t(out_height));
  for (int j = 0; j < out_height; ++j) {
    const Tap& t = ty[size_t(j)];
    for (int i = 0; i < out_width; ++i) {
      double v = 0;
      for (size_t k = 0; k < t.w.size(); ++k) v += t.w[k] * rows[(size_t(t.first) + k) * size_t(out_width) + size_t(i)];
      out[size_t(j) * size_t(out_width) + size_t(i)] = float(v);
    }
  }
  return out;
}

}  // namespace plb
