// Polygonal models for the 3D renderer (chapter 6): the original polygons of an OBJ file, welded
// vertices, triangles cut from the polygons (concave ones included), and the model's edges with
// the polygons on either side.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace plb {

// The largest OBJ file read (bytes): about 10 million faces of text.
constexpr uintmax_t kMaxModelBytes = uintmax_t(1) << 30;

// One original polygon of the model.
struct Face {
  std::vector<int> v;   // welded vertex indices, in the file's order
  Vec3 normal;          // unit Newell normal (zero for a degenerate polygon)
  double offset = 0;    // plane: dot(normal, p) = offset
  double area = 0;
  int material = -1;
  std::vector<Vec3> vn; // the file's vertex normals, one per vertex (empty: none in the file)
};

// An edge of the original polygons (triangulation diagonals are not edges).
struct Edge {
  int a = 0, b = 0;        // welded vertices, a < b
  std::vector<int> faces;  // non-degenerate polygons using it
};

struct Triangle {
  std::array<int, 3> v;
  int face;  // the polygon it was cut from
};

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Face> faces;
  std::vector<Triangle> triangles;
  std::vector<Edge> edges;
  std::vector<std::string> notices;  // what was ignored or repaired, for the user
  Vec3 lo, hi;                        // bounding box of the positions used by faces
  // Welds vertices, computes face planes, triangulates and builds the edges. Called by the
  // loaders; call it after filling positions and faces by hand. Throws PLB_ERROR_OUT_OF_RANGE
  // for NaN or infinite coordinates or a model too large to project, INVALID_ARGUMENT when no
  // face with area remains.
  void finish();
};

// Reads an OBJ file (its MTL files are optional). Indices are range-checked, face vertex counts
// must add up; points and lines are ignored with a notice. Throws PLB_ERROR_IO for a missing or
// unreadable file and PLB_ERROR_INVALID_ARGUMENT for a malformed one, naming the file.
Mesh load_obj(const std::string& path);

// Writes positions and polygons as OBJ (used by the demo model generator).
void write_obj(const std::string& path, const std::vector<Vec3>& positions,
               const std::vector<std::vector<int>>& polygons, const std::string& comment);

// Cuts a simple polygon (possibly concave) into triangles by ear clipping in its plane; returns
// indices into `poly` (3 per triangle). A polygon that is not simple still gives n - 2 triangles.
std::vector<int> triangulate_polygon(const std::vector<Vec3>& poly, Vec3 normal);

}  // namespace plb
