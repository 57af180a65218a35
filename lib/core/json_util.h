// Helpers of the JSON readers (strokes, scenes): errors that name the element and checked numbers.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "plumbago/plumbago.h"

namespace plb {

// The deepest nesting the readers accept (PLB_MAX_JSON_DEPTH, the C API's): far beyond any scene
// or stroke file (they nest 4 to 6 deep), and far below what would exhaust the stack when the
// document is copied or printed.
constexpr int kMaxJsonDepth = PLB_MAX_JSON_DEPTH;
// Parses JSON text; PLB_ERROR_INVALID_ARGUMENT "what: not valid JSON: ..." or "what: nested more
// than 64 deep", the latter found while parsing, before any deep structure is built.
nlohmann::json parse_json(const std::string& text, const std::string& what);

// Throws PLB_ERROR_INVALID_ARGUMENT "where: what".
[[noreturn]] void json_bad(const std::string& where, const std::string& what);
// Returns a number in [lo, hi] (PLB_ERROR_OUT_OF_RANGE outside, NaN and infinities included).
double json_number(const nlohmann::json& j, const std::string& where, double lo, double hi);

}  // namespace plb
