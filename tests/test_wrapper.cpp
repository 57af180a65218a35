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
  opt.paperMm = 12.8;  // 64 cells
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

TEST_CASE("wrapper: strokes as data, SVG, images for compositing") {
  plumbago::Device dev("reference");
  plumbago::Pencil pen(dev);
  pen.set("grade", "HB").commit();
  plumbago::Batch b(dev);
  b.add_stroke(pen, R"({"points": [[2, 2], [30, 12]]})");
  const auto strokes = b.strokes();
  REQUIRE(strokes.size() == 1);
  CHECK(strokes[0].dabCount == b.size());
  CHECK(b.dabs().size() == b.size());
  plumbago::StrokeSet set;
  set.append(b);
  set.append(b);  // the second copy's strokes index its own dabs
  REQUIRE(set.strokes.size() == 2);
  CHECK(set.strokes[1].firstDab == b.size());
  set.write_svg("wrapper_strokes.svg", 32, 16, 150, true);
  try {
    set.write_svg("no/such/folder/s.svg", 32, 16, 150);
    FAIL("no error");
  } catch (const plumbago::ApiError& e) {
    CHECK(e.code() == plumbago::ErrorCode::IO);
  }

  // a render's strokes gathered, with its step names
  plumbago::write_demo_models(".");
  plumbago::RenderOptions opt;
  opt.paperMm = 9.6;  // 48 cells
  plumbago::StrokeSet drawn;
  opt.record(drawn);
  plumbago::RenderReport rep;
  plumbago::Paper paper = plumbago::render_scene(dev, "cube.obj", &opt, &rep);
  CHECK(drawn.strokes.size() == rep.outlineStrokes + rep.shadingStrokes);
  REQUIRE(drawn.step_names.size() == 3);  // the default scene's steps: a sketch, mass shading, accents
  CHECK(!drawn.step_names[0].empty());
  drawn.write_svg("wrapper_render.svg", paper.width(), paper.height(), paper.number("dpi"));

  plumbago::SaveOptions so;
  CHECK(so.size == sizeof(PlbSaveOptions));
  so.tint = 1;
  so.paper[2] = 0.9f;
  paper.save("wrapper_tint.png", so);
  paper.save_fields("wrapper_fields.exr");
  CHECK(plumbago::image_size("wrapper_tint.png").width == paper.width());
  so.tint = 0;
  so.alpha = 1;
  CHECK_THROWS_AS(paper.save("wrapper_alpha.jpg", so), plumbago::ApiError);
  plumbago::write_image("wrapper_alpha.png", 2, 1, {0.f, 1.f}, so);
  CHECK_THROWS_AS(plumbago::write_image("wrapper_alpha.png", 2, 2, {0.f, 1.f}, so), plumbago::ApiError);
  for (const char* f : {"wrapper_strokes.svg", "wrapper_render.svg", "wrapper_tint.png", "wrapper_fields.exr",
                        "wrapper_alpha.png"})
    std::remove(f);
}

TEST_CASE("wrapper: a cleared paper is the fresh paper again, on both devices", "[opencl]") {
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

TEST_CASE("wrapper: the names and defaults of the Python package (issue 21)") {
  // Device() opens "auto", as plumbago.Device() does: a device, never a null handle
  plumbago::Device dev;
  REQUIRE(dev);
  const std::string kind = dev.string("kind");
  CHECK((kind == "opencl" || kind == "reference"));
  CHECK(!dev.string("name").empty());
  // a default-made paper holds no device and opens none
  plumbago::Paper none;
  CHECK(!none);
  // Batch's add_dab, add_dabs and add_stroke, as in Python and the C API
  plumbago::Device ref("reference");
  plumbago::Pencil pen(ref);
  pen.set("grade", "2B").commit();
  plumbago::Batch b(ref);
  b.add_dab(pen, 4, 4, 0.5f).add_dab(pen, 5, 4, 0.5f, 30, 10);
  const float records[10] = {6, 4, 0.5f, 0, 0, 7, 4, 0.5f, 0, 0};
  b.add_dabs(pen, records, 2);
  CHECK(b.size() == 4);
  b.add_stroke(pen, R"({"points": [[2, 2], [12, 8]]})");
  CHECK(b.size() > 4);
  const auto d = b.dabs();
  CHECK(d[1].x == 5.f);
  CHECK(d[1].slant == 30.f);
  CHECK(d[3].x == 7.f);
}
