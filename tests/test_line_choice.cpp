// Line choice (issue 22): the outline keeps the lines that carry the form and drops or merges
// what is shorter or closer together on the paper than the lead can draw. Synthetic segments
// with known answers, then dense meshes the test makes (a bumpy sphere, a tower of thin boxes,
// a house with a stepped roof), rendered small: far fewer strokes, the silhouette still drawn,
// the area tones near their targets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "scene/demo_models.h"
#include "scene/line_choice.h"
#include "scene/marks.h"
#include "scene/render.h"
#include "scene/scene_json.h"
#include "support.h"

using namespace plbtest;
using plb::EdgeKind;
using plb::Vec2;
using plb::Vec3;
using plb::VisibleSegment;

namespace {

VisibleSegment seg(Vec2 a, Vec2 b, EdgeKind k) {
  VisibleSegment s;
  s.a = a, s.b = b, s.kind = k;
  return s;
}

double total_length(const std::vector<VisibleSegment>& v, EdgeKind k) {
  double l = 0;
  for (const auto& s : v)
    if (s.kind == k) l += std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
  return l;
}

// A sphere whose radius wanders (a scanned, dense surface): many creases and small folds.
plb::PolyModel bumpy_sphere(int segments, int rings, double amplitude) {
  plb::PolyModel m;
  m.sphere({0, 0, 0}, 1, segments, rings);
  for (Vec3& p : m.positions) {
    const double r = 1 + amplitude * std::sin(9 * p.x + 2) * std::sin(11 * p.y + 1) * std::sin(10 * p.z) +
                     0.3 * amplitude * std::sin(37 * p.x + 23 * p.y + 29 * p.z);
    p = p * r;
  }
  return m;
}

// A tower of thin boxes, every other one set in: a crease along each box, a few cells apart.
plb::PolyModel tower(int boxes) {
  plb::PolyModel m;
  const double h = 6.0 / boxes;
  for (int i = 0; i < boxes; ++i) {
    const double in = i % 2 ? 0.03 : 0;
    m.box({-0.5 + in, i * h, -0.5 + in}, {0.5 - in, (i + 1) * h, 0.5 - in});
  }
  return m;
}

// A house whose gable roof is a staircase of `steps` treads and risers each side (shingles):
// four walls (open at the ground), the stepped gable ends in the walls' planes, and a ridge.
plb::PolyModel house(int steps) {
  plb::PolyModel m;
  const auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) { m.polygons.push_back({m.vertex(a), m.vertex(b), m.vertex(c), m.vertex(d)}); };
  quad({-2, 0, -1.5}, {-2, 0, 1.5}, {-2, 2, 1.5}, {-2, 2, -1.5});
  quad({2, 0, 1.5}, {2, 0, -1.5}, {2, 2, -1.5}, {2, 2, 1.5});
  quad({-2, 0, 1.5}, {2, 0, 1.5}, {2, 2, 1.5}, {-2, 2, 1.5});
  quad({2, 0, -1.5}, {-2, 0, -1.5}, {-2, 2, -1.5}, {2, 2, -1.5});
  const double ridge = 1.5;  // above the walls
  const auto y = [&](int i) { return 2 + ridge * i / steps; };
  const auto z = [&](int i, int side) { return side * 1.5 * (1 - double(i) / steps); };
  for (int side = -1; side <= 1; side += 2) {
    for (int i = 0; i < steps; ++i) {
      // the riser at z(i) from y(i) to y(i + 1), the tread at y(i + 1) on to z(i + 1)
      const Vec3 a{-2, y(i), z(i, side)}, b{2, y(i), z(i, side)}, c{2, y(i + 1), z(i, side)}, d{-2, y(i + 1), z(i, side)};
      const Vec3 e{2, y(i + 1), z(i + 1, side)}, f{-2, y(i + 1), z(i + 1, side)};
      if (side > 0) quad(a, b, c, d), quad(d, c, e, f);
      else quad(b, a, d, c), quad(c, d, f, e);
    }
  }
  // the gable ends at x = -2 and x = 2: up the staircase of z > 0, down that of z < 0
  for (double x : {-2.0, 2.0}) {
    std::vector<int> g;
    for (int i = 0; i < steps; ++i) g.push_back(m.vertex({x, y(i), z(i, 1)})), g.push_back(m.vertex({x, y(i + 1), z(i, 1)}));
    g.push_back(m.vertex({x, y(steps), 0}));
    for (int i = steps - 1; i >= 0; --i) g.push_back(m.vertex({x, y(i + 1), z(i, -1)})), g.push_back(m.vertex({x, y(i), z(i, -1)}));
    if (x > 0) std::reverse(g.begin(), g.end());
    m.polygons.push_back(g);
  }
  return m;
}

// A house whose flat gable roof is laid in `rows` strips along the ridge, of two materials in
// turn (shingles in two colours): each side one region, crossed by a material edge every strip.
plb::PolyModel striped_house(int rows, std::vector<int>& material) {
  plb::PolyModel m;
  m.gable({-2, 0, -1.5}, {2, 3.5, 1.5}, 2, 3.5);
  // the roof's two faces (the last but one and the last) give way to strips
  const std::vector<int> sides[2] = {m.polygons[5], m.polygons[6]};
  m.polygons.resize(5);
  material.assign(5, 0);
  for (const auto& f : sides) {
    // f: eave corner, ridge corner, ridge corner, eave corner (counter-clockwise from outside)
    const Vec3 p0 = m.positions[size_t(f[0])], p1 = m.positions[size_t(f[1])], p2 = m.positions[size_t(f[2])],
               p3 = m.positions[size_t(f[3])];
    for (int i = 0; i < rows; ++i) {
      const double t0 = double(i) / rows, t1 = double(i + 1) / rows;
      const auto at = [&](Vec3 a, Vec3 b, double t) { return a + (b - a) * t; };
      // strips from the eave (p0 -> p3 side) up to the ridge (p1 -> p2 side)
      m.polygons.push_back({m.vertex(at(p0, p1, t0)), m.vertex(at(p0, p1, t1)), m.vertex(at(p3, p2, t1)), m.vertex(at(p3, p2, t0))});
      material.push_back(1 + i % 2);
    }
  }
  return m;
}

struct Dense {
  const char* name;
  plb::PolyModel model;
  std::vector<int> material;  // per polygon (0: none named), empty: none
};

std::string write_model(const Dense& d) {
  const std::string path = std::string("line_choice_") + d.name + ".obj";
  if (d.material.empty()) {
    plb::write_obj(path, d.model.positions, d.model.polygons, d.name);
    return path;
  }
  std::string text;
  for (const Vec3& p : d.model.positions) text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  for (size_t f = 0; f < d.model.polygons.size(); ++f) {
    if (d.material[f]) text += "usemtl shingle" + std::to_string(d.material[f]) + "\n";
    text += "f";
    for (int v : d.model.polygons[f]) text += " " + std::to_string(v + 1);
    text += "\n";
  }
  return write_text(path, text);
}

// The fraction of the length of the lines of the kinds in `kinds` (sampled every cell) within
// `width` of a chosen line.
double lines_kept(const std::vector<VisibleSegment>& all, const std::vector<VisibleSegment>& chosen, double width,
                  unsigned kinds = plb::edge_bit(EdgeKind::Silhouette)) {
  size_t n = 0, near = 0;
  for (const auto& s : all) {
    if (!(kinds & plb::edge_bit(s.kind))) continue;
    const double l = std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
    for (int i = 0, k = std::max(1, int(l)); i <= k; ++i) {
      const Vec2 p{s.a.x + (s.b.x - s.a.x) * i / k, s.a.y + (s.b.y - s.a.y) * i / k};
      ++n;
      for (const auto& c : chosen) {
        const double dx = c.b.x - c.a.x, dy = c.b.y - c.a.y, ll = dx * dx + dy * dy;
        const double t = ll > 0 ? std::clamp(((p.x - c.a.x) * dx + (p.y - c.a.y) * dy) / ll, 0.0, 1.0) : 0;
        if (std::hypot(c.a.x + dx * t - p.x, c.a.y + dy * t - p.y) <= width) {
          ++near;
          break;
        }
      }
    }
  }
  return n ? double(near) / double(n) : 1;
}

// The cells of an area 6 or more cells inside it (the 3x3 points 6 cells apart around a cell all
// in the area), as the render report measures tones.
size_t interior_cells(const plb::ShadedArea& ar) {
  const int bw = ar.x1 - ar.x0, bh = ar.y1 - ar.y0, r = 6;
  const auto in = [&](int x, int y) { return x >= 0 && y >= 0 && x < bw && y < bh && ar.mask[size_t(y) * size_t(bw) + size_t(x)]; };
  size_t n = 0;
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      bool inside = true;
      for (int dy = -r; dy <= r && inside; dy += r)
        for (int dx = -r; dx <= r && inside; dx += r) inside = in(x + dx, y + dy);
      n += inside;
    }
  return n;
}

}  // namespace

TEST_CASE("line choice: parallel lines merge, corners and continuations stay, specks go", "[line_choice]") {
  const plb::Mesh none;
  plb::LineChoice c;
  c.width = 3;
  // a square of silhouette with a crease drawn 2 cells inside its top side (closer than 1.5
  // widths), one 20 cells inside (far enough), a speck 2 cells long far away, and a side cut in two
  const std::vector<VisibleSegment> in = {
      seg({0, 0}, {100, 0}, EdgeKind::Silhouette),  seg({100, 0}, {100, 100}, EdgeKind::Silhouette),
      seg({100, 100}, {40, 100}, EdgeKind::Silhouette), seg({40, 100}, {0, 100}, EdgeKind::Silhouette),
      seg({0, 100}, {0, 0}, EdgeKind::Silhouette),  seg({5, 2}, {95, 2}, EdgeKind::Crease),
      seg({5, 20}, {95, 20}, EdgeKind::Crease),      seg({300, 300}, {302, 300}, EdgeKind::Boundary)};
  const auto out = plb::choose_lines(in, none, c);
  // the silhouette whole and unchanged, the far crease kept, the close one and the speck gone
  CHECK(total_length(out, EdgeKind::Silhouette) == Approx(400).epsilon(1e-12));
  CHECK(total_length(out, EdgeKind::Crease) == Approx(90).epsilon(1e-12));
  CHECK(total_length(out, EdgeKind::Boundary) == 0);
  REQUIRE(out.size() == 6);
  for (size_t i = 0; i < 5; ++i) CHECK((out[i].a.x == in[i].a.x && out[i].b.y == in[i].b.y));
  // a crease overlapping the top side over half its length keeps the other half (within a sample)
  const auto half = plb::choose_lines({in[0], seg({50, 1}, {150, 1}, EdgeKind::Crease)}, none, c);
  REQUIRE(half.size() == 2);
  CHECK(std::hypot(half[1].b.x - half[1].a.x, half[1].b.y - half[1].a.y) == Approx(50).margin(c.width));
  // without a width nothing is chosen away
  c.width = 0;
  CHECK(plb::choose_lines(in, none, c).size() == in.size());
}

TEST_CASE("line choice: creases rank by their angle, weak ones need more room", "[line_choice]") {
  // two quads folded along x = 0 by a given angle between their normals
  const auto fold = [](double deg) {
    plb::PolyModel m;
    const double a = deg * plb::kPi / 180;
    const int p0 = m.vertex({0, 0, 0}), p1 = m.vertex({0, 0, 1}), p2 = m.vertex({-1, 0, 1}), p3 = m.vertex({-1, 0, 0});
    const int q1 = m.vertex({std::cos(a), std::sin(a), 1}), q0 = m.vertex({std::cos(a), std::sin(a), 0});
    m.polygons = {{p0, p3, p2, p1}, {p0, p1, q1, q0}};
    return plb::to_mesh(m);
  };
  plb::LineChoice c;
  for (double deg : {20.0, 45.0, 70.0, 120.0}) {
    const plb::Mesh m = fold(deg);
    int e = -1;
    for (size_t i = 0; i < m.edges.size(); ++i)
      if (m.edges[i].faces.size() == 2) e = int(i);
    REQUIRE(e >= 0);
    VisibleSegment s = seg({0, 0}, {50, 0}, EdgeKind::Crease);
    s.edge = e;
    const double r = plb::line_importance(s, m, c);
    // strong (>= 60 degrees) creases rank between boundaries and material edges, sharper higher
    if (deg >= c.strong_angle) CHECK((r > 3.5 && r < 5));
    else CHECK(r < 2.5);
    CHECK(r == Approx((deg >= c.strong_angle ? 3.5 : 1) + deg / 180).margin(1e-9));
    // a parallel crease 8 cells away (between 1.5 and 4 widths): a weak one goes, a strong one stays
    VisibleSegment t = s;
    t.a.y = t.b.y = 8;
    const auto out = plb::choose_lines({s, t}, m, c);
    CHECK(out.size() == (deg >= c.strong_angle ? 2u : 1u));
  }
}

TEST_CASE("dense meshes: far fewer outline strokes, the silhouette kept, tones near targets",
          "[line_choice][render3d][opencl]") {
  auto dev = opencl_device();
  std::vector<int> striped;
  plb::PolyModel roof = striped_house(60, striped);
  const Dense models[] = {{"bumpy_sphere", bumpy_sphere(96, 48, 0.06), {}},
                          {"tower", tower(90), {}},
                          {"house", house(40), {}},
                          {"striped_roof", roof, striped}};
  for (const Dense& d : models) {
    plb::SceneSpec scene;
    scene.model = write_model(d);
    scene.size = 256;
    scene.paper_mm = plbtest::paper_mm_for(256, scene.paper.get_float("dpi"));  // a paper of 256 cells
    plb::RenderReport rep;
    auto paper = plb::render_scene(dev, scene, {}, &rep);
    // the analysis the render made, the lines it chose, and what drawing all would have taken
    plb::SceneSpec full = scene;
    full.steps = plb::default_steps();
    for (auto& st : full.steps) plb::apply_method_defaults(st);
    const plb::Mesh mesh = plb::load_obj(scene.model);
    int W, H;
    plb::scene_paper_size(scene, mesh, W, H);
    const plb::View view = plb::make_view(scene.camera, mesh, W, H);
    const plb::SceneAnalysis an = plb::analyse_scene(*dev, mesh, view, scene.light, plb::AnalysisOptions{});
    const auto t0 = std::chrono::steady_clock::now();
    const auto chosen = plb::choose_scene_lines(an, mesh, full, paper->committed());
    const double choice_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    size_t all_strokes = 0, chosen_strokes = 0;
    for (const auto& st : full.steps) {
      if (st.outline.method == plb::OutlineMethod::None) continue;
      const size_t per = size_t(plb::outline_passes(st.outline));
      // the chains the outline draws (not dots, nor the rims of shadow islands)
      const double lw = plb::line_width_cells(plb::make_pencil(st.outline.pencils.front(), "")->state(),
                                              paper->committed().get_float("dpi"));
      for (const auto& c : plb::outline_chains(an.segments, st.outline.edges)) all_strokes += plb::outline_chain_drawn(c, lw) ? per : 0;
      for (const auto& c : plb::outline_chains(chosen, st.outline.edges)) chosen_strokes += plb::outline_chain_drawn(c, lw) ? per : 0;
    }
    // a silhouette this close to a kept line is drawn by it (the choice merges them)
    const double width = plb::LineChoice{}.spacing * plb::kLineWidthMm * paper->committed().get_float("dpi") / 25.4;
    // the figure's outline: the silhouettes that are not folds inside it
    const plb::LineRoom room = plb::segment_room(an.segments, mesh, an);
    std::vector<VisibleSegment> outline;
    for (size_t i = 0; i < an.segments.size(); ++i)
      if (!room.fold[i]) outline.push_back(an.segments[i]);
    const double kept = lines_kept(outline, chosen, width);
    // the same drawing without outlines: how dark the shading alone leaves each area (the
    // shading of a strip a few cells wide spills over it from its neighbours, dilated by the tip)
    plb::SceneSpec bare = full;
    for (auto& st : bare.steps) st.outline.method = plb::OutlineMethod::None;
    plb::RenderReport bare_rep;
    plb::render_scene(dev, bare, {}, &bare_rep);
    REQUIRE(bare_rep.area_tones.size() == rep.area_tones.size());
    // How much darker than its target (or than the shading alone left it) the outline leaves an
    // area: over the areas the report measures on their interior (64 cells or more 6 cells
    // inside), and over all (an area narrower than that is measured with its border, which the
    // silhouette's or a kept line's width covers; reported, not checked).
    double excess = 0, excess_all = 0;
    REQUIRE(an.areas.size() == rep.area_tones.size());
    for (size_t k = 0; k < rep.area_tones.size(); ++k) {
      const plb::AreaTone& a = rep.area_tones[k];
      const double e = std::min(a.target, bare_rep.area_tones[k].achieved) - a.achieved;
      excess_all = std::max(excess_all, e);
      if (interior_cells(an.areas[k]) >= 64) excess = std::max(excess, e);
    }
    std::printf("%s: %zu faces, outline strokes %zu of %zu, silhouette kept %.3f, worst tone excess %.3f (all areas %.3f), %.2f s (choice %.1f ms)\n",
                d.name, rep.faces, rep.outline_strokes, all_strokes, kept, excess, excess_all, rep.total_seconds, choice_ms);
    INFO(d.name << ": strokes " << rep.outline_strokes << " of " << all_strokes << ", silhouette " << kept
                << ", excess " << excess);
    CHECK(rep.outline_strokes == chosen_strokes);  // the render drew the choice
    CHECK(rep.outline_strokes * 2 <= all_strokes);
    // Tolerance: a kept line within the merging distance (2 line widths) draws the silhouette.
    CHECK(kept >= 0.95);
    // Tolerance 0.1 (the issue's): outline strokes darken no area that much beyond its target.
    CHECK(excess <= 0.1);
  }
}

TEST_CASE("the bundled scenes at 768 cells: every line of the form drawn or merged", "[line_choice][render3d][opencl]") {
  auto dev = opencl_device();
  for (const char* name : {"cube_mass", "parallelepipeds", "church", "desk", "chair"}) {
    plb::SceneSpec s = plb::load_scene_file(std::string(PLB_SOURCE_DIR) + "/examples/scenes/" + name + ".json");
    s.size = 768;
    s.paper_mm = plbtest::paper_mm_for(768, s.paper.get_float("dpi"));  // a paper of 768 cells
    if (s.steps.empty()) s.steps = plb::default_steps();
    for (auto& st : s.steps) plb::apply_method_defaults(st);
    const plb::Mesh mesh = plb::load_obj(s.model, s.up);
    int W, H;
    plb::scene_paper_size(s, mesh, W, H);
    const plb::View view = plb::make_view(s.camera, mesh, W, H);
    plb::AnalysisOptions ao;
    ao.crease_angle = s.crease_angle, ao.coplanar_angle = s.coplanar_angle, ao.shadows = s.light.shadows;
    const plb::SceneAnalysis an = plb::analyse_scene(*dev, mesh, view, s.light, ao);
    plb::Paper paper(dev, W, H);
    paper.pending = s.paper;
    paper.commit();
    const auto chosen = plb::choose_scene_lines(an, mesh, s, paper.committed());
    // every line of the form is drawn, or merged into a kept line that draws it
    const double merge = plb::LineChoice{}.spacing * plb::kLineWidthMm * paper.committed().get_float("dpi") / 25.4;
    const unsigned form = plb::edge_bit(EdgeKind::Silhouette) | plb::edge_bit(EdgeKind::Boundary) | plb::edge_bit(EdgeKind::Crease);
    const double kept = lines_kept(an.segments, chosen, merge, form);
    std::printf("%s at 768: %zu segments chosen of %zu, form lines kept %.3f\n", name, chosen.size(), an.segments.size(), kept);
    INFO(name << ": " << chosen.size() << " chosen of " << an.segments.size() << ", kept " << kept);
    // Tolerance: a kept line within the merging distance (2 line widths) draws it.
    CHECK(kept >= 0.98);
  }
}
