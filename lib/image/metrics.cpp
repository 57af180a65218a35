#include "image/metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "core/errors.h"
#include "core/geometry.h"

namespace plb {

namespace {

void check_view(const GreyView& img, const char* what) {
  if (!img.pixels || img.width < 1 || img.height < 1)
    fail(PLB_ERROR_INVALID_ARGUMENT, std::string(what) + ": an empty image");
}

// Mean of the 5 x 5 box around each pixel (clamped at the edges), through a summed-area table.
std::vector<double> box_mean5(const GreyView& img) {
  const int w = img.width, h = img.height;
  std::vector<double> sat(size_t(w + 1) * size_t(h + 1), 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      sat[size_t(y + 1) * size_t(w + 1) + size_t(x + 1)] = img.at(x, y) + sat[size_t(y) * size_t(w + 1) + size_t(x + 1)] +
                                                           sat[size_t(y + 1) * size_t(w + 1) + size_t(x)] -
                                                           sat[size_t(y) * size_t(w + 1) + size_t(x)];
  std::vector<double> out(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int xa = std::max(0, x - 2), xb = std::min(w, x + 3), ya = std::max(0, y - 2), yb = std::min(h, y + 3);
      const double s = sat[size_t(yb) * size_t(w + 1) + size_t(xb)] - sat[size_t(ya) * size_t(w + 1) + size_t(xb)] -
                       sat[size_t(yb) * size_t(w + 1) + size_t(xa)] + sat[size_t(ya) * size_t(w + 1) + size_t(xa)];
      out[size_t(y) * size_t(w) + size_t(x)] = s / double((xb - xa) * (yb - ya));
    }
  return out;
}

struct Blob {
  std::vector<size_t> cells;
  int x0, y0, x1, y1;
};

// The 8-connected blob of dark pixels around a seed; marks its pixels in `seen`. With `stop_at`,
// the growth stops once the blob is that many pixels across (what it holds then is marked).
Blob grow_blob(const GreyView& img, float dark, size_t seed, std::vector<uint8_t>& seen, int stop_at = 0) {
  const int w = img.width, h = img.height;
  Blob b{{seed}, int(seed % size_t(w)), int(seed / size_t(w)), int(seed % size_t(w)), int(seed / size_t(w))};
  seen[seed] = 1;
  for (size_t i = 0; i < b.cells.size(); ++i) {
    if (stop_at > 0 && (b.x1 - b.x0 + 1 >= stop_at || b.y1 - b.y0 + 1 >= stop_at)) break;
    const int x = int(b.cells[i] % size_t(w)), y = int(b.cells[i] / size_t(w));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const size_t c = size_t(ny) * size_t(w) + size_t(nx);
        if (seen[c] || img.at(nx, ny) >= dark) continue;
        seen[c] = 1;
        b.cells.push_back(c);
        b.x0 = std::min(b.x0, nx), b.y0 = std::min(b.y0, ny), b.x1 = std::max(b.x1, nx), b.y1 = std::max(b.y1, ny);
      }
  }
  return b;
}

// `scratch`: an image's worth of zeros, returned as zeros (the looser blob's marks are cleared).
bool is_speck(const GreyView& img, const Blob& b, const SpeckOptions& opt, std::vector<uint8_t>& scratch) {
  if (b.cells.size() < opt.min_pixels || b.cells.size() > opt.max_pixels) return false;
  if (b.x1 - b.x0 + 1 >= opt.max_extent || b.y1 - b.y0 + 1 >= opt.max_extent) return false;
  double inside = 0;
  for (size_t c : b.cells) inside += img.pixels[c];
  inside /= double(b.cells.size());
  // the ring: pixels within `ring` (Chebyshev) of the blob that are not dark themselves
  const int w = img.width, h = img.height, r = opt.ring;
  const int bw = b.x1 - b.x0 + 1 + 2 * r, bh = b.y1 - b.y0 + 1 + 2 * r;
  std::vector<uint8_t> near(size_t(bw) * size_t(bh), 0);
  for (size_t c : b.cells) {
    const int x = int(c % size_t(w)) - b.x0 + r, y = int(c / size_t(w)) - b.y0 + r;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) near[size_t(y + dy) * size_t(bw) + size_t(x + dx)] = 1;
  }
  double ring = 0;
  size_t n = 0, alike = 0;
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      const int ix = x + b.x0 - r, iy = y + b.y0 - r;
      if (!near[size_t(y) * size_t(bw) + size_t(x)] || ix < 0 || iy < 0 || ix >= w || iy >= h) continue;
      const float v = img.at(ix, iy);
      if (v < opt.dark) continue;
      ring += v, ++n;
      alike += v - inside < 0.5 * opt.contrast;
    }
  // lighter all round: a dark grain on the edge of a dark patch next to white paper has a ring
  // lighter on average, but a part of it as dark as the grain (the patch it belongs to)
  if (!(n > 0 && ring / double(n) - inside > opt.contrast && double(alike) <= opt.alike * double(n))) return false;
  // and compact still where the threshold is looser by half the contrast: the darkest stretch of a
  // line that the tooth breaks is a blob at `dark`, but at dark + contrast / 2 it joins the line
  // it is part of, which runs on past max_extent
  const Blob loose = grow_blob(img, float(opt.dark + 0.5 * opt.contrast), b.cells.front(), scratch, opt.max_extent);
  for (size_t c : loose.cells) scratch[c] = 0;
  return loose.x1 - loose.x0 + 1 < opt.max_extent && loose.y1 - loose.y0 + 1 < opt.max_extent;
}

void fft1(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> wl = std::polar(1.0, -2 * kPi / double(len));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1;
      for (size_t k = 0; k < len / 2; ++k, wk *= wl) {
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * wk;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

}  // namespace

void check_window(const GreyView& img, int x0, int y0, int size, int min_size, const char* what) {
  check_view(img, what);
  if (size < min_size || size > 1024 || (size & (size - 1)))
    fail(PLB_ERROR_OUT_OF_RANGE, std::string(what) + ": the window's size must be a power of two from " +
                                     std::to_string(min_size) + " to 1024");
  if (x0 < 0 || y0 < 0 || x0 > img.width - size || y0 > img.height - size)
    fail(PLB_ERROR_OUT_OF_RANGE, std::string(what) + ": the window must lie inside the image");
}

void fft2(std::vector<std::complex<double>>& a, size_t n) {
  std::vector<std::complex<double>> line(n);
  for (size_t y = 0; y < n; ++y) {
    std::copy(a.begin() + long(y * n), a.begin() + long((y + 1) * n), line.begin());
    fft1(line);
    std::copy(line.begin(), line.end(), a.begin() + long(y * n));
  }
  for (size_t x = 0; x < n; ++x) {
    for (size_t y = 0; y < n; ++y) line[y] = a[y * n + x];
    fft1(line);
    for (size_t y = 0; y < n; ++y) a[y * n + x] = line[y];
  }
}

SpeckCount count_specks(const GreyView& img, const SpeckOptions& opt) {
  check_view(img, "count_specks");
  SpeckCount out;
  for (double m : box_mean5(img)) out.drawn_pixels += m < opt.drawn;
  std::vector<uint8_t> seen(size_t(img.width) * size_t(img.height), 0), scratch(seen.size(), 0);
  for (size_t c = 0; c < seen.size(); ++c) {
    if (seen[c] || img.pixels[c] >= opt.dark) continue;
    out.specks += is_speck(img, grow_blob(img, opt.dark, c, seen), opt, scratch);
  }
  out.per_megapixel = out.drawn_pixels ? double(out.specks) * 1e6 / double(out.drawn_pixels) : 0;
  return out;
}

Anisotropy anisotropy(const GreyView& img, int x0, int y0, int size) {
  check_window(img, x0, y0, size, 8, "anisotropy");
  const size_t n = size_t(size);
  double mean = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) mean += img.at(x0 + x, y0 + y);
  mean /= double(n * n);
  std::vector<std::complex<double>> a(n * n);
  for (size_t y = 0; y < n; ++y)
    for (size_t x = 0; x < n; ++x) {
      // a radial Hann window: a separable one leaks the strong low frequencies along the axes
      const double r = std::hypot(double(x) + 0.5 - 0.5 * double(n), double(y) + 0.5 - 0.5 * double(n)) / (0.5 * double(n));
      const double hann = r < 1 ? 0.5 + 0.5 * std::cos(kPi * r) : 0.0;
      a[y * n + x] = (img.at(x0 + int(x), y0 + int(y)) - mean) * hann;
    }
  fft2(a, n);
  // mean power per frequency sample in each bin: the frequency lattice puts more samples on the
  // axes and diagonals than between them, which would read as a direction in plain noise
  constexpr int kBins = 36;
  double bins[kBins] = {}, samples[kBins] = {};
  const double rmin = 2, rmax = double(n) / 2;  // wavelengths from size/2 down to 2 pixels
  for (size_t v = 0; v < n; ++v)
    for (size_t u = 0; u < n; ++u) {
      const double fu = u < n / 2 ? double(u) : double(u) - double(n), fv = v < n / 2 ? double(v) : double(v) - double(n);
      const double r = std::hypot(fu, fv);
      if (r < rmin || r >= rmax) continue;
      double ang = std::atan2(fv, fu) * 180 / kPi;  // frequency direction
      ang = std::fmod(ang + 360.0, 180.0);
      const int b = std::min(kBins - 1, int(ang / (180.0 / kBins)));
      bins[b] += std::norm(a[v * n + u]);
      samples[b] += 1;
    }
  for (int i = 0; i < kBins; ++i) bins[i] = samples[i] > 0 ? bins[i] / samples[i] : 0;
  double total = 0;
  int best = 0;
  for (int i = 0; i < kBins; ++i) total += bins[i], best = bins[i] > bins[best] ? i : best;
  Anisotropy out;
  if (total <= 0) return out;
  const double avg = total / kBins;
  int second = -1;
  for (int i = 0; i < kBins; ++i) {
    const int d = std::abs(i - best), circ = std::min(d, kBins - d);
    if (circ * (180 / kBins) >= 30 && (second < 0 || bins[i] > bins[second])) second = i;
  }
  const auto stroke = [&](int bin) { return std::fmod((bin + 0.5) * (180.0 / kBins) + 90.0, 180.0); };
  out.ratio = bins[best] / avg;
  out.stroke_deg = stroke(best);
  out.second_ratio = bins[second] / avg;
  out.second_deg = stroke(second);
  return out;
}

std::vector<float> gaussian_blur(const GreyView& img, double sigma) {
  check_view(img, "gaussian_blur");
  if (!(sigma > 0 && sigma <= 100)) fail(PLB_ERROR_OUT_OF_RANGE, "gaussian_blur: sigma must be in (0, 100]");
  const int w = img.width, h = img.height, r = int(std::ceil(3 * sigma));
  std::vector<double> k(size_t(2 * r + 1));
  double ks = 0;
  for (int i = -r; i <= r; ++i) ks += k[size_t(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= ks;
  std::vector<double> tmp(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0;
      for (int i = -r; i <= r; ++i) s += k[size_t(i + r)] * img.at(std::clamp(x + i, 0, w - 1), y);
      tmp[size_t(y) * size_t(w) + size_t(x)] = s;
    }
  std::vector<float> out(tmp.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0;
      for (int i = -r; i <= r; ++i) s += k[size_t(i + r)] * tmp[size_t(std::clamp(y + i, 0, h - 1)) * size_t(w) + size_t(x)];
      out[size_t(y) * size_t(w) + size_t(x)] = float(s);
    }
  return out;
}

double percentile(std::vector<float> values, double q) {
  if (values.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "percentile of no values");
  if (!(q >= 0 && q <= 1)) fail(PLB_ERROR_OUT_OF_RANGE, "percentile: q must be in [0, 1]");
  const size_t k = std::min(values.size() - 1, size_t(std::floor(q * double(values.size()))));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
}

ToneError tone_error(const GreyView& out, const GreyView& ref, double sigma) {
  check_view(out, "tone_error");
  check_view(ref, "tone_error");
  if (out.width != ref.width || out.height != ref.height)
    fail(PLB_ERROR_INVALID_ARGUMENT, "tone_error: the drawing and the reference differ in size");
  const std::vector<float> a = gaussian_blur(out, sigma), b = gaussian_blur(ref, sigma);
  ToneError e;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = std::fabs(double(a[i]) - double(b[i]));
    e.mean += d, e.max = std::max(e.max, d);
  }
  e.mean /= double(a.size());
  e.out_p5 = percentile(a, 0.05), e.out_p95 = percentile(a, 0.95);
  e.ref_p5 = percentile(b, 0.05), e.ref_p95 = percentile(b, 0.95);
  return e;
}

}  // namespace plb
