// What a render did: counts, stage times and notices (the C API's PlbRenderReport).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace plb {

struct RenderReport {
  size_t faces = 0, triangles = 0, edges = 0;
  size_t visible_faces = 0, regions = 0, visible_regions = 0, visible_edges = 0, segments = 0, areas = 0;
  size_t outline_dabs = 0, shading_dabs = 0;
  double visibility_seconds = 0, chart_seconds = 0, outline_seconds = 0, shading_seconds = 0, total_seconds = 0;
  int width = 0, height = 0;
  double grains = 0;        // grain updates of every dab applied
  size_t device_bytes = 0;  // the paper's memory at the end
  std::vector<std::string> notices;
};

}  // namespace plb
