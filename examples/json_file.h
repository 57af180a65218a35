// Reading the command line's JSON files (stroke files) with the library's nesting limit, so a
// hostile file is a clear error before anything deep is built, copied or printed.
#pragma once
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace plbcli {

// The library's limit (lib/core/json_util.h, kMaxJsonDepth): the items this file holds are
// read again by the library, which refuses deeper nesting too.
constexpr int kMaxJsonDepth = 64;

inline nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + what + " '" + path + "'");
  struct TooDeep {};
  try {
    return nlohmann::json::parse(f, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > kMaxJsonDepth) throw TooDeep{};
      return true;
    });
  } catch (const TooDeep&) {
    throw std::runtime_error("'" + path + "' is nested more than " + std::to_string(kMaxJsonDepth) + " deep");
  } catch (const nlohmann::json::exception& e) {  // parse errors and numbers beyond a double (1e400)
    throw std::runtime_error("'" + path + "' is not valid JSON: " + e.what());
  }
}

}  // namespace plbcli
