#include "scene/analysis_areas.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry.h"

namespace plb {

namespace {

Vec3 face_centre(const Mesh& m, const Face& f) {
  Vec3 c;
  for (int i : f.v) c = c + m.positions[size_t(i)];
  return c * (1.0 / double(f.v.size()));
}

// The face normal turned towards the viewer (faces are lit two-sided).
Vec3 front_normal(const Mesh& m, const Face& f, const View& v) {
  return dot(f.normal, v.to_viewer(face_centre(m, f))) >= 0 ? f.normal : f.normal * -1.0;
}

double phong(Vec3 n, Vec3 L, Vec3 V, const LightSpec& l) {
  const double nl = dot(n, L);
  double I = l.ambient;
  if (nl > 0) {
    I += l.diffuse * nl;
    if (l.specular > 0) {
      const Vec3 R = n * (2 * nl) - L;
      I += l.specular * std::pow(std::max(0.0, dot(R, V)), l.shininess);
    }
  }
  return std::clamp(I, 0.0, 1.0);
}

// The light a draughtsman leaves along the rim of a rounded form's shadow side (light thrown
// back from what surrounds it): kr (1 - N.V)^4 where the surface turns away from the viewer,
// faded in from N.L = 0.25 (lit) to N.L = -0.25 (in shadow), so the lit side keeps its Phong
// value. It puts the core shadow a little inside the silhouette, and the outline of the shadow
// side is then a line against a lighter tone instead of a dark line on a dark tone
// (docs/scenes.md, Light). Smooth regions only: a flat face has no rim.
double reflected_light(Vec3 n, Vec3 L, Vec3 V, const LightSpec& l) {
  if (!(l.reflected > 0)) return 0;
  const double grazing = 1 - std::clamp(dot(n, V), 0.0, 1.0), side = std::clamp((0.25 - dot(n, L)) / 0.5, 0.0, 1.0);
  return l.reflected * (grazing * grazing) * (grazing * grazing) * side;
}

// The normal of each corner of the faces of smooth regions, oriented as the face: the file's
// normal, or the area-weighted mean of the normals of the region's faces at the vertex.
std::vector<std::vector<Vec3>> corner_normals(const Mesh& mesh, const SceneAnalysis& a) {
  const size_t nf = mesh.faces.size();
  std::vector<std::vector<int>> at(mesh.positions.size());
  for (size_t f = 0; f < nf; ++f)
    if (a.region_of_face[f] >= 0 && a.smooth_region[size_t(a.region_of_face[f])])
      for (int v : mesh.faces[f].v)
        if (at[size_t(v)].empty() || at[size_t(v)].back() != int(f)) at[size_t(v)].push_back(int(f));  // once per face
  std::vector<std::vector<Vec3>> out(nf);
  for (size_t f = 0; f < nf; ++f) {
    const Face& F = mesh.faces[f];
    if (a.region_of_face[f] < 0 || !a.smooth_region[size_t(a.region_of_face[f])]) continue;
    for (size_t i = 0; i < F.v.size(); ++i) {
      Vec3 n;
      if (!F.vn.empty()) {
        n = F.vn[i];
      } else {
        for (int g : at[size_t(F.v[i])]) {
          const Face& G = mesh.faces[size_t(g)];
          if (a.region_of_face[size_t(g)] != a.region_of_face[f]) continue;
          n = n + G.normal * (G.area * (dot(G.normal, F.normal) >= 0 ? 1.0 : -1.0));
        }
      }
      if (dot(n, F.normal) < 0) n = n * -1.0;
      out[f].push_back(length(n) > 0 ? normalized(n) : F.normal);
    }
  }
  return out;
}

// The lighting of a cell of a smooth face: the corner normals interpolated at the point the
// cell sees (barycentric in the face's triangle that holds it), turned towards the viewer.
struct SmoothLighting {
  const Mesh& mesh;
  const View& view;
  const LightSpec& light;
  Vec3 L;
  std::vector<std::vector<Vec3>> corners;
  std::vector<std::vector<int>> tris;  // per face, its triangles

  SmoothLighting(const Mesh& m, const View& v, const LightSpec& l, Vec3 to_light, const SceneAnalysis& a)
      : mesh(m), view(v), light(l), L(to_light), corners(corner_normals(m, a)), tris(m.faces.size()) {
    for (size_t t = 0; t < m.triangles.size(); ++t) tris[size_t(m.triangles[t].face)].push_back(int(t));
  }

  double at(int f, Vec3 P) const {
    const Face& F = mesh.faces[size_t(f)];
    double best = -1e300, b[3] = {1, 0, 0};
    int tbest = -1;
    for (int t : tris[size_t(f)]) {
      const Triangle& T = mesh.triangles[size_t(t)];
      const Vec3 A = mesh.positions[size_t(T.v[0])], e1 = mesh.positions[size_t(T.v[1])] - A,
                 e2 = mesh.positions[size_t(T.v[2])] - A, q = P - A;
      const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), q1 = dot(q, e1), q2 = dot(q, e2);
      const double den = d11 * d22 - d12 * d12;
      if (!(den > 0)) continue;
      const double v = (d22 * q1 - d12 * q2) / den, w = (d11 * q2 - d12 * q1) / den, u = 1 - v - w;
      const double inside = std::min({u, v, w});
      if (inside > best) best = inside, tbest = t, b[0] = u, b[1] = v, b[2] = w;
    }
    Vec3 n = F.normal;
    if (tbest >= 0) {
      const Triangle& T = mesh.triangles[size_t(tbest)];
      double sum = 0;
      for (double& x : b) sum += (x = std::max(x, 0.0));
      n = {};
      for (int k = 0; k < 3; ++k) {
        size_t i = 0;
        while (i + 1 < F.v.size() && F.v[i] != T.v[size_t(k)]) ++i;
        n = n + corners[size_t(f)][i] * (b[k] / std::max(sum, 1e-300));
      }
      n = length(n) > 0 ? normalized(n) : F.normal;
    }
    const Vec3 V = view.to_viewer(P);
    if (dot(F.normal, V) < 0) n = n * -1.0;  // two-sided, as the face is lit
    return std::min(1.0, phong(n, L, V, light) + reflected_light(n, L, V, light));
  }
};

// Cells of one region, lit (slot 0) or in shadow (slot 1), gathered before the area is made.
struct Acc {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  size_t n = 0;
  double sx = 0, sy = 0;
  Vec3 s3, sn;  // sums of the cells' points and their faces' normals (towards the viewer)
  int face = -1;
};

// A smooth region's cells facing away from the light or in cast shadow stay with its lit cells
// (their lighting the ambient's in cast shadow): the interpolated lighting falls to the ambient
// across the terminator without a border, and the shadow map's acne near the terminator makes
// no specks of another area.
size_t area_slot(const SceneAnalysis& a, size_t c, int f) {
  const uint8_t s = a.vis.shadow[c];
  const int r = a.region_of_face[size_t(f)];
  if (a.smooth_region[size_t(r)]) return size_t(r) * 2;
  return size_t(r) * 2 + (s == kCastShadow || s == kFacingAway ? 1 : 0);
}

std::vector<Acc> gather_cells(const Mesh& mesh, const View& view, SceneAnalysis& a) {
  const size_t nf = mesh.faces.size();
  const int w = view.width, h = view.height;
  std::vector<Acc> acc(size_t(a.regions) * 2);
  std::vector<uint8_t> face_seen(nf, 0);
  std::vector<Vec3> fn(nf);
  for (size_t f = 0; f < nf; ++f)
    if (mesh.faces[f].area > 0) fn[f] = front_normal(mesh, mesh.faces[f], view);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * size_t(w) + size_t(x);
      const int f = a.vis.buf.face[c];
      if (f < 0) continue;
      face_seen[size_t(f)] = 1;
      Acc& q = acc[area_slot(a, c, f)];
      q.x0 = std::min(q.x0, x), q.y0 = std::min(q.y0, y), q.x1 = std::max(q.x1, x), q.y1 = std::max(q.y1, y);
      ++q.n;
      q.sx += x + 0.5, q.sy += y + 0.5;
      q.s3 = q.s3 + view.unproject(x + 0.5, y + 0.5, a.vis.buf.depth[c]);
      q.sn = q.sn + fn[size_t(f)];
      if (q.face < 0) q.face = f;
    }
  for (uint8_t s : face_seen) a.visible_faces += s;
  return acc;
}

// Shading direction: the projected normal (6.3.2 a); faces seen head-on take a diagonal.
Vec2 shading_direction(const View& view, Vec3 c3, Vec3 n) {
  double x0 = 0, y0 = 0, d0 = 0, x1 = 0, y1 = 0, d1 = 0;
  const bool ok = view.project(c3, x0, y0, d0) && view.project(c3 + n * (0.05 * view.depth_scale), x1, y1, d1);
  const double dx = x1 - x0, dy = y1 - y0, l = std::hypot(dx, dy);
  const double scale = 0.05 * view.depth_scale * double(view.width) / std::max(view.u1 - view.u0, 1e-30) /
                       (view.perspective ? std::max(d0, 1e-30) : 1.0);
  return ok && l > 0.05 * scale ? Vec2{dx / l, dy / l} : Vec2{std::sqrt(0.5), std::sqrt(0.5)};
}

}  // namespace

// The lit Phong value of every face.
void light_faces(const Mesh& mesh, const View& view, const LightSpec& light, Vec3 L, SceneAnalysis& a) {
  const size_t nf = mesh.faces.size();
  a.face_tone.assign(nf, 1.0);
  for (size_t f = 0; f < nf; ++f)
    if (mesh.faces[f].area > 0)
      a.face_tone[f] = phong(front_normal(mesh, mesh.faces[f], view), L, view.to_viewer(face_centre(mesh, mesh.faces[f])), light);
}

void shaded_areas(const Mesh& mesh, const View& view, const LightSpec& light, Vec3 L, SceneAnalysis& a) {
  const std::vector<Acc> acc = gather_cells(mesh, view, a);
  std::vector<uint8_t> region_seen(size_t(a.regions), 0);
  std::vector<int> area_of(acc.size(), -1);
  for (size_t k = 0; k < acc.size(); ++k) {
    const Acc& q = acc[k];
    if (q.n == 0) continue;
    region_seen[k / 2] = 1;
    if (q.n < 8) continue;  // a few cells: nothing to shade
    ShadedArea ar;
    ar.region = int(k / 2);
    ar.shadow = k % 2 == 1;
    ar.x0 = q.x0, ar.y0 = q.y0, ar.x1 = q.x1 + 1, ar.y1 = q.y1 + 1;
    ar.mask.assign(size_t(ar.x1 - ar.x0) * size_t(ar.y1 - ar.y0), 0);
    ar.centre = {q.sx / double(q.n), q.sy / double(q.n)};
    const Face& f = mesh.faces[size_t(q.face)];
    ar.target = ar.darkest = ar.shadow ? light.ambient : a.face_tone[size_t(q.face)];
    const bool smooth = a.smooth_region[size_t(ar.region)] && !ar.shadow;
    // a smooth area's strokes follow its mean normal, a flat one's its face's
    const Vec3 n = smooth && length(q.sn) > 0 ? normalized(q.sn) : front_normal(mesh, f, view);
    ar.direction = shading_direction(view, q.s3 * (1.0 / double(q.n)), n);
    if (smooth) ar.lighting.assign(ar.mask.size(), 0.f);
    area_of[k] = int(a.areas.size());
    a.areas.push_back(std::move(ar));
  }
  for (uint8_t s : region_seen) a.visible_regions += s;
  const int w = view.width, h = view.height;
  std::unique_ptr<SmoothLighting> lit;  // made for the first smooth cell
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * size_t(w) + size_t(x);
      const int f = a.vis.buf.face[c];
      if (f < 0) continue;
      const int k = area_of[area_slot(a, c, f)];
      if (k < 0) continue;
      ShadedArea& ar = a.areas[size_t(k)];
      const size_t m = size_t(y - ar.y0) * size_t(ar.x1 - ar.x0) + size_t(x - ar.x0);
      ar.mask[m] = 1;
      ++ar.cells;
      if (!ar.lighting.empty()) {
        if (!lit) lit = std::make_unique<SmoothLighting>(mesh, view, light, L, a);
        ar.lighting[m] = a.vis.shadow[c] == kCastShadow
                             ? float(light.ambient)
                             : float(lit->at(f, view.unproject(x + 0.5, y + 0.5, a.vis.buf.depth[c])));
      }
    }
  for (ShadedArea& ar : a.areas) {
    if (ar.lighting.empty() || ar.cells == 0) continue;
    double sum = 0, low = 1e300;
    for (size_t m = 0; m < ar.mask.size(); ++m)
      if (ar.mask[m]) sum += ar.lighting[m], low = std::min(low, double(ar.lighting[m]));
    ar.target = sum / double(ar.cells);
    ar.darkest = low;
  }
}

}  // namespace plb
