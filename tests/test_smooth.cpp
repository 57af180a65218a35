// Smooth surfaces shaded smoothly and silhouettes drawn as lines (issue 10, items 5 and 6),
// measured on a render of the demo sphere (1040 faces) that the test writes and draws at 768 px
// with the default steps (a sketch, mass shading, an accented outline).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "image/metrics.h"
#include "scene/camera.h"
#include "scene/demo_models.h"
#include "scene/marks.h"
#include "scene/render.h"
#include "support.h"

namespace {

struct SphereRender {
  plb::SceneSpec scene;
  plb::Mesh mesh;
  plb::View view;
  plb::SceneAnalysis an;
  std::vector<float> I, B3, B1;  // intensity, blurred with sigma 3 and sigma 1
  int w = 0, h = 0;
  std::vector<int> inside;       // per cell: distance (cells, chamfer) to the nearest background cell
  plb::RenderReport rep;

  float b3(double x, double y) const { return B3[size_t(std::lround(y - 0.5)) * size_t(w) + size_t(std::lround(x - 0.5))]; }
  bool on(double x, double y) const { return x >= 0.5 && y >= 0.5 && x < w - 0.5 && y < h - 0.5; }
  int face(double x, double y) const { return an.vis.buf.face[size_t(std::lround(y - 0.5)) * size_t(w) + size_t(std::lround(x - 0.5))]; }
  int depth_in(double x, double y) const { return inside[size_t(std::lround(y - 0.5)) * size_t(w) + size_t(std::lround(x - 0.5))]; }
};

const SphereRender& sphere_render() {
  static SphereRender r = [] {
    SphereRender s;
    plb::write_demo_model("smooth_sphere.obj", "sphere");
    s.scene.model = "smooth_sphere.obj";
    s.scene.paper_mm = plbtest::paper_mm_for(768);
    s.scene.camera.azimuth = 30, s.scene.camera.elevation = 20;
    s.scene.light.azimuth = -50, s.scene.light.elevation = 35;
    s.scene.light.ambient = 0.2, s.scene.light.diffuse = 0.8, s.scene.light.specular = 0;
    // Phong alone: the walk below checks that lit runs to dark; the reflected light along the
    // shadow side's rim (which lightens it by design) has its own case at the end
    s.scene.light.reflected = 0;
    auto dev = plbtest::opencl_device();
    auto paper = plb::render_scene(dev, s.scene, {}, &s.rep);
    s.w = paper->width(), s.h = paper->height();
    s.I.resize(size_t(s.w) * size_t(s.h));
    paper->read(PLB_FIELD_INTENSITY, s.I.data());
    s.B3 = plb::gaussian_blur({s.w, s.h, s.I.data()}, 3.0);
    s.B1 = plb::gaussian_blur({s.w, s.h, s.I.data()}, 1.0);
    s.mesh = plb::load_obj(s.scene.model);
    s.view = plb::make_view(s.scene.camera, s.mesh, s.w, s.h);
    plb::AnalysisOptions ao;
    ao.crease_angle = s.scene.crease_angle, ao.coplanar_angle = s.scene.coplanar_angle, ao.shadows = s.scene.light.shadows;
    s.an = plb::analyse_scene(*dev, s.mesh, s.view, s.scene.light, ao);
    // chamfer distance to the background (3-4 metric, in cells)
    const int big = 1 << 20;
    s.inside.assign(s.I.size(), big);
    const auto at = [&](int x, int y) -> int& { return s.inside[size_t(y) * size_t(s.w) + size_t(x)]; };
    for (int y = 0; y < s.h; ++y)
      for (int x = 0; x < s.w; ++x)
        if (s.an.vis.buf.face[size_t(y) * size_t(s.w) + size_t(x)] < 0) at(x, y) = 0;
    for (int y = 0; y < s.h; ++y)
      for (int x = 0; x < s.w; ++x) {
        int& d = at(x, y);
        if (x > 0) d = std::min(d, at(x - 1, y) + 3);
        if (y > 0) d = std::min(d, at(x, y - 1) + 3);
        if (x > 0 && y > 0) d = std::min(d, at(x - 1, y - 1) + 4);
        if (x + 1 < s.w && y > 0) d = std::min(d, at(x + 1, y - 1) + 4);
      }
    for (int y = s.h - 1; y >= 0; --y)
      for (int x = s.w - 1; x >= 0; --x) {
        int& d = at(x, y);
        if (x + 1 < s.w) d = std::min(d, at(x + 1, y) + 3);
        if (y + 1 < s.h) d = std::min(d, at(x, y + 1) + 3);
        if (x + 1 < s.w && y + 1 < s.h) d = std::min(d, at(x + 1, y + 1) + 4);
        if (x > 0 && y + 1 < s.h) d = std::min(d, at(x - 1, y + 1) + 4);
      }
    for (int& d : s.inside) d = d / 3;
    return s;
  }();
  return r;
}

double dihedral_deg(const plb::Mesh& m, const plb::Edge& e) {
  const double c = std::fabs(plb::dot(m.faces[size_t(e.faces[0])].normal, m.faces[size_t(e.faces[1])].normal));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / plb::kPi;
}

}  // namespace

TEST_CASE("a smooth sphere is shaded without face borders, lit to dark", "[smooth][opencl]") {
  const SphereRender& s = sphere_render();
  REQUIRE(s.mesh.faces.size() >= 1000);
  // Every edge between two faces of the smooth surface (dihedral below the crease angle): cells
  // 3 cells either side of it, each in one of the edge's faces, at least 14 cells from the
  // silhouette (the outline, some 10 cells wide, and its blurred halo are not the shading). The jump of an edge is the mean,
  // over its samples, of the sigma-3 blurred tone on one side minus the other.
  double worst = 0, sum = 0;
  int measured = 0, above = 0;
  for (const plb::Edge& e : s.mesh.edges) {
    if (e.faces.size() != 2 || dihedral_deg(s.mesh, e) >= s.scene.crease_angle) continue;
    double xa, ya, da, xb, yb, db;
    if (!s.view.project(s.mesh.positions[size_t(e.a)], xa, ya, da) || !s.view.project(s.mesh.positions[size_t(e.b)], xb, yb, db)) continue;
    const double len = std::hypot(xb - xa, yb - ya);
    if (len < 12) continue;
    const plb::Vec2 n{-(yb - ya) / len, (xb - xa) / len};
    double jump = 0;
    int samples = 0;
    for (double t = 0.2; t <= 0.8; t += 2 / len) {
      const double x = xa + (xb - xa) * t, y = ya + (yb - ya) * t;
      const double px = x + 3 * n.x, py = y + 3 * n.y, qx = x - 3 * n.x, qy = y - 3 * n.y;
      if (!s.on(px, py) || !s.on(qx, qy) || s.depth_in(px, py) < 14 || s.depth_in(qx, qy) < 14) continue;
      const int fp = s.face(px, py), fq = s.face(qx, qy);
      if (!((fp == e.faces[0] && fq == e.faces[1]) || (fp == e.faces[1] && fq == e.faces[0]))) continue;
      jump += double(s.b3(px, py)) - double(s.b3(qx, qy));
      ++samples;
    }
    if (samples < 8) continue;  // 16 cells or more: the mean spans the strokes' texture (period ~16 cells)
    jump = std::fabs(jump / samples);
    worst = std::max(worst, jump), sum += jump, ++measured;
    above += jump >= 0.05;
  }
  std::printf("smooth sphere: %d face borders measured, blurred tone jump mean %.4f max %.4f, %d at 0.05 or more\n",
              measured, measured ? sum / measured : 0.0, worst, above);
  CHECK(measured > 300);  // most of the visible interior edges were measured
  // The target of the issue: < 0.05 across a face border inside a smooth region. Flat-shaded
  // facets of this sphere differ by 0.05 to 0.15 in tone (about half of that after the blur,
  // 3 cells either side). What remains is the paper's grain and the mass shading's stroke bands
  // (period ~25 cells, up to ~0.07 after the blur) where one happens to run along an edge: so
  // at most 1 % of the borders may reach 0.05, none 0.1, and the mean stays below 0.02.
  CHECK(above * 100 <= measured);
  CHECK(worst < 0.1);
  CHECK(sum / measured < 0.02);

  // Lit to dark along the light direction on the paper: from where the normal points at the
  // light to the far side, in 8-cell steps, the blurred tone (sigma 3, averaged over 11 cells
  // across the walk) never gets lighter by more than 0.03 (the grain and stroke texture left
  // after the blur: 0.02 before issue 22 gathered the tooth into clusters of 4-16 cells, which
  // keep about 0.35 of a tone's spread through a blur where the even grain kept 0.2), and it
  // falls by more than 0.3 in all (the walk crosses the tonal range).
  const plb::Vec3 L = plb::light_direction(s.scene.light, s.view);
  double cx, cy, cd, lx, ly, ld;
  REQUIRE(s.view.project({0, 0, 0}, cx, cy, cd));
  REQUIRE(s.view.project(L, lx, ly, ld));  // the point of the unit sphere facing the light
  const double dl = std::hypot(lx - cx, ly - cy);
  REQUIRE(dl > 20);  // the light comes from the side: the walk has a direction
  const plb::Vec2 d{(cx - lx) / dl, (cy - ly) / dl}, p{-d.y, d.x};
  std::vector<double> walk;
  for (double t = 0;; t += 8) {
    const double x = lx + d.x * t, y = ly + d.y * t;
    if (!s.on(x, y) || s.depth_in(x, y) < 14) break;
    double v = 0;
    for (int k = -5; k <= 5; ++k) v += s.b3(x + p.x * k, y + p.y * k);
    walk.push_back(v / 11);
  }
  REQUIRE(walk.size() > 20);
  double rise = 0;
  for (size_t i = 1; i < walk.size(); ++i) rise = std::max(rise, walk[i] - walk[i - 1]);
  std::printf("smooth sphere: walk of %zu steps from %.3f to %.3f, largest rise %.4f\n", walk.size(), walk.front(),
              walk.back(), rise);
  CHECK(rise <= 0.03);
  CHECK(walk.front() - walk.back() > 0.3);
}

TEST_CASE("a smooth sphere's silhouette is drawn as long strokes, darker than its shading", "[smooth][opencl]") {
  const SphereRender& s = sphere_render();
  size_t silhouette = 0;
  for (const plb::VisibleSegment& g : s.an.segments) silhouette += g.kind == plb::EdgeKind::Silhouette;
  REQUIRE(silhouette > 30);
  // One stroke per chain of segments that meet: far fewer strokes than silhouette segments.
  const std::vector<plb::OutlineChain> chains = plb::outline_chains(s.an.segments, plb::edge_bit(plb::EdgeKind::Silhouette));
  size_t in_chains = 0;
  for (const auto& c : chains) in_chains += c.segments;
  std::printf("smooth sphere: %zu silhouette segments in %zu chains\n", silhouette, chains.size());
  CHECK(in_chains == silhouette);       // every segment is drawn, once
  CHECK(chains.size() * 8 <= silhouette);  // the silhouette is a few long strokes, not beads
  // The line against the shading beside it: along every silhouette segment (its middle 80 %),
  // the line's tone is the darkest sigma-1 blurred value within 2 cells across the segment (the
  // strokes wander about a cell); the shading's is the sigma-1 mean 6 to 10 cells inwards.
  double line = 0, shade = 0;
  int n = 0;
  for (const plb::VisibleSegment& g : s.an.segments) {
    if (g.kind != plb::EdgeKind::Silhouette) continue;
    const double len = std::hypot(g.b.x - g.a.x, g.b.y - g.a.y);
    if (len < 4) continue;
    plb::Vec2 nr{-(g.b.y - g.a.y) / len, (g.b.x - g.a.x) / len};
    const plb::Vec2 mid{0.5 * (g.a.x + g.b.x), 0.5 * (g.a.y + g.b.y)};
    if (s.on(mid.x + 8 * nr.x, mid.y + 8 * nr.y) && s.face(mid.x + 8 * nr.x, mid.y + 8 * nr.y) < 0) nr = {-nr.x, -nr.y};
    for (double t = 0.1; t <= 0.9; t += 1 / len) {
      const double x = g.a.x + (g.b.x - g.a.x) * t, y = g.a.y + (g.b.y - g.a.y) * t;
      if (!s.on(x + 12 * nr.x, y + 12 * nr.y) || !s.on(x - 3 * nr.x, y - 3 * nr.y)) continue;
      double l = 1;
      for (int k = -2; k <= 2; ++k)
        l = std::min(l, double(s.B1[size_t(std::lround(y + k * nr.y - 0.5)) * size_t(s.w) + size_t(std::lround(x + k * nr.x - 0.5))]));
      double sh = 0;
      for (int k = 6; k <= 10; ++k)
        sh += s.B1[size_t(std::lround(y + k * nr.y - 0.5)) * size_t(s.w) + size_t(std::lround(x + k * nr.x - 0.5))];
      line += l, shade += sh / 5, ++n;
    }
  }
  REQUIRE(n > 500);
  std::printf("smooth sphere: silhouette line %.3f against the shading inside it %.3f (%d samples)\n", line / n,
              shade / n, n);
  CHECK(line / n <= shade / n);
}

TEST_CASE("a file's vertex normals decide smooth and hard edges", "[smooth][opencl]") {
  // two quads folded along x = 0 by `fold` degrees; vn either shared along the fold (one
  // normal per fold vertex, the mean of the faces') or split (each face its own)
  const auto regions = [](double fold, bool shared) {
    const double t = fold * plb::kPi / 180;
    std::FILE* f = std::fopen("vn_fold.obj", "w");
    REQUIRE(f);
    std::fprintf(f, "v -1 0 0\nv 0 0 0\nv 0 1 0\nv -1 1 0\nv %f 0 %f\nv %f 1 %f\n", std::cos(t), std::sin(t), std::cos(t),
                 std::sin(t));
    // normals: 1 left face, 2 right face, 3 their mean (the fold)
    std::fprintf(f, "vn 0 0 1\nvn %f 0 %f\nvn %f 0 %f\n", -std::sin(t), std::cos(t), -std::sin(t / 2), std::cos(t / 2));
    const int fold_left = shared ? 3 : 1, fold_right = shared ? 3 : 2;
    std::fprintf(f, "f 1//1 2//%d 3//%d 4//1\nf 2//%d 5//2 6//2 3//%d\n", fold_left, fold_left, fold_right, fold_right);
    std::fclose(f);
    plb::SceneSpec scene;
    scene.model = "vn_fold.obj";
    scene.camera.azimuth = 10, scene.camera.elevation = 20;
    plb::Mesh mesh = plb::load_obj(scene.model);
    const plb::View view = plb::make_view(scene.camera, mesh, 256, 256);
    auto dev = plbtest::opencl_device();
    const plb::SceneAnalysis an = plb::analyse_scene(*dev, mesh, view, scene.light, plb::AnalysisOptions{});
    return std::make_pair(an.regions, an.regions == 1 && an.smooth_region[0] != 0);
  };
  // shared normals: one smooth region, even across a 50-degree fold (above the crease angle)
  CHECK(regions(10, true) == std::make_pair(1, true));
  CHECK(regions(50, true) == std::make_pair(1, true));
  // split normals: a hard edge, even at a 10-degree fold (below the crease angle)
  CHECK(regions(10, false).first == 2);
}

TEST_CASE("reflected light lightens the rim of a smooth form's shadow side and nothing else", "[smooth][opencl]") {
  // The analysis of the demo sphere (384 cells) with light.reflected 0 and 0.4 (the default):
  // the term is kr (1 - N.V)^4 faded in from N.L = 0.25 to -0.25 (analysis_areas.cpp). Where the
  // sphere is lit at N.L >= 0.25 it must not change (float rounding of the lighting: 1e-6); in
  // the shadow the cells within 1% of the radius of the rim (N.V <= 0.14: at least
  // 0.4 * 0.86^4 = 0.22 where N.L <= -0.25) gain at least 0.1, those more than 30% of the
  // radius inside (N.V >= 0.71: at most 0.4 * 0.29^4 = 0.003) at most 0.01; no cell darkens,
  // none passes 1.
  plb::write_demo_model("reflected_sphere.obj", "sphere");
  plb::SceneSpec scene;
  scene.model = "reflected_sphere.obj";
  const plb::Mesh mesh = plb::load_obj(scene.model);
  const plb::View view = plb::make_view(scene.camera, mesh, 384, 384);
  auto dev = plbtest::opencl_device();
  const auto lighting_with = [&](double kr) {
    plb::LightSpec light = scene.light;
    light.reflected = kr;
    const plb::SceneAnalysis an = plb::analyse_scene(*dev, mesh, view, light, plb::AnalysisOptions{});
    REQUIRE(an.areas.size() == 1);
    REQUIRE(!an.areas[0].lighting.empty());
    return an.areas[0];
  };
  const plb::ShadedArea none = lighting_with(0), kr = lighting_with(0.4);
  REQUIRE(none.mask == kr.mask);
  const double cx = 0.5 * (none.x0 + none.x1), cy = 0.5 * (none.y0 + none.y1);
  const double R = 0.25 * ((none.x1 - none.x0) + (none.y1 - none.y0));
  const double lit = scene.light.ambient + scene.light.diffuse * 0.25;
  size_t rim = 0, deep = 0, kept = 0;
  double rim_least = 1, deep_most = 0, kept_most = 0, least_change = 0, most = 0;
  const int w = none.x1 - none.x0;
  for (size_t m = 0; m < none.mask.size(); ++m) {
    if (!none.mask[m]) continue;
    const double x = none.x0 + double(m % size_t(w)) + 0.5, y = none.y0 + double(m / size_t(w)) + 0.5;
    const double from_rim = R - std::hypot(x - cx, y - cy), d = double(kr.lighting[m]) - double(none.lighting[m]);
    least_change = std::min(least_change, d), most = std::max(most, double(kr.lighting[m]));
    if (none.lighting[m] >= lit + 1e-3) ++kept, kept_most = std::max(kept_most, std::fabs(d));
    const bool shadow = none.lighting[m] <= scene.light.ambient + 1e-6;
    if (shadow && from_rim >= 1 && from_rim <= 0.01 * R) ++rim, rim_least = std::min(rim_least, d);
    if (shadow && from_rim > 0.3 * R) ++deep, deep_most = std::max(deep_most, d);
  }
  INFO("lit cells " << kept << " change up to " << kept_most << "; rim cells " << rim << " gain at least " << rim_least
                    << "; deep shadow cells " << deep << " gain up to " << deep_most);
  REQUIRE(kept > 1000);
  REQUIRE(rim > 20);
  REQUIRE(deep > 1000);
  CHECK(kept_most <= 1e-6);
  CHECK(rim_least >= 0.1);
  CHECK(deep_most <= 0.01);
  CHECK(least_change >= -1e-6);
  CHECK(most <= 1.0);
}
