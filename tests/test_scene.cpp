// The scene's declared fields, its method names and its tone chart cache.
#include <catch2/catch.hpp>

#include <cmath>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "support.h"
#include "core/errors.h"
#include "scene/fields.h"
#include "scene/methods.h"
#include "scene/scene_json.h"
#include "scene/tone_chart.h"

using plbtest::error_of;

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

// The rows of docs/scenes.md's tables, by section: {section, cells}.
std::vector<std::pair<std::string, std::vector<std::string>>> doc_rows() {
  std::ifstream f(std::string(PLB_SOURCE_DIR) + "/docs/scenes.md");
  REQUIRE(f.good());
  std::vector<std::pair<std::string, std::vector<std::string>>> rows;
  std::string line, section;
  while (std::getline(f, line)) {
    if (line.rfind("#", 0) == 0) section = trim(line.substr(line.find_first_not_of('#')));
    if (line.rfind("|", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string c;
    while (std::getline(ss, c, '|')) cells.push_back(trim(c));
    rows.push_back({section, cells});
  }
  return rows;
}

}  // namespace

TEST_CASE("docs/scenes.md documents every field of the field table", "[scene][docs]") {
  const auto rows = doc_rows();
  for (const plb::FieldSpec& s : plb::kFields) {
    const std::string name = std::string("`") + s.name + "`";
    const std::string def = std::isnan(s.def) ? "by method" : number_text(s.def);
    INFO("expected in section '" << s.group << "': | " << name << " | " << s.meaning << " | "
                                 << plb::range_text(s.id) << " | " << def << " |");
    bool found = false;
    for (const auto& r : rows) {
      if (r.second.size() < 4 || r.second[0] != name) continue;
      std::string section = r.first;
      for (char& ch : section) ch = char(std::tolower((unsigned char)ch));
      if (section != s.group) continue;
      found = true;
      CHECK(r.second[2] == plb::range_text(s.id));
      CHECK(r.second[3].rfind(def, 0) == 0);  // the default, perhaps followed by more words
    }
    CHECK(found);
  }
}

TEST_CASE("fields: ranges and the paper size range", "[scene][fields]") {
  CHECK(plb::kMinPaperSize == 16);
  CHECK(plb::kMaxPaperSize == 16384);
  CHECK(plb::range_text(plb::Field::PaperSize) == "0 or [16, 16384]");  // 0: the paper's cells
  CHECK(plb::range_text(plb::Field::PaperMm) == "[5, 2000]");
  CHECK(plb::range_text(plb::Field::PaperAspect) == "0 or [0.1, 10]");
  CHECK(plb::in_range(plb::Field::PaperAspect, 0));
  CHECK(!plb::in_range(plb::Field::PaperAspect, 0.05));
  CHECK(!plb::in_range(plb::Field::PressureScale, std::nan("")));
  // pressure_scale: the JSON reader's range holds for specs built in code too
  plb::StepSpec st;
  st.pressure_scale = 0.005;
  CHECK(error_of([&] { plb::apply_method_defaults(st); }) == PLB_ERROR_OUT_OF_RANGE);
  st.pressure_scale = 0.01;
  plb::apply_method_defaults(st);
}

TEST_CASE("method names: one table each for parsing, messages and printing", "[scene][methods]") {
  CHECK(plb::parse_method<plb::OutlineMethod>("sketchy") == plb::OutlineMethod::Sketchy);
  CHECK(std::string(plb::method_name(plb::ShadingMethod::Crosshatching)) == "crosshatching");
  CHECK(std::string(plb::method_name(plb::ChartApproach::Grades)) == "grades");
  for (int i = 0; i < 5; ++i) CHECK(plb::parse_method<plb::ShadingMethod>(plb::method_name(plb::ShadingMethod(i))) == plb::ShadingMethod(i));
  std::string msg;
  CHECK(error_of([] { plb::parse_method<plb::OutlineMethod>("dotted"); }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg == "outline method 'dotted' is not uniform, accented, sketchy or none");
  CHECK(error_of([] { plb::parse_scene(R"({"model": "x.obj", "steps": [{"shading": "wash"}]})", "."); }, &msg) ==
        PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg == "scene.steps[0]: shading method 'wash' is not mass, hatching, crosshatching, feathering or none");
  CHECK(error_of([] {
          plb::parse_scene(R"({"model": "x.obj", "steps": [{"outline": {"method": "accented", "accent": "cosine"}}]})", ".");
        }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg == "scene.steps[0]: outline accent 'cosine' is not lightness or sine");
  CHECK(error_of([] {
          plb::parse_scene(R"({"model": "x.obj", "steps": [{"shading": {"chart": {"approach": "many"}}}]})", ".");
        }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg == "scene.steps[0]: chart approach 'many' is not single or grades");
}

TEST_CASE("tone charts: the device's cache is bounded and returns the same chart again", "[scene][chart]") {
  auto dev = plb::Device::open("reference");  // a cache of its own
  plb::ParamSet paper("paper");
  paper.set_float("dpi", 100);
  const auto spec = [](int k) {
    plb::StepSpec st;
    st.shading.method = plb::ShadingMethod::Hatching;
    st.shading.spacing = 20;
    st.shading.chart.size = 3;
    st.shading.chart.max_passes = 1;
    st.shading.chart.pressure = 0.01 * (k + 1);  // distinct keys; a single chart ignores it
    plb::apply_method_defaults(st);
    return st.shading;
  };
  const size_t cap = dev->results().capacity();
  REQUIRE(cap == plb::Device::kResultCacheEntries);
  auto first = plb::tone_chart(dev, paper, spec(0));
  CHECK(plb::tone_chart(dev, paper, spec(0)) == first);
  for (size_t k = 1; k <= cap + 2; ++k) {
    plb::tone_chart(dev, paper, spec(int(k % 99)));
    CHECK(dev->results().size() <= cap);
  }
  CHECK(dev->results().size() == cap);
  CHECK(plb::tone_chart(dev, paper, spec(0)) != first);  // the first was dropped and built again
}

TEST_CASE("a chart whose pencils reach fewer values than asked is a shorter chart", "[scene][chart]") {
  // one grade, one pass: at most three distinct swatches (the grade at its pressure, and the two
  // lighter hands of the palette) for 11 entries asked; the chart's image has one swatch per
  // entry it holds (issue 12: the image loop read past the entries)
  auto dev = plb::Device::open("reference");
  plb::ParamSet paper("paper");
  paper.set_float("dpi", 100);
  plb::StepSpec st;
  st.shading.method = plb::ShadingMethod::Mass;
  st.shading.chart.approach = plb::ChartApproach::Grades;
  st.shading.chart.grades = {"HB"};
  st.shading.chart.size = 11;
  st.shading.chart.max_passes = 1;
  plb::apply_method_defaults(st);
  const auto chart = plb::tone_chart(dev, paper, st.shading);
  REQUIRE(chart->entries.size() >= 2);
  CHECK(chart->entries.size() < 11);
  CHECK(chart->image.size() == size_t(chart->swatch) * size_t(chart->swatch) * chart->entries.size());
  for (size_t i = 0; i + 1 < chart->entries.size(); ++i) CHECK(chart->entries[i].av < chart->entries[i + 1].av);
}

TEST_CASE("deeply nested scene JSON is a clear error, not a stack overflow (issue 12)", "[scene][hostile]") {
  // a scene whose camera holds objects nested n deep
  const auto nested = [](int n) {
    std::string s = "{\"model\": \"x.obj\", \"camera\": ";
    for (int i = 0; i < n; ++i) s += "{\"a\": ";
    s += "1" + std::string(size_t(n), '}') + "}";
    return s;
  };
  // before: 100,000 nested objects overflowed the stack (10,000 under ASan)
  std::string message;
  CHECK(error_of([&] { plb::parse_scene(nested(100000), "."); }, &message) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(message.find("nested more than 64 deep") != std::string::npos);
  // 60 deep is only a wrong field, found by the reader as before
  try {
    plb::parse_scene(nested(60), ".");
    FAIL("accepted an unknown camera field");
  } catch (const plb::Error& e) {
    CHECK(std::string(e.what()).find("nested") == std::string::npos);
  }
}

TEST_CASE("a number beyond a double is invalid JSON, not an internal error (fuzzing)", "[scene][hostile]") {
  // found by fuzz_scene (fuzz/crashes/scene/): the JSON reader threw its out_of_range exception,
  // which the C API reported as PLB_ERROR_UNKNOWN "internal error"
  std::string message;
  const auto parse = [] { plb::parse_scene(R"({"model": "cube.obj", "camera": {"elevation": 1e40025}})", "."); };
  CHECK(error_of(parse, &message) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(message.find("scene: not valid JSON") != std::string::npos);
  CHECK(message.find("1e40025") != std::string::npos);
}

TEST_CASE("scenes beyond the documented limits are refused before any work (issue 12)", "[scene][hostile]") {
  // before: 1,000 steps x repeat 100 ran for minutes
  plb::SceneSpec scene;
  scene.model = "none.obj";
  scene.steps.resize(10);
  for (auto& st : scene.steps) st.repeat = 100;
  std::string message;
  CHECK(error_of([&] { plb::validate_scene(scene); }, &message) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(message.find("1000 repetitions in all") != std::string::npos);
  scene.steps.resize(2);
  CHECK_NOTHROW(plb::validate_scene(scene));  // 200 repetitions
  // a model that is not a regular file: "/dev/zero" read one endless line
  CHECK(error_of([&] { plb::load_obj("/dev/zero"); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("not a regular file") != std::string::npos);
}

TEST_CASE("light.reflected: read, its range's ends accepted, outside it refused", "[scene]") {
  // the field added by issue 22 (docs/scenes.md, Light): [0, 1], default 0.4
  const auto with = [](const std::string& v) {
    return plb::parse_scene(R"({"model": "cube.obj", "light": {"reflected": )" + v + "}}", ".");
  };
  CHECK(plb::SceneSpec{}.light.reflected == 0.4);
  CHECK(with("0").light.reflected == 0);
  CHECK(with("1").light.reflected == 1);
  CHECK(with("0.25").light.reflected == 0.25);
  std::string message;
  CHECK(error_of([&] { with("1.5"); }, &message) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(message.find("light.reflected") != std::string::npos);
  CHECK(message.find("[0, 1]") != std::string::npos);
  CHECK(error_of([&] { with("-0.01"); }) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(error_of([&] { with("\"strong\""); }) == PLB_ERROR_INVALID_ARGUMENT);
  // specs built in code: the same range, NaN refused
  plb::SceneSpec scene;
  scene.model = "none.obj";
  scene.light.reflected = std::nan("");
  CHECK(error_of([&] { plb::validate_scene(scene); }) == PLB_ERROR_OUT_OF_RANGE);
  scene.light.reflected = 2;
  CHECK(error_of([&] { plb::validate_scene(scene); }) == PLB_ERROR_OUT_OF_RANGE);
  scene.light.reflected = 1;
  CHECK_NOTHROW(plb::validate_scene(scene));
}

TEST_CASE("a scene file's folder: a bare name is '.', a file at the root is '/'", "[scene]") {
  // before: "/x.json" gave "", so its model's relative path was taken from the current folder
  CHECK(plb::scene_folder("x.json") == ".");
  CHECK(plb::scene_folder("/x.json") == "/");
  CHECK(plb::scene_folder("a/b/x.json") == "a/b");
  CHECK(plb::scene_folder("/a/x.json") == "/a");
}
