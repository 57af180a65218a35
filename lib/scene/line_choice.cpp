#include "scene/line_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/geometry.h"
#include "scene/marks.h"

namespace plb {

namespace {

double length(Vec2 a, Vec2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Whether face f walks from a to b (its neighbour across a consistently oriented edge walks b to a).
bool walks(const Face& f, int a, int b) {
  for (size_t i = 0; i < f.v.size(); ++i)
    if (f.v[i] == a && f.v[(i + 1) % f.v.size()] == b) return true;
  return false;
}

// The angle in degrees between the normals of the two faces at a mesh edge (0 when flat; 180
// for an edge with another count of faces).
double dihedral_degrees(const Mesh& mesh, int edge) {
  if (edge < 0 || size_t(edge) >= mesh.edges.size()) return 180;
  const Edge& E = mesh.edges[size_t(edge)];
  if (E.faces.size() != 2) return 180;
  const Face &f = mesh.faces[size_t(E.faces[0])], &g = mesh.faces[size_t(E.faces[1])];
  const double sign = walks(f, E.a, E.b) == walks(g, E.a, E.b) ? -1.0 : 1.0;
  return std::acos(std::clamp(sign * dot(f.normal, g.normal), -1.0, 1.0)) * 180 / kPi;
}

// A kept piece of line: where it runs, its direction and length.
struct Piece {
  Vec2 a, d;
  double len;
};

// The kept pieces, found by the buckets their sample points fall in.
class KeptLines {
 public:
  explicit KeptLines(double bucket) : b_(bucket) {}
  void add(Vec2 a, Vec2 b) {
    const double l = length(a, b);
    if (l < 1e-9) return;
    const int id = int(pieces_.size());
    pieces_.push_back({a, {(b.x - a.x) / l, (b.y - a.y) / l}, l});
    stamp_.push_back(0);
    const int n = int(std::ceil(l / (0.5 * b_)));
    int64_t last = INT64_MIN;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      const int64_t k = key(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
      if (k != last) grid_[k].push_back(id), last = k;
    }
  }
  // Whether p, on a line along u, lies beside a kept parallel piece (within `dist` of it, its
  // foot on the piece by more than `margin`, or a quarter of a short piece, from either end:
  // not a piece that continues it).
  bool crowded(Vec2 p, Vec2 u, double dist, double margin, double cos_parallel) {
    ++query_;
    const int64_t cx = cell(p.x), cy = cell(p.y);
    const int reach = int(std::ceil(dist / b_)) + 1;
    for (int64_t y = cy - reach; y <= cy + reach; ++y)
      for (int64_t x = cx - reach; x <= cx + reach; ++x) {
        const auto it = grid_.find(pack(x, y));
        if (it == grid_.end()) continue;
        for (int id : it->second) {
          if (stamp_[size_t(id)] == query_) continue;
          stamp_[size_t(id)] = query_;
          const Piece& q = pieces_[size_t(id)];
          if (std::fabs(u.x * q.d.x + u.y * q.d.y) < cos_parallel) continue;
          const double rx = p.x - q.a.x, ry = p.y - q.a.y;
          const double t = rx * q.d.x + ry * q.d.y;
          const double m = std::min(margin, 0.25 * q.len);
          if (t < m || t > q.len - m) continue;
          if (std::fabs(rx * q.d.y - ry * q.d.x) < dist) return true;
        }
      }
    return false;
  }

 private:
  int64_t cell(double v) const { return int64_t(std::floor(v / b_)); }
  static int64_t pack(int64_t x, int64_t y) { return int64_t((uint64_t(y) << 32) ^ uint64_t(uint32_t(x))); }
  int64_t key(double x, double y) const { return pack(cell(x), cell(y)); }
  double b_;
  std::vector<Piece> pieces_;
  std::vector<uint64_t> stamp_;
  uint64_t query_ = 0;
  std::unordered_map<int64_t, std::vector<int>> grid_;
};

// The parts of s not crowded by kept lines: runs of uncrowded sample points half a width apart,
// each at least a width long; s itself when no point is crowded.
std::vector<VisibleSegment> uncrowded_parts(const VisibleSegment& s, KeptLines& kept, double dist, const LineChoice& c) {
  const double l = length(s.a, s.b);
  const Vec2 u{(s.b.x - s.a.x) / l, (s.b.y - s.a.y) / l};
  const int n = std::max(2, int(std::ceil(l / (0.5 * c.width))));
  const double cos_parallel = std::cos(c.parallel_angle * kPi / 180);
  std::vector<uint8_t> free(size_t(n) + 1);
  size_t nfree = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    free[size_t(i)] = !kept.crowded({s.a.x + (s.b.x - s.a.x) * t, s.a.y + (s.b.y - s.a.y) * t}, u, dist, 0.5 * c.width, cos_parallel);
    nfree += free[size_t(i)];
  }
  if (nfree == free.size()) return {s};
  std::vector<VisibleSegment> out;
  for (int i = 0; i <= n;) {
    if (!free[size_t(i)]) { ++i; continue; }
    int j = i;
    while (j + 1 <= n && free[size_t(j) + 1]) ++j;
    const double t0 = i == 0 ? 0 : (i - 0.5) / n, t1 = j == n ? 1 : (j + 0.5) / n;
    if ((t1 - t0) * l >= c.width) {
      VisibleSegment p = s;
      p.a = {s.a.x + (s.b.x - s.a.x) * t0, s.a.y + (s.b.y - s.a.y) * t0};
      p.b = {s.a.x + (s.b.x - s.a.x) * t1, s.a.y + (s.b.y - s.a.y) * t1};
      p.ea = s.ea + (s.eb - s.ea) * t0, p.eb = s.ea + (s.eb - s.ea) * t1;
      out.push_back(p);
    }
    i = j + 1;
  }
  return out;
}

// The length of the connected group (ends within `tol` of each other) of each piece.
std::vector<double> group_lengths(const std::vector<VisibleSegment>& pieces, double tol) {
  std::unordered_map<int64_t, std::vector<size_t>> ends;  // bucket -> piece
  const auto cell = [&](double v) { return int64_t(std::floor(v / tol)); };
  const auto pack = [](int64_t x, int64_t y) { return int64_t((uint64_t(y) << 32) ^ uint64_t(uint32_t(x))); };
  for (size_t i = 0; i < pieces.size(); ++i)
    for (Vec2 p : {pieces[i].a, pieces[i].b}) ends[pack(cell(p.x), cell(p.y))].push_back(i);
  std::vector<int> group(pieces.size(), -1);
  std::vector<double> group_len;
  for (size_t s = 0; s < pieces.size(); ++s) {
    if (group[s] >= 0) continue;
    const int g = int(group_len.size());
    group_len.push_back(0);
    std::vector<size_t> todo{s};
    group[s] = g;
    while (!todo.empty()) {
      const size_t i = todo.back();
      todo.pop_back();
      group_len.back() += length(pieces[i].a, pieces[i].b);
      for (Vec2 p : {pieces[i].a, pieces[i].b})
        for (int64_t y = cell(p.y) - 1; y <= cell(p.y) + 1; ++y)
          for (int64_t x = cell(p.x) - 1; x <= cell(p.x) + 1; ++x) {
            const auto it = ends.find(pack(x, y));
            if (it == ends.end()) continue;
            for (size_t j : it->second) {
              if (group[j] >= 0) continue;
              const VisibleSegment& o = pieces[j];
              if (std::min(length(p, o.a), length(p, o.b)) > tol) continue;
              group[j] = g, todo.push_back(j);
            }
          }
    }
  }
  std::vector<double> out(pieces.size());
  for (size_t i = 0; i < pieces.size(); ++i) out[i] = group_len[size_t(group[i])];
  return out;
}

}  // namespace

LineRoom segment_room(const std::vector<VisibleSegment>& segments, const Mesh& mesh, const SceneAnalysis& an) {
  // per region: its cells on the paper and the length of the visible lines around it
  LineRoom out;
  out.cells.assign(size_t(an.regions), 0);
  std::vector<double> border(size_t(an.regions), 0);
  for (const ShadedArea& ar : an.areas)
    if (ar.region >= 0 && ar.region < an.regions) out.cells[size_t(ar.region)] += double(ar.cells);
  // the regions on either side of a segment (one when both faces are in it; none for shadows)
  const auto regions_of = [&](const VisibleSegment& s) {
    std::vector<int> r;
    if (s.edge < 0 || size_t(s.edge) >= mesh.edges.size()) return r;
    for (int face : mesh.edges[size_t(s.edge)].faces) {
      const int g = size_t(face) < an.region_of_face.size() ? an.region_of_face[size_t(face)] : -1;
      if (g >= 0 && std::find(r.begin(), r.end(), g) == r.end()) r.push_back(g);
    }
    return r;
  };
  std::vector<std::vector<int>> sides(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    sides[i] = regions_of(segments[i]);
    for (int r : sides[i]) border[size_t(r)] += length(segments[i].a, segments[i].b);
  }
  out.room.assign(segments.size(), 1e300);
  out.inner.assign(segments.size(), -1);
  out.fold.assign(segments.size(), 0);
  const DepthBuffer& buf = an.vis.buf;
  const auto covered = [&](double x, double y) {
    const int cx = int(std::floor(x)), cy = int(std::floor(y));
    return cx >= 0 && cy >= 0 && cx < buf.width && cy < buf.height && buf.face[size_t(cy) * size_t(buf.width) + size_t(cx)] >= 0;
  };
  for (size_t i = 0; i < segments.size(); ++i) {
    const VisibleSegment& s = segments[i];
    const double l = length(s.a, s.b);
    if (s.kind != EdgeKind::Silhouette || l < 1e-9 || buf.face.empty()) continue;
    // a fold: the model on both sides of the silhouette, 3 cells off its middle
    const Vec2 m{0.5 * (s.a.x + s.b.x), 0.5 * (s.a.y + s.b.y)}, n{-(s.b.y - s.a.y) / l * 3, (s.b.x - s.a.x) / l * 3};
    out.fold[i] = covered(m.x + n.x, m.y + n.y) && covered(m.x - n.x, m.y - n.y);
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    const size_t faces = segments[i].edge >= 0 && size_t(segments[i].edge) < mesh.edges.size() ? mesh.edges[size_t(segments[i].edge)].faces.size() : 0;
    if (sides[i].size() == 1 && faces >= 2) out.inner[i] = sides[i][0];
    for (int r : sides[i])
      if (border[size_t(r)] > 0) out.room[i] = std::min(out.room[i], 2 * out.cells[size_t(r)] / border[size_t(r)]);
  }
  return out;
}

double line_importance(const VisibleSegment& s, const Mesh& mesh, const LineChoice& c) {
  switch (s.kind) {
    case EdgeKind::Silhouette: return 6;
    case EdgeKind::Boundary: return 5;
    case EdgeKind::Material: return 3;
    case EdgeKind::Shadow: return 2.5;
    case EdgeKind::Polygon: return 0;
    case EdgeKind::Crease: break;
  }
  const double angle = dihedral_degrees(mesh, s.edge);
  return (angle >= c.strong_angle ? 3.5 : 1) + angle / 180;
}

std::vector<VisibleSegment> choose_lines(const std::vector<VisibleSegment>& segments, const Mesh& mesh,
                                         const LineChoice& c, const LineRoom* room) {
  if (!(c.width > 0)) return segments;
  const std::vector<double> group = group_lengths(segments, std::max(3.0, c.width));
  std::vector<double> rank(segments.size()), len(segments.size());
  std::vector<size_t> order;
  std::vector<std::vector<VisibleSegment>> parts(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    rank[i] = line_importance(segments[i], mesh, c), len[i] = length(segments[i].a, segments[i].b);
    if (room && room->fold[i]) rank[i] = 4.9;  // below the outline of the figure, counted in its region's ink
    const bool form = segments[i].kind == EdgeKind::Silhouette || segments[i].kind == EdgeKind::Boundary;
    if (!(len[i] > 1e-9 && (c.edges & edge_bit(segments[i].kind)))) parts[i] = {segments[i]};  // not chosen among
    else if (form || !room || room->room[i] >= c.min_room * c.width) order.push_back(i);
    // else: a line between faces narrower on the paper than the lead would cover them: it goes
  }
  // the most important first; among equals those of the longest group, the longest, the first
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (rank[a] != rank[b]) return rank[a] > rank[b];
    if (group[a] != group[b]) return group[a] > group[b];
    return len[a] != len[b] ? len[a] > len[b] : a < b;
  });
  KeptLines kept(std::max(1.0, c.width * c.weak_spacing));
  std::vector<double> ink(room ? room->cells.size() : 0, 0);  // cells the lines inside each region cover
  for (size_t i : order) {
    const bool weak = segments[i].kind == EdgeKind::Crease && rank[i] < 3.5;
    const int inside = room && rank[i] < 5 ? room->inner[i] : -1;  // silhouettes and boundaries: no budget
    if (inside >= 0 && ink[size_t(inside)] + len[i] * c.width > c.ink * room->cells[size_t(inside)]) continue;
    parts[i] = uncrowded_parts(segments[i], kept, c.width * (weak ? c.weak_spacing : c.spacing), c);
    for (const VisibleSegment& p : parts[i]) {
      kept.add(p.a, p.b);
      if (inside >= 0) ink[size_t(inside)] += length(p.a, p.b) * c.width;
    }
  }
  // tiny groups among the drawn parts go; the choice keeps the segments' order
  std::vector<VisibleSegment> drawn;
  for (size_t i : order) drawn.insert(drawn.end(), parts[i].begin(), parts[i].end());
  const std::vector<double> drawn_group = group_lengths(drawn, std::max(3.0, c.width));
  size_t k = 0;
  for (size_t i : order) {
    std::vector<VisibleSegment> left;
    for (const VisibleSegment& p : parts[i])
      if (drawn_group[k++] >= c.min_chain * c.width) left.push_back(p);
    parts[i] = std::move(left);
  }
  std::vector<VisibleSegment> chosen;
  for (const auto& p : parts) chosen.insert(chosen.end(), p.begin(), p.end());
  return chosen;
}

std::vector<VisibleSegment> choose_scene_lines(const SceneAnalysis& an, const Mesh& mesh, const SceneSpec& scene,
                                               const ParamSet& paper) {
  LineChoice c;
  const double dpi = paper.get_float("dpi");
  c.width = kLineWidthMm * dpi / 25.4;
  c.edges = 0;
  double widest = 0;  // the widest line the steps draw (their pencils' sharpened points)
  for (const StepSpec& st : scene.steps)
    if (st.outline.method != OutlineMethod::None) {
      c.edges |= st.outline.edges;
      if (!st.outline.pencils.empty())
        widest = std::max(widest, line_width_cells(make_pencil(st.outline.pencils.front(), "")->state(), dpi));
    }
  if (widest > 0) c.width = widest;
  const LineRoom room = segment_room(an.segments, mesh, an);
  return choose_lines(an.segments, mesh, c, &room);
}

}  // namespace plb
