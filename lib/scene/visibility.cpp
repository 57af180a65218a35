#include "scene/visibility.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace plb {

namespace {

// Sutherland-Hodgman against depth >= near in view space.
std::vector<Vec3> clip_near(const std::array<Vec3, 3>& p, const View& v) {
  std::vector<Vec3> out;
  for (int i = 0; i < 3; ++i) {
    const Vec3 &a = p[size_t(i)], &b = p[size_t((i + 1) % 3)];
    const double da = dot(a - v.eye, v.forward) - v.near_depth, db = dot(b - v.eye, v.forward) - v.near_depth;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

}  // namespace

ScreenTriangles project_triangles(const Mesh& mesh, const View& view) {
  ScreenTriangles out;
  for (const Triangle& t : mesh.triangles) {
    std::array<Vec3, 3> p{mesh.positions[size_t(t.v[0])], mesh.positions[size_t(t.v[1])], mesh.positions[size_t(t.v[2])]};
    std::vector<Vec3> poly = clip_near(p, view);
    if (poly.size() < 3) continue;
    std::vector<float> q;
    for (const Vec3& w : poly) {
      double x, y, d;
      view.project_clipped(w, x, y, d);
      q.insert(q.end(), {float(x), float(y), float(view.perspective ? 1 / d : d)});
    }
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      out.xyz.insert(out.xyz.end(), q.begin(), q.begin() + 3);
      out.xyz.insert(out.xyz.end(), q.begin() + long(3 * k), q.begin() + long(3 * k + 6));
      out.face.push_back(t.face);
    }
  }
  for (float c : out.xyz)
    if (!std::isfinite(c)) fail(PLB_ERROR_OUT_OF_RANGE, "the model projects to coordinates beyond float range");
  return out;
}

}  // namespace plb
