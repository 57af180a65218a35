// Visibility of a model (6.1.1), the device's part: a depth and face-id buffer of projected
// triangles, the visibility of points sampled along edges, and a shadow mask from a shadow map.
// Each back end runs it (cl/raster.cl on OpenCL, lib/device/reference/ on the host).
#pragma once
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/projection.h"
#include "cl/shared.h"

namespace plb {

// Depth of empty cells (no face): FLT_MAX-like, far behind everything.
constexpr float kFarDepth = PLB_FAR_DEPTH;

struct ScreenTriangles {
  std::vector<float> xyz;     // PLB_TRIANGLE_FLOATS per triangle: x, y (cells), z (1/depth in perspective, depth else)
  std::vector<int32_t> face;  // the original polygon
  size_t size() const { return face.size(); }
};

struct DepthBuffer {
  int width = 0, height = 0;
  std::vector<float> depth;    // kFarDepth where empty
  std::vector<int32_t> face;   // -1 where empty
};

// Shadow mask values.
enum ShadowValue : uint8_t {
  kLit = PLB_SHADOW_LIT,
  kCastShadow = PLB_SHADOW_CAST,
  kFacingAway = PLB_SHADOW_FACING_AWAY,
  kEmpty = PLB_SHADOW_EMPTY
};

struct VisibilityInput {
  View view;
  ScreenTriangles tris;
  std::vector<float> samples;  // 3 per edge sample: x, y (cells), depth
  std::vector<int32_t> sample_edge;  // per sample: its edge
  std::vector<int32_t> edge_faces;   // 2 per edge: the faces on either side (-1: none)
  float edge_tol = 0;          // depth tolerance of the edge test (world units)
  bool shadows = false;
  View light;                  // the shadow map's view
  ScreenTriangles light_tris;
  Vec3 to_light;
  std::vector<float> normals;  // 3 per face (unit; either orientation)
  float shadow_bias = 0;       // absolute depth bias of the shadow test
};

struct VisibilityResult {
  DepthBuffer buf;
  std::vector<uint8_t> sample_visible;  // per sample
  std::vector<uint8_t> shadow;          // per cell, ShadowValue (all kLit without shadows)
};


// Shared by the back ends.
struct Tiles {
  int tiles_x = 0, tiles_y = 0;
  std::vector<int32_t> start, tris;
};
// Lists, for each PLB_TILE square tile, the triangles whose bounding box meets it (in order).
Tiles bin(const ScreenTriangles& t, int width, int height);
// The PLB_SP_COUNT numbers of plb_shadow's p (cl/shared.h).
std::vector<float> shadow_params(const VisibilityInput& in);
// The shadow mask without shadows: kLit on faces, kEmpty elsewhere.
std::vector<uint8_t> unshadowed_mask(const DepthBuffer& buf);

}  // namespace plb
