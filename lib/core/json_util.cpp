#include "core/json_util.h"

#include <cmath>

#include "core/errors.h"
#include "core/number_text.h"

namespace plb {

void json_bad(const std::string& where, const std::string& what) {
  fail(PLB_ERROR_INVALID_ARGUMENT, where + ": " + what);
}

double json_number(const nlohmann::json& j, const std::string& where, double lo, double hi) {
  if (!j.is_number()) json_bad(where, "expected a number");
  double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(PLB_ERROR_OUT_OF_RANGE, where + ": " + number_text(v) + " is outside [" + number_text(lo) + ", " +
                                     number_text(hi) + "]");
  return v;
}

}  // namespace plb

namespace plb {

nlohmann::json parse_json(const std::string& text, const std::string& what) {
  struct TooDeep {};
  try {
    return nlohmann::json::parse(text, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > kMaxJsonDepth) throw TooDeep{};
      return true;
    });
  } catch (const TooDeep&) {
    fail(PLB_ERROR_INVALID_ARGUMENT, what + ": nested more than " + std::to_string(kMaxJsonDepth) + " deep");
  } catch (const nlohmann::json::exception& e) {
    // parse errors, and numbers beyond a double (1e400: out_of_range.406)
    fail(PLB_ERROR_INVALID_ARGUMENT, what + ": not valid JSON: " + e.what());
  }
}

}  // namespace plb
