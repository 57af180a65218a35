// `plumbago inspect`: how a drawing looks, measured (docs/look.md): specks, blurred tone and its
// percentiles, the error against a reference image, and the direction strokes show in windows.
#pragma once
#include <string>
#include <vector>

namespace plbcli {

struct InspectOptions {
  std::string image;
  std::string reference;             // empty: none
  std::vector<std::string> windows;  // "x,y,size"
};

// Reads "x,y,size"; throws std::invalid_argument with a message naming the option otherwise.
void parse_window(const std::string& w, int& x, int& y, int& size);

// Prints the measures on stdout; throws plumbago::ApiError or std::invalid_argument.
void run_inspect(const InspectOptions& o);

}  // namespace plbcli
