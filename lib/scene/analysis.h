// What the camera sees (6.1): regions of merged coplanar faces or smooth surfaces, classified
// edges and their visible segments, shadows, and the shaded areas with their target tones.
#pragma once
#include <cstdint>
#include <vector>

#include "device/device.h"
#include "scene/camera.h"
#include "scene/mesh.h"
#include "scene/spec.h"
#include "scene/visibility.h"

namespace plb {

struct VisibleSegment {
  Vec2 a, b;          // paper cells
  double ea = 1, eb = 1;  // lightness at the ends (interpolated vertex lightness)
  EdgeKind kind;
  int edge = -1;      // index into Mesh::edges (-1 for shadow outlines)
};

// The cells of one region (merged coplanar faces, or a smooth surface: faces joined across
// edges below the crease angle or with shared normals in the file), lit or in shadow, with
// their target tone. A smooth region is one area: its cells facing away from the light and in
// cast shadow are in it, their lighting falling continuously to the ambient.
struct ShadedArea {
  int region = 0;
  bool shadow = false;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box of the cells, half-open
  std::vector<uint8_t> mask;           // (x1 - x0) * (y1 - y0), 1 = in the area
  size_t cells = 0;
  Vec2 centre;                          // mean of the cells' centres
  Vec2 direction;                       // shading direction: the projected normal (unit)
  double target = 1;                    // target lighting (Phong): the mean over the cells
  double darkest = 1;                   // the lowest lighting of a cell (= target when flat)
  // Per cell of the mask, the lighting of a smooth region (Phong of the normal interpolated
  // from the vertex normals, Gouraud-like; the ambient in cast shadow); empty for flat regions.
  std::vector<float> lighting;
};

struct SceneAnalysis {
  View view;
  VisibilityResult vis;
  std::vector<int> region_of_face;   // -1 for degenerate faces
  int regions = 0;
  std::vector<uint8_t> smooth_region;  // per region: faces joined across smooth (non-coplanar) edges
  std::vector<EdgeKind> edge_kind;   // per Mesh::edges entry
  std::vector<VisibleSegment> segments;  // visible parts of edges, then shadow outlines
  std::vector<ShadedArea> areas;
  size_t visible_faces = 0, visible_regions = 0, visible_edges = 0;
  std::vector<double> face_tone;     // lit Phong value per face
  double seconds = 0;
};

struct AnalysisOptions {
  double crease_angle = 30, coplanar_angle = 1;
  bool shadows = true;
};

// Finds what the view sees: regions, classified edges and their visible segments, shadows and
// the shaded areas with target tones. Visibility runs on the device.
SceneAnalysis analyse_scene(const Device& device, const Mesh& mesh, const View& view,
                            const LightSpec& light, const AnalysisOptions& opt);

}  // namespace plb
