#include "scene/demo_models.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/geometry.h"

namespace plb {

int PolyModel::vertex(Vec3 p) {
  positions.push_back(p);
  return int(positions.size()) - 1;
}

void PolyModel::box(Vec3 lo, Vec3 hi, int n) {
  const Vec3 d = hi - lo;
  // each face: an origin and two spanning vectors whose cross product points outwards
  const Vec3 faces[6][3] = {
      {lo, {0, 0, d.z}, {0, d.y, 0}},                   // -x
      {{hi.x, lo.y, lo.z}, {0, d.y, 0}, {0, 0, d.z}},   // +x
      {lo, {d.x, 0, 0}, {0, 0, d.z}},                   // -y
      {{lo.x, hi.y, lo.z}, {0, 0, d.z}, {d.x, 0, 0}},   // +y
      {lo, {0, d.y, 0}, {d.x, 0, 0}},                   // -z
      {{lo.x, lo.y, hi.z}, {d.x, 0, 0}, {0, d.y, 0}},   // +z
  };
  n = std::max(n, 1);
  for (const auto& f : faces) {
    const int base = int(positions.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) vertex(f[0] + f[1] * (double(i) / n) + f[2] * (double(j) / n));
    const auto at = [&](int i, int j) { return base + j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) polygons.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  }
}

void PolyModel::gable(Vec3 lo, Vec3 hi, double eave, double ridge) {
  const double zm = 0.5 * (lo.z + hi.z);
  const int b = int(positions.size());
  for (Vec3 p : {Vec3{lo.x, lo.y, lo.z}, Vec3{hi.x, lo.y, lo.z}, Vec3{hi.x, lo.y, hi.z}, Vec3{lo.x, lo.y, hi.z},
                 Vec3{lo.x, eave, lo.z}, Vec3{hi.x, eave, lo.z}, Vec3{hi.x, eave, hi.z}, Vec3{lo.x, eave, hi.z},
                 Vec3{lo.x, ridge, zm}, Vec3{hi.x, ridge, zm}})
    vertex(p);
  const std::vector<std::vector<int>> f = {{0, 1, 2, 3},    {0, 4, 5, 1}, {3, 2, 6, 7}, {0, 3, 7, 8, 4},
                                           {1, 5, 9, 6, 2}, {4, 8, 9, 5}, {7, 6, 9, 8}};
  for (auto p : f) {
    for (int& i : p) i += b;
    polygons.push_back(p);
  }
}

void PolyModel::pyramid(Vec3 lo, Vec3 hi, double apex_y) {
  const int b = int(positions.size());
  vertex({lo.x, lo.y, lo.z});
  vertex({hi.x, lo.y, lo.z});
  vertex({hi.x, lo.y, hi.z});
  vertex({lo.x, lo.y, hi.z});
  const int apex = vertex({0.5 * (lo.x + hi.x), apex_y, 0.5 * (lo.z + hi.z)});
  polygons.push_back({b, b + 1, b + 2, b + 3});
  for (int i = 0; i < 4; ++i) polygons.push_back({b + i, apex, b + (i + 1) % 4});
}

void PolyModel::sphere(Vec3 c, double r, int segments, int rings) {
  segments = std::max(segments, 3), rings = std::max(rings, 2);
  const int top = vertex(c + Vec3{0, r, 0});
  const int first = int(positions.size());
  for (int j = 1; j < rings; ++j) {
    const double th = kPi * double(j) / rings;
    for (int i = 0; i < segments; ++i) {
      const double ph = 2 * kPi * double(i) / segments;
      vertex(c + Vec3{r * std::sin(th) * std::cos(ph), r * std::cos(th), -r * std::sin(th) * std::sin(ph)});
    }
  }
  const int bottom = vertex(c + Vec3{0, -r, 0});
  const auto at = [&](int j, int i) { return first + (j - 1) * segments + (i % segments); };  // ring j = 1 .. rings - 1
  for (int i = 0; i < segments; ++i) polygons.push_back({top, at(1, i), at(1, i + 1)});
  for (int j = 1; j + 1 < rings; ++j)
    for (int i = 0; i < segments; ++i) polygons.push_back({at(j, i), at(j + 1, i), at(j + 1, i + 1), at(j, i + 1)});
  for (int i = 0; i < segments; ++i) polygons.push_back({at(rings - 1, i), bottom, at(rings - 1, i + 1)});
}

void PolyModel::ground(double x0, double z0, double x1, double z1, double y) {
  const int b = int(positions.size());
  vertex({x0, y, z0});
  vertex({x0, y, z1});
  vertex({x1, y, z1});
  vertex({x1, y, z0});
  polygons.push_back({b, b + 1, b + 2, b + 3});
}

const std::vector<std::string>& demo_model_names() {
  static const std::vector<std::string> n = {"cube", "parallelepipeds", "church", "desk", "chair", "sphere"};
  return n;
}

PolyModel demo_model(const std::string& name) {
  PolyModel m;
  if (name == "cube") {
    m.box({-1, -1, -1}, {1, 1, 1});
  } else if (name == "parallelepipeds") {
    m.ground(-3.2, -2.4, 3.2, 2.4, 0);
    m.box({-2.4, 0, -1.0}, {-1.2, 2.8, 0.2});
    m.box({-0.6, 0, -0.2}, {1.6, 1.0, 1.4});
    m.box({1.0, 0, -1.8}, {2.0, 1.9, -0.8});
  } else if (name == "church") {
    m.ground(-7, -5, 9, 5, 0);
    m.gable({-4, 0, -1.6}, {3.2, 0, 1.6}, 2.6, 4.2);           // nave
    m.gable({3.2, 0, -1.1}, {5.0, 0, 1.1}, 2.0, 3.2);          // apse
    m.box({-6.2, 0, -1.0}, {-4.0, 5.6, 1.0}, 3);               // tower, tessellated walls
    m.pyramid({-6.4, 5.6, -1.2}, {-3.8, 5.6, 1.2}, 8.4);      // spire
    m.box({-1.6, 0, 1.6}, {0.2, 2.0, 2.6});                    // porch
    m.box({-1.0, 0, 2.6}, {-0.4, 1.3, 2.62});                  // door
    for (int i = 0; i < 3; ++i)                                // nave windows
      m.box({-3.2 + 2.2 * i, 1.0, -1.62}, {-2.6 + 2.2 * i, 2.0, -1.6});
  } else if (name == "desk") {
    m.box({0, 0.72, 0}, {1.6, 0.76, 0.75}, 4);                 // top, tessellated
    m.box({0, 0, 0.02}, {0.45, 0.72, 0.7});                    // pedestals
    m.box({1.15, 0, 0.02}, {1.6, 0.72, 0.7});
    m.box({0.45, 0.25, 0.05}, {1.15, 0.72, 0.08});             // modesty panel
    for (double x0 : {0.0, 1.15})
      for (int k = 0; k < 3; ++k) {
        const double y0 = 0.04 + 0.225 * k, y1 = y0 + 0.2;
        m.box({x0 + 0.02, y0, 0.7}, {x0 + 0.43, y1, 0.72});    // drawer front
        m.box({x0 + 0.16, y0 + 0.09, 0.72}, {x0 + 0.29, y0 + 0.11, 0.745});  // handle
      }
    m.box({0.55, 0.76, 0.15}, {1.05, 1.12, 0.2});              // a screen on the desk
    m.box({0.75, 0.76, 0.2}, {0.85, 0.86, 0.3});               // its stand
  } else if (name == "chair") {
    m.ground(-0.6, -0.6, 0.6, 0.7, 0);
    m.box({-0.24, 0.45, -0.22}, {0.24, 0.5, 0.24});            // seat
    for (double x : {-0.22, 0.18})
      for (double z : {-0.2, 0.18}) m.box({x, 0, z}, {x + 0.04, 0.45, z + 0.04});  // legs
    for (double x : {-0.22, 0.18}) m.box({x, 0.5, -0.22}, {x + 0.04, 1.0, -0.18});  // back posts
    for (int k = 0; k < 3; ++k) m.box({-0.18, 0.62 + 0.13 * k, -0.215}, {0.18, 0.68 + 0.13 * k, -0.185});  // slats
    m.box({-0.18, 0.12, -0.19}, {0.18, 0.15, -0.17});          // stretchers
    m.box({-0.18, 0.12, 0.19}, {0.18, 0.15, 0.21});
  } else if (name == "sphere") {
    m.sphere({0, 0, 0}, 1.0, 40, 26);                          // 1040 faces: a smooth surface
  } else {
    fail(PLB_ERROR_INVALID_ARGUMENT, "no demo model '" + name + "' (cube, parallelepipeds, church, desk, chair, sphere)");
  }
  return m;
}

Mesh to_mesh(const PolyModel& pm) {
  Mesh m;
  m.positions = pm.positions;
  for (const auto& p : pm.polygons) {
    Face f;
    f.v = p;
    m.faces.push_back(f);
  }
  m.finish();
  return m;
}

Mesh demo_mesh(const std::string& name) { return to_mesh(demo_model(name)); }

void write_demo_model(const std::string& path, const std::string& name) {
  const PolyModel m = demo_model(name);
  write_obj(path, m.positions, m.polygons, "Plumbago demo model '" + name + "', written by `plumbago models`");
}

}  // namespace plb
