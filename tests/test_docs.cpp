// docs/parameters.md is the output of the parameter table; this keeps them equal, and holds each
// row to what the setters do: a range prints in its parameter's type and is the setters' range.
#include <catch2/catch.hpp>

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

std::string read_doc(const std::string& name) {
  std::ifstream f(std::string(PLB_SOURCE_DIR) + "/docs/" + name);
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

}  // namespace

TEST_CASE("docs/parameters.md matches the parameter table", "[docs]") {
  INFO("regenerate with: plumbago params -o docs/parameters.md");
  CHECK(read_doc("parameters.md") == std::string(plbGetParameterMarkdown()));
}

TEST_CASE("docs/parameters.md prints each range in its type, and it is the setters' range", "[docs]") {
  const std::vector<Row> rows = parameter_rows(read_doc("parameters.md"));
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
