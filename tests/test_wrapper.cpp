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

TEST_CASE("wrapper: doubles beyond the float range are out of range, not undefined (fuzzing)") {
  // set(name, double) converted with float(v): undefined for 1e300 (UBSan, .ci/sanitizers);
  // now an infinity, which the setters refuse
  plumbago::Device dev("reference");
  plumbago::Pencil pen(dev);
  plumbago::Paper paper(dev, 8, 8);
  for (double v : {1e300, -1e300}) {
    try {
      pen.set("point_size", v);
      FAIL("accepted a point size of " << v);
    } catch (const plumbago::ApiError& e) {
      CHECK(e.code() == plumbago::ErrorCode::OutOfRange);
    }
    CHECK_THROWS_AS(paper.set("dpi", v), plumbago::ApiError);
  }
  pen.set("point_size", 2.0).commit();  // ordinary doubles as before
  CHECK(pen.number("point_size") == 2.0f);
}
