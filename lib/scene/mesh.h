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

// One original polygon of the model. A polygon with a hole is written as one outline joined to
// the hole by a slit (along a bridge and back): it visits the bridge's ends twice, and the slit's
// sides are not edges.
struct Face {
  std::vector<int> v;   // welded vertex indices, in the file's order
  Vec3 normal;          // unit Newell normal (zero for a degenerate polygon)
  double offset = 0;    // plane: dot(normal, p) = offset
  double area = 0;
  int material = -1;    // index into Mesh::materials (-1: none named)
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
  std::vector<std::string> materials; // the file's material names (usemtl), for Face::material
  std::vector<std::string> notices;  // what was ignored or repaired, for the user
  Vec3 lo, hi;                        // bounding box of the positions used by faces
  // Welds vertices, computes face planes, triangulates and builds the edges. Called by the
  // loaders; call it after filling positions and faces by hand. Throws PLB_ERROR_OUT_OF_RANGE
  // for NaN or infinite coordinates or a model too large to project, INVALID_ARGUMENT when no
  // face with area remains.
  void finish();
};

// The model's axis that points up: the model is turned so that it becomes +y (the renderer's up)
// before the camera sees it. Auto: automatic_up.
enum class UpAxis : int { X = 0, Y = 1, Z = 2, Auto = 3 };
const char* up_axis_name(UpAxis a);
// "x", "y", "z" or "auto"; anything else is PLB_ERROR_INVALID_ARGUMENT.
UpAxis parse_up_axis(const std::string& name);
// The up axis of a model as made (before finish): the axis whose coordinate plane through 0 the
// model's bounding box stands on, when it stands on exactly one of x = 0, y = 0, z = 0 (within
// 1e-6 of its diagonal), as modellers export objects standing on the ground; else y. `why` (if
// not null) gets the reason in words.
UpAxis automatic_up(const Mesh& m, std::string* why = nullptr);
// Turns a model as made (before finish: its positions and file normals) by a quarter turn so that
// `up` becomes +y; exact in floating point. Auto chooses with automatic_up and adds a notice.
void turn_up(Mesh& m, UpAxis up);

// Reads an OBJ file, turned so that `up` is +y. MTL files are not read (a notice says so); the
// usemtl names are the faces' materials. Indices are range-checked, face vertex counts must add
// up; points and lines are ignored with a notice. Throws PLB_ERROR_IO for a missing or
// unreadable file and PLB_ERROR_INVALID_ARGUMENT for a malformed one, naming the file.
Mesh load_obj(const std::string& path, UpAxis up = UpAxis::Y);

// Writes positions and polygons as OBJ (used by the demo model generator).
void write_obj(const std::string& path, const std::vector<Vec3>& positions,
               const std::vector<std::vector<int>>& polygons, const std::string& comment);

// Cuts a simple polygon (possibly concave) into triangles by ear clipping in its plane; returns
// indices into `poly` (3 per triangle): n - 2 of them. A polygon with holes written as one,
// joined to them by slits of zero width (points written twice), is cut with its holes left out,
// and the slits give no triangle. A polygon that is not simple still gives triangles, at most n - 2.
std::vector<int> triangulate_polygon(const std::vector<Vec3>& poly, Vec3 normal);

}  // namespace plb
