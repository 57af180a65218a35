// Helpers of the JSON readers (strokes, scenes): errors that name the element and checked numbers.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace plb {

// Throws PLB_ERROR_INVALID_ARGUMENT "where: what".
[[noreturn]] void json_bad(const std::string& where, const std::string& what);
// Returns a number in [lo, hi] (PLB_ERROR_OUT_OF_RANGE outside, NaN and infinities included).
double json_number(const nlohmann::json& j, const std::string& where, double lo, double hi);

}  // namespace plb
