// The kernel files of cl/, embedded at build time by cmake/EmbedCL.cmake.
#pragma once
#include <vector>

namespace plb {
struct ClSource {
  const char* name;
  const char* text;
};
// Returns the kernel files of cl/; programs pick theirs by name (context.h).
const std::vector<ClSource>& cl_sources();
}  // namespace plb
