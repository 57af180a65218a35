// The drawn method of image-based rendering (issue 22, item 5): edges found and linked as lines,
// photographs' tones kept (issue 10's figures), hatching visible on a flat grey, and a step
// drawn as a dark line along it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "image/image_drawn.h"
#include "image/image_edges.h"
#include "image/metrics.h"
#include "plumbago/plumbago.h"
#include "../examples/still_life.h"

namespace {

struct Fixture {
  PlbDevice dev = plbNewDevice(std::getenv("PLB_TEST_DEVICE") ? std::getenv("PLB_TEST_DEVICE") : "opencl");
  ~Fixture() { plbReleaseDevice(dev); }
};

// A step: `left` for x < edge, `right` from it on.
std::vector<float> step(int w, int h, int edge, float left, float right) {
  std::vector<float> img(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img[size_t(y) * w + x] = x < edge ? left : right;
  return img;
}

// The image drawn as `plumbago image` draws it by default (6B, 8B into the darks, on its
// semi-rough paper at 150 dpi); returns the paper's intensity.
std::vector<float> draw(PlbDevice dev, const std::vector<float>& img, int w, int h, PlbImageToneOptions* out = nullptr) {
  PlbPencil pen = plbNewPencil(dev), dark = plbNewPencil(dev);
  plbSetPencilString(pen, "grade", "6B");
  REQUIRE(plbCommitPencil(pen) == PLB_ERROR_NONE);
  plbSetPencilString(dark, "grade", "8B");
  REQUIRE(plbCommitPencil(dark) == PLB_ERROR_NONE);
  PlbPaper p = plbNewPaper(dev, w, h);
  plbSetPaperString(p, "texture", "semi-rough");
  plbSetPaperFloat(p, "weight", 0.f);
  REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
  PlbImageToneOptions o;
  plbDefaultImageToneOptions(&o);
  o.drawn = 1;
  REQUIRE(plbDrawImage(p, pen, dark, img.data(), img.size(), &o) == PLB_ERROR_NONE);
  if (out) *out = o;
  std::vector<float> I(img.size());
  REQUIRE(plbReadPaperField(p, PLB_FIELD_INTENSITY, I.data(), I.size()) == PLB_ERROR_NONE);
  plbReleasePaper(p);
  plbReleasePencil(pen);
  plbReleasePencil(dark);
  return I;
}

// Issue 10's figures: blurred (sigma 3) tone error at most 0.06, the 5th and 95th percentiles of
// the blurred drawing within 0.1 of the input's.
void check_tones(const std::vector<float>& I, const std::vector<float>& img, int w, int h) {
  PlbImageMetrics m{};
  m.size = sizeof m;
  REQUIRE(plbMeasureImage(I.data(), w, h, img.data(), &m) == PLB_ERROR_NONE);
  INFO("tone error " << m.toneError << ", p5 " << m.p5 << " (" << m.referenceP5 << "), p95 " << m.p95 << " ("
                     << m.referenceP95 << ")");
  CHECK(m.toneError <= 0.06);
  CHECK(std::fabs(m.p5 - m.referenceP5) <= 0.1);
  CHECK(std::fabs(m.p95 - m.referenceP95) <= 0.1);
}

}  // namespace

TEST_CASE("drawn image: a step is one straight edge line along it", "[image]") {
  const int w = 64, h = 48;
  const std::vector<plb::EdgeLine> lines = plb::edge_lines(step(w, h, 30, 0.9f, 0.3f), w, h);
  REQUIRE(lines.size() == 1);
  // the line runs the image's height but for the suppressed border row at each end (within 3
  // cells), on the step: within a cell of x = 30, the boundary between cells 29 and 30
  CHECK(lines[0].length >= h - 4);
  for (const plb::Vec2& q : lines[0].points) CHECK(std::fabs(q.x - 30) <= 1.0);
  // a flat image and a gentle ramp (0.004 per cell, below the low threshold) have none
  CHECK(plb::edge_lines(std::vector<float>(size_t(w) * h, 0.5f), w, h).empty());
  std::vector<float> ramp(size_t(w) * h);
  for (size_t c = 0; c < ramp.size(); ++c) ramp[c] = 0.3f + 0.004f * float(c % size_t(w));
  CHECK(plb::edge_lines(ramp, w, h).empty());
}

TEST_CASE("drawn image: hatching strokes follow the isophotes, turned per layer", "[image]") {
  // a radial ramp (0.6 over 64 cells: 0.0094 per cell, where the field follows the image): its
  // isophotes are circles about the centre
  const int w = 128, h = 128;
  std::vector<float> img(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img[size_t(y) * w + x] = float(std::min(0.2 + 0.6 * std::hypot(x + 0.5 - 64, y + 0.5 - 64) / 64, 0.95));
  const plb::HatchField f = plb::hatch_field(img, w, h);
  for (double turn : {0.0, 90.0}) {
    INFO("turned " << turn << " degrees");
    size_t checked = 0;
    for (const auto& path : plb::hatch_paths(f, turn * plb::kPi / 180, 45 * plb::kPi / 180, 4, 40, 7))
      for (size_t i = 1; i < path.size(); ++i) {
        const double mx = 0.5 * (path[i].x + path[i - 1].x) - 64, my = 0.5 * (path[i].y + path[i - 1].y) - 64;
        const double r = std::hypot(mx, my);
        if (r < 16 || r > 50) continue;  // away from the centre and from the flat rim
        const double dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y, l = std::hypot(dx, dy);
        // along the circle (turn 0) or across it (90): the cosine with the radius under 0.2
        // (11.5 degrees; a step of one cell at r >= 16 turns the tangent by at most 3.6)
        const double c = std::fabs(dx * mx + dy * my) / (l * r), sn = std::fabs(dx * my - dy * mx) / (l * r);
        CHECK((turn == 0 ? c : sn) < 0.2);
        ++checked;
      }
    CHECK(checked > 1000);
  }
}

TEST_CASE("drawn image: a photograph's tones come through", "[image]") {
  Fixture f;
  const int w = 192, h = 128;
  for (bool dark : {false, true}) {
    INFO((dark ? "dark still life" : "still life"));
    const std::vector<float> img = plbcli::still_life(w, h, dark);
    check_tones(draw(f.dev, img, w, h), img, w, h);
  }
}

TEST_CASE("drawn image: a flat grey is hatched, with the strokes visible", "[image]") {
  Fixture f;
  const int w = 128, h = 128;
  const std::vector<float> img(size_t(w) * h, 0.55f);
  const std::vector<float> I = draw(f.dev, img, w, h);
  // the hatching's direction stands out of the window's spectrum: at least 3 times the mean
  // bin, as issue 10 asks of hatched tones (isotropic grain measures about 1.5)
  const plb::Anisotropy a = plb::anisotropy(plb::GreyView{w, h, I.data()}, 32, 32, 64);
  INFO("anisotropy " << a.ratio << " at " << a.stroke_deg << " degrees");
  CHECK(a.ratio >= 3);
  check_tones(I, img, w, h);
}

TEST_CASE("drawn image: an edge of the input is drawn as a dark line along it", "[image]") {
  Fixture f;
  const int w = 96, h = 96, edge = 48;
  const std::vector<float> img = step(w, h, edge, 0.95f, 0.75f);
  const std::vector<float> I = draw(f.dev, img, w, h);
  // column means over the rows away from the ends
  std::vector<double> col(w, 0);
  for (int y = 8; y < h - 8; ++y)
    for (int x = 0; x < w; ++x) col[x] += I[size_t(y) * w + x] / (h - 16);
  const double line = *std::min_element(col.begin() + edge - 3, col.begin() + edge + 3);
  double side = 0;  // the darker side's tone, a few line widths from the edge
  for (int x = edge + 8; x < edge + 24; ++x) side += col[x] / 16;
  INFO("darkest column at the edge " << line << ", the darker side " << side);
  // the line is darker than the darker side by a visible step (0.1 of the tone scale)
  CHECK(line <= side - 0.1);
}
