// The still life of the image pipeline's tests (tests/test_capi.cpp) and of `plumbago testimage
// still-life` / `dark-still-life`: one source for both. A backdrop lit from the right, a ball lit
// from the upper left, a box and a window, with a fine deterministic grain.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace plbcli {

// Spans 0.25 to 0.99 (dark = false); dark = true is a low-key version spanning about 0.05 to
// 0.45 (5th percentile near 0.1), darker than a 6B's one-cell point reaches, with a window
// at 0.99 (8% of the area: large enough for the 3 mm eraser, and the 95th percentile) for the eraser.
inline std::vector<float> still_life(int w, int h, bool dark = false) {
  std::vector<float> img(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v;
      const double bx = x - 0.35 * w, by = y - 0.5 * h, br = 0.28 * h;  // ball
      const bool ball = bx * bx + by * by < br * br;
      const double lit = std::max(0.0, -(bx + by) / (1.5 * br) + 0.5);
      const bool box = x > 0.65 * w && x < 0.85 * w && y > 0.55 * h;
      if (!dark) {
        v = 0.35 + 0.4 * double(x) / w;  // backdrop
        if (ball) v = 0.25 + 0.6 * lit;
        if (box) v = 0.25;
        if (x > 0.7 * w && y < 0.3 * h) v = 0.99;  // window
      } else {
        v = 0.12 + 0.2 * double(x) / w;  // backdrop
        if (ball) v = 0.08 + 0.37 * lit;
        if (box) v = 0.12;
        if (box && y > 0.9 * h) v = 0.05;  // the box's cast shadow, the deepest dark
        if (x > 0.7 * w && x < 0.95 * w && y > 0.03 * h && y < 0.36 * h) v = 0.99;  // window
      }
      v += 0.04 * (double((x * 7919 + y * 104729) % 101) / 100.0 - 0.5);  // grain
      img[size_t(y) * w + x] = float(std::clamp(v, 0.0, 1.0));
    }
  return img;
}

}  // namespace plbcli
