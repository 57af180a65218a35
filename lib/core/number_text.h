// Numbers as messages and docs print them: an integral value without a decimal point (16, not
// 16.000000; 2147483647, not 2.14748e+09), any other with the digits it needs, up to 15
// significant (0.25, 89.9, 1e+30).
#pragma once
#include <cstdio>
#include <string>

namespace plb {

inline std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", v);
  return b;
}

}  // namespace plb
