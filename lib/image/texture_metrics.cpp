// The texture figures of a drawn tone (issue 22): contrast, spectral slope and blur retention of
// a window (metrics.h).
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/geometry.h"
#include "image/metrics.h"

namespace plb {

namespace {

// An n x n row-major window less its least-squares plane a + b x + c y. On a whole square grid
// the centred x and y are orthogonal to each other and to the constant, so the fit is the mean
// and one slope along each axis.
std::vector<double> detrend(std::vector<double> v, size_t n) {
  const double c = 0.5 * double(n - 1);
  double mean = 0, sx = 0, sy = 0, sxx = 0;
  for (size_t y = 0; y < n; ++y)
    for (size_t x = 0; x < n; ++x) {
      const double p = v[y * n + x];
      mean += p, sx += (double(x) - c) * p, sy += (double(y) - c) * p;
    }
  for (size_t x = 0; x < n; ++x) sxx += (double(x) - c) * (double(x) - c);
  sxx *= double(n);  // the sum over the grid of (x - c)^2, the same for y
  mean /= double(n * n);
  const double bx = sx / sxx, by = sy / sxx;
  for (size_t y = 0; y < n; ++y)
    for (size_t x = 0; x < n; ++x) v[y * n + x] -= mean + bx * (double(x) - c) + by * (double(y) - c);
  return v;
}

// The standard deviation (over the count, not count - 1) of an n x n window less a border.
double deviation(const std::vector<double>& v, size_t n, size_t border) {
  double s = 0, ss = 0;
  for (size_t y = border; y < n - border; ++y)
    for (size_t x = border; x < n - border; ++x) s += v[y * n + x];
  const double count = double((n - 2 * border) * (n - 2 * border)), mean = s / count;
  for (size_t y = border; y < n - border; ++y)
    for (size_t x = border; x < n - border; ++x) ss += (v[y * n + x] - mean) * (v[y * n + x] - mean);
  return std::sqrt(ss / count);
}

// Minus the slope of log mean power against log frequency (metrics.h), 0 with fewer than two
// bins holding power.
double spectral_slope(const std::vector<double>& d, size_t n) {
  std::vector<double> hann(n);  // numpy.hanning: zero at both ends
  for (size_t k = 0; k < n; ++k) hann[k] = 0.5 - 0.5 * std::cos(2 * kPi * double(k) / double(n - 1));
  std::vector<std::complex<double>> a(n * n);
  for (size_t y = 0; y < n; ++y)
    for (size_t x = 0; x < n; ++x) a[y * n + x] = d[y * n + x] * hann[x] * hann[y];
  fft2(a, n);
  // the edges as numpy.geomspace(1/64, 1/4, 13) computes them, so that a sample on an edge (the
  // axis samples at 1/32 and 1/8 cycles) falls in the same bin as in the reference script
  constexpr int kBins = 12;
  const double lo = std::log10(1.0 / 64), step = (std::log10(1.0 / 4) - lo) / kBins;
  double edge[kBins + 1];
  for (int i = 0; i <= kBins; ++i) edge[i] = std::pow(10.0, double(i) * step + lo);
  edge[0] = 1.0 / 64, edge[kBins] = 1.0 / 4;
  double power[kBins] = {}, samples[kBins] = {};
  for (size_t v = 0; v < n; ++v)
    for (size_t u = 0; u < n; ++u) {
      const double fu = u < n / 2 ? double(u) : double(u) - double(n), fv = v < n / 2 ? double(v) : double(v) - double(n);
      const double f = std::hypot(fu, fv) / double(n);
      if (f < edge[0] || f >= edge[kBins]) continue;
      int b = 0;
      while (f >= edge[b + 1]) ++b;
      power[b] += std::norm(a[v * n + u]), samples[b] += 1;
    }
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (int b = 0; b < kBins; ++b) {
    if (samples[b] == 0 || !(power[b] > 0)) continue;
    const double lx = std::log(std::sqrt(edge[b] * edge[b + 1])), ly = std::log(power[b] / samples[b]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, m += 1;
  }
  if (m < 2) return 0;
  return -(m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace

TextureFigures texture_figures(const GreyView& img, int x0, int y0, int size) {
  check_window(img, x0, y0, size, 32, "texture_figures");
  const size_t n = size_t(size);
  std::vector<double> w(n * n);
  for (size_t y = 0; y < n; ++y)
    for (size_t x = 0; x < n; ++x) {
      const float p = img.at(x0 + int(x), y0 + int(y));
      if (!std::isfinite(p))
        fail(PLB_ERROR_INVALID_ARGUMENT, "texture_figures: the window holds a value that is not a finite number");
      w[y * n + x] = p;
    }
  const std::vector<double> d = detrend(std::move(w), n);
  TextureFigures out;
  out.contrast = deviation(d, n, 0);
  if (out.contrast < kFlatContrast) return out;
  out.beta = spectral_slope(d, n);
  constexpr double kSigma = 4;
  constexpr size_t kBorder = 12;  // the blur's reach, 3 sigma: the clamped edges are left out
  const std::vector<float> df(d.begin(), d.end());
  const std::vector<float> blurred = gaussian_blur(GreyView{size, size, df.data()}, kSigma);
  const std::vector<double> b = detrend(std::vector<double>(blurred.begin(), blurred.end()), n);
  out.blur_retention = deviation(b, n, kBorder) / out.contrast;
  return out;
}

}  // namespace plb
