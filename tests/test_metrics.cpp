// The image metrics of issues 10 and 22 on images the test makes: known specks, stripes at known
// angles, noise, power-law fields, blurs and tone offsets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/random.h"
#include "image/line_metrics.h"
#include "image/metrics.h"

namespace {

struct Img {
  int w, h;
  std::vector<float> px;
  Img(int w_, int h_, float v) : w(w_), h(h_), px(size_t(w_) * size_t(h_), v) {}
  float& at(int x, int y) { return px[size_t(y) * size_t(w) + size_t(x)]; }
  plb::GreyView view() const { return {w, h, px.data()}; }
  void fill(int x0, int y0, int x1, int y1, float v) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) at(x, y) = v;
  }
};

// Stripes whose lines run at `deg` from +x towards +y, with a period of `period` pixels.
void add_stripes(Img& im, double deg, double period, double amp) {
  const double nx = -std::sin(deg * plb::kPi / 180), ny = std::cos(deg * plb::kPi / 180);
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) im.at(x, y) += float(amp * std::sin(2 * plb::kPi * (x * nx + y * ny) / period));
}

// A field whose power spectrum falls as f^-beta: a cosine of random phase at every frequency of
// the size x size lattice from 1 to 0.4 * size cycles across (inside the bins' 1/64 to 1/4
// cycles per pixel and past them), amplitude f^(-beta/2); lattice frequencies are periodic in the
// window, so each lands on one frequency sample (the Hann window spreads it to its neighbours).
// size: a power of two.
Img power_law(int size, double beta, uint32_t seed) {
  Img im(size, size, 0.f);
  const size_t n = size_t(size);
  std::vector<double> c(n), s(n), field(n * n, 0.0);
  for (size_t i = 0; i < n; ++i) c[i] = std::cos(2 * plb::kPi * double(i) / double(n)), s[i] = std::sin(2 * plb::kPi * double(i) / double(n));
  const int top = int(0.4 * size);
  for (int v = 0; v <= top; ++v)
    for (int u = -top; u <= top; ++u) {
      const double r = std::hypot(u, v);
      if ((v == 0 && u <= 0) || r < 1 || r > top) continue;  // one of each +-(u, v) pair
      const double amp = std::pow(r / size, -0.5 * beta);
      const double phase = 2 * plb::kPi * plb::unit_hash(seed, uint32_t(u + top), uint32_t(v), 0);
      const double ca = amp * std::cos(phase), sa = amp * std::sin(phase);
      const size_t uu = size_t(u + size), vv = size_t(v);
      for (size_t y = 0; y < n; ++y)
        for (size_t x = 0, k = (vv * y) & (n - 1); x < n; ++x, k = (k + uu) & (n - 1))  // (u x + v y) mod n
          field[y * n + x] += ca * c[k] - sa * s[k];
    }
  double lo = field[0], hi = field[0];
  for (double f : field) lo = std::min(lo, f), hi = std::max(hi, f);
  for (size_t i = 0; i < n * n; ++i) im.px[i] = float(0.4 + 0.2 * (field[i] - lo) / (hi - lo));
  return im;
}

double angle_diff(double a, double b) {
  const double d = std::fabs(std::fmod(a - b + 180.0, 180.0));
  return std::min(d, 180 - d);
}

}  // namespace

TEST_CASE("specks: compact dark blobs with a light ring, nothing else", "[metrics]") {
  Img im(200, 100, 0.8f);
  for (int k = 0; k < 5; ++k) im.fill(10 + 20 * k, 10, 13 + 20 * k, 13, 0.05f);  // 5 specks, 3 x 3
  im.fill(10, 40, 12, 41, 0.0f);     // 2 pixels: too small
  im.fill(10, 60, 40, 62, 0.0f);     // a line 30 px long: too wide
  im.fill(120, 40, 180, 90, 0.1f);   // a dark area
  im.fill(150, 10, 153, 13, 0.25f);  // dark, but its ring is only 0.55 - 0.25 = 0.3 lighter:
  im.fill(146, 6, 157, 17, 0.55f);   // not a speck
  im.fill(150, 10, 153, 13, 0.25f);
  const plb::SpeckCount s = plb::count_specks(im.view());
  CHECK(s.specks == 5);
  CHECK(s.drawn_pixels == size_t(200 * 100));  // 0.8 everywhere is drawn (below 0.97)
  CHECK(s.per_megapixel == Approx(5e6 / (200 * 100)));
  // a dark grain on the edge of a dark patch next to white paper: its ring is lighter on average
  // (0.3 above, white below: about 0.58, 0.43 lighter than the grain, which the mean alone would
  // call a speck), but most of it is within 0.2 of the grain: the patch it belongs to
  Img edge(100, 60, 1.0f);
  edge.fill(10, 10, 60, 30, 0.3f);
  edge.fill(30, 28, 32, 30, 0.15f);
  // and a true speck on a mid tone beside white paper still counts
  edge.fill(10, 40, 60, 50, 0.65f);
  edge.fill(30, 47, 33, 50, 0.1f);
  CHECK(plb::count_specks(edge.view()).specks == 1);
  Img white(64, 64, 1.0f);
  CHECK(plb::count_specks(white.view()).drawn_pixels == 0);
  CHECK(plb::count_specks(white.view()).per_megapixel == 0);
}

TEST_CASE("anisotropy finds the stroke direction; noise and crossings read as such", "[metrics]") {
  for (double deg : {0.0, 30.0, 95.0, 150.0}) {
    Img im(128, 128, 0.6f);
    add_stripes(im, deg, 6, 0.3);
    const plb::Anisotropy a = plb::anisotropy(im.view(), 0, 0, 128);
    INFO("stripes at " << deg << " deg: ratio " << a.ratio << ", found " << a.stroke_deg);
    CHECK(a.ratio > 8);
    CHECK(angle_diff(a.stroke_deg, deg) <= 5);  // the bins are 5 degrees wide
  }
  Img noise(128, 128, 0.f);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) noise.at(x, y) = float(plb::unit_hash(7, uint32_t(x), uint32_t(y), 0));
  const plb::Anisotropy n = plb::anisotropy(noise.view(), 0, 0, 128);
  CHECK(n.ratio < 1.6);
  Img cross(128, 128, 0.6f);
  add_stripes(cross, 40, 6, 0.2);
  add_stripes(cross, 130, 7, 0.2);
  const plb::Anisotropy c = plb::anisotropy(cross.view(), 0, 0, 128);
  CHECK(c.ratio > 4);
  CHECK(c.second_ratio > 0.5 * c.ratio);
  const double as_given = angle_diff(c.stroke_deg, 40) + angle_diff(c.second_deg, 130);
  const double swapped = angle_diff(c.stroke_deg, 130) + angle_diff(c.second_deg, 40);
  CHECK(std::min(as_given, swapped) <= 10 + 1e-9);
  CHECK_THROWS_AS(plb::anisotropy(cross.view(), 0, 0, 100), plb::Error);  // not a power of two
  CHECK_THROWS_AS(plb::anisotropy(cross.view(), 64, 0, 128), plb::Error);  // outside
}

TEST_CASE("blur and tone error: constants stay, offsets are measured", "[metrics]") {
  Img a(80, 60, 0.4f), b(80, 60, 0.5f);
  for (float v : plb::gaussian_blur(a.view(), 3)) REQUIRE(v == Approx(0.4f).margin(1e-6));
  const plb::ToneError e = plb::tone_error(a.view(), b.view());
  CHECK(e.mean == Approx(0.1).margin(1e-6));
  CHECK(e.max == Approx(0.1).margin(1e-6));
  CHECK(e.out_p5 == Approx(0.4).margin(1e-6));
  CHECK(e.ref_p95 == Approx(0.5).margin(1e-6));
  // a step blurred: the mean is kept (mass preserved away from the clamped edges)
  Img s(80, 60, 1.0f);
  s.fill(0, 0, 40, 60, 0.0f);
  const std::vector<float> bl = plb::gaussian_blur(s.view(), 3);
  double sum = 0;
  for (float v : bl) sum += v;
  CHECK(sum / double(bl.size()) == Approx(0.5).margin(1e-3));
  CHECK(bl[30 * 80 + 39] > 0.2f);
  CHECK(bl[30 * 80 + 39] < 0.5f);
  std::vector<float> ramp(100);
  for (int i = 0; i < 100; ++i) ramp[size_t(i)] = float(i);
  CHECK(plb::percentile(ramp, 0.05) == 5);
  CHECK(plb::percentile(ramp, 1.0) == 99);
  Img small(10, 10, 0.f);
  CHECK_THROWS_AS(plb::tone_error(a.view(), small.view()), plb::Error);
}

TEST_CASE("texture figures: white noise, power-law fields, stripes, flat windows, bad windows", "[metrics]") {
  // white noise: a flat spectrum. Over 20 seeded 256 windows (numpy, the reference script) beta
  // scatters by 0.08 about 0 and the retention by 0.0024 about 1 / (2 sqrt(pi) sigma) = 0.0705,
  // what a blur of sigma 4 px keeps of white noise; the mean of 4 windows halves that: 0.15 and
  // 0.006 are over three times it.
  Img noise(512, 512, 0.f);
  for (int y = 0; y < noise.h; ++y)
    for (int x = 0; x < noise.w; ++x) noise.at(x, y) = float(0.5 + 0.1 * plb::unit_hash(3, uint32_t(x), uint32_t(y), 1));
  plb::TextureFigures n;
  for (int w = 0; w < 4; ++w) {
    const plb::TextureFigures t = plb::texture_figures(noise.view(), 256 * (w % 2), 256 * (w / 2), 256);
    CHECK(t.contrast == Approx(0.1 / std::sqrt(12.0)).epsilon(0.02));  // uniform on [0.5, 0.6]
    n.beta += t.beta / 4, n.blur_retention += t.blur_retention / 4;
  }
  INFO("noise: beta " << n.beta << ", retention " << n.blur_retention);
  CHECK(std::fabs(n.beta) < 0.15);
  CHECK(n.blur_retention == Approx(0.0705).margin(0.006));
  // power-law fields give their slope back. Over 12 seeds (the reference script on fields built
  // so, numpy's phases) the slope comes back 0.04 (beta 1) to 0.14 (beta 3) high, the Hann
  // window's leakage from the stronger lower frequencies, and scatters by 0.14: the interference
  // of the leaked random phases in the lowest bins, which hold 12 to 30 samples. The mean of 4
  // seeds scatters by 0.07: 0.35 is the largest bias and three times that.
  for (double beta : {1.0, 2.0, 3.0}) {
    double mean = 0;
    for (uint32_t seed = 1; seed <= 4; ++seed) {
      const Img f = power_law(128, beta, seed);
      const plb::TextureFigures t = plb::texture_figures(f.view(), 0, 0, 128);
      CHECK(t.contrast > 0.01);
      mean += t.beta / 4;
    }
    INFO("beta " << beta << ": measured " << mean);
    CHECK(mean == Approx(beta).margin(0.35));
  }
  // the coarser the grain, the more survives the blur
  const double r1 = plb::texture_figures(power_law(128, 1, 5).view(), 0, 0, 128).blur_retention;
  const double r3 = plb::texture_figures(power_law(128, 3, 5).view(), 0, 0, 128).blur_retention;
  CHECK(r1 < r3);
  // stripes of period 32 blurred by sigma 4 keep exp(-2 pi^2 sigma^2 / 32^2) = 0.735 of their
  // deviation; the plane taken out and the border left out cut the sine at a part of a
  // period, which moves the figure by a few percent: 0.04.
  Img stripes(256, 256, 0.5f);
  add_stripes(stripes, 90, 32, 0.2);
  const plb::TextureFigures st = plb::texture_figures(stripes.view(), 0, 0, 256);
  INFO("stripes: contrast " << st.contrast << ", retention " << st.blur_retention);
  CHECK(st.blur_retention == Approx(std::exp(-2 * plb::kPi * plb::kPi * 16 / 1024)).margin(0.04));
  CHECK(st.contrast == Approx(0.2 / std::sqrt(2.0)).epsilon(0.03));
  // a plane and a constant are flat: the plane is taken out (left: float rounding, about 3e-8)
  Img plane(64, 64, 0.f), flat(64, 64, 0.7f);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) plane.at(x, y) = float(0.2 + 0.004 * x + 0.007 * y);
  for (const Img* im : {&plane, &flat}) {
    const plb::TextureFigures t = plb::texture_figures(im->view(), 0, 0, 64);
    CHECK(t.contrast < plb::kFlatContrast);
    CHECK(t.beta == 0);
    CHECK(t.blur_retention == 0);
  }
  // the plane under a texture does not change it
  Img tilted = noise;
  for (int y = 0; y < tilted.h; ++y)
    for (int x = 0; x < tilted.w; ++x) tilted.at(x, y) += float(0.001 * x - 0.0005 * y);
  const plb::TextureFigures t0 = plb::texture_figures(noise.view(), 20, 10, 256);
  const plb::TextureFigures tt = plb::texture_figures(tilted.view(), 20, 10, 256);
  CHECK(tt.contrast == Approx(t0.contrast).epsilon(1e-4));  // float rounding of the tilted values
  CHECK(tt.beta == Approx(t0.beta).margin(1e-3));
  CHECK(tt.blur_retention == Approx(t0.blur_retention).epsilon(1e-3));
  const auto code = [&](const Img& im, int x, int y, int size) {
    try {
      plb::texture_figures(im.view(), x, y, size);
    } catch (const plb::Error& e) {
      return e.code();
    }
    return PLB_ERROR_NONE;
  };
  CHECK(code(noise, 0, 0, 16) == PLB_ERROR_OUT_OF_RANGE);    // under 32
  CHECK(code(noise, 0, 0, 96) == PLB_ERROR_OUT_OF_RANGE);    // not a power of two
  CHECK(code(noise, 300, 0, 256) == PLB_ERROR_OUT_OF_RANGE);  // outside
  CHECK(code(noise, -1, 0, 32) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(code(noise, 0, 0, 32) == PLB_ERROR_NONE);
  Img holed = flat;
  holed.at(10, 20) = std::nanf("");
  CHECK(code(holed, 0, 0, 64) == PLB_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("line figures: width, depth, knots; a hole is a gap, a lighter stretch is not", "[metrics]") {
  // A horizontal line at y = 50.5 on paper of 0.9: a Gaussian profile of sigma 1 px (width at
  // half depth 2 sqrt(2 ln 2) = 2.35 px), its darkest tone `core(x)`. Sampled every 2 px with
  // profiles averaged over 3 px along and bilinear samples (width within 0.3 px, depth 0.02).
  const auto draw = [](const std::function<double(int)>& core) {
    Img im(400, 100, 0.9f);
    for (int x = 0; x < im.w; ++x)
      for (int y = 40; y < 61; ++y) {
        const double d = y - 50.0;  // pixel 50 is the core (centre at 50.5)
        im.at(x, y) = float(0.9 - (0.9 - core(x)) * std::exp(-d * d / 2));
      }
    return im;
  };
  const std::vector<std::vector<plb::Vec2>> line{{{10, 50.5}, {390, 50.5}}};
  const plb::LineFigures even = plb::line_figures(draw([](int) { return 0.3; }).view(), line);
  CHECK(even.samples > 150);
  CHECK(even.width == Approx(2.355).margin(0.3));
  CHECK(even.depth == Approx(0.6).margin(0.02));
  CHECK(even.line_tone == Approx(0.3).margin(0.02));
  CHECK(even.longest_gap == 0);
  CHECK(even.knot < 0.01);
  // weight following the light: the core from 0.2 to 0.75 along the line (0.044 across the 32-px
  // window each side against a fade of half the median depth, 0.21): no gap. Against the median
  // of the whole line (0.475 + 0.21) its last 30 px or so would read as one.
  const auto ramp_core = [](int x) { return 0.2 + 0.55 * x / 400.0; };
  const plb::LineFigures ramp = plb::line_figures(draw(ramp_core).view(), line);
  CHECK(ramp.longest_gap == 0);
  // a hole: 12 px undrawn in the middle of the light half and of the dark one; the samples
  // whose averaged profile (3 px along) still sees no line: about 12 - 3 = 9 px, at 2-px steps
  for (int at : {120, 300}) {
    const plb::LineFigures hole =
        plb::line_figures(draw([&](int x) { return x >= at && x < at + 12 ? 0.9 : ramp_core(x); }).view(), line);
    INFO("hole at " << at << ": longest gap " << hole.longest_gap);
    CHECK(hole.longest_gap >= 6);
    CHECK(hole.longest_gap <= 14);
  }
  // a knot: a 6-px stretch 0.15 darker among 0.3 reads in the lowest percentile of the tones
  const plb::LineFigures knot = plb::line_figures(draw([](int x) { return x >= 200 && x < 206 ? 0.15 : 0.3; }).view(), line);
  CHECK(knot.knot > 0.08);
}
