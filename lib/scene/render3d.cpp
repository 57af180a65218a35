#include "scene/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "core/errors.h"
#include "model/grades.h"
#include "core/random.h"
#include "strokes/stroke_json.h"
#include "core/geometry.h"

namespace plb {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

// +1 when the face walks the edge a -> b, -1 when b -> a.
int edge_direction(const Face& f, int a, int b) {
  for (size_t i = 0; i < f.v.size(); ++i)
    if (f.v[i] == a) return f.v[(i + 1) % f.v.size()] == b ? 1 : -1;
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

Vec2 rotate(Vec2 d, double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  return {c * d.x - s * d.y, s * d.x + c * d.y};
}

std::string param_key(const ParamSet& p, const char* object) {
  std::ostringstream o;
  o.precision(17);
  for (const ParamSpec& s : param_table()) {
    if (std::string(s.object) != object) continue;
    o << s.name << '=';
    switch (s.type) {
      case ParamType::Int:
      case ParamType::Float: o << p.get_number(s.name); break;
      case ParamType::String: o << p.get_string(s.name); break;
      case ParamType::Floats:
        for (float f : p.get_floats(s.name)) o << f << ',';
        break;
    }
    o << ';';
  }
  return o.str();
}

std::shared_ptr<Pencil> make_pencil(const ParamSet& base, const std::string& grade) {
  auto p = std::make_shared<Pencil>();
  p->pending = base;
  if (!grade.empty()) p->pending.set_string("grade", grade);
  p->commit();
  return p;
}

// Half the tip's largest extent in cells (stretched by the slant).
double tip_radius_cells(const PencilState& s, double dpi, double slant_deg) {
  double r = 0;
  for (size_t i = 0; i + 1 < s.polygon.size(); i += 2) r = std::max(r, std::hypot(s.polygon[i], s.polygon[i + 1]));
  return r * tip_scale_cells(s, dpi, 1.0) / std::cos(slant_deg * kPi / 180);
}

double method_slant(const std::string& method) {
  if (method == "mass") return 35;
  if (method == "hatching" || method == "crosshatching") return 50;
  return 30;  // feathering
}

}  // namespace

const char* edge_kind_name(EdgeKind k) {
  switch (k) {
    case EdgeKind::Boundary: return "boundary";
    case EdgeKind::Crease: return "crease";
    case EdgeKind::Silhouette: return "silhouette";
    case EdgeKind::Polygon: return "polygon";
    case EdgeKind::Shadow: return "shadow";
  }
  return "?";
}

// ---- defaults ---------------------------------------------------------------------------------

void apply_method_defaults(StepSpec& st) {
  OutlineSpec& o = st.outline;
  if (o.method != "none" && o.method != "uniform" && o.method != "accented" && o.method != "sketchy")
    fail(PLB_ERROR_INVALID_ARGUMENT, "outline method '" + o.method + "' is not uniform, accented, sketchy or none");
  if (o.accent != "lightness" && o.accent != "sine")
    fail(PLB_ERROR_INVALID_ARGUMENT, "outline accent '" + o.accent + "' is not lightness or sine");
  if (o.pencils.empty()) {  // table 6.1
    auto add = [&](const char* grade, const char* tip) {
      ParamSet p("pencil");
      p.set_string("grade", grade);
      p.set_string("tip", tip);
      o.pencils.push_back(p);
    };
    if (o.method == "uniform") add("2B", "typical");
    else if (o.method == "accented") add("B", "broad");
    else if (o.method == "sketchy") add("HB", "broad"), add("4B", "chisel");
  }
  if (o.pressure < 0) o.pressure = o.method == "uniform" ? 0.7 : o.method == "accented" ? 0.8 : 0.55;
  ShadingSpec& s = st.shading;
  if (s.method != "none" && s.method != "mass" && s.method != "hatching" && s.method != "crosshatching" &&
      s.method != "feathering")
    fail(PLB_ERROR_INVALID_ARGUMENT,
         "shading method '" + s.method + "' is not mass, hatching, crosshatching, feathering or none");
  if (!s.pencil.is_set("grade"))  // table 6.2
    s.pencil.set_string("grade", s.method == "mass" ? "2B" : s.method == "feathering" ? "2B" : "HB");
  if (!s.pencil.is_set("tip")) s.pencil.set_string("tip", s.method == "feathering" ? "broad" : "typical");
  if (s.spacing < 0) s.spacing = s.method == "mass" ? 2.5 : s.method == "feathering" ? 4 : 5;
  if (!(s.spacing >= 0.25 && s.spacing <= 1000)) fail(PLB_ERROR_OUT_OF_RANGE, "shading spacing must be in [0.25, 1000] cells");
  if (!(s.dab_spacing >= 0.25 && s.dab_spacing <= 100)) fail(PLB_ERROR_OUT_OF_RANGE, "shading dab_spacing must be in [0.25, 100] cells");
  ChartSpec& c = s.chart;
  if (c.approach != "single" && c.approach != "grades")
    fail(PLB_ERROR_INVALID_ARGUMENT, "chart approach '" + c.approach + "' is not single or grades");
  if (c.size < 3 || c.size > 11) fail(PLB_ERROR_OUT_OF_RANGE, "a tone value chart has 3 to 11 entries");
  if (c.max_passes < 1 || c.max_passes > 16) fail(PLB_ERROR_OUT_OF_RANGE, "chart max_passes must be in [1, 16]");
  if (!(c.pressure > 0 && c.pressure <= 1)) fail(PLB_ERROR_OUT_OF_RANGE, "chart pressure must be in (0, 1]");
  if (c.grades.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "a grades chart needs at least one grade");
  if (!(st.pressure_scale > 0 && st.pressure_scale <= 2)) fail(PLB_ERROR_OUT_OF_RANGE, "pressure_scale must be in (0, 2]");
  if (st.repeat < 1 || st.repeat > 100) fail(PLB_ERROR_OUT_OF_RANGE, "repeat must be in [1, 100]");
  if (o.sketch_strokes < 1 || o.sketch_strokes > 8) fail(PLB_ERROR_OUT_OF_RANGE, "sketch_strokes must be in [1, 8]");
  if (!(o.overshoot >= 0 && o.overshoot <= 0.5) || !(o.offset >= 0 && o.offset <= 50))
    fail(PLB_ERROR_OUT_OF_RANGE, "overshoot must be in [0, 0.5] and offset in [0, 50] cells");
  if (!(o.pressure >= 0 && o.pressure <= 1)) fail(PLB_ERROR_OUT_OF_RANGE, "outline pressure must be in [0, 1]");
}

std::vector<StepSpec> default_steps() {
  std::vector<StepSpec> s(3);
  s[0].name = "sketch";
  s[0].outline.method = "sketchy";
  s[0].outline.pressure = 0.35;
  s[1].name = "mass shading";
  s[1].shading.method = "mass";
  s[1].shading.chart.size = 7;
  s[2].name = "accents";
  s[2].outline.method = "accented";
  for (auto& st : s) apply_method_defaults(st);
  return s;
}

// ---- analysis ---------------------------------------------------------------------------------

SceneAnalysis analyse_scene(const Device& device, const Mesh& mesh, const View& view, const LightSpec& light,
                            const AnalysisOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneAnalysis a;
  a.view = view;
  const size_t nf = mesh.faces.size();
  const double cos_coplanar = std::cos(opt.coplanar_angle * kPi / 180), cos_crease = std::cos(opt.crease_angle * kPi / 180);
  // regions and edge kinds
  UnionFind uf(nf);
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
    const Vec3 ng = edge_direction(f, E.a, E.b) == edge_direction(g, E.a, E.b) ? g.normal * -1.0 : g.normal;
    const double c = dot(f.normal, ng);
    const Vec3 mid = (mesh.positions[size_t(E.a)] + mesh.positions[size_t(E.b)]) * 0.5;
    const Vec3 V = view.to_viewer(mid);
    if (c >= cos_coplanar) uf.join(E.faces[0], E.faces[1]);
    if ((dot(f.normal, V) > 0) != (dot(ng, V) > 0) && c < cos_coplanar) a.edge_kind[e] = EdgeKind::Silhouette;
    else if (c < cos_crease) a.edge_kind[e] = EdgeKind::Crease;
  }
  a.region_of_face.assign(nf, -1);
  std::vector<int> region_id(nf, -1);
  for (size_t f = 0; f < nf; ++f) {
    if (mesh.faces[f].area <= 0) continue;
    const int r = uf.find(int(f));
    if (region_id[size_t(r)] < 0) region_id[size_t(r)] = a.regions++;
    a.region_of_face[f] = region_id[size_t(r)];
  }
  // lighting
  const Vec3 L = light_direction(light, view);
  a.face_tone.assign(nf, 1.0);
  for (size_t f = 0; f < nf; ++f)
    if (mesh.faces[f].area > 0)
      a.face_tone[f] = phong(front_normal(mesh, mesh.faces[f], view), L, view.to_viewer(face_centre(mesh, mesh.faces[f])), light);
  // vertex lightness for accented outlines: mean tone of the faces around a vertex
  std::vector<double> vsum(mesh.positions.size(), 0), vcount(mesh.positions.size(), 0);
  for (size_t f = 0; f < nf; ++f)
    if (mesh.faces[f].area > 0)
      for (int i : mesh.faces[f].v) vsum[size_t(i)] += a.face_tone[f], vcount[size_t(i)] += 1;
  // edge samples: one per cell along the projected edge, clipped at the near plane
  VisibilityInput in;
  in.view = view;
  in.tris = project_triangles(mesh, view);
  in.edge_tol = float(0.002 * view.depth_scale);
  struct Span {
    size_t edge, first, count;  // the edge's samples: [first, first + count)
  };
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
  in.shadows = opt.shadows;
  if (opt.shadows) {
    const int side = std::clamp(std::max(view.width, view.height), 256, 4096);
    in.light = light_view(L, mesh, side);
    in.light_tris = project_triangles(mesh, in.light);
    in.to_light = L;
    in.shadow_bias = float(1e-4 * view.depth_scale);
    for (const Face& f : mesh.faces) in.normals.insert(in.normals.end(), {float(f.normal.x), float(f.normal.y), float(f.normal.z)});
  }
  a.vis = compute_visibility(device, in);
  // visible runs of samples become segments
  std::vector<uint8_t> edge_seen(mesh.edges.size(), 0);
  for (const Span& s : spans) {
    const Edge& E = mesh.edges[s.edge];
    const double ea = vcount[size_t(E.a)] ? vsum[size_t(E.a)] / vcount[size_t(E.a)] : 1;
    const double eb = vcount[size_t(E.b)] ? vsum[size_t(E.b)] / vcount[size_t(E.b)] : 1;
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
  if (opt.shadows)
    for (const auto& line : shadow_outlines(a.vis, a.region_of_face))
      for (size_t k = 0; k + 1 < line.size(); ++k) {
        VisibleSegment seg;
        seg.a = line[k];
        seg.b = line[k + 1];
        seg.ea = seg.eb = light.ambient;
        seg.kind = EdgeKind::Shadow;
        a.segments.push_back(seg);
      }
  // shaded areas: a region's lit cells and its shadowed cells
  const int w = view.width, h = view.height;
  struct Acc {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    size_t n = 0;
    double sx = 0, sy = 0;
    Vec3 s3;
    int face = -1;
  };
  std::vector<Acc> acc(size_t(a.regions) * 2);
  std::vector<uint8_t> face_seen(nf, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * size_t(w) + size_t(x);
      const int f = a.vis.buf.face[c];
      if (f < 0) continue;
      face_seen[size_t(f)] = 1;
      const uint8_t s = a.vis.shadow[c];
      Acc& q = acc[size_t(a.region_of_face[size_t(f)]) * 2 + (s == kCastShadow || s == kFacingAway ? 1 : 0)];
      q.x0 = std::min(q.x0, x), q.y0 = std::min(q.y0, y), q.x1 = std::max(q.x1, x), q.y1 = std::max(q.y1, y);
      ++q.n;
      q.sx += x + 0.5, q.sy += y + 0.5;
      q.s3 = q.s3 + view.unproject(x + 0.5, y + 0.5, a.vis.buf.depth[c]);
      if (q.face < 0) q.face = f;
    }
  for (uint8_t s : face_seen) a.visible_faces += s;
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
    const Vec3 c3 = q.s3 * (1.0 / double(q.n));
    const Vec3 n = front_normal(mesh, f, view);
    ar.target = ar.shadow ? light.ambient : a.face_tone[size_t(q.face)];
    // shading direction: the projected normal (6.3.2 a); faces seen head-on take a diagonal
    double x0 = 0, y0 = 0, d0 = 0, x1 = 0, y1 = 0, d1 = 0;
    const bool ok = view.project(c3, x0, y0, d0) && view.project(c3 + n * (0.05 * view.depth_scale), x1, y1, d1);
    const double dx = x1 - x0, dy = y1 - y0, l = std::hypot(dx, dy);
    const double scale = 0.05 * view.depth_scale * double(view.width) / std::max(view.u1 - view.u0, 1e-30) /
                         (view.perspective ? std::max(d0, 1e-30) : 1.0);
    ar.direction = ok && l > 0.05 * scale ? Vec2{dx / l, dy / l} : Vec2{std::sqrt(0.5), std::sqrt(0.5)};
    area_of[k] = int(a.areas.size());
    a.areas.push_back(std::move(ar));
  }
  for (uint8_t s : region_seen) a.visible_regions += s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * size_t(w) + size_t(x);
      const int f = a.vis.buf.face[c];
      if (f < 0) continue;
      const uint8_t s = a.vis.shadow[c];
      const int k = area_of[size_t(a.region_of_face[size_t(f)]) * 2 + (s == kCastShadow || s == kFacingAway ? 1 : 0)];
      if (k < 0) continue;
      ShadedArea& ar = a.areas[size_t(k)];
      ar.mask[size_t(y - ar.y0) * size_t(ar.x1 - ar.x0) + size_t(x - ar.x0)] = 1;
      ++ar.cells;
    }
  a.seconds = seconds_since(t0);
  return a;
}

// ---- strokes ----------------------------------------------------------------------------------

size_t outline_dabs(DabBatch& batch, const std::vector<VisibleSegment>& segments, const OutlineSpec& o,
                    const std::vector<std::shared_ptr<Pencil>>& pencils, double pressure_scale, uint32_t seed) {
  if (o.method == "none" || pencils.empty()) return 0;
  size_t total = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    const VisibleSegment& s = segments[i];
    if (!(o.edges & edge_bit(s.kind))) continue;
    const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) continue;
    const Vec2 t{dx / len, dy / len}, nrm{-t.y, t.x};
    const int strokes = o.method == "sketchy" ? o.sketch_strokes : 1;
    for (int k = 0; k < strokes; ++k) {
      const uint32_t sd = hash4(seed, uint32_t(i), uint32_t(k), 811);
      DrawItem item;
      StrokeSpec& st = item.stroke;
      st.path = PathKind::Polyline;
      st.spacing = 1;
      st.seed = sd;
      Character& ch = st.character;
      const double p = std::clamp(o.pressure * pressure_scale, 0.0, 1.0);
      ch.rotation = Curve::constant(90);  // perpendicular with the path (table 6.1)
      if (o.method == "uniform") {
        st.points = {s.a, s.b};
        ch.pressure = Curve::constant(p);
        ch.coefficients = Curve::constant(1.0);
        ch.waviness = Curve::constant(0.3);
        ch.waviness.noise = 0.2;
        ch.finger = Curve::constant(0.5);
        ch.slant = Curve::constant(20);
      } else if (o.method == "accented") {
        st.points = {s.a, s.b};
        if (o.accent == "sine") {
          ch.pressure.kind = Curve::Kind::Wave;
          ch.pressure.wave = 4;
          ch.pressure.value = p * 0.75;
          ch.pressure.amplitude = 0.25 * p;
          ch.pressure.wavelength = 0.5;
        } else {  // p(t) = 1 - e(t), scaled by the step
          ch.pressure.kind = Curve::Kind::Linear;
          ch.pressure.knots = {{0.0, std::clamp((1 - s.ea) * p / 0.8, 0.05, 1.0)},
                               {1.0, std::clamp((1 - s.eb) * p / 0.8, 0.05, 1.0)}};
        }
        ch.coefficients = Curve::constant(0.85);
        ch.waviness = Curve::constant(0.4);
        ch.waviness.turbulence = 0.3;
        ch.finger = Curve::constant(0.55);
        ch.slant = Curve::constant(30);
      } else {  // sketchy: quick strokes past the ends, offset sideways
        const double o1 = o.overshoot * len * (0.5 + unit_hash(sd, 1, 0, 0)) + 1;
        const double o2 = o.overshoot * len * (0.5 + unit_hash(sd, 2, 0, 0)) + 1;
        const double f1 = o.offset * (2 * unit_hash(sd, 3, 0, 0) - 1), f2 = o.offset * (2 * unit_hash(sd, 4, 0, 0) - 1);
        st.points = {{s.a.x - t.x * o1 + nrm.x * f1, s.a.y - t.y * o1 + nrm.y * f1},
                     {s.b.x + t.x * o2 + nrm.x * f2, s.b.y + t.y * o2 + nrm.y * f2}};
        ch.pressure = Curve::constant(p);
        ch.pressure.noise = 0.25;
        ch.coefficients = Curve::constant(0.6);
        ch.waviness = Curve::constant(0.6);
        ch.waviness.turbulence = 0.3;
        ch.finger = Curve::constant(0.65);
        ch.slant = Curve::constant(30);
      }
      const Pencil& pen = *pencils[size_t(k) % pencils.size()];
      total += add_draw_item(batch, item, pen.state(), pen.version());
    }
  }
  return total;
}

size_t shade_area_dabs(DabBatch& batch, const ShadedArea& area, const ShadingSpec& s, const ToneEntry& entry,
                       const Pencil& pencil, double pressure_scale, double tip_radius, uint32_t seed,
                       int first_pass) {
  if (s.method == "none" || entry.passes <= 0 || area.cells == 0) return 0;
  // directions of the layers (table 6.2: mass within +-45 degrees, cross-hatching across)
  static const double kMass[] = {0, 40, -40, 20, -20, 10, -10, 30};
  static const double kCross[] = {0, 60, -60, 30, -30, 90, 15, -15};
  static const double kHatch[] = {0, 4, -4, 2, -2, 5, -5, 1};
  static const double kFeather[] = {0, 15, -15, 8, -8, 12, -12, 4};
  const double* turns = s.method == "mass" ? kMass : s.method == "crosshatching" ? kCross
                        : s.method == "hatching" ? kHatch : kFeather;
  const int bw = area.x1 - area.x0, bh = area.y1 - area.y0;
  size_t total = 0;
  for (int pass = std::max(first_pass, 0); pass < entry.passes; ++pass) {
    const Vec2 sd = rotate(area.direction, turns[pass % 8]);
    const Vec2 pd{-sd.y, sd.x};  // the path runs across the shading direction (6.3.2 b)
    double smin = 1e300, smax = -1e300, tmin = 1e300, tmax = -1e300;
    for (int y = 0; y < bh; ++y)
      for (int x = 0; x < bw; ++x) {
        if (!area.mask[size_t(y) * size_t(bw) + size_t(x)]) continue;
        const double rx = area.x0 + x + 0.5 - area.centre.x, ry = area.y0 + y + 0.5 - area.centre.y;
        const double u = rx * sd.x + ry * sd.y, v = rx * pd.x + ry * pd.y;
        smin = std::min(smin, u), smax = std::max(smax, u), tmin = std::min(tmin, v), tmax = std::max(tmax, v);
      }
    const double margin = tip_radius + 1;
    const double smid = 0.5 * (smin + smax);
    const Vec2 c{area.centre.x + sd.x * smid, area.centre.y + sd.y * smid};
    MarkSpec m;
    m.kind = s.method == "mass" ? MarkSpec::Kind::Zigzag : s.method == "feathering" ? MarkSpec::Kind::Feathering
                                                                                    : MarkSpec::Kind::Hatching;
    m.path = {{c.x + pd.x * (tmin - margin), c.y + pd.y * (tmin - margin)}, {c.x + pd.x * (tmax + margin), c.y + pd.y * (tmax + margin)}};
    const double plen = tmax - tmin + 2 * margin;
    m.extent = smax - smin + 2 * margin;
    m.d = std::clamp(s.spacing / plen, 1e-4, 1.0);
    m.l = s.method == "feathering" ? 0.85 : 1.0;
    m.t1 = 1.0, m.t2 = 0.0;
    m.noise = s.method == "mass" ? 0.03 : 0.06;
    m.spacing = s.dab_spacing;
    m.seed = hash4(seed, uint32_t(pass), 0, 821);
    m.clip_mask = area.mask;
    m.mask_width = bw, m.mask_height = bh;
    m.mask_x0 = area.x0, m.mask_y0 = area.y0;
    Character& ch = m.character;
    ch.pressure = Curve::constant(std::clamp(entry.pressure * pressure_scale, 0.0, 1.0));
    ch.slant = Curve::constant(method_slant(s.method));
    ch.rotation = Curve::constant(90);
    ch.finger = Curve::constant(0.55);
    ch.coefficients = Curve::constant(s.method == "mass" ? 0.85 : s.method == "feathering" ? 0.75 : 0.9);
    ch.waviness = Curve::constant(s.method == "feathering" ? 0.5 : 0.3);
    ch.waviness.noise = 0.2;
    DrawItem item;
    item.is_mark = true;
    item.mark = std::move(m);
    total += add_draw_item(batch, item, pencil.state(), pencil.version());
  }
  return total;
}

// ---- tone value chart -------------------------------------------------------------------------

size_t ToneChart::lookup(double target) const {
  size_t best = 0;
  double err = 1e300;
  for (size_t i = 0; i < entries.size(); ++i) {
    const double e = std::fabs(entries[i].av - target);
    if (e < err) err = e, best = i;
  }
  return best;
}

std::shared_ptr<const ToneChart> tone_chart(const std::shared_ptr<Device>& device, const ParamSet& paper,
                                            const ShadingSpec& shading) {
  const ChartSpec& cs = shading.chart;
  std::ostringstream key;
  key.precision(17);
  key << device->name << '|' << device->kind << '|' << param_key(paper, "paper") << '|' << param_key(shading.pencil, "pencil")
      << '|' << shading.method << ' ' << shading.spacing << ' ' << shading.dab_spacing << '|' << cs.approach << ' '
      << cs.size << ' ' << cs.pressure << ' ' << cs.max_passes;
  for (const auto& g : cs.grades) key << ' ' << g;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const ToneChart>> cache;
  {
    std::lock_guard<std::mutex> g(mutex);
    auto it = cache.find(key.str());
    if (it != cache.end()) return it->second;
  }
  auto chart = std::make_shared<ToneChart>();
  // swatch: large against the tip; measured inside, away from the clipped border
  auto base = make_pencil(shading.pencil, "");
  const double dpi = paper.get_float("dpi");
  const double r = tip_radius_cells(base->state(), dpi, method_slant(shading.method));
  const int S = int(std::clamp(std::ceil(6 * r), 64.0, 256.0));
  const int inner = int(std::ceil(r)) + 1;
  chart->swatch = S;
  Paper sw(device, S, S);
  sw.pending = paper;
  sw.commit();
  ShadedArea area;
  area.x0 = area.y0 = 0;
  area.x1 = area.y1 = S;
  area.mask.assign(size_t(S) * size_t(S), 1);
  area.cells = size_t(S) * size_t(S);
  area.centre = {S / 2.0, S / 2.0};
  area.direction = {std::cos(40 * kPi / 180), std::sin(40 * kPi / 180)};
  std::map<std::string, std::shared_ptr<Pencil>> pencils;
  std::vector<float> I(size_t(S) * size_t(S));
  float darkest_cell = 1;
  const auto measure = [&](ToneEntry& e) {
    sw.read(PLB_FIELD_INTENSITY, I.data());
    std::vector<float> v;
    double sum = 0;
    for (int y = inner; y < S - inner; ++y)
      for (int x = inner; x < S - inner; ++x) {
        v.push_back(I[size_t(y) * size_t(S) + size_t(x)]);
        sum += v.back();
      }
    std::sort(v.begin(), v.end());
    darkest_cell = v.front();
    e.av = sum / double(v.size());
    e.vmin = v[v.size() / 20];
    e.vmax = v[v.size() - 1 - v.size() / 20];
  };
  // Candidates: series of passes laid one at a time on a clean swatch, each pass measured
  // (6.3.1: darker values take more passes). A pass that leaves black specks in the deep
  // valleys of the tooth (the model's deposit has no cap per cell, so they saturate long
  // before the rest) ends its series: a light tone with black specks is no value of a chart.
  const int cap = cs.max_passes;
  std::vector<ToneEntry> candidates;
  const auto series = [&](const std::string& grade, double p) {
    ToneEntry e;
    e.grade = grade;
    e.pressure = p;
    auto& pen = pencils[grade];
    if (!pen) pen = make_pencil(shading.pencil, grade);
    sw.clear();
    for (int np = 1; np <= cap; ++np) {
      e.passes = np;
      DabBatch b;
      shade_area_dabs(b, area, shading, e, *pen, 1.0, r, 0x51a7c4u, np - 1);
      sw.apply(b);
      measure(e);
      if (e.av > 0.7 && darkest_cell < 0.05) break;
      candidates.push_back(e);
    }
  };
  const bool single = cs.approach == "single";
  ToneEntry white;
  sw.clear();
  measure(white);
  white.passes = 0;
  const int n = cs.size - 1;  // simulated entries; the last one is the white of the paper
  const double top = std::min(0.92, white.av - 0.02);
  if (single) {
    // one pencil; the pressure of a value is p = 1 - av (6.3.1 a), for values spread over the
    // range, and full pressure for the darkest
    for (int k = 0; k < n; ++k) series(shading.pencil.get_string("grade"), std::clamp(1 - (0.1 + (top - 0.1) * k / std::max(n - 1, 1)), 0.05, 1.0));
    series(shading.pencil.get_string("grade"), 1.0);
  } else {
    // grades from the softest to the hardest (whatever order the scene lists), one pressure
    std::vector<std::string> grades = cs.grades;
    std::stable_sort(grades.begin(), grades.end(),
                     [](const std::string& x, const std::string& y) { return grade_index(x) > grade_index(y); });
    grades.erase(std::unique(grades.begin(), grades.end()), grades.end());
    for (const auto& g : grades) series(g, cs.pressure);
  }
  if (candidates.empty()) fail(PLB_ERROR_INVALID_OPERATION, "the chart's pencils leave no tone on this paper");
  double dark = 1;
  for (const auto& c : candidates) dark = std::min(dark, c.av);
  // values evenly spread from the darkest to `top`, each the candidate nearest to its target
  // among those darker than the value before: the chart is monotone by what was measured
  std::vector<ToneEntry> entries;
  double lighter = white.av;
  for (int k = n - 1; k >= 0; --k) {
    const double target = dark + (std::max(top, dark) - dark) * (n > 1 ? double(k) / double(n - 1) : 0);
    // distance to the target; with one pencil, also to the rule p = 1 - av; then fewer passes
    const auto cost = [&](const ToneEntry& c) {
      return std::fabs(c.av - target) + (single ? 0.1 * std::fabs(c.pressure - (1 - c.av)) : 0) + 1e-4 * c.passes;
    };
    const ToneEntry* best = nullptr;
    for (const auto& c : candidates)
      if (c.av < lighter - 0.003 && (!best || cost(c) < cost(*best))) best = &c;
    if (!best) break;  // the pencils reach no darker value: a shorter chart
    entries.insert(entries.begin(), *best);
    lighter = best->av;
  }
  chart->entries = entries;
  chart->entries.push_back(white);
  // the chart as an image: each entry's swatch again, side by side (fig. 6.8)
  chart->image.assign(size_t(S) * size_t(S) * size_t(cs.size), float(white.av));
  for (int i = 0; i < n; ++i) {
    const ToneEntry& e = chart->entries[size_t(i)];
    sw.clear();
    DabBatch b;
    shade_area_dabs(b, area, shading, e, *pencils[e.grade], 1.0, r, 0x51a7c4u);
    sw.apply(b);
    sw.read(PLB_FIELD_INTENSITY, I.data());
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x)
        chart->image[size_t(y) * size_t(S) * size_t(cs.size) + size_t(i) * size_t(S) + size_t(x)] = I[size_t(y) * size_t(S) + size_t(x)];
  }
  std::lock_guard<std::mutex> g(mutex);
  cache[key.str()] = chart;
  return chart;
}

// ---- rendering ----------------------------------------------------------------------------------

void scene_paper_size(const SceneSpec& scene, const Mesh& mesh, int& width, int& height) {
  if (scene.size < 16 || scene.size > 16384) fail(PLB_ERROR_OUT_OF_RANGE, "paper size must be in [16, 16384] cells");
  if (!(scene.aspect == 0 || (scene.aspect >= 0.1 && scene.aspect <= 10)))
    fail(PLB_ERROR_OUT_OF_RANGE, "aspect must be 0 (automatic) or in [0.1, 10]");
  const double aspect = scene.aspect > 0 ? scene.aspect : preferred_aspect(scene.camera, mesh);
  width = aspect >= 1 ? scene.size : std::max(16, int(std::lround(scene.size * aspect)));
  height = aspect >= 1 ? std::max(16, int(std::lround(scene.size / aspect))) : scene.size;
}

std::unique_ptr<Paper> render_scene(const std::shared_ptr<Device>& device, const SceneSpec& scene0,
                                    const RenderCallbacks& cb, RenderReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneSpec scene = scene0;
  if (scene.steps.empty()) scene.steps = default_steps();
  for (auto& st : scene.steps) apply_method_defaults(st);
  if (!(scene.crease_angle >= 0 && scene.crease_angle <= 180) || !(scene.coplanar_angle >= 0 && scene.coplanar_angle <= 45))
    fail(PLB_ERROR_OUT_OF_RANGE, "crease_angle must be in [0, 180] and coplanar_angle in [0, 45] degrees");
  const LightSpec& l = scene.light;
  if (!(l.ambient >= 0 && l.ambient <= 1 && l.diffuse >= 0 && l.diffuse <= 1 && l.specular >= 0 && l.specular <= 1 &&
        l.shininess >= 1 && l.shininess <= 1000 && std::isfinite(l.azimuth) && std::isfinite(l.elevation)))
    fail(PLB_ERROR_OUT_OF_RANGE, "light: ambient, diffuse and specular must be in [0, 1], shininess in [1, 1000]");
  RenderReport rep;
  auto progress = [&](const std::string& stage, double f) {
    if (cb.progress && !cb.progress(stage, std::clamp(f, 0.0, 1.0)))
      fail(PLB_ERROR_CANCELLED, "rendering was cancelled during " + stage);
  };
  progress("model", 0);
  Mesh mesh = load_obj(scene.model);
  rep.notices = mesh.notices;
  rep.faces = mesh.faces.size(), rep.triangles = mesh.triangles.size(), rep.edges = mesh.edges.size();
  int W, H;
  scene_paper_size(scene, mesh, W, H);
  rep.width = W, rep.height = H;
  const View view = make_view(scene.camera, mesh, W, H);
  // the paper first: a paper too large for the device fails before any work
  auto paper = std::make_unique<Paper>(device, W, H);
  paper->pending = scene.paper;
  paper->commit();
  progress("visibility", 0.01);
  AnalysisOptions ao;
  ao.crease_angle = scene.crease_angle, ao.coplanar_angle = scene.coplanar_angle, ao.shadows = scene.light.shadows;
  const SceneAnalysis an = analyse_scene(*device, mesh, view, scene.light, ao);
  if (an.visible_faces == 0)
    fail(PLB_ERROR_INVALID_OPERATION, "no part of the model is in front of the camera and on the paper");
  rep.visibility_seconds = an.seconds;
  rep.visible_faces = an.visible_faces, rep.regions = size_t(an.regions), rep.visible_regions = an.visible_regions;
  rep.visible_edges = an.visible_edges, rep.segments = an.segments.size(), rep.areas = an.areas.size();
  progress("tone value charts", 0.05);
  const auto tc = std::chrono::steady_clock::now();
  std::vector<std::shared_ptr<const ToneChart>> charts(scene.steps.size());
  for (size_t i = 0; i < scene.steps.size(); ++i)
    if (scene.steps[i].shading.method != "none") {
      charts[i] = tone_chart(device, paper->committed(), scene.steps[i].shading);
      progress("tone value charts", 0.05 + 0.1 * double(i + 1) / double(scene.steps.size()));
    }
  rep.chart_seconds = seconds_since(tc);
  const double dpi = paper->committed().get_float("dpi");
  size_t units = 0;
  for (const auto& st : scene.steps) units += size_t(st.repeat);
  size_t unit = 0;
  for (size_t si = 0; si < scene.steps.size(); ++si) {
    const StepSpec& st = scene.steps[si];
    std::vector<std::shared_ptr<Pencil>> outline_pencils;
    for (const auto& p : st.outline.pencils) outline_pencils.push_back(make_pencil(p, ""));
    std::map<std::string, std::shared_ptr<Pencil>> shade_pencils;
    for (int rpt = 0; rpt < st.repeat; ++rpt, ++unit) {
      const std::string stage = "step " + std::to_string(si + 1) + (st.name.empty() ? "" : " (" + st.name + ")");
      const double f0 = 0.15 + 0.85 * double(unit) / double(units), f1 = 0.15 + 0.85 * double(unit + 1) / double(units);
      progress(stage, f0);
      const uint32_t seed = hash4(scene.seed, uint32_t(si), uint32_t(rpt), 907);
      auto to = std::chrono::steady_clock::now();
      DabBatch batch;
      rep.outline_dabs += outline_dabs(batch, an.segments, st.outline, outline_pencils, st.pressure_scale, seed);
      paper->apply(batch);
      rep.grains += paper->last_apply().grains;
      batch.clear();
      rep.outline_seconds += seconds_since(to);
      if (charts[si]) {
        auto ts = std::chrono::steady_clock::now();
        const ToneChart& chart = *charts[si];
        for (size_t k = 0; k < an.areas.size(); ++k) {
          const ShadedArea& ar = an.areas[k];
          const ToneEntry& e = chart.entries[chart.lookup(ar.target)];
          if (e.passes == 0) continue;
          auto& pen = shade_pencils[e.grade];
          if (!pen) pen = make_pencil(st.shading.pencil, e.grade);
          const double r = tip_radius_cells(pen->state(), dpi, method_slant(st.shading.method));
          rep.shading_dabs += shade_area_dabs(batch, ar, st.shading, e, *pen, st.pressure_scale, r,
                                              hash4(seed, uint32_t(ar.region), ar.shadow ? 1u : 0u, 911));
          if (batch.dabs.size() >= (size_t(1) << 18) || k + 1 == an.areas.size()) {
            paper->apply(batch);
            rep.grains += paper->last_apply().grains;
            batch.clear();
            progress(stage, f0 + (f1 - f0) * double(k + 1) / double(an.areas.size()));
          }
        }
        rep.shading_seconds += seconds_since(ts);
      }
      if (cb.frame) cb.frame(int(si), rpt, st.name, *paper);
      progress(stage, f1);
    }
  }
  rep.total_seconds = seconds_since(t0);
  rep.device_bytes = paper->bytes();
  if (report) *report = rep;
  return paper;
}

}  // namespace plb
