// Visibility of a model (6.1.1): triangles projected and clipped at the near plane, a depth and
// face-id buffer, the visibility of points sampled along edges, and a shadow mask from a shadow
// map. Runs as kernels (cl/raster.cl) on an OpenCL device, or as the host reference.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "device/device.h"
#include "scene/mesh.h"
#include "scene/camera.h"

namespace plb {

// Depth of empty cells (no face): FLT_MAX-like, far behind everything.
constexpr float kFarDepth = 3.0e38f;

struct ScreenTriangles {
  std::vector<float> xyz;     // 9 per triangle: x, y (cells), z (1/depth in perspective, depth else)
  std::vector<int32_t> face;  // the original polygon
  size_t size() const { return face.size(); }
};
// Projects the mesh's triangles for the view, clipping them at the near plane (a triangle
// crossing it becomes one or two).
ScreenTriangles project_triangles(const Mesh& mesh, const View& view);

struct DepthBuffer {
  int width = 0, height = 0;
  std::vector<float> depth;    // kFarDepth where empty
  std::vector<int32_t> face;   // -1 where empty
};

// Shadow mask values.
enum ShadowValue : uint8_t { kLit = 0, kCastShadow = 1, kFacingAway = 2, kEmpty = 3 };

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

// Runs visibility on the device (kernels) or, for the reference device, on the host.
VisibilityResult compute_visibility(const Device& device, const VisibilityInput& in);
// The host reference in double precision.
VisibilityResult compute_visibility_host(const VisibilityInput& in);

}  // namespace plb
