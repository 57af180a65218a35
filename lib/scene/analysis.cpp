#include "scene/analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <unordered_map>

#include "core/geometry.h"
#include "scene/analysis_areas.h"
#include "strokes/polyline.h"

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
    // a closed border (a shadow island) collapses to its ends, as it always has
    out.push_back(simplify_polyline(pts, 1.0, ClosedRuns::Collapse));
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