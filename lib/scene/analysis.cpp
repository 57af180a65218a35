#include "scene/analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <unordered_map>

#include "core/geometry.h"

namespace plb {

namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[size_t(x)] != x) x = p[size_t(x)] = p[size_t(p[size_t(x)])];
    return x;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) p[size_t(std::max(a, b))] = std::min(a, b);
  }
};

// +1 when the face walks the edge a -> b, -1 when b -> a (a face with a hole visits the corners
// of its slit twice: the side itself is looked for, not the corner).
int edge_direction(const Face& f, int a, int b) {
  const size_t n = f.v.size();
  for (size_t i = 0; i < n; ++i) {
    if (f.v[i] == a && f.v[(i + 1) % n] == b) return 1;
    if (f.v[i] == b && f.v[(i + 1) % n] == a) return -1;
  }
  return 1;
}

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

// Douglas-Peucker simplification of a polyline.
void simplify(const std::vector<Vec2>& p, size_t a, size_t b, double eps, std::vector<Vec2>& out) {
  double worst = -1;
  size_t at = a;
  const double dx = p[b].x - p[a].x, dy = p[b].y - p[a].y, len = std::max(std::hypot(dx, dy), 1e-12);
  for (size_t i = a + 1; i < b; ++i) {
    const double d = std::fabs((p[i].x - p[a].x) * dy - (p[i].y - p[a].y) * dx) / len;
    if (d > worst) worst = d, at = i;
  }
  if (worst > eps) {
    simplify(p, a, at, eps, out);
    simplify(p, at, b, eps, out);
  } else {
    out.push_back(p[b]);
  }
}

// Outlines of cast shadows: the borders between lit cells and cast-shadow cells of the same
// region, chained into polylines on the cell-corner lattice and simplified.
std::vector<std::vector<Vec2>> shadow_outlines(const VisibilityResult& vis, const std::vector<int>& region_of_face) {
  const int w = vis.buf.width, h = vis.buf.height;
  const auto region = [&](int x, int y) { return region_of_face[size_t(vis.buf.face[size_t(y) * size_t(w) + size_t(x)])]; };
  const auto shadow = [&](int x, int y) { return vis.shadow[size_t(y) * size_t(w) + size_t(x)]; };
  std::vector<std::pair<int64_t, int64_t>> segs;  // lattice point ids
  const auto id = [&](int x, int y) { return int64_t(y) * int64_t(w + 1) + x; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t s = shadow(x, y);
      if (s != kLit && s != kCastShadow) continue;
      if (x + 1 < w) {
        const uint8_t t = shadow(x + 1, y);
        if ((t == kLit || t == kCastShadow) && t != s && region(x, y) == region(x + 1, y))
          segs.push_back({id(x + 1, y), id(x + 1, y + 1)});
      }
      if (y + 1 < h) {
        const uint8_t t = shadow(x, y + 1);
        if ((t == kLit || t == kCastShadow) && t != s && region(x, y) == region(x, y + 1))
          segs.push_back({id(x, y + 1), id(x + 1, y + 1)});
      }
    }
  std::unordered_map<int64_t, std::vector<size_t>> at;
  for (size_t i = 0; i < segs.size(); ++i) {
    at[segs[i].first].push_back(i);
    at[segs[i].second].push_back(i);
  }
  std::vector<uint8_t> used(segs.size(), 0);
  std::vector<std::vector<Vec2>> out;
  const auto point = [&](int64_t p) { return Vec2{double(p % (w + 1)), double(p / (w + 1))}; };
  for (size_t s0 = 0; s0 < segs.size(); ++s0) {
    if (used[s0]) continue;
    // walk both ways from the segment
    std::vector<int64_t> chain{segs[s0].first, segs[s0].second};
    used[s0] = 1;
    for (int dir = 0; dir < 2; ++dir) {
      for (;;) {
        const int64_t end = dir == 0 ? chain.back() : chain.front();
        size_t next = segs.size();
        for (size_t k : at[end])
          if (!used[k]) {
            next = k;
            break;
          }
        if (next == segs.size()) break;
        used[next] = 1;
        const int64_t other = segs[next].first == end ? segs[next].second : segs[next].first;
        if (dir == 0) chain.push_back(other);
        else chain.insert(chain.begin(), other);
      }
    }
    if (chain.size() < 5) continue;  // shorter than 4 cells: noise of the shadow map
    std::vector<Vec2> pts;
    for (int64_t p : chain) pts.push_back(point(p));
    std::vector<Vec2> simple{pts.front()};
    simplify(pts, 0, pts.size() - 1, 1.0, simple);
    out.push_back(simple);
  }
  return out;
}

// The file's normal of face f at vertex v (zero when the file has none).
Vec3 file_normal(const Face& f, int v) {
  if (f.vn.empty()) return {};
  for (size_t i = 0; i < f.v.size(); ++i)
    if (f.v[i] == v) return f.vn[i];
  return {};
}

// Whether the surface is smooth across the edge between f and g (g's normal oriented as f's):
// the file's normals where both faces have them at both ends (shared normals: smooth, split
// normals: a hard edge), else a dihedral angle below the crease angle.
bool smooth_edge(const Edge& E, const Face& f, const Face& g, bool g_flipped, double c, double cos_crease) {
  if (!f.vn.empty() && !g.vn.empty()) {
    for (int v : {E.a, E.b}) {
      const Vec3 nf = file_normal(f, v), ng = file_normal(g, v) * (g_flipped ? -1.0 : 1.0);
      if (dot(nf, ng) < 0.999) return false;
    }
    return true;
  }
  return c >= cos_crease;
}

// Regions (faces joined across coplanar or smooth edges) and the kind of every edge.
void classify_edges(const Mesh& mesh, const View& view, const AnalysisOptions& opt, SceneAnalysis& a) {
  const size_t nf = mesh.faces.size();
  const double cos_coplanar = std::cos(opt.coplanar_angle * kPi / 180), cos_crease = std::cos(opt.crease_angle * kPi / 180);
  UnionFind uf(nf);
  std::vector<int> curved;  // faces joined across a smooth edge that is not coplanar
  a.edge_kind.assign(mesh.edges.size(), EdgeKind::Polygon);
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    const Edge& E = mesh.edges[e];
    if (E.faces.size() == 1) {
      a.edge_kind[e] = EdgeKind::Boundary;
      continue;
    }
    if (E.faces.size() > 2) {
      a.edge_kind[e] = EdgeKind::Crease;  // non-manifold: several surfaces meet here
      continue;
    }
    const Face &f = mesh.faces[size_t(E.faces[0])], &g = mesh.faces[size_t(E.faces[1])];
    // orient g consistently with f: neighbours walk a shared edge in opposite directions
    const bool flipped = edge_direction(f, E.a, E.b) == edge_direction(g, E.a, E.b);
    const Vec3 ng = flipped ? g.normal * -1.0 : g.normal;
    const double c = dot(f.normal, ng);
    const Vec3 mid = (mesh.positions[size_t(E.a)] + mesh.positions[size_t(E.b)]) * 0.5;
    const Vec3 V = view.to_viewer(mid);
    const bool smooth = f.area > 0 && g.area > 0 && smooth_edge(E, f, g, flipped, c, cos_crease);
    if (c >= cos_coplanar || smooth) uf.join(E.faces[0], E.faces[1]);
    if (smooth && c < cos_coplanar) curved.push_back(E.faces[0]);
    if ((dot(f.normal, V) > 0) != (dot(ng, V) > 0) && c < cos_coplanar) a.edge_kind[e] = EdgeKind::Silhouette;
    else if (!smooth && c < cos_crease) a.edge_kind[e] = EdgeKind::Crease;
    else if (f.material != g.material) a.edge_kind[e] = EdgeKind::Material;  // regions still join: tones come from the light
  }
  a.region_of_face.assign(nf, -1);
  std::vector<int> region_id(nf, -1);
  for (size_t f = 0; f < nf; ++f) {
    if (mesh.faces[f].area <= 0) continue;
    const int r = uf.find(int(f));
    if (region_id[size_t(r)] < 0) region_id[size_t(r)] = a.regions++;
    a.region_of_face[f] = region_id[size_t(r)];
  }
  a.smooth_region.assign(size_t(a.regions), 0);
  for (int f : curved)
    if (a.region_of_face[size_t(f)] >= 0) a.smooth_region[size_t(a.region_of_face[size_t(f)])] = 1;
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
    return phong(n, L, V, light);
  }
};

// The lit Phong value of every face.
void light_faces(const Mesh& mesh, const View& view, const LightSpec& light, Vec3 L, SceneAnalysis& a) {
  const size_t nf = mesh.faces.size();
  a.face_tone.assign(nf, 1.0);
  for (size_t f = 0; f < nf; ++f)
    if (mesh.faces[f].area > 0)
      a.face_tone[f] = phong(front_normal(mesh, mesh.faces[f], view), L, view.to_viewer(face_centre(mesh, mesh.faces[f])), light);
}

// The lightness of a vertex for accented outlines: the mean tone of the faces around it.
std::vector<double> vertex_lightness(const Mesh& mesh, const std::vector<double>& face_tone) {
  const size_t nf = mesh.faces.size();
  std::vector<double> vsum(mesh.positions.size(), 0), vcount(mesh.positions.size(), 0);
  std::vector<int> last(mesh.positions.size(), -1);  // each face once at a corner it visits twice
  for (size_t f = 0; f < nf; ++f)
    if (mesh.faces[f].area > 0)
      for (int i : mesh.faces[f].v)
        if (last[size_t(i)] != int(f)) last[size_t(i)] = int(f), vsum[size_t(i)] += face_tone[f], vcount[size_t(i)] += 1;
  std::vector<double> e(mesh.positions.size(), 1);
  for (size_t v = 0; v < e.size(); ++v)
    if (vcount[v]) e[v] = vsum[v] / vcount[v];
  return e;
}

struct Span {
  size_t edge, first, count;  // the edge's samples: [first, first + count)
};

// Edge samples: one per cell along the projected edge, clipped at the near plane.
std::vector<Span> sample_edges(const Mesh& mesh, const View& view, VisibilityInput& in) {
  std::vector<Span> spans;
  for (const Edge& E : mesh.edges)
    in.edge_faces.insert(in.edge_faces.end(), {E.faces.empty() ? -1 : E.faces[0], E.faces.size() < 2 ? -1 : E.faces[1]});
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    Vec3 p = mesh.positions[size_t(mesh.edges[e].a)], q = mesh.positions[size_t(mesh.edges[e].b)];
    const double dp = dot(p - view.eye, view.forward) - view.near_depth, dq = dot(q - view.eye, view.forward) - view.near_depth;
    if (dp < 0 && dq < 0) continue;
    if (dp < 0) p = p + (q - p) * (dp / (dp - dq));
    if (dq < 0) q = q + (p - q) * (dq / (dq - dp));
    double x0, y0, d0, x1, y1, d1;
    view.project_clipped(p, x0, y0, d0);
    view.project_clipped(q, x1, y1, d1);
    // only the part near the paper matters; very long projections are capped
    const double len = std::min(std::hypot(x1 - x0, y1 - y0), 4.0 * (view.width + view.height));
    const size_t n = size_t(std::max(3.0, std::ceil(len) + 1));
    spans.push_back({e, in.samples.size() / 3, n});
    in.sample_edge.insert(in.sample_edge.end(), n, int32_t(e));
    for (size_t i = 0; i < n; ++i) {
      double x, y, d;
      view.project_clipped(p + (q - p) * (double(i) / double(n - 1)), x, y, d);
      in.samples.insert(in.samples.end(), {float(x), float(y), float(d)});
    }
  }
  return spans;
}

// What the shadow map needs: the light's view of the model and the face normals.
void shadow_input(const Mesh& mesh, const View& view, Vec3 L, VisibilityInput& in) {
  const int side = std::clamp(std::max(view.width, view.height), 256, 4096);
  in.light = light_view(L, mesh, side);
  in.light_tris = project_triangles(mesh, in.light);
  in.to_light = L;
  in.shadow_bias = float(1e-4 * view.depth_scale);
  for (const Face& f : mesh.faces) in.normals.insert(in.normals.end(), {float(f.normal.x), float(f.normal.y), float(f.normal.z)});
}

// The silhouette of a smooth region runs along edges whose front face is seen edge-on: it may
// cover no cell, and the rim lies just behind the cells inside it, so the device's test (the
// edge's own faces near the sample, or depth within tolerance) loses runs of the rim and the
// line comes out beaded. A silhouette sample of a smooth region is also visible where a cell
// next to it shows the background, or the same region at about the sample's depth (within 10
// times the edge tolerance: the surface meets its rim tangentially).
void rescue_silhouettes(const Mesh& mesh, const std::vector<Span>& spans, const VisibilityInput& in, SceneAnalysis& a) {
  const int w = a.vis.buf.width, h = a.vis.buf.height;
  for (const Span& s : spans) {
    if (a.edge_kind[s.edge] != EdgeKind::Silhouette) continue;
    const int region = a.region_of_face[size_t(mesh.edges[s.edge].faces[0])];
    if (region < 0 || !a.smooth_region[size_t(region)]) continue;
    for (size_t i = s.first; i < s.first + s.count; ++i) {
      if (a.vis.sample_visible[i]) continue;
      const double x = in.samples[3 * i], y = in.samples[3 * i + 1], d = in.samples[3 * i + 2];
      const int ix = int(std::floor(x)), iy = int(std::floor(y));
      if (!(x >= 0 && y >= 0 && ix < w && iy < h)) continue;
      bool seen = false;
      for (int dy = -1; dy <= 1 && !seen; ++dy)
        for (int dx = -1; dx <= 1 && !seen; ++dx) {
          const int cx = ix + dx, cy = iy + dy;
          if (cx < 0 || cy < 0 || cx >= w || cy >= h) continue;
          const size_t c = size_t(cy) * size_t(w) + size_t(cx);
          const int f = a.vis.buf.face[c];
          seen = f < 0 || (a.region_of_face[size_t(f)] == region && std::fabs(d - a.vis.buf.depth[c]) <= 10 * in.edge_tol);
        }
      if (seen) a.vis.sample_visible[i] = 1;
    }
  }
}

// Visible runs of samples become segments.
void visible_segments(const Mesh& mesh, const std::vector<Span>& spans, const VisibilityInput& in,
                      const std::vector<double>& lightness, SceneAnalysis& a) {
  rescue_silhouettes(mesh, spans, in, a);
  std::vector<uint8_t> edge_seen(mesh.edges.size(), 0);
  for (const Span& s : spans) {
    const Edge& E = mesh.edges[s.edge];
    const double ea = lightness[size_t(E.a)], eb = lightness[size_t(E.b)];
    size_t i = 0;
    while (i < s.count) {
      if (!a.vis.sample_visible[s.first + i]) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j + 1 < s.count && a.vis.sample_visible[s.first + j + 1]) ++j;
      const float* P = &in.samples[3 * (s.first + i)];
      const float* Q = &in.samples[3 * (s.first + j)];
      // runs shorter than 4 cells (or half the edge) are where hidden edges meet visible ones
      const double run = std::hypot(Q[0] - P[0], Q[1] - P[1]);
      if (j - i + 1 >= 3 && run >= std::min(4.0, 0.5 * double(s.count - 1))) {
        const double ti = double(i) / double(s.count - 1), tj = double(j) / double(s.count - 1);
        VisibleSegment seg;
        seg.a = {P[0], P[1]};
        seg.b = {Q[0], Q[1]};
        seg.ea = ea + (eb - ea) * ti;
        seg.eb = ea + (eb - ea) * tj;
        seg.kind = a.edge_kind[s.edge];
        seg.edge = int(s.edge);
        a.segments.push_back(seg);
        edge_seen[s.edge] = 1;
      }
      i = j + 1;
    }
  }
  for (uint8_t s : edge_seen) a.visible_edges += s;
}

void shadow_segments(const LightSpec& light, SceneAnalysis& a) {
  for (const auto& line : shadow_outlines(a.vis, a.region_of_face))
    for (size_t k = 0; k + 1 < line.size(); ++k) {
      VisibleSegment seg;
      seg.a = line[k];
      seg.b = line[k + 1];
      seg.ea = seg.eb = light.ambient;
      seg.kind = EdgeKind::Shadow;
      a.segments.push_back(seg);
    }
}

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

// The shaded areas: a region's lit cells and its shadowed cells, with their masks; smooth
// regions' lit areas with the lighting of every cell.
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

}  // namespace

SceneAnalysis analyse_scene(const Device& device, const Mesh& mesh, const View& view, const LightSpec& light,
                            const AnalysisOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneAnalysis a;
  a.view = view;
  classify_edges(mesh, view, opt, a);
  const Vec3 L = light_direction(light, view);
  light_faces(mesh, view, light, L, a);
  const std::vector<double> lightness = vertex_lightness(mesh, a.face_tone);
  VisibilityInput in;
  in.view = view;
  in.tris = project_triangles(mesh, view);
  in.edge_tol = float(0.002 * view.depth_scale);
  const std::vector<Span> spans = sample_edges(mesh, view, in);
  in.shadows = opt.shadows;
  if (opt.shadows) shadow_input(mesh, view, L, in);
  a.vis = device.compute_visibility(in);
  visible_segments(mesh, spans, in, lightness, a);
  if (opt.shadows) shadow_segments(light, a);
  shaded_areas(mesh, view, light, L, a);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace plb
