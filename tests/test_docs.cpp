// docs/parameters.md is the output of the parameter table; this keeps them equal. The docs, the
// fuzz dictionaries and plumbago.h's enumerators name every name of the library's name sets
// (plbGetName), so that none of them drifts from the tables.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "plumbago/plumbago.h"

namespace {

std::string source_file(const std::string& path) {
  std::ifstream f(std::string(PLB_SOURCE_DIR) + "/" + path);
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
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
    const std::regex body("typedef enum " + std::string(e.type) + " \\{([^}]*)\\}");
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
