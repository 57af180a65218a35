// Reading the command line's JSON files (stroke files) with the library's nesting limit
// (PLB_MAX_JSON_DEPTH: the items this file holds are read again by the library, which refuses
// deeper nesting too), so a hostile file is a clear error before anything deep is built, copied
// or printed.
#pragma once
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "plumbago/plumbago.hpp"

namespace plbcli {

// The largest JSON file read: the library's cap for scene files (PLB_MAX_JSON_FILE_BYTES).
constexpr size_t kMaxJsonFileBytes = PLB_MAX_JSON_FILE_BYTES;

inline nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::string text;
  try {
    text = plumbago::read_file(path, kMaxJsonFileBytes);  // a regular file, checked on its descriptor
  } catch (const std::exception& e) {
    throw std::runtime_error(what + ": " + e.what());
  }
  struct TooDeep {};
  try {
    return nlohmann::json::parse(text, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > PLB_MAX_JSON_DEPTH) throw TooDeep{};
      return true;
    });
  } catch (const TooDeep&) {
    throw std::runtime_error("'" + path + "' is nested more than " + std::to_string(PLB_MAX_JSON_DEPTH) + " deep");
  } catch (const nlohmann::json::exception& e) {  // parse errors and numbers beyond a double (1e400)
    throw std::runtime_error("'" + path + "' is not valid JSON: " + e.what());
  }
}

}  // namespace plbcli
