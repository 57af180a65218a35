// The bundled demo models, built by code (no third-party models): the cube of the tone studies
// (fig. 6.10), parallelepipeds (fig. 6.12a), a church-like building (figs. 6.5, 6.17b), a desk
// (fig. 6.17a), a chair (fig. 6.20) and a sphere (a smooth surface). `plumbago models` writes them as OBJ.
#pragma once
#include <string>
#include <vector>

#include "scene/mesh.h"

namespace plb {

struct PolyModel {
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> polygons;  // counter-clockwise seen from outside
  // Appends an axis-aligned box; each face is cut into n x n quads when n > 1 (a tessellated
  // surface, which the renderer merges back into one region).
  void box(Vec3 lo, Vec3 hi, int n = 1);
  // Appends a house-shaped prism along x: walls up to `eave`, a gable roof up to `ridge`.
  void gable(Vec3 lo, Vec3 hi, double eave, double ridge);
  // Appends a square pyramid on the rectangle [lo, hi] at height lo.y with its apex at `apex_y`.
  void pyramid(Vec3 lo, Vec3 hi, double apex_y);
  // Appends a UV sphere: `segments` around the axis (y), `rings` from pole to pole; quads
  // between rings, triangles at the poles.
  void sphere(Vec3 centre, double radius, int segments, int rings);
  // Appends a quad facing +y.
  void ground(double x0, double z0, double x1, double z1, double y);
  int vertex(Vec3 p);
};

// Names of the demo models, in the order `plumbago models` writes them.
const std::vector<std::string>& demo_model_names();
// Builds a demo model by name (PLB_ERROR_INVALID_ARGUMENT for an unknown name).
PolyModel demo_model(const std::string& name);
// Returns the model as a Mesh (finished), without a file.
Mesh demo_mesh(const std::string& name);
Mesh to_mesh(const PolyModel& m);
// Writes a demo model as an OBJ file (what `plumbago models` writes).
void write_demo_model(const std::string& path, const std::string& name);

}  // namespace plb
