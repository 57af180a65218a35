// The render report's table (lib/scene/report.h) against its other forms: the public C struct
// (types, order, offsets, size), the Python ctypes Structure (python/plumbago/_lib.py), and
// the JSON form.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "scene/report.h"

namespace {

// The text of a file of the source tree (path from its root); the test stops when it cannot be
// read.
std::string source_text(const std::string& path) {
  std::ifstream in(PLB_SOURCE_DIR + path);
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Field {
  std::string c_name, json_key;
  size_t offset, size, align;
  std::string ctype;  // the ctypes type the Python module must use
};

template <class T>
std::string ctypes_name() {
  if (std::is_same_v<T, int>) return "c_int";
  if (std::is_same_v<T, uint64_t>) return "c_uint64";
  if (std::is_same_v<T, double>) return "c_double";
  if (std::is_same_v<T, const char*>) return "c_char_p";
  if (std::is_same_v<T, const PlbAreaTone*>) return "POINTER(AreaTone)";
  return "?";
}

// Every field of the table, with where plumbago.h put it.
std::vector<Field> table() {
  std::vector<Field> f;
#define PLB_REPORT_ROW(c, cxx, cxx_type, c_type, json, meaning)                                       \
  static_assert(std::is_same_v<decltype(PlbRenderReport::c), c_type>, "PlbRenderReport." #c " type"); \
  f.push_back({#c, json, offsetof(PlbRenderReport, c), sizeof(c_type), alignof(c_type), ctypes_name<c_type>()});
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_ROW)
#undef PLB_REPORT_ROW
  return f;
}

}  // namespace

TEST_CASE("PlbRenderReport is the table's fields in order, after size, with nothing else") {
  size_t at = sizeof(size_t);  // the struct opens with its size
  size_t align = alignof(size_t);
  for (const Field& f : table()) {
    at = (at + f.align - 1) / f.align * f.align;
    INFO(f.c_name);
    CHECK(f.offset == at);
    at += f.size;
    align = std::max(align, f.align);
  }
  at = (at + align - 1) / align * align;
  CHECK(sizeof(PlbRenderReport) == at);
}

TEST_CASE("the Python RenderReport Structure lists the table's fields") {
  const std::string text = source_text("/python/plumbago/_lib.py");
  const size_t cls = text.find("class RenderReport(ctypes.Structure):");
  REQUIRE(cls != std::string::npos);
  const size_t open = text.find("_fields_ = [", cls);
  const size_t close = text.find("\n    ]", open);
  REQUIRE(close != std::string::npos);
  const std::string list = text.substr(open, close - open);
  std::vector<std::pair<std::string, std::string>> py;
  const std::regex row(R"re(\("(\w+)", ctypes\.(\w+|POINTER\(\w+\))\))re");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), row); it != std::sregex_iterator(); ++it)
    py.emplace_back((*it)[1], (*it)[2]);
  std::vector<std::pair<std::string, std::string>> want = {{"size", "c_size_t"}};
  for (const Field& f : table()) want.emplace_back(f.c_name, f.ctype);
  CHECK(py == want);
}

TEST_CASE("the JSON form has every key of the table and survives the C struct") {
  plb::RenderReport r;
  r.width = 3, r.visible_edges = 7, r.total_seconds = 1.5, r.device_bytes = 9;
  r.notices = {"one", "two"};
  r.area_tones = {{3, false, 120, 0.5, 0.52}, {3, true, 40, 0.3, 0.29}};
  r.area_tone_count = 2;
  PlbRenderReport c{};
  c.size = sizeof c;
  plb::ReportBuffers buffers;
  plb::export_report(r, c, buffers);
  CHECK(c.size == sizeof c);
  CHECK(std::string(c.notices) == "one\ntwo\n");
  REQUIRE(c.areaToneCount == 2);
  CHECK(c.areaTones[1].region == 3);
  CHECK(c.areaTones[1].shadow == 1);
  CHECK(c.areaTones[1].cells == 40);
  CHECK(c.areaTones[0].achieved == 0.52);
  CHECK(plb::report_json(plb::import_report(c)) == plb::report_json(r));
  const auto j = nlohmann::json::parse(plb::report_json(r));
  for (const Field& f : table()) {
    INFO(f.json_key);
    const size_t slash = f.json_key.find('/');
    if (slash == std::string::npos) CHECK(j.contains(f.json_key));
    else CHECK(j.at(f.json_key.substr(0, slash)).contains(f.json_key.substr(slash + 1)));
  }
  CHECK(j["visible_edges"] == 7);
  CHECK(j["seconds"]["total"] == 1.5);
  CHECK(j["area_tones"].size() == 2);
  CHECK(j["area_tones"][1]["shadow"] == true);
  CHECK(j["area_tones"][0]["target"] == 0.5);
}

TEST_CASE("docs/scenes.md lists every key of the report with the table's meaning") {
  const std::string text = source_text("/docs/scenes.md");
#define PLB_REPORT_DOC(c, cxx, cxx_type, c_type, json, meaning) \
  CHECK(text.find(std::string("| `") + json + "` | " + meaning + " |") != std::string::npos);
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_DOC)
#undef PLB_REPORT_DOC
}
