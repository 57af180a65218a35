// The C++ wrapper's newer parts (free functions, renders, reports, property reads), through the
// shared library's public headers only.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

#include "plumbago/plumbago.hpp"

TEST_CASE("wrapper: library facts, devices, image files") {
  CHECK(plumbago::version() == plbGetVersion());
  CHECK(plumbago::version_string() == plbGetVersionString());
  CHECK(plumbago::parameter_markdown().find("point_size") != std::string::npos);
  const auto list = plumbago::devices();
  REQUIRE(!list.empty());
  CHECK(list[0].config == "reference");
  plumbago::write_image("wrapper_ramp.png", 4, 2, {0, 0.25f, 0.5f, 1, 1, 0.5f, 0.25f, 0});
  const auto img = plumbago::read_image("wrapper_ramp.png");
  CHECK(img.width == 4);
  CHECK(img.height == 2);
  CHECK(img.pixels.size() == 8);
  try {
    plumbago::read_image("no-such-image.png");
    FAIL("no error");
  } catch (const plumbago::ApiError& e) {
    CHECK(e.code() == plumbago::ErrorCode::IO);
  }
  std::remove("wrapper_ramp.png");
}

TEST_CASE("wrapper: properties, errors and a render with its report") {
  plumbago::Device dev("reference");
  plumbago::Pencil pen(dev);
  pen.set("grade", "2B").commit();
  CHECK(pen.number("point_size") > 0);
  plumbago::Paper paper(dev, 32, 16);
  paper.set("texture", "smooth").commit();
  CHECK(paper.number("width") == 32);
  CHECK(!paper.string("effects").empty());
  paper.rub(pen, 0.5f);
  CHECK(paper.read16().size() == 32 * 16);
  CHECK_THROWS_AS(paper.number("no_such_property"), plumbago::ApiError);
  CHECK(dev.take_error() == plumbago::ErrorCode::None);  // the wrapper took the error

  plumbago::write_demo_models(".");
  plumbago::RenderOptions opt;
  opt.paperSize = 64;
  plumbago::RenderReport rep;
  plumbago::Paper drawing = plumbago::render_scene(dev, "cube.obj", &opt, &rep);
  CHECK(std::max(drawing.width(), drawing.height()) == 64);
  CHECK(drawing.width() == rep.width);
  const std::string json = rep.json();
  CHECK(json.find("\"visible_faces\": 3") != std::string::npos);
  CHECK(json.find("\"total\"") != std::string::npos);
  const std::string chart = plumbago::tone_chart(dev, "cube.obj", 1);
  CHECK(chart.rfind("# entry", 0) == 0);
}

TEST_CASE("wrapper: a cleared paper is the fresh paper again, on both devices") {
  // clear() puts the heights back and empties the lead. A fresh paper's lead starts as fresh
  // zeroed memory (no fill); the clear after drawing must really empty it, and drawing again
  // must give the first drawing's bits.
  for (const char* config : {"reference", "opencl"}) {
    INFO(config);
    plumbago::Device dev(config);
    plumbago::Pencil pen(dev);
    pen.set("grade", "6B").commit();
    plumbago::Paper paper(dev, 96, 64);
    paper.set("texture", "semi-rough").set("seed", 3).set("M", 0.95).commit();
    const auto h0 = paper.read(plumbago::Field::Height);
    paper.rub(pen, 0.8f);
    const auto G1 = paper.read(plumbago::Field::Graphite);
    REQUIRE(*std::max_element(G1.begin(), G1.end()) > 0);
    REQUIRE(paper.read(plumbago::Field::Height) != h0);  // the rub took some tooth
    paper.clear();
    for (auto f : {plumbago::Field::Graphite, plumbago::Field::Clay, plumbago::Field::Wax}) {
      const auto v = paper.read(f);
      CHECK(std::all_of(v.begin(), v.end(), [](float x) { return x == 0; }));
    }
    const auto S = paper.read(plumbago::Field::Saturation);
    CHECK(std::all_of(S.begin(), S.end(), [](float x) { return x == 1; }));
    CHECK(paper.read(plumbago::Field::Height) == h0);
    paper.rub(pen, 0.8f);
    CHECK(paper.read(plumbago::Field::Graphite) == G1);
  }
}
