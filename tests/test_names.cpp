// The name tables against the code that reads them: each table's rows are what its enum, the
// stroke JSON reader, the SVG layers and the paper's texture take, so that a row added to a
// table is read everywhere (and a list that drifts from it fails here or in test_docs).
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "model/grades.h"
#include "model/paper_texture.h"
#include "model/tip.h"
#include "scene/methods.h"
#include "scene/spec.h"
#include "strokes/stroke_json.h"
#include "strokes/stroke_kinds.h"
#include "strokes/svg.h"

namespace {
// A NameList holds const char*: compared as text, since equal literals need not share an
// address (the sanitizer build keeps each translation unit's copy apart).
std::vector<std::string> texts(const plb::NameList& names) { return {names.begin(), names.end()}; }
}  // namespace

TEST_CASE("the tool table is indexed by ToolKind and each tool commits", "[names]") {
  const auto& tools = plb::tool_specs();
  REQUIRE(tools.size() == 4);
  for (size_t i = 0; i < tools.size(); ++i) {
    INFO(tools[i].name);
    CHECK(int(tools[i].kind) == int(i));
    plb::ParamSet p("pencil");
    p.set_string("tool", tools[i].name);
    const plb::PencilState s = plb::make_pencil_state(p);
    CHECK(int(s.tool) == int(i));
    CHECK(s.polygon == plb::canonical_tip(tools[i].tip));
  }
  CHECK(texts(plb::blender_names()) == std::vector<std::string>{"tortillon", "stump"});
}

TEST_CASE("every tip of the table is a canonical polygon; custom comes last", "[names]") {
  const plb::NameList tips = plb::tip_names();
  REQUIRE(tips.size() == plb::tip_shapes().size() + 1);
  CHECK(std::string(tips.back()) == "custom");
  for (const plb::TipShape& t : plb::tip_shapes()) {
    INFO(t.name);
    CHECK(t.polygon.size() >= 6);
    CHECK(t.polygon.size() % 2 == 0);
  }
}

TEST_CASE("every procedural preset makes heights; the others are flat and image", "[names]") {
  for (const plb::PaperTexture& t : plb::paper_textures()) {
    INFO(t.name);
    if (t.source == plb::TextureSource::Image) continue;
    const auto h = plb::procedural_heights(t.name, 16, 8, 1);
    REQUIRE(h->size() == 128);
    for (float v : *h) CHECK((v >= 0.f && v <= 1.f));
  }
  CHECK(texts(plb::paper_preset_names()) == std::vector<std::string>{"smooth", "semi-rough", "rough"});
  CHECK(plb::name_index(plb::paper_texture_names(), "flat") == 0);
  CHECK_THROWS_WITH(plb::procedural_heights("wove", 4, 4, 1),
                    "unknown paper texture 'wove' (flat, smooth, semi-rough, rough or image)");
}

TEST_CASE("the stroke kinds are indexed by PlbStrokeKind; every type parses to its kind", "[names]") {
  const auto& kinds = plb::stroke_kinds();
  for (size_t i = 0; i < kinds.size(); ++i) CHECK(kinds[i].kind == int(i));
  for (const plb::StrokeKindSpec& k : kinds) {
    if (!k.type) continue;
    INFO(k.type);
    const bool mark = k.mark >= 0;
    if (!mark) {
      CHECK_FALSE(plb::parse_draw_item(std::string("{\"type\": \"") + k.type + "\", \"points\": [[0, 0], [9, 0]]}").is_mark);
      continue;
    }
    const plb::DrawItem item = plb::parse_draw_item(std::string("{\"type\": \"") + k.type + "\", \"path\": [[0, 0], [9, 0]]}");
    CHECK(item.is_mark);
    CHECK(int(item.mark.kind) == k.mark);
    CHECK(plb::mark_stroke_kind(item.mark.kind) == k.kind);
  }
  CHECK_THROWS_WITH(plb::parse_draw_item(std::string("{\"type\": \"stipple\"}")),
                    "item.type: 'stipple' is not stroke, hatching, zigzag or feathering");
}

TEST_CASE("the SVG layers are the tables' layer names", "[names]") {
  // one stroke of each kind, then one of each tool
  const auto& kinds = plb::stroke_kinds();
  const auto& tools = plb::tool_specs();
  const size_t n = kinds.size() + tools.size();
  std::vector<PlbDab> d(n);
  std::vector<PlbStroke> s(n);
  for (size_t i = 0; i < n; ++i) {
    d[i] = PlbDab{};
    d[i].x = 2.f + float(i), d[i].y = 4.f, d[i].pressure = 0.5f, d[i].width = 0.5f;
    d[i].tool = i < kinds.size() ? PLB_PENCIL : int32_t(i - kinds.size());
    std::strcpy(d[i].grade, "HB");
    s[i] = PlbStroke{};
    s[i].firstDab = i, s[i].dabCount = 1, s[i].step = -1, s[i].region = -1, s[i].edge = PLB_EDGE_CREASE;
    s[i].kind = i < kinds.size() ? kinds[i].kind : PLB_STROKE_LINE;
  }
  PlbSvgOptions o{};
  o.size = sizeof o;
  const std::string svg = plb::strokes_svg(plb::SvgPaper{32, 8, 150}, s.data(), n, d.data(), n, o);
  const auto has_layer = [&](const std::string& label) {
    return svg.find("inkscape:label=\"" + label + "\"") != std::string::npos;
  };
  for (const plb::StrokeKindSpec& k : kinds) {
    INFO(k.name);
    if (k.kind == PLB_STROKE_OUTLINE) CHECK(has_layer(std::string(k.layer) + ": crease"));
    else if (k.mark >= 0) CHECK(has_layer(std::string("marks: ") + k.layer));
    else CHECK(has_layer(k.layer));
  }
  for (const plb::ToolSpec& t : tools)
    if (t.layer) CHECK(has_layer(t.layer));
}

TEST_CASE("the edge kinds are the scene's EdgeKind, by value", "[names]") {
  const plb::NameList edges = plb::edge_kind_names();
  REQUIRE(edges.size() == size_t(plb::kEdgeKinds));
  for (int e = 0; e < plb::kEdgeKinds; ++e) CHECK(std::string(plb::edge_kind_name(plb::EdgeKind(e))) == edges[size_t(e)]);
  CHECK(std::string(plb::edge_kind_label(plb::kEdgeKinds)) == "edges");
}

TEST_CASE("grades and methods list their tables", "[names]") {
  const plb::NameList grades = plb::grade_names();
  REQUIRE(grades.size() == size_t(plb::kGradeCount));
  for (int i = 0; i < plb::kGradeCount; ++i) CHECK(plb::grade_index(grades[size_t(i)]) == i);
  const plb::NameList shading = plb::method_names<plb::ShadingMethod>();
  for (size_t i = 0; i < shading.size(); ++i) CHECK(plb::parse_method<plb::ShadingMethod>(shading[i]) == plb::ShadingMethod(i));
  CHECK_THROWS_WITH(plb::parse_method<plb::OutlineMethod>("wavy"),
                    "outline method 'wavy' is not uniform, accented, sketchy or none");
}
