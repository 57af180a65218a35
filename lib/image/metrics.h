// Measures of how a drawing looks (issue 10): black specks, the direction strokes show in a
// window, the texture of a flat tone in a window (issue 22), and how well the blurred tone
// follows a reference. Images are intensities in [0, 1]
// (1 = white paper), row-major.
#pragma once
#include <complex>
#include <cstddef>
#include <vector>

namespace plb {

struct GreyView {
  int width = 0, height = 0;
  const float* pixels = nullptr;
  float at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

// A speck is a compact dark blob: an 8-connected set of pixels darker than `dark`, of
// min_pixels..max_pixels pixels and under max_extent pixels across, whose ring (the pixels
// within `ring` of it, the blob and other dark pixels excluded) is lighter than the blob's
// mean by more than `contrast`, and which stays under max_extent across at the looser threshold
// dark + contrast / 2 (else it is the darkest stretch of a line or an edge the tooth broke, not
// a speck on its own). Drawn area: pixels whose 5 x 5 mean is below `drawn`.
struct SpeckOptions {
  float dark = 0.3f;
  size_t min_pixels = 3, max_pixels = 150;
  int max_extent = 14;
  int ring = 4;
  double contrast = 0.4;
  // the largest share of the ring within contrast / 2 of the blob: more, and the blob is the
  // edge of a dark area rather than a speck in a lighter one
  double alike = 0.25;
  float drawn = 0.97f;
};

struct SpeckCount {
  size_t specks = 0;
  size_t drawn_pixels = 0;
  double per_megapixel = 0;  // specks per million drawn pixels (0 when nothing is drawn)
};

SpeckCount count_specks(const GreyView& img, const SpeckOptions& opt = {});

// Directional energy of a window's power spectrum (mean removed, a radial Hann window):
// the mean power per frequency sample in 5-degree bins over 180 degrees for wavelengths of 2 to
// size/2 pixels. ratio: the strongest bin over the mean bin (1 for isotropic texture). stroke_deg: the direction of the strokes that make
// the strongest bin (perpendicular to its frequency), in [0, 180), measured from +x towards +y
// (image rows grow downwards). second_*: the strongest bin at least 30 degrees from the first.
struct Anisotropy {
  double ratio = 1, stroke_deg = 0;
  double second_ratio = 1, second_deg = 0;
};

// size: a power of two from 8 to 1024; the window must lie inside the image.
Anisotropy anisotropy(const GreyView& img, int x0, int y0, int size);

// The texture figures of a drawn tone (issue 22): whether a flat tone reads as graphite on paper
// rather than an even grey with per-pixel noise. The window less its least-squares plane
// a + b x + c y (the tone's gradient is not texture) gives:
// - contrast: its standard deviation;
// - beta: the spectral slope. Weighted by a separable Hann window, its power |FFT|^2 is averaged
//   in 12 log-spaced radial bins from 1/64 to 1/4 cycles per pixel; beta is minus the
//   least-squares slope of log mean power against log bin centre (sqrt(lo * hi)), empty bins
//   skipped: 0 for white noise, larger where the coarse grain carries more of the contrast;
// - blur_retention: the standard deviation of it blurred by a Gaussian of sigma 4 px (edges
//   clamped), less its own plane, over the window less a 12 px border, divided by contrast:
//   about 0.07 for white noise, more where the texture survives the eye's blur.
// A window whose contrast is under kFlatContrast (float rounding of a plane is about 3e-8) is
// flat: beta and blur_retention are 0.
struct TextureFigures {
  double contrast = 0, beta = 0, blur_retention = 0;
};
constexpr double kFlatContrast = 1e-6;

// size: a power of two from 32 to 1024; the window must lie inside the image and hold finite
// values.
TextureFigures texture_figures(const GreyView& img, int x0, int y0, int size);

// Separable Gaussian blur (edges clamped), radius 3 sigma.
std::vector<float> gaussian_blur(const GreyView& img, double sigma);

// The value below which a fraction q in [0, 1] of the values lie (nearest rank).
double percentile(std::vector<float> values, double q);

struct ToneError {
  double mean = 0, max = 0;          // |blur(out) - blur(ref)| over every pixel
  double out_p5 = 0, out_p95 = 0;    // percentiles of blur(out)
  double ref_p5 = 0, ref_p95 = 0;    // percentiles of blur(ref)
};

// Compares the tones of a drawing with a reference of the same size after a blur of sigma.
ToneError tone_error(const GreyView& out, const GreyView& ref, double sigma = 3);

// Shared by the window measures (metrics.cpp, texture_metrics.cpp). check_window fails
// (PLB_ERROR_OUT_OF_RANGE, naming `what`) unless size is a power of two from min_size to 1024
// and the size x size window at (x0, y0) lies inside img.
void check_window(const GreyView& img, int x0, int y0, int size, int min_size, const char* what);
// The 2-D discrete Fourier transform of an n x n row-major array, in place (n a power of two).
void fft2(std::vector<std::complex<double>>& a, size_t n);

}  // namespace plb
