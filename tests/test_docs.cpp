// docs/parameters.md is the output of the parameter table; this keeps them equal, and holds each
// row to what the setters do: a range prints in its parameter's type and is the setters' range.
// The docs, the fuzz dictionaries and plumbago.h's enumerators name every name of the library's
// name sets (plbGetName), so that none of them drifts from the tables.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "model/params.h"
#include "plumbago/plumbago.h"

namespace {

std::string source_file(const std::string& path) {
  std::ifstream f(std::string(PLB_SOURCE_DIR) + "/" + path);
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// One row of a parameter table: the object (its section) and the cells.
struct Row {
  std::string object, name, type, range, def;
};

std::vector<Row> parameter_rows(const std::string& doc) {
  std::vector<Row> rows;
  std::istringstream in(doc);
  std::string line, object;
  const std::regex row(R"(^\| `([A-Za-z_]+)` \| ([a-z]+) \| (.*) \| (.*) \| .* \|$)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) object = line.substr(3);
    if (std::regex_match(line, m, row)) rows.push_back({object, m[1], m[2], m[3], m[4]});
  }
  return rows;
}

// A bound or default as a number, only when written in its type: an int as an integer, a float
// as a decimal without trailing zeros (16, 0.25; never 16.000000 or 2.14748e+09's six digits).
double parse_number(const std::string& text, bool integer) {
  static const std::regex int_form(R"(-?[0-9]+)");
  static const std::regex float_form(R"(-?[0-9]+(\.[0-9]*[1-9])?)");
  INFO("'" << text << "' as " << (integer ? "an int" : "a float"));
  REQUIRE(std::regex_match(text, integer ? int_form : float_form));
  return std::stod(text);
}

bool accepted(const std::function<void()>& set) {
  try {
    set();
    return true;
  } catch (const plb::Error&) {
    return false;
  }
}

void check_numbers(const Row& r) {
  const bool integer = r.type == "int";
  const std::regex form(R"((.+) \.\. (.+))");
  std::smatch m;
  REQUIRE(std::regex_match(r.range, m, form));
  const double lo = parse_number(m[1], integer), hi = parse_number(m[2], integer);
  plb::ParamSet s(r.object.c_str());
  CHECK(s.get_number(r.name) == parse_number(r.def, integer));
  if (integer) {
    const auto lo_i = (long long)lo, hi_i = (long long)hi;
    CHECK(accepted([&] { s.set_int(r.name, lo_i); }));
    CHECK(accepted([&] { s.set_int(r.name, hi_i); }));
    CHECK_FALSE(accepted([&] { s.set_int(r.name, lo_i - 1); }));
    CHECK_FALSE(accepted([&] { s.set_int(r.name, hi_i + 1); }));
    CHECK_FALSE(accepted([&] { s.set_float(r.name, lo + 0.5); }));  // an integer
  } else {
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(accepted([&] { s.set_float(r.name, lo); }));
    CHECK(accepted([&] { s.set_float(r.name, hi); }));
    CHECK_FALSE(accepted([&] { s.set_float(r.name, std::nextafter(lo, -inf)); }));
    CHECK_FALSE(accepted([&] { s.set_float(r.name, std::nextafter(hi, inf)); }));
  }
}

void check_floats(const Row& r) {
  const std::regex form(R"(([0-9]+) to ([0-9]+) values in (.+) \.\. (.+))");
  std::smatch m;
  REQUIRE(std::regex_match(r.range, m, form));
  const size_t most = std::stoul(m[2]);
  const float lo = float(parse_number(m[3], false)), hi = float(parse_number(m[4], false));
  const float inf = std::numeric_limits<float>::infinity();
  plb::ParamSet s(r.object.c_str());
  CHECK(r.def == "empty");
  CHECK(s.get_floats(r.name).empty());
  CHECK(accepted([&] { s.set_floats(r.name, std::vector<float>(most, lo)); }));
  CHECK(accepted([&] { s.set_floats(r.name, std::vector<float>(most, hi)); }));
  CHECK_FALSE(accepted([&] { s.set_floats(r.name, std::vector<float>(most + 1, hi)); }));
  CHECK_FALSE(accepted([&] { s.set_floats(r.name, std::vector<float>(most, std::nextafter(lo, -inf))); }));
  CHECK_FALSE(accepted([&] { s.set_floats(r.name, std::vector<float>(most, std::nextafter(hi, inf))); }));
}

// A string's range: "any path", or its values by ", ", each literal or "prefix:K (K = a..b)".
void check_strings(const Row& r) {
  plb::ParamSet s(r.object.c_str());
  CHECK(s.get_string(r.name) == (r.def == "\"\"" ? "" : r.def));
  const auto set = [&](const std::string& v) { return accepted([&] { s.set_string(r.name, v); }); };
  if (r.range == "any path") {
    CHECK(set("some folder/a file.png"));
    return;
  }
  const std::regex pattern(R"(([a-z_]+:)K \(K = ([0-9]+)\.\.([0-9]+)\))");
  std::smatch m;
  size_t at = 0;
  while (at <= r.range.size()) {
    size_t end = r.range.find(", ", at);
    if (end == std::string::npos) end = r.range.size();
    const std::string v = r.range.substr(at, end - at);
    INFO("value '" << v << "'");
    if (std::regex_match(v, m, pattern)) {
      const int a = std::stoi(m[2]), b = std::stoi(m[3]);
      CHECK(set(m[1].str() + std::to_string(a)));
      CHECK(set(m[1].str() + std::to_string(b)));
      CHECK_FALSE(set(m[1].str() + std::to_string(a - 1)));
      CHECK_FALSE(set(m[1].str() + std::to_string(b + 1)));
    } else {
      CHECK(set(v));
    }
    at = end + 2;
  }
  CHECK_FALSE(set("no such value"));
}


std::vector<std::string> names(PlbNameSet set) {
  const int n = plbGetNameCount(set);
  REQUIRE(n > 0);
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) {
    const char* name = plbGetName(set, i);
    REQUIRE(name != nullptr);
    out.push_back(name);
  }
  return out;
}

// Whether the text names `name` as code (`name`) or as a JSON string ("name").
bool names_it(const std::string& text, const std::string& name) {
  return text.find("`" + name + "`") != std::string::npos || text.find("\"" + name + "\"") != std::string::npos;
}

}  // namespace

TEST_CASE("docs/parameters.md matches the parameter table", "[docs]") {
  INFO("regenerate with: plumbago params -o docs/parameters.md");
  CHECK(source_file("docs/parameters.md") == std::string(plbGetParameterMarkdown()));
}

TEST_CASE("docs/parameters.md prints each range in its type, and it is the setters' range", "[docs]") {
  const std::vector<Row> rows = parameter_rows(source_file("docs/parameters.md"));
  REQUIRE(rows.size() == plb::param_table().size());
  for (const Row& r : rows) {
    INFO(r.object << " parameter " << r.name << ": | " << r.type << " | " << r.range << " | " << r.def << " |");
    if (r.type == "int" || r.type == "float")
      check_numbers(r);
    else if (r.type == "floats")
      check_floats(r);
    else if (r.type == "string")
      check_strings(r);
    else
      FAIL("unknown type " << r.type);
  }
}

TEST_CASE("name sets: counts, names and refusals", "[docs][names]") {
  CHECK(plbGetNameCount(PlbNameSet(-1)) == -1);
  CHECK(plbGetDeviceError(nullptr, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbGetNameCount(PlbNameSet(PLB_NAMES_CHART_APPROACH + 1)) == -1);
  CHECK(plbGetDeviceError(nullptr, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  const int n = plbGetNameCount(PLB_NAMES_TOOL);
  CHECK(plbGetName(PLB_NAMES_TOOL, n) == nullptr);
  CHECK(plbGetDeviceError(nullptr, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbGetName(PLB_NAMES_TOOL, -1) == nullptr);
  CHECK(plbGetDeviceError(nullptr, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  // the enum-valued sets are indexed by their enumerators
  CHECK(std::string(plbGetName(PLB_NAMES_TOOL, PLB_STUMP)) == "stump");
  CHECK(std::string(plbGetName(PLB_NAMES_STROKE_KIND, PLB_STROKE_ZIGZAG)) == "zigzag");
  CHECK(std::string(plbGetName(PLB_NAMES_EDGE_KIND, PLB_EDGE_SHADOW)) == "shadow");
  // the parameter choices are the same lists
  const std::string md = plbGetParameterMarkdown();
  for (PlbNameSet set : {PLB_NAMES_PAPER_TEXTURE, PLB_NAMES_TOOL, PLB_NAMES_TIP, PLB_NAMES_GRADE}) {
    std::string joined;
    for (const std::string& name : names(set)) joined += (joined.empty() ? "" : ", ") + name;
    INFO(joined);
    CHECK(md.find("| " + joined + " |") != std::string::npos);
  }
}

// plumbago.h's PlbTool, PlbStrokeKind and PlbEdgeKind have one enumerator per name, valued by
// its index: PLB_<prefix><NAME> = index.
TEST_CASE("plumbago.h's enumerators are the name sets' rows", "[docs][names]") {
  const std::string header = source_file("include/plumbago/plumbago.h");
  struct Enum {
    const char* type;
    const char* prefix;
    PlbNameSet set;
  };
  for (const Enum& e : {Enum{"PlbTool", "PLB_", PLB_NAMES_TOOL}, Enum{"PlbStrokeKind", "PLB_STROKE_", PLB_NAMES_STROKE_KIND},
                        Enum{"PlbEdgeKind", "PLB_EDGE_", PLB_NAMES_EDGE_KIND}}) {
    const std::regex body("typedef enum " + std::string(e.type) + "[^{]*\\{([^}]*)\\}");  // PLB_ENUM_TYPE between
    std::smatch m;
    REQUIRE(std::regex_search(header, m, body));
    const std::string text = m[1].str();
    std::vector<std::string> enumerators;
    const std::regex item(std::string(e.prefix) + "([A-Z_]+) = ([0-9]+)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator(); ++it) {
      INFO(e.type << " " << (*it)[1].str());
      REQUIRE(std::stoi((*it)[2].str()) == int(enumerators.size()));
      enumerators.push_back((*it)[1].str());
    }
    std::vector<std::string> expected;
    for (std::string name : names(e.set)) {
      for (char& c : name) c = c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
      expected.push_back(name);
    }
    INFO(e.type);
    CHECK(enumerators == expected);
  }
}

TEST_CASE("the docs name every name of the sets they document", "[docs][names]") {
  struct Doc {
    const char* path;
    std::vector<PlbNameSet> sets;
  };
  const Doc docs[] = {
      {"docs/strokes.md", {PLB_NAMES_STROKE_TYPE, PLB_NAMES_TOOL}},
      {"docs/scenes.md",
       {PLB_NAMES_OUTLINE_METHOD, PLB_NAMES_OUTLINE_ACCENT, PLB_NAMES_SHADING_METHOD, PLB_NAMES_CHART_APPROACH,
        PLB_NAMES_EDGE_KIND}},
      {"docs/model.md", {PLB_NAMES_PAPER_PRESET}},
  };
  for (const Doc& d : docs) {
    const std::string text = source_file(d.path);
    for (PlbNameSet set : d.sets)
      for (const std::string& name : names(set)) {
        INFO(d.path << " does not name `" << name << "` (set " << int(set) << ")");
        CHECK(names_it(text, name));
      }
  }
}

// The fuzzers' dictionaries hold every name their input reads, so that no value goes unfuzzed.
TEST_CASE("the fuzz dictionaries hold every name their inputs read", "[docs][names]") {
  struct Dict {
    const char* path;
    std::vector<PlbNameSet> sets;
  };
  const Dict dicts[] = {
      {"fuzz/dict/strokes.dict", {PLB_NAMES_STROKE_TYPE, PLB_NAMES_TOOL, PLB_NAMES_TIP, PLB_NAMES_PAPER_TEXTURE}},
      {"fuzz/dict/scene.dict",
       {PLB_NAMES_PAPER_TEXTURE, PLB_NAMES_TIP, PLB_NAMES_EDGE_KIND, PLB_NAMES_OUTLINE_METHOD, PLB_NAMES_OUTLINE_ACCENT,
        PLB_NAMES_SHADING_METHOD, PLB_NAMES_CHART_APPROACH}},
  };
  for (const Dict& d : dicts) {
    std::istringstream in(source_file(d.path));
    std::vector<std::string> entries;
    for (std::string line; std::getline(in, line);) entries.push_back(line);
    for (PlbNameSet set : d.sets)
      for (const std::string& name : names(set)) {
        INFO(d.path << " lacks \"" << name << "\" (set " << int(set) << ")");
        CHECK(std::find(entries.begin(), entries.end(), "\"" + name + "\"") != entries.end());
      }
  }
  // fuzz_capi's pools of string values, the valid names among invalid ones
  const std::string capi = source_file("fuzz/fuzz_capi.cpp");
  for (PlbNameSet set : {PLB_NAMES_TOOL, PLB_NAMES_TIP, PLB_NAMES_PAPER_TEXTURE})
    for (const std::string& name : names(set)) {
      INFO("fuzz/fuzz_capi.cpp's string pools lack \"" << name << "\"");
      CHECK(names_it(capi, name));
    }
}
