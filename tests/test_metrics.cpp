// The image metrics of issue 10 on images the test makes: known specks, stripes at known
// angles, noise, blurs and tone offsets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/random.h"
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
