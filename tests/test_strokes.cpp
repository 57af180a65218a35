// The stroke and mark-making primitives (chapter 5): paths, arc-length spacing, the character
// function's parameters in the direction the thesis says, hatching spacing, zigzag and
// feathering connections, clipping, and device/reference agreement on stroke batches.
#include <catch2/catch.hpp>

#include <cstring>

#include "core/errors.h"
#include "strokes/draw_item.h"
#include "strokes/markmaking.h"
#include "strokes/polyline.h"
#include "strokes/stroke.h"
#include "strokes/stroke_json.h"
#include "strokes/svg.h"
#include "support.h"

using namespace plbtest;
using plb::Vec2;

namespace {
std::vector<float> expand(const plb::StrokeSpec& s) {
  std::vector<float> out;
  plb::expand_stroke(s, [&](const float* r, size_t n) { out.insert(out.end(), r, r + 7 * n); }, 100);
  return out;
}

// Renders one item with a pencil on a fresh paper and returns the intensity.
std::vector<float> render(const std::shared_ptr<plb::Device>& dev, const plb::DrawItem& item,
                          const plb::PencilState& pen, int w = 96, int h = 64, uint32_t seed = 1) {
  PaperSpec s;
  s.width = w;
  s.height = h;
  s.seed = int(seed);
  s.weight = 0;
  auto p = make_paper(dev, s);
  plb::DabBatch b;
  plb::add_draw_item(b, item, pen, 1);
  p->apply(b);
  return field(*p, PLB_FIELD_INTENSITY);
}

plb::DrawItem line_stroke(double y = 32) {
  plb::DrawItem it;
  it.stroke.points = {{10, y}, {86, y}};
  it.stroke.path = plb::PathKind::Polyline;
  it.stroke.character.finger = plb::Curve::constant(0);
  return it;
}

// Mean darkness (1 - I) over the band |y - 32| <= 8, and the stroke's width: the rows whose
// mean darkness is more than 0.01.
std::pair<double, int> measure(const std::vector<float>& I, int w = 96) {
  double dark = 0;
  int n = 0, width = 0;
  for (int y = 16; y <= 48; ++y) {
    double row = 0;
    for (int x = 20; x < 76; ++x) row += 1 - I[size_t(y) * w + x];
    row /= 56;
    if (row > 0.01) ++width;
    if (y >= 24 && y <= 40) {
      dark += row;
      ++n;
    }
  }
  return {dark / n, width};
}
}  // namespace

TEST_CASE("paths hit their control points", "[strokes]") {
  std::vector<Vec2> pts = {{0, 0}, {10, 5}, {20, -5}, {30, 0}};
  auto bez = plb::path_polyline(pts, plb::PathKind::Bezier);
  for (const auto& p : pts) {  // a Bezier path passes through every point
    double best = 1e9;
    for (const auto& q : bez) best = std::min(best, std::hypot(q.x - p.x, q.y - p.y));
    CHECK(best < 1e-9);
  }
  auto bsp = plb::path_polyline(pts, plb::PathKind::BSpline);  // a clamped B-spline: the ends
  CHECK(std::hypot(bsp.front().x, bsp.front().y) < 1e-9);
  CHECK(std::hypot(bsp.back().x - 30, bsp.back().y) < 1e-9);
  double best = 1e9;  // and it only approaches the interior points
  for (const auto& q : bsp) best = std::min(best, std::hypot(q.x - 10, q.y - 5));
  CHECK(best > 0.1);
}

TEST_CASE("dabs are evenly spaced by arc length", "[strokes]") {
  plb::StrokeSpec s;
  for (int i = 0; i <= 12; ++i) s.points.push_back({50 + 30 * std::cos(i * 0.5), 50 + 30 * std::sin(i * 0.5)});
  s.character.waviness = plb::Curve::constant(0);
  for (double spacing : {1.0, 2.5}) {
    s.spacing = spacing;
    auto r = expand(s);
    REQUIRE(r.size() / 7 > 20);
    for (size_t i = 7; i < r.size(); i += 7) {
      double d = std::hypot(r[i] - r[i - 7], r[i + 1] - r[i - 6]);
      // along the arc the step is exact; the chord of a 30-cell radius arc is shorter by
      // at most spacing^2 / (24 r^2) relative, and the last step may be short
      if (i + 7 < r.size()) REQUIRE(d == Approx(spacing).epsilon(0.01));
      else REQUIRE(d <= spacing + 1e-6);
    }
  }
}

TEST_CASE("zero-length, repeated, empty and NaN paths", "[strokes]") {
  plb::StrokeSpec s;
  s.points = {{5, 5}, {5, 5}, {5, 5}};
  CHECK(expand(s).size() == 7);  // one dab
  s.points = {{5, 5}, {5, 5}, {9, 5}, {9, 5}};
  auto r = expand(s);
  CHECK(r.size() / 7 == 5);  // repeated points dropped: 4 cells, 5 dabs
  s.points.clear();
  CHECK(expand(s).empty());
  s.points = {{1, 1}, {std::nan(""), 2}};
  CHECK(error_of([&] { expand(s); }) == PLB_ERROR_OUT_OF_RANGE);
}

TEST_CASE("character parameters change the stroke the way the thesis says", "[strokes][opencl]") {
  auto dev = opencl_device();
  auto pen = pencil_state("4B", "typical", 1.0);
  auto with = [&](auto change) {
    auto it = line_stroke();
    change(it.stroke.character);
    return measure(render(dev, it, pen));
  };
  using plb::Curve;
  auto light = with([](plb::Character& c) { c.pressure = Curve::constant(0.3); });
  auto firm = with([](plb::Character& c) { c.pressure = Curve::constant(0.9); });
  CHECK(firm.first > light.first);  // more pressure: darker
  auto fine = with([](plb::Character& c) { c.point = Curve::constant(0.6); });
  auto broad = with([](plb::Character& c) { c.point = Curve::constant(1.8); });
  CHECK(broad.second > fine.second);  // broader point: wider stroke
  auto upright = with([](plb::Character& c) { c.slant = Curve::constant(0); });
  auto slanted = with([](plb::Character& c) { c.slant = Curve::constant(65); });
  CHECK(slanted.second > upright.second);  // more slant: wider
  CHECK(slanted.first / slanted.second < upright.first / upright.second);  // and lighter
  auto low = with([](plb::Character& c) { c.coefficients = Curve::constant(0.3); });
  auto high = with([](plb::Character& c) { c.coefficients = Curve::constant(1.0); });
  CHECK(high.first > low.first);  // more of the point in contact: darker
  // waviness and finger distance move the path: the spread of dab positions grows
  auto spread = [&](auto change) {
    auto it = line_stroke();
    change(it.stroke.character);
    auto r = expand(it.stroke);
    double m = 0, v = 0;
    size_t n = r.size() / 7;
    for (size_t i = 0; i < n; ++i) m += r[7 * i + 1] / double(n);
    for (size_t i = 0; i < n; ++i) v += std::pow(r[7 * i + 1] - m, 2) / double(n);
    return v;
  };
  CHECK(spread([](plb::Character& c) { c.waviness = Curve::constant(4); }) >
        spread([](plb::Character& c) { c.waviness = Curve::constant(1); }));
  CHECK(spread([](plb::Character& c) { c.waviness = Curve::constant(2); c.finger = Curve::constant(1); }) >
        spread([](plb::Character& c) { c.waviness = Curve::constant(2); c.finger = Curve::constant(0); }));
  // rotation turns a chisel point: across the path it draws wide, along it narrow
  auto chisel = pencil_state("4B", "chisel", 1.0);
  auto turned = [&](double rot) {
    auto it = line_stroke();
    it.stroke.character.rotation = Curve::constant(rot);
    return measure(render(dev, it, chisel)).second;
  };
  CHECK(turned(90) > turned(0) + 3);
  // a pressure curve: w4 (the accent sine) varies the darkness along the stroke
  auto it = line_stroke();
  it.stroke.character.pressure.kind = Curve::Kind::Wave;
  it.stroke.character.pressure.value = 0.5;
  it.stroke.character.pressure.amplitude = 0.4;
  it.stroke.character.pressure.wavelength = 0.5;
  auto r = expand(it.stroke);
  float lo = 1, hi = 0;
  for (size_t i = 0; i < r.size(); i += 7) {
    lo = std::min(lo, r[i + 2]);
    hi = std::max(hi, r[i + 2]);
  }
  CHECK(hi - lo > 0.5f);
}

TEST_CASE("hatching at spacing d gives parallel strokes d apart", "[marks][opencl]") {
  auto dev = opencl_device();
  for (double d : {0.1, 0.2}) {
    plb::DrawItem it;
    it.is_mark = true;
    it.mark.kind = plb::MarkSpec::Kind::Hatching;
    it.mark.path = {{8, 32}, {88, 32}};  // across the region; strokes run vertically
    it.mark.extent = 40;
    it.mark.d = d;
    it.mark.character.finger = plb::Curve::constant(0);
    it.mark.character.slant = plb::Curve::constant(0);
    auto I = render(dev, it, pencil_state("2B", "typical", 0.5));
    // column darkness; the strokes are its local maxima
    std::vector<double> col(96, 0);
    for (int x = 0; x < 96; ++x)
      for (int y = 20; y < 44; ++y) col[size_t(x)] += 1 - I[size_t(y) * 96 + x];
    std::vector<int> peaks;
    for (int x = 1; x < 95; ++x)
      if (col[size_t(x)] > col[size_t(x - 1)] && col[size_t(x)] >= col[size_t(x + 1)] && col[size_t(x)] > 0.5) peaks.push_back(x);
    REQUIRE(peaks.size() >= 3);
    double mean = double(peaks.back() - peaks.front()) / double(peaks.size() - 1);
    INFO("d " << d << " peaks " << peaks.size());
    CHECK(mean == Approx(d * 80).epsilon(0.1));  // d of the path's 80 cells, within 10%
  }
}

TEST_CASE("zigzag connects at t1 and t2; feathering breaks at c", "[marks]") {
  plb::MarkSpec m;
  m.path = {{0, 0}, {100, 0}};
  m.extent = 50;
  m.l = 1.0;  // strokes the region's full extent, so u maps to y = 50 u - 25
  m.d = 0.1;
  m.kind = plb::MarkSpec::Kind::Zigzag;
  m.t1 = 0.9;
  m.t2 = 0.2;
  auto zz = plb::mark_strokes(m);
  REQUIRE(zz.size() == 1);  // one continuous stroke
  REQUIRE(zz[0].size() == 10);
  for (size_t i = 0; i < zz[0].size(); ++i) {
    // strokes run across the path (y) from -25 to +25: u = t1 is y = 20, u = t2 is y = -10
    double u = (zz[0][i].y + 25) / 50;
    CHECK(u == Approx(i % 2 == 0 ? 0.9 : 0.2).margin(1e-9));
    CHECK(zz[0][i].x == Approx(5 + 10 * double(i)).margin(1e-9));
  }
  m.kind = plb::MarkSpec::Kind::Feathering;
  m.a = 0.2;
  m.b = 0.7;
  m.c = 0.3;
  auto fe = plb::mark_strokes(m);
  REQUIRE(fe.size() == 9);  // each leg its own stroke: the pencil lifts at c
  for (size_t i = 0; i < fe.size(); ++i) {
    const double u0 = (fe[i][0].y + 25) / 50;
    CHECK(u0 == Approx(i % 2 == 0 ? 0.7 : 0.2).margin(1e-9));
    // the leg towards the next line stops 1 - c of the way
    const double full_dx = 10;
    CHECK(fe[i][1].x - fe[i][0].x == Approx(full_dx * 0.7).margin(1e-9));
  }
  // and the expanded zigzag has no gap between consecutive dabs
  m.kind = plb::MarkSpec::Kind::Zigzag;
  std::vector<float> r;
  plb::expand_mark(m, [&](const float* p, size_t n) { r.insert(r.end(), p, p + 7 * n); });
  for (size_t i = 7; i < r.size(); i += 7) REQUIRE(std::hypot(r[i] - r[i - 7], r[i + 1] - r[i - 6]) <= 1.0 + 1e-4);  // float positions
}

TEST_CASE("clipped marks leave no lead outside the region dilated by the tip", "[marks][opencl]") {
  auto dev = opencl_device();
  plb::DrawItem it;
  it.is_mark = true;
  it.mark.kind = plb::MarkSpec::Kind::Hatching;
  it.mark.path = {{0, 32}, {96, 32}};
  it.mark.extent = 80;
  it.mark.d = 0.03;
  it.mark.noise = 0.3;
  it.mark.clip_polygon = {30, 12, 70, 20, 60, 52, 26, 44};
  auto pen = pencil_state("6B", "broad", 1.0);
  PaperSpec s;
  s.width = 96;
  s.height = 64;
  auto p = make_paper(dev, s);
  plb::DabBatch b;
  plb::add_draw_item(b, it, pen, 1);
  REQUIRE(!b.dabs.empty());
  p->apply(b);
  auto G = field(*p, PLB_FIELD_GRAPHITE);
  // the tip's reach: half the broad point's diagonal at 100 dpi, slant 20, plus a grain
  const double reach = 0.5 * std::hypot(0.9 / std::cos(20 * 3.14159 / 180), 0.52) * pen.thickness_mm * 100 / 25.4 + 1.5;
  auto dist_to_poly = [&](double x, double y) {
    if (plb::inside_clip(it.mark, x, y)) return 0.0;
    const auto& q = it.mark.clip_polygon;
    double best = 1e9;
    for (size_t i = 0; i < 4; ++i) {
      size_t j = (i + 1) % 4;
      double ax = q[2 * i], ay = q[2 * i + 1], bx = q[2 * j], by = q[2 * j + 1];
      double t = std::clamp(((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / ((bx - ax) * (bx - ax) + (by - ay) * (by - ay)), 0.0, 1.0);
      best = std::min(best, std::hypot(x - ax - t * (bx - ax), y - ay - t * (by - ay)));
    }
    return best;
  };
  size_t inside_lead = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x) {
      double dd = dist_to_poly(x + 0.5, y + 0.5);
      if (dd > reach) REQUIRE(G[size_t(y) * 96 + x] == 0.f);
      if (dd == 0 && G[size_t(y) * 96 + x] > 0) ++inside_lead;
    }
  CHECK(inside_lead > 500);  // and the region itself is shaded
}

TEST_CASE("a cell mask clips a mark like a polygon does", "[marks]") {
  plb::MarkSpec m;
  m.path = {{0, 20}, {64, 20}};
  m.extent = 40, m.d = 0.05;
  m.mask_width = 64, m.mask_height = 40;
  m.clip_mask.assign(64 * 40, 0);
  for (int y = 10; y < 30; ++y)
    for (int x = 16; x < 48; ++x) m.clip_mask[size_t(y) * 64 + x] = 1;
  size_t n = 0;
  plb::expand_mark(m, [&](const float* r, size_t k) {
    for (size_t i = 0; i < k; ++i) {
      REQUIRE(r[7 * i] >= 16.f);
      REQUIRE(r[7 * i] < 48.f);
      REQUIRE(r[7 * i + 1] >= 10.f);
      REQUIRE(r[7 * i + 1] < 30.f);
    }
    n += k;
  });
  CHECK(n >= 10 * 20);  // about ten strokes cross the mask's 32 columns, 20 dabs each
  m.clip_mask.pop_back();  // a mask of the wrong size is an error
  CHECK_THROWS_AS(plb::expand_mark(m, [](const float*, size_t) {}), plb::Error);
}

TEST_CASE("stroke batches: device matches reference, the same seed gives the same bytes", "[strokes][opencl]") {
  plb::DrawItem it = plb::parse_draw_item(std::string(R"({"type": "feathering", "path": [[4, 30], [60, 10], [90, 40]],
      "extent": 30, "d": 0.05, "noise": 0.4, "turbulence": 0.5, "seed": 9,
      "character": {"pressure": {"wave": 4, "value": 0.6, "amplitude": 0.3, "wavelength": 0.3, "noise": 0.1},
                    "waviness": {"value": 1.5, "turbulence": 0.5}, "slant": [[0, 10], [1, 50]]}})"));
  auto pen = pencil_state("HB", "broad", 1.0);
  PaperSpec s;
  s.width = 96;
  s.height = 64;
  s.weight = 0.5;
  plb::DabBatch b;
  plb::add_draw_item(b, it, pen, 1);
  auto d1 = make_paper(opencl_device(), s), d2 = make_paper(opencl_device(), s);
  d1->apply(b);
  d2->apply(b);
  auto G1 = field(*d1, PLB_FIELD_GRAPHITE), G2 = field(*d2, PLB_FIELD_GRAPHITE);
  CHECK(std::memcmp(G1.data(), G2.data(), G1.size() * sizeof(float)) == 0);
  auto ref = run_reference(s, b);
  for (size_t c = 0; c < G1.size(); ++c) {
    if (ref->near_flat[c]) continue;
    const double tol = 1e-2 + (2e-4 + 0.03 * ref->near_saturation[c]) * ref->G[c];
    REQUIRE(std::fabs(G1[c] - ref->G[c]) <= tol);  // tolerances of test_device_vs_reference
  }
  // a different seed draws a different mark
  it.mark.seed = 10;
  plb::DabBatch b2;
  plb::add_draw_item(b2, it, pen, 1);
  auto d3 = make_paper(opencl_device(), s);
  d3->apply(b2);
  CHECK(field(*d3, PLB_FIELD_GRAPHITE) != G1);
}

TEST_CASE("marks with the most noise still end", "[marks]") {
  plb::MarkSpec m;
  m.path = {{0, 0}, {200, 0}};
  m.d = 0.01, m.noise = 1, m.turbulence = 1;
  for (auto kind : {plb::MarkSpec::Kind::Hatching, plb::MarkSpec::Kind::Zigzag, plb::MarkSpec::Kind::Feathering}) {
    m.kind = kind;
    auto strokes = plb::mark_strokes(m);
    CHECK(!strokes.empty());
    CHECK(strokes.size() <= 1000);  // every step is at least d / 10
  }
}

TEST_CASE("bad stroke JSON names the element", "[strokes]") {
  auto code_and_message = [](const std::string& text) {
    try {
      plb::parse_draw_item(text);
    } catch (const plb::Error& e) {
      return std::make_pair(e.code(), std::string(e.what()));
    }
    return std::make_pair(PLB_ERROR_NONE, std::string());
  };
  auto r = code_and_message(R"({"points": [[1, 2], [3, "x"]]})");
  CHECK(r.first == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(r.second.find("points[1][1]") != std::string::npos);
  r = code_and_message(R"({"type": "hatching", "path": [[0, 0], [1, 0]], "d": 2})");
  CHECK(r.first == PLB_ERROR_OUT_OF_RANGE);
  CHECK(r.second.find(".d") != std::string::npos);
  r = code_and_message(R"({"points": [[0, 0]], "character": {"presure": 0.5}})");
  CHECK(r.second.find("character.presure") != std::string::npos);
  r = code_and_message(R"({"points": [[0, 0]], "character": {"pressure": [[0.5, 0.1], [0.2, 0.3]]}})");
  CHECK(r.second.find("must not decrease") != std::string::npos);
  r = code_and_message("{\"points\": ");
  CHECK(r.first == PLB_ERROR_INVALID_ARGUMENT);
  r = code_and_message(R"({"type": "spiral", "path": []})");
  CHECK(r.second.find("spiral") != std::string::npos);
}

TEST_CASE("deeply nested stroke JSON is a clear error, not a stack overflow (issue 12)", "[strokes][hostile]") {
  std::string deep = "{\"points\": ";
  for (int i = 0; i < 100000; ++i) deep += "[";
  for (int i = 0; i < 100000; ++i) deep += "]";
  deep += "}";
  std::string message;
  CHECK(error_of([&] { plb::parse_draw_item(deep); }, &message) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(message.find("nested more than 64 deep") != std::string::npos);
}

TEST_CASE("a number beyond a double in stroke JSON is invalid JSON (fuzzing)", "[strokes][hostile]") {
  // the JSON reader's out_of_range exception was an internal error (PLB_ERROR_UNKNOWN)
  std::string message;
  const auto parse = [] { plb::parse_draw_item(R"({"points": [[0, 0], [1e400, 2]]})"); };
  CHECK(error_of(parse, &message) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(message.find("item: not valid JSON") != std::string::npos);
}

TEST_CASE("strokes beyond the documented limits are refused before they are expanded (issue 12)", "[strokes][hostile]") {
  // before: 2 points 2e7 cells apart at spacing 0.05 expanded into 5.7e8 dabs (4.3 GB, 78 s)
  plb::StrokeSpec s;
  s.points = {{-1e7, 0}, {1e7, 0}};
  s.spacing = 0.05;
  size_t emitted = 0;
  std::string message;
  const auto run = [&] { plb::expand_stroke(s, [&](const float*, size_t k) { emitted += k; }, 1024); };
  CHECK(error_of(run, &message) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(message.find("dabs is more than 10000000") != std::string::npos);
  CHECK(emitted == 0);
  plb::StrokeSpec many;
  many.points.resize(plb::kMaxStrokePoints + 1);
  for (size_t i = 0; i < many.points.size(); ++i) many.points[i] = {double(i % 100), double(i / 100)};
  CHECK_THROWS_AS(plb::expand_stroke(many, [](const float*, size_t) {}, 1024), plb::Error);
  // at the limits, strokes still draw
  plb::StrokeSpec fine;
  fine.points = {{0, 0}, {1000, 0}};
  fine.spacing = 1;
  CHECK(plb::expand_stroke(fine, [](const float*, size_t) {}, 1024) == 1001);
}

TEST_CASE("a batch's strokes: kept dabs split them where dropped ones lifted the pencil", "[strokes]") {
  const plb::PencilState pen = pencil_state("HB", "typical");
  plb::DabBatch b;
  add_dab(b, pen, 1, 1, 1, 0.5f);  // a loose dab: in no stroke
  plb::DrawItem item;
  item.stroke.points = {{0, 10}, {9, 10}};
  item.stroke.path = plb::PathKind::Polyline;
  plb::StrokeTag tag;
  tag.region = 7;
  REQUIRE(plb::add_draw_item(b, item, pen, 1, tag) == 10);
  REQUIRE(b.strokes.size() == 1);
  CHECK(b.strokes[0].first == 1);
  CHECK(b.strokes[0].count == 10);
  CHECK(b.strokes[0].tag.region == 7);
  CHECK(b.strokes[0].tag.kind == PLB_STROKE_LINE);
  // drop dabs 3 and 4 of the stroke (batch dabs 4, 5) and its last: two strokes of 3 and 4 dabs
  std::vector<uint8_t> keep(b.dabs.size(), 1);
  keep[4] = keep[5] = keep[10] = 0;
  b.keep_dabs(0, keep);
  REQUIRE(b.dabs.size() == 8);
  REQUIRE(b.strokes.size() == 2);
  CHECK((b.strokes[0].first == 1 && b.strokes[0].count == 3));
  CHECK((b.strokes[1].first == 4 && b.strokes[1].count == 4));
  CHECK(b.dabs[4].x == 5.f);  // the dab after the gap moved down
  CHECK(b.strokes[1].tag.region == 7);
  // a stroke cut by truncate keeps what is left of it; one past it goes
  b.truncate(6);
  REQUIRE(b.strokes.size() == 2);
  CHECK(b.strokes[1].count == 2);
  b.truncate(3);
  REQUIRE(b.strokes.size() == 1);
  CHECK(b.strokes[0].count == 2);
  b.clear();
  CHECK(b.strokes.empty());
}

TEST_CASE("a clipped mark's strokes break where the clip lifts them", "[marks]") {
  plb::MarkSpec m;
  m.kind = plb::MarkSpec::Kind::Hatching;
  m.path = {{10, 20}, {30, 20}};
  m.extent = 30, m.l = 1, m.d = 0.25, m.noise = 0;
  // a band across the middle is outside: every stroke comes out in two pieces
  m.clip_mask.assign(40 * 40, 1);
  for (int y = 15; y < 25; ++y)
    for (int x = 0; x < 40; ++x) m.clip_mask[size_t(y) * 40 + size_t(x)] = 0;
  m.mask_width = m.mask_height = 40;
  size_t pieces = 0, dabs = 0;
  std::vector<size_t> sizes;
  plb::expand_mark(m, [&](const float*, size_t n) { dabs += n, sizes.back() += n; }, 4096, [&] { ++pieces, sizes.push_back(0); });
  CHECK(pieces == 2 * plb::mark_strokes(m).size());
  size_t total = 0;
  for (size_t s : sizes) {
    CHECK(s > 0);
    total += s;
  }
  CHECK(total == dabs);
}

TEST_CASE("SVG: paths clipped to the paper, simplified, in layers by step and kind", "[strokes]") {
  // a straight stroke of 21 dabs that runs off the paper's right edge, and an outline of step 2
  std::vector<PlbDab> d(24);
  for (size_t i = 0; i < 21; ++i) {
    d[i] = PlbDab{};
    d[i].x = 5.f + float(i), d[i].y = 4.f, d[i].pressure = 0.5f, d[i].width = 0.5f;
    std::strcpy(d[i].grade, "HB");
  }
  for (size_t i = 21; i < 24; ++i) d[i] = d[i - 21], d[i].y = 8.f;
  PlbStroke s[2]{};
  s[0].firstDab = 0, s[0].dabCount = 21, s[0].kind = PLB_STROKE_LINE, s[0].edge = -1, s[0].step = -1, s[0].region = -1;
  s[1].firstDab = 21, s[1].dabCount = 3, s[1].kind = PLB_STROKE_OUTLINE, s[1].edge = PLB_EDGE_SILHOUETTE, s[1].step = 1;
  PlbSvgOptions o{};
  o.size = sizeof o;
  const std::string svg = plb::strokes_svg(plb::SvgPaper{16, 12, 150}, s, 2, d.data(), d.size(), o);
  // the collinear dabs reduce to their ends, the line ends at the paper's edge (x = 16)
  CHECK(svg.find("<path d=\"M5 4L16 4\"") != std::string::npos);
  CHECK(svg.find("<path d=\"M5 8L7 8\"") != std::string::npos);
  CHECK(svg.find("inkscape:label=\"step 2\"") != std::string::npos);
  CHECK(svg.find("inkscape:label=\"outline: silhouette\"") != std::string::npos);
  CHECK(svg.find("inkscape:label=\"strokes\"") != std::string::npos);
  // 16 x 12 cells at 150 dpi
  CHECK(svg.find("width=\"2.709mm\" height=\"2.032mm\" viewBox=\"0 0 16 12\"") != std::string::npos);
  // HB at pressure 0.5: opacity 0.25 * 0.5 * (0.68 / 0.90); width 0.5 mm * (0.8 + 0.1) in cells + 1
  CHECK(svg.find("stroke-opacity=\"0.094\"") != std::string::npos);
  CHECK(svg.find("stroke-width=\"3.66\"") != std::string::npos);
  // in mm
  o.millimetres = 1;
  const std::string mm = plb::strokes_svg(plb::SvgPaper{16, 12, 150}, s, 2, d.data(), d.size(), o);
  CHECK(mm.find("viewBox=\"0 0 2.709 2.032\"") != std::string::npos);
  CHECK(mm.find("<path d=\"M0.847 0.677L2.709 0.677\"") != std::string::npos);
  // a stroke wholly off the paper keeps its path, with nothing to draw
  for (size_t i = 21; i < 24; ++i) d[i].x = 40.f + float(i);
  const std::string off = plb::strokes_svg(plb::SvgPaper{16, 12, 150}, s, 2, d.data(), d.size(), PlbSvgOptions{sizeof o, 0, nullptr, 0});
  CHECK(off.find("<path d=\"\"") != std::string::npos);
}

TEST_CASE("Douglas-Peucker keeps corners and drops near points; closed runs by distance or collapsed", "[strokes]") {
  using plb::Vec2;
  const auto same = [](const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
    return true;
  };
  // within 0.1 of the chord: only the ends stay
  CHECK(same(plb::simplify_polyline({{0, 0}, {1, 0.05}, {2, 0}, {3, 0.04}, {4, 0}}, 0.1), {{0, 0}, {4, 0}}));
  // a corner 1.41 from the chord stays; the points on the two legs go
  CHECK(same(plb::simplify_polyline({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}}, 0.1), {{0, 0}, {2, 0}, {2, 2}}));
  // a closed square: measured from its end every corner is 2 or more away; collapsed, none is
  const std::vector<Vec2> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
  CHECK(same(plb::simplify_polyline(square, 0.5), square));
  CHECK(same(plb::simplify_polyline(square, 0.5, plb::ClosedRuns::Collapse), {{0, 0}, {0, 0}}));
}
