// What a render did: counts, stage times and notices (the C API's PlbRenderReport).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "plumbago/plumbago.h"

// The one list of the report's fields, in PlbRenderReport's order (after its `size`):
// X(c_name, cxx_name, cxx_type, c_type, json_key, meaning). A json_key "a/b" nests b in
// object a. The struct below, the copies to and from PlbRenderReport and the JSON form are
// generated from it; tests/test_report_table.cpp checks plumbago.h, the Python Structure and
// docs/scenes.md against it.
#define PLB_RENDER_REPORT_FIELDS(X)                                                                  \
  X(width, width, int, int, "width", "paper width in cells")                                         \
  X(height, height, int, int, "height", "paper height in cells")                                     \
  X(faces, faces, size_t, uint64_t, "faces", "polygons of the model as read")                        \
  X(triangles, triangles, size_t, uint64_t, "triangles", "triangles of the model")                   \
  X(edges, edges, size_t, uint64_t, "edges", "edges of the model")                                   \
  X(visibleFaces, visible_faces, size_t, uint64_t, "visible_faces", "faces seen by the camera")      \
  X(regions, regions, size_t, uint64_t, "regions", "regions of coplanar faces")                      \
  X(visibleRegions, visible_regions, size_t, uint64_t, "visible_regions", "regions seen")            \
  X(visibleEdges, visible_edges, size_t, uint64_t, "visible_edges", "edges drawn as outline")        \
  X(segments, segments, size_t, uint64_t, "segments", "visible edge segments")                       \
  X(areas, areas, size_t, uint64_t, "areas", "shaded areas (regions and shadows)")                   \
  X(outlineDabs, outline_dabs, size_t, uint64_t, "outline_dabs", "dabs of the outline strokes")      \
  X(shadingDabs, shading_dabs, size_t, uint64_t, "shading_dabs", "dabs of the shading marks")        \
  X(visibilitySeconds, visibility_seconds, double, double, "seconds/visibility", "visibility time")  \
  X(chartSeconds, chart_seconds, double, double, "seconds/chart", "tone chart time")                 \
  X(outlineSeconds, outline_seconds, double, double, "seconds/outline", "outline time")              \
  X(shadingSeconds, shading_seconds, double, double, "seconds/shading", "shading time")              \
  X(totalSeconds, total_seconds, double, double, "seconds/total", "whole render time")               \
  X(notices, notices, std::vector<std::string>, const char*, "notices",                             \
    "what was ignored or repaired in the model, one per line")                                       \
  X(grains, grains, double, uint64_t, "grains", "grain updates of every dab applied")                \
  X(deviceBytes, device_bytes, size_t, uint64_t, "device_bytes", "memory the paper holds at the end")   \
  X(areaTones, area_tones, std::vector<AreaTone>, const PlbAreaTone*, "area_tones",                    \
    "per shaded area: region, shadow, cells, target and achieved mean tone")                           \
  X(areaToneCount, area_tone_count, size_t, uint64_t, "area_tone_count", "shaded areas in area_tones") \
  X(outlineStrokes, outline_strokes, size_t, uint64_t, "outline_strokes", "outline strokes drawn")    \
  X(shadingStrokes, shading_strokes, size_t, uint64_t, "shading_strokes", "strokes of the shading marks") \
  X(outputWidth, output_width, int, int, "output/width", "output image width in pixels")             \
  X(outputHeight, output_height, int, int, "output/height", "output image height in pixels")         \
  X(paperWidthMm, paper_width_mm, double, double, "paper/width_mm", "paper width in mm")             \
  X(paperHeightMm, paper_height_mm, double, double, "paper/height_mm", "paper height in mm")         \
  X(cellsPerMm, cells_per_mm, double, double, "paper/cells_per_mm", "paper cells (grains) per mm")   \
  X(outputPixelsPerMm, output_pixels_per_mm, double, double, "output/pixels_per_mm", "output pixels per mm of paper") \
  X(chartsBuilt, charts_built, size_t, uint64_t, "charts/built", "tone value charts simulated by this render")         \
  X(chartsFromDisk, charts_from_disk, size_t, uint64_t, "charts/from_disk", "tone value charts read from the disk cache") \
  X(programsBuilt, programs_built, size_t, uint64_t, "programs/built", "OpenCL programs built by this render")          \
  X(buildSeconds, build_seconds, double, double, "seconds/build", "wall time of those builds, summed (beside the stages)")

namespace plb {

// One shaded area's tones (PlbAreaTone).
struct AreaTone {
  int region = 0;
  bool shadow = false;
  size_t cells = 0;
  double target = 1, achieved = 1;
};

// What a C report points into: its notices and its area tones.
struct ReportBuffers {
  std::string notices;
  std::vector<PlbAreaTone> areas;
};

struct RenderReport {
#define PLB_REPORT_MEMBER(c, cxx, cxx_type, c_type, json, meaning) cxx_type cxx{};
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_MEMBER)
#undef PLB_REPORT_MEMBER
};

// The size of PlbRenderReport in 0.1.0 (before outlineStrokes): reports of that size are filled
// up to it.
constexpr size_t kReportSize010 = offsetof(PlbRenderReport, outlineStrokes);

// The report as JSON (keys from the table), indented by `indent` (< 0: one line).
std::string report_json(const RenderReport& r, int indent = 2);
// Fills a caller's PlbRenderReport (its size is kept); notices and areaTones point into `buffers`.
void export_report(const RenderReport& r, PlbRenderReport& out, ReportBuffers& buffers);
// The reverse: a report from a PlbRenderReport (notices split at newlines).
RenderReport import_report(const PlbRenderReport& in);

}  // namespace plb
