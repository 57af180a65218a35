// Models as polygons: ear-clipping triangulation, the checks and welding of a model as made,
// its edges with their faces (Mesh::finish), and the up axis (the OBJ reader: mesh_obj.cpp).
#include "scene/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "core/errors.h"

namespace plb {

namespace {

// Twice the signed area of (a, b, c) in the plane's 2D coordinates.
double orient(const double* a, const double* b, const double* c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool in_triangle(const double* p, const double* a, const double* b, const double* c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

}  // namespace

std::vector<int> triangulate_polygon(const std::vector<Vec3>& poly, Vec3 n) {
  const size_t count = poly.size();
  std::vector<int> out;
  if (count < 3) return out;
  // 2D coordinates in the plane: drop the normal's dominant axis, keep the winding counter-
  // clockwise with respect to the normal.
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  std::vector<double> p(2 * count);
  for (size_t i = 0; i < count; ++i) {
    const Vec3& q = poly[i];
    if (az >= ax && az >= ay) {
      p[2 * i] = q.x, p[2 * i + 1] = n.z >= 0 ? q.y : -q.y;
    } else if (ax >= ay) {
      p[2 * i] = q.y, p[2 * i + 1] = n.x >= 0 ? q.z : -q.z;
    } else {
      p[2 * i] = q.z, p[2 * i + 1] = n.y >= 0 ? q.x : -q.x;
    }
  }
  // A polygon with a hole is written as its outline joined to the hole by a slit of zero width
  // (there and back along one bridge), so the bridge's ends are corners twice. Such twins are the
  // same point, not an obstacle inside an ear; and what is left of a slit as ears are cut (a
  // point twice in a row, a spike out along the slit and back) covers nothing: it is dropped
  // without a triangle. A polygon without repeated points is cut as before.
  const auto same = [&](int i, int j) {
    const Vec3 &a = poly[size_t(i)], &b = poly[size_t(j)];
    return a.x == b.x && a.y == b.y && a.z == b.z;
  };
  const auto emit = [&](int a, int b, int c) {
    if (same(a, b) || same(b, c) || same(a, c)) return;
    out.insert(out.end(), {a, b, c});
  };
  std::vector<int> left(count);
  for (size_t i = 0; i < count; ++i) left[i] = int(i);
  const auto drop_slit = [&]() {
    const size_t m = left.size();
    for (size_t i = 0; i < m; ++i) {
      if (same(left[i], left[(i + 1) % m])) {
        left.erase(left.begin() + long((i + 1) % m));
        return true;
      }
      if (same(left[(i + m - 1) % m], left[(i + 1) % m])) {
        left.erase(left.begin() + long(i));
        return true;
      }
    }
    return false;
  };
  while (left.size() > 3) {
    if (drop_slit()) continue;
    const size_t m = left.size();
    size_t best = m;
    double best_turn = -1e300;
    for (size_t i = 0; i < m && best == m; ++i) {
      const int a = left[(i + m - 1) % m], b = left[i], c = left[(i + 1) % m];
      const double turn = orient(&p[2 * a], &p[2 * b], &p[2 * c]);
      if (turn <= 0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (size_t j = 0; j < m && empty; ++j) {
        const int q = left[j];
        if (same(q, a) || same(q, b) || same(q, c)) continue;
        if (in_triangle(&p[2 * q], &p[2 * a], &p[2 * b], &p[2 * c])) empty = false;
      }
      if (empty) best = i;
    }
    if (best == m) {
      // No ear (the polygon crosses itself or is degenerate): cut the most convex corner.
      for (size_t i = 0; i < m; ++i) {
        const double turn = orient(&p[2 * left[(i + m - 1) % m]], &p[2 * left[i]], &p[2 * left[(i + 1) % m]]);
        if (turn > best_turn) best_turn = turn, best = i;
      }
    }
    emit(left[(best + m - 1) % m], left[best], left[(best + 1) % m]);
    left.erase(left.begin() + long(best));
  }
  if (left.size() == 3) emit(left[0], left[1], left[2]);
  return out;
}

namespace {

// Checks the indices and coordinates, sets the bounding box and returns its diagonal.
double check_and_bound(Mesh& m) {
  for (const Face& f : m.faces)
    for (int i : f.v)
      if (i < 0 || size_t(i) >= m.positions.size())
        fail(PLB_ERROR_INVALID_ARGUMENT, "a face refers to vertex " + std::to_string(i) + " of " +
                                             std::to_string(m.positions.size()));
  for (const Vec3& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail(PLB_ERROR_OUT_OF_RANGE, "the model has a NaN or infinite vertex coordinate");
  // The bounding box of the vertices that faces use; its diagonal sets the welding tolerance.
  bool any = false;
  for (const Face& f : m.faces)
    for (int i : f.v) {
      const Vec3& p = m.positions[size_t(i)];
      if (!any) m.lo = m.hi = p, any = true;
      m.lo = {std::min(m.lo.x, p.x), std::min(m.lo.y, p.y), std::min(m.lo.z, p.z)};
      m.hi = {std::max(m.hi.x, p.x), std::max(m.hi.y, p.y), std::max(m.hi.z, p.z)};
    }
  if (!any) fail(PLB_ERROR_INVALID_ARGUMENT, "the model has no faces");
  const double diag = length(m.hi - m.lo);
  if (!std::isfinite(diag) || diag > 1e30)
    fail(PLB_ERROR_OUT_OF_RANGE, "the model's coordinates are too large (bounding box diagonal " +
                                     std::to_string(diag) + "; at most 1e30)");
  if (!(diag > 0)) fail(PLB_ERROR_INVALID_ARGUMENT, "the model's faces have no extent (all vertices coincide)");
  return diag;
}

void weld(Mesh& m, double diag) {
  // Weld vertices closer than 1e-7 of the diagonal: files often repeat a corner per face.
  const double q = diag * 1e-7;
  std::map<std::array<long long, 3>, int> cells;
  std::vector<int> remap(m.positions.size(), -1);
  std::vector<Vec3> welded;
  for (Face& f : m.faces)
    for (int& i : f.v) {
      if (remap[size_t(i)] < 0) {
        const Vec3& p = m.positions[size_t(i)];
        std::array<long long, 3> key{(long long)std::llround((p.x - m.lo.x) / q), (long long)std::llround((p.y - m.lo.y) / q),
                                     (long long)std::llround((p.z - m.lo.z) / q)};
        auto it = cells.emplace(key, int(welded.size()));
        if (it.second) welded.push_back(p);
        remap[size_t(i)] = it.first->second;
      }
      i = remap[size_t(i)];
    }
  m.positions = std::move(welded);
}

}  // namespace

void Mesh::finish() {
  const double diag = check_and_bound(*this);
  weld(*this, diag);
  // Planes, degenerate polygons, triangles and edges.
  size_t degenerate = 0, repeated = 0;
  std::map<std::pair<int, int>, int> edge_index;
  std::set<std::vector<int>> seen;  // each face's vertices, sorted: the same face in either winding
  triangles.clear();
  edges.clear();
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    Face& f = faces[fi];
    // drop repeated consecutive vertices left by welding
    std::vector<int> v;
    std::vector<Vec3> vn;
    const bool normals = f.vn.size() == f.v.size();
    for (size_t k = 0; k < f.v.size(); ++k)
      if (v.empty() || v.back() != f.v[k]) {
        v.push_back(f.v[k]);
        if (normals) vn.push_back(f.vn[k]);
      }
    while (v.size() > 1 && v.front() == v.back()) {
      v.pop_back();
      if (normals) vn.pop_back();
    }
    f.v = v;
    f.vn = vn;
    std::vector<int> key = v;
    std::sort(key.begin(), key.end());
    const bool revisits = std::adjacent_find(key.begin(), key.end()) != key.end();  // a corner twice
    if (v.size() >= 3 && !seen.insert(std::move(key)).second) {
      // a face written twice (often once per winding, for two-sided renderers): drawn once, as
      // its copy would double every outline and shading stroke along it
      f.normal = {};
      f.area = 0;
      ++repeated;
      continue;
    }
    Vec3 nn;
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec3 &a = positions[size_t(v[i])], &b = positions[size_t(v[(i + 1) % v.size()])];
      nn = nn + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    f.area = 0.5 * length(nn);
    if (v.size() < 3 || !(f.area > 1e-12 * diag * diag)) {
      f.normal = {};
      f.area = 0;
      ++degenerate;
      continue;
    }
    f.normal = normalized(nn);
    Vec3 c;
    for (int i : v) c = c + positions[size_t(i)];
    f.offset = dot(f.normal, c * (1.0 / double(v.size())));
    std::vector<Vec3> poly;
    for (int i : v) poly.push_back(positions[size_t(i)]);
    const std::vector<int> t = triangulate_polygon(poly, f.normal);
    for (size_t k = 0; k + 2 < t.size(); k += 3)
      triangles.push_back({{v[size_t(t[k])], v[size_t(t[k + 1])], v[size_t(t[k + 2])]}, int(fi)});
    // A side the face walks both ways is the slit joining its outline to a hole (a polygon
    // with a hole written as one): inside the face, not an edge of the model.
    std::set<std::pair<int, int>> walked;
    if (revisits)
      for (size_t i = 0; i < v.size(); ++i) walked.insert({v[i], v[(i + 1) % v.size()]});
    for (size_t i = 0; i < v.size(); ++i) {
      int a = v[i], b = v[(i + 1) % v.size()];
      if (revisits && walked.count({b, a})) continue;
      if (a > b) std::swap(a, b);
      auto it = edge_index.emplace(std::make_pair(a, b), int(edges.size()));
      if (it.second) edges.push_back({a, b, {}});
      std::vector<int>& on = edges[size_t(it.first->second)].faces;
      if (on.empty() || on.back() != int(fi)) on.push_back(int(fi));
    }
  }
  if (degenerate)
    notices.push_back(std::to_string(degenerate) + " degenerate or zero-area face(s) ignored");
  if (repeated)
    notices.push_back(std::to_string(repeated) + " repeated face(s) (the same vertices, either winding) drawn once");
  if (triangles.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "the model has no face with area");
}

const char* up_axis_name(UpAxis a) {
  switch (a) {
    case UpAxis::X: return "x";
    case UpAxis::Y: return "y";
    case UpAxis::Z: return "z";
    case UpAxis::Auto: return "auto";
  }
  return "?";
}

UpAxis parse_up_axis(const std::string& name) {
  for (UpAxis a : {UpAxis::X, UpAxis::Y, UpAxis::Z, UpAxis::Auto})
    if (name == up_axis_name(a)) return a;
  fail(PLB_ERROR_INVALID_ARGUMENT, "up axis '" + name + "' is not x, y, z or auto");
}

UpAxis automatic_up(const Mesh& m, std::string* why) {
  // the bounding box of the vertices faces use (finish() has not run yet)
  bool any = false;
  Vec3 lo, hi;
  for (const Face& f : m.faces)
    for (int i : f.v) {
      if (i < 0 || size_t(i) >= m.positions.size()) continue;
      const Vec3& p = m.positions[size_t(i)];
      if (!any) lo = hi = p, any = true;
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  const double tol = 1e-6 * length(hi - lo);
  const double low[3] = {lo.x, lo.y, lo.z};
  int on = -1, planes = 0;
  for (int k = 0; k < 3; ++k)
    if (any && std::isfinite(low[k]) && std::fabs(low[k]) <= tol) on = k, ++planes;
  const char* axis[3] = {"x", "y", "z"};
  if (planes == 1) {
    if (why) *why = std::string("the model stands on the plane ") + axis[on] + " = 0";
    return UpAxis(on);
  }
  if (why) *why = planes == 0 ? "the model stands on none of the planes x = 0, y = 0, z = 0"
                              : "the model stands on several of the planes x = 0, y = 0, z = 0";
  return UpAxis::Y;
}

void turn_up(Mesh& m, UpAxis up) {
  if (up == UpAxis::Auto) {
    std::string why;
    up = automatic_up(m, &why);
    m.notices.push_back(std::string("up axis (auto): ") + up_axis_name(up) + ", as " + why);
  }
  // quarter turns, exact in floating point: up = z is (x, y, z) -> (x, z, -y), up = x is
  // (x, y, z) -> (-y, x, z); both keep the model's handedness
  const auto turn = [up](Vec3 p) -> Vec3 {
    if (up == UpAxis::Z) return {p.x, p.z, -p.y};
    if (up == UpAxis::X) return {-p.y, p.x, p.z};
    return p;
  };
  if (up == UpAxis::Y) return;
  for (Vec3& p : m.positions) p = turn(p);
  for (Face& f : m.faces)
    for (Vec3& n : f.vn) n = turn(n);
}

}  // namespace plb
