#include "model/paper_relief.h"

#include <algorithm>

namespace plb {

// The binomial filter's passes in paper_relief (each a blur of sigma 1 cell: four make sigma 2).
constexpr int kReliefPasses = 4;

namespace {
// One binomial 1 4 6 4 1 (/16) pass along rows, then along columns, the edges clamped (b: scratch).
void binomial_pass(std::vector<float>& a, std::vector<float>& b, int width, int height) {
  static const float kTap[5] = {1.f / 16, 4.f / 16, 6.f / 16, 4.f / 16, 1.f / 16};
  for (int y = 0; y < height; ++y) {
    const float* src = a.data() + size_t(y) * size_t(width);
    float* dst = b.data() + size_t(y) * size_t(width);
    for (int x = 0; x < width; ++x) {
      float s = 0;
      for (int t = -2; t <= 2; ++t) s += kTap[t + 2] * src[std::min(std::max(x + t, 0), width - 1)];
      dst[x] = s;
    }
  }
  for (int y = 0; y < height; ++y) {
    float* dst = a.data() + size_t(y) * size_t(width);
    for (int x = 0; x < width; ++x) {
      float s = 0;
      for (int t = -2; t <= 2; ++t)
        s += kTap[t + 2] * b[size_t(std::min(std::max(y + t, 0), height - 1)) * size_t(width) + size_t(x)];
      dst[x] = s;
    }
  }
}
}  // namespace

std::vector<float> paper_relief(const Heights& heights, int width, int height) {
  const size_t n = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
  std::vector<float> out(n, 0.f);
  if (n == 0 || heights.size() != n) return out;
  double sum = 0;
  for (float v : heights) sum += double(v);
  const double mean = sum / double(n);
  if (!(mean > 1e-6)) return out;  // zero heights: no relief
  std::vector<float> a(heights.begin(), heights.end()), b(n);
  for (int pass = 0; pass < kReliefPasses; ++pass) binomial_pass(a, b, width, height);
  const float inv = float(1.0 / mean), m = float(mean);
  for (size_t i = 0; i < n; ++i) out[i] = (a[i] - m) * inv;
  return out;
}

}  // namespace plb
