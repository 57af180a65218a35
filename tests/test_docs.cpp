// docs/parameters.md is the output of the parameter table; this keeps them equal.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "plumbago/plumbago.h"

TEST_CASE("docs/parameters.md matches the parameter table", "[docs]") {
  std::ifstream f(std::string(PLB_SOURCE_DIR) + "/docs/parameters.md");
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  INFO("regenerate with: plumbago params -o docs/parameters.md");
  CHECK(ss.str() == std::string(plbGetParameterMarkdown()));
}
