// Rendering 3D models (chapter 6): OBJ reading and its hostile inputs, triangulation, visibility
// on the device against the host reference on scenes with known answers, edge classes, region
// merging, tone value charts, tone fidelity, clipping, robustness and determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <dirent.h>
#include <fstream>
#include <set>

#include "scene/demo_models.h"
#include "core/errors.h"
#include "scene/render.h"
#include "scene/scene_json.h"
#include "support.h"

using namespace plbtest;
using plb::Vec2;
using plb::Vec3;

namespace {

std::string temp_file(const std::string& name, const std::string& text) { return write_text("render3d_" + name, text); }

plb::Mesh boxes(const std::vector<std::pair<Vec3, Vec3>>& list) {
  plb::PolyModel m;
  for (const auto& b : list) m.box(b.first, b.second);
  return plb::to_mesh(m);
}

plb::View corner_view(const plb::Mesh& m, int size) {
  plb::CameraSpec cam;
  cam.azimuth = 45;
  cam.elevation = 35.26438968;  // along the cube's diagonal
  return plb::make_view(cam, m, size, size);
}

// An explicit camera at (0, 0, 10) looking at the origin; ortho_height 0 frames the model.
plb::View front_view(const plb::Mesh& m, int size, bool perspective = true, double ortho_height = 0) {
  plb::CameraSpec cam;
  cam.automatic = false;
  cam.perspective = perspective;
  cam.eye = {0, 0, 10};
  cam.target = {0, 0, 0};
  cam.fov = 40;
  cam.ortho_height = ortho_height;
  return plb::make_view(cam, m, size, size);
}

plb::SceneAnalysis analyse(const std::shared_ptr<plb::Device>& dev, const plb::Mesh& m, const plb::View& v,
                           bool shadows = false) {
  plb::LightSpec light;
  light.shadows = shadows;
  plb::AnalysisOptions o;
  o.shadows = shadows;
  return plb::analyse_scene(*dev, m, v, light, o);
}

std::set<int> visible_edges(const plb::SceneAnalysis& a) {
  std::set<int> s;
  for (const auto& seg : a.segments)
    if (seg.edge >= 0) s.insert(seg.edge);
  return s;
}

// A scene of one shading step (no outline) on the demo model, small and quick.
plb::SceneSpec shading_scene(const std::string& model_path, const std::string& method, int size) {
  plb::SceneSpec s;
  s.model = model_path;
  s.paper.set_float("dpi", 100);
  s.paper_mm = plbtest::paper_mm_for(size, 100);  // `size` cells
  plb::StepSpec st;
  st.name = "shade";
  st.shading.method = plb::parse_method<plb::ShadingMethod>(method);
  st.shading.chart.size = 9;
  st.shading.chart.max_passes = 4;
  s.steps = {st};
  return s;
}

std::string demo_obj(const std::string& name) {
  const std::string path = "render3d_" + name + ".obj";
  plb::write_demo_model(path, name);
  return path;
}

}  // namespace

TEST_CASE("OBJ files: polygons kept, indices checked, points and lines ignored", "[render3d][obj]") {
  SECTION("a quad and a concave L-shaped hexagon keep their edges, diagonals are not edges") {
    auto p = temp_file("poly.obj",
                       "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "v 3 0 0\nv 5 0 0\nv 5 1 0\nv 4 1 0\nv 4 3 0\nv 3 3 0\n"
                       "f 1 2 3 4\nf 5 6 7 8 9 10\np 1\nl 1 2\n");
    plb::Mesh m = plb::load_obj(p);
    REQUIRE(m.faces.size() == 2);
    CHECK(m.triangles.size() == 2 + 4);  // n - 2 each
    CHECK(m.edges.size() == 4 + 6);      // the polygons' sides only
    // the triangles of the L cover exactly its area (4 - 2 + 1 ... = 1x2 + 1x... = 4 cells? area 2*1+1*2 = 4)
    double area = 0;
    for (const auto& t : m.triangles)
      if (t.face == 1) {
        const Vec3 a = m.positions[size_t(t.v[0])], b = m.positions[size_t(t.v[1])], c = m.positions[size_t(t.v[2])];
        area += 0.5 * plb::length(plb::cross(b - a, c - a));
        // each triangle's centroid is inside the L (not in its notch x > 4, y > 1)
        const Vec3 g = (a + b + c) * (1.0 / 3);
        CHECK_FALSE((g.x > 4 && g.y > 1));
      }
    CHECK(area == Approx(m.faces[1].area).epsilon(1e-12));
    CHECK(area == Approx(4.0).epsilon(1e-12));
    bool noted_points = false, noted_lines = false;
    for (const auto& n : m.notices) {
      noted_points |= n.find("point") != std::string::npos;
      noted_lines |= n.find("line") != std::string::npos;
    }
    CHECK(noted_points);
    CHECK(noted_lines);
  }
  SECTION("out-of-range and bad negative indices are errors that name the face") {
    for (const char* f : {"f 1 2 9\n", "f 1 2 -7\n", "f 1 2 0\n"}) {
      auto p = temp_file("badidx.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + f);
      std::string msg;
      CHECK(error_of([&] { plb::load_obj(p); }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
      CHECK(msg.find("badidx.obj") != std::string::npos);
    }
    // relative indices that stay in range are fine
    auto ok = temp_file("relidx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
    CHECK(plb::load_obj(ok).faces.size() == 1);
  }
  SECTION("OBJ as people write it: 1// corners and continued lines (issue 12)") {
    // before: "f 1// 2// 3//" was refused ("zero value for face index"), and a line continued
    // with a backslash (a Rhino export) was refused
    const plb::Mesh a = plb::load_obj(temp_file("slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1// 2// 3//\n"));
    CHECK(a.faces.size() == 1);
    const plb::Mesh b = plb::load_obj(temp_file("continued.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 \\\n3 4\n"));
    REQUIRE(b.faces.size() == 1);
    CHECK(b.faces[0].v.size() == 4);
  }
  SECTION("every face twice, once per winding: drawn once (issue 12)") {
    // before: 498k outline dabs and solid black tubes on such a mesh
    std::string once = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
    const char* quads[] = {"1 4 3 2", "5 6 7 8", "1 2 6 5", "2 3 7 6", "3 4 8 7", "4 1 5 8"};
    std::string twice = once;
    for (const char* q : quads) once += std::string("f ") + q + "\n";
    twice = once;
    for (const char* q : quads) {
      std::string r = q;  // the same quad, the other way round
      std::reverse(r.begin(), r.end());
      twice += "f " + r + "\n";
    }
    const plb::Mesh a = plb::load_obj(temp_file("cube_once.obj", once)), b = plb::load_obj(temp_file("cube_twice.obj", twice));
    CHECK(b.triangles.size() == a.triangles.size());
    CHECK(b.edges.size() == a.edges.size());
    for (const auto& e : b.edges) CHECK(e.faces.size() == 2);  // closed and manifold again
    REQUIRE(!b.notices.empty());
    CHECK(b.notices.back() == "6 repeated face(s) (the same vertices, either winding) drawn once");
  }
  SECTION("material files are not read; their use is noted (issue 12)") {
    // before: the MTL file was read (and a missing or hostile one was the reader's business);
    // the usemtl names are read (test_obj: material edges)
    const plb::Mesh m = plb::load_obj(temp_file("with_mtl.obj", "mtllib /dev/zero\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    CHECK(m.faces.size() == 1);
    CHECK(m.faces[0].material == 0);
    REQUIRE(!m.notices.empty());
    CHECK(m.notices.front() == "material files (mtllib) not read: tones come from the light; usemtl names mark material edges");
  }
  SECTION("missing, empty, NaN, huge and degenerate") {
    CHECK(error_of([] { plb::load_obj("no/such/model.obj"); }) == PLB_ERROR_IO);
    CHECK(error_of([] { plb::load_obj(temp_file("empty.obj", "")); }) == PLB_ERROR_INVALID_ARGUMENT);
    // tinyobjloader reads "nan" as 0; the file's coordinates are checked first (issue 12), so a
    // NaN or infinity is the documented out-of-range error naming the file and the line
    std::string msg;
    CHECK(error_of([] { plb::load_obj(temp_file("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 nan 0\nf 1 2 3\n")); }, &msg) ==
          PLB_ERROR_OUT_OF_RANGE);
    CHECK(msg.find("nan.obj', line 2") != std::string::npos);
    CHECK(error_of([] { plb::load_obj(temp_file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n")); }) ==
          PLB_ERROR_OUT_OF_RANGE);
    plb::Mesh nan;
    nan.positions = {{0, 0, 0}, {std::nan(""), 0, 0}, {0, 1, 0}};
    nan.faces.resize(1);
    nan.faces[0].v = {0, 1, 2};
    CHECK(error_of([&] { nan.finish(); }) == PLB_ERROR_OUT_OF_RANGE);
    CHECK(error_of([] { plb::load_obj(temp_file("huge.obj", "v 0 0 0\nv 1e300 0 0\nv 0 1e300 0\nf 1 2 3\n")); }) ==
          PLB_ERROR_OUT_OF_RANGE);
    CHECK(error_of([] { plb::load_obj(temp_file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")); }) ==
          PLB_ERROR_INVALID_ARGUMENT);
    // a zero-area face beside a good one is dropped with a notice
    plb::Mesh m = plb::load_obj(temp_file("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n"));
    CHECK(m.triangles.size() == 1);
    CHECK_FALSE(m.notices.empty());
  }
}

TEST_CASE("visibility of a cube seen from a corner: 3 faces and 9 edges", "[render3d][visibility][opencl]") {
  const plb::Mesh m = boxes({{{-1, -1, -1}, {1, 1, 1}}});
  const plb::View v = corner_view(m, 160);
  for (auto dev : {reference_device(), opencl_device()}) {
    const plb::SceneAnalysis a = analyse(dev, m, v);
    CHECK(a.visible_faces == 3);
    CHECK(visible_edges(a).size() == 9);
    int silhouettes = 0;
    for (int e : visible_edges(a)) silhouettes += a.edge_kind[size_t(e)] == plb::EdgeKind::Silhouette;
    CHECK(silhouettes == 6);
  }
}

TEST_CASE("the device's visibility agrees with the host reference", "[render3d][visibility][opencl]") {
  // the church from the default camera, with shadows: depth, faces, edge samples and shadow mask
  const plb::Mesh m = plb::demo_mesh("church");
  plb::CameraSpec cam;
  const plb::View v = plb::make_view(cam, m, 200, 150);
  const plb::SceneAnalysis ref = analyse(reference_device(), m, v, true);
  const plb::SceneAnalysis dev = analyse(opencl_device(), m, v, true);
  const size_t n = ref.vis.buf.face.size();
  size_t face_diff = 0, shadow_diff = 0;
  double depth_err = 0;
  for (size_t c = 0; c < n; ++c) {
    if (ref.vis.buf.face[c] != dev.vis.buf.face[c]) ++face_diff;
    else if (ref.vis.buf.face[c] >= 0)
      depth_err = std::max(depth_err, double(std::fabs(ref.vis.buf.depth[c] - dev.vis.buf.depth[c]) / ref.vis.buf.depth[c]));
    if (ref.vis.shadow[c] != dev.vis.shadow[c]) ++shadow_diff;
  }
  // float against double: cells whose centre lies within rounding of an edge between two faces
  // may go either way (at most 0.5% of the cells); depths agree to float precision.
  CHECK(double(face_diff) <= 0.005 * double(n));
  CHECK(depth_err < 1e-5);
  CHECK(double(shadow_diff) <= 0.01 * double(n));
  size_t sample_diff = 0;
  for (size_t i = 0; i < ref.vis.sample_visible.size(); ++i) sample_diff += ref.vis.sample_visible[i] != dev.vis.sample_visible[i];
  CHECK(double(sample_diff) <= 0.01 * double(ref.vis.sample_visible.size()));
  CHECK(ref.visible_edges == dev.visible_edges);
  CHECK(ref.visible_faces == dev.visible_faces);
}

TEST_CASE("a box hidden behind another shows nothing", "[render3d][visibility][opencl]") {
  // the small box (faces 6..11) is right behind the big one along the view axis
  const plb::Mesh m = boxes({{{-2, -2, -1}, {2, 2, 1}}, {{-0.5, -0.5, -4}, {0.5, 0.5, -3}}});
  for (bool persp : {true, false}) {
    const plb::View v = front_view(m, 128, persp);
    for (auto dev : {reference_device(), opencl_device()}) {
      const plb::SceneAnalysis a = analyse(dev, m, v);
      for (int f : a.vis.buf.face) CHECK(f < 6);
      for (int e : visible_edges(a)) {
        const plb::Edge& E = m.edges[size_t(e)];
        CHECK(m.positions[size_t(E.a)].z > -2);  // no edge of the back box
      }
    }
  }
}

TEST_CASE("an edge half behind a wall is cut where the wall is", "[render3d][visibility][opencl]") {
  // a thin horizontal plank far back, crossing x = 0; a wall in front covers x < 0
  plb::PolyModel pm;
  pm.box({-3, -0.1, -3}, {3, 0.1, -2.8});  // plank
  pm.box({-4, -2, 0}, {0, 2, 0.2});        // wall, its right side at x = 0
  const plb::Mesh m = plb::to_mesh(pm);
  const plb::View v = front_view(m, 200, false, 10);
  double wall_x, y, d;
  v.project({0, 0, 0.2}, wall_x, y, d);
  for (auto dev : {reference_device(), opencl_device()}) {
    const plb::SceneAnalysis a = analyse(dev, m, v);
    // the plank's front top edge runs from x = -3 to 3 at y = 0.1, z = -2.8
    bool found = false;
    for (const auto& s : a.segments) {
      if (s.edge < 0) continue;
      const plb::Edge& E = m.edges[size_t(s.edge)];
      const Vec3 A = m.positions[size_t(E.a)], B = m.positions[size_t(E.b)];
      if (!(std::fabs(A.y - 0.1) < 1e-9 && std::fabs(B.y - 0.1) < 1e-9 && std::fabs(A.z + 2.8) < 1e-9 &&
            std::fabs(B.z + 2.8) < 1e-9))
        continue;
      found = true;
      const double lo = std::min(s.a.x, s.b.x);
      // cut at the wall (within 2 cells: the 3x3 test and the sampling at one per cell)
      CHECK(lo == Approx(wall_x).margin(2.0));
      double right_x;
      v.project({3, 0.1, -2.8}, right_x, y, d);
      CHECK(std::max(s.a.x, s.b.x) == Approx(right_x).margin(1.5));
    }
    CHECK(found);
  }
}

TEST_CASE("edge classes on a cube, a cylinder and an open box; triangulated quads merge", "[render3d][edges][opencl]") {
  auto kinds = [](const plb::SceneAnalysis& a) {
    std::map<plb::EdgeKind, int> k;
    for (auto e : a.edge_kind) ++k[e];
    return k;
  };
  SECTION("cube: every edge a crease or, from a corner, a silhouette") {
    const plb::Mesh m = boxes({{{-1, -1, -1}, {1, 1, 1}}});
    auto k = kinds(analyse(reference_device(), m, corner_view(m, 64)));
    CHECK(k[plb::EdgeKind::Crease] + k[plb::EdgeKind::Silhouette] == 12);
    CHECK(k[plb::EdgeKind::Silhouette] == 6);
  }
  SECTION("cylinder of 24 sides: smooth sides are polygon edges, rims creases") {
    plb::PolyModel pm;
    const int n = 24;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n;
      pm.vertex({std::cos(a), -1, std::sin(a)});
      pm.vertex({std::cos(a), 1, std::sin(a)});
    }
    std::vector<int> top, bottom;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      pm.polygons.push_back({2 * i, 2 * i + 1, 2 * j + 1, 2 * j});
      top.push_back(2 * (n - 1 - i) + 1);
      bottom.push_back(2 * i);
    }
    pm.polygons.push_back(top);
    pm.polygons.push_back(bottom);
    const plb::Mesh m = plb::to_mesh(pm);
    plb::CameraSpec cam;
    cam.elevation = 0.01;  // from the side: the rims are seen edge-on
    const plb::SceneAnalysis a = analyse(reference_device(), m, plb::make_view(cam, m, 64, 64));
    int side_polygon = 0, side_silhouette = 0, rim_crease = 0;
    for (size_t e = 0; e < m.edges.size(); ++e) {
      const bool vertical = std::fabs(m.positions[size_t(m.edges[e].a)].y - m.positions[size_t(m.edges[e].b)].y) > 1;
      if (vertical) {
        side_polygon += a.edge_kind[e] == plb::EdgeKind::Polygon;
        side_silhouette += a.edge_kind[e] == plb::EdgeKind::Silhouette;
      } else {
        rim_crease += a.edge_kind[e] == plb::EdgeKind::Crease || a.edge_kind[e] == plb::EdgeKind::Silhouette;
      }
    }
    CHECK(side_polygon + side_silhouette == n);
    CHECK(side_silhouette == 2);  // the two sides where the surface turns away
    CHECK(rim_crease == 2 * n);
  }
  SECTION("open box: the rim is boundary") {
    plb::PolyModel pm;
    pm.box({-1, -1, -1}, {1, 1, 1});
    pm.polygons.erase(pm.polygons.begin() + 3);  // the +y face
    const plb::Mesh m = plb::to_mesh(pm);
    auto k = kinds(analyse(reference_device(), m, corner_view(m, 64)));
    CHECK(k[plb::EdgeKind::Boundary] == 4);
  }
  SECTION("a cube of triangles merges into 6 regions; the diagonals are polygon edges") {
    plb::PolyModel quads;
    quads.box({-1, -1, -1}, {1, 1, 1});
    plb::PolyModel tris;
    tris.positions = quads.positions;
    for (const auto& q : quads.polygons) {
      tris.polygons.push_back({q[0], q[1], q[2]});
      tris.polygons.push_back({q[0], q[2], q[3]});
    }
    const plb::Mesh m = plb::to_mesh(tris);
    REQUIRE(m.faces.size() == 12);
    const plb::SceneAnalysis a = analyse(opencl_device(), m, corner_view(m, 96));
    CHECK(a.regions == 6);
    CHECK(a.visible_regions == 3);
    CHECK(a.areas.size() == 3);  // one shaded area per visible side, not two
    auto k = kinds(a);
    CHECK(k[plb::EdgeKind::Polygon] == 6);
    CHECK(visible_edges(a).size() == 9 + 3);  // 9 outline edges and the 3 visible diagonals
  }
  SECTION("a tessellated wall is one region") {
    plb::PolyModel pm;
    pm.box({0, 0, 0}, {4, 2, 1}, 5);
    const plb::Mesh m = plb::to_mesh(pm);
    CHECK(m.faces.size() == 6 * 25);
    const plb::SceneAnalysis a = analyse(reference_device(), m, corner_view(m, 64));
    CHECK(a.regions == 6);
  }
}

TEST_CASE("tone value charts are monotone; targets outside clamp to the ends", "[render3d][chart][opencl]") {
  auto dev = opencl_device();
  plb::ParamSet paper("paper");
  paper.set_float("dpi", 100);
  for (const char* approach : {"single", "grades"}) {
    plb::ShadingSpec s;
    s.method = plb::ShadingMethod::Mass;
    s.chart.approach = plb::parse_method<plb::ChartApproach>(approach);
    s.chart.size = 11;
    s.chart.max_passes = 4;
    plb::StepSpec st;
    st.shading = s;
    plb::apply_method_defaults(st);
    auto chart = plb::tone_chart(dev, paper, st.shading);
    INFO(approach);
    REQUIRE(chart->entries.size() >= 6);
    for (size_t i = 0; i + 1 < chart->entries.size(); ++i) {
      CHECK(chart->entries[i].av < chart->entries[i + 1].av);  // darker entries first
      CHECK(chart->entries[i].vmin <= chart->entries[i].av);
      CHECK(chart->entries[i].av <= chart->entries[i].vmax);
      CHECK(chart->entries[i].passes >= 1);
    }
    CHECK(chart->entries.back().passes == 0);  // the white of the paper
    CHECK(chart->lookup(-1.0) == 0);
    CHECK(chart->lookup(2.0) == chart->entries.size() - 1);
    // the chart is cached per paper and pencil set: the same object comes back
    CHECK(plb::tone_chart(dev, paper, st.shading) == chart);
    if (std::string(approach) == "grades") {
      std::set<std::string> grades;
      for (const auto& e : chart->entries) grades.insert(e.grade);
      CHECK(grades.size() >= 4);  // several pencils, constant pressure
      for (size_t i = 0; i + 1 < chart->entries.size(); ++i) CHECK(chart->entries[i].pressure == 0.5);
    }
  }
}

TEST_CASE("tone fidelity: each region's mean is near its target, darker targets darker", "[render3d][tone][opencl]") {
  auto dev = opencl_device();
  for (const char* model : {"cube", "parallelepipeds"}) {
    plb::SceneSpec scene = shading_scene(demo_obj(model), "mass", std::string(model) == "cube" ? 320 : 560);
    scene.light.ambient = 0.3;  // targets inside the chart's range
    plb::RenderReport rep;
    auto paper = plb::render_scene(dev, scene, {}, &rep);
    // the same analysis the render made, and the chart it used
    plb::Mesh mesh = plb::load_obj(scene.model);
    int W, H;
    plb::scene_paper_size(scene, mesh, W, H);
    const plb::View view = plb::make_view(scene.camera, mesh, W, H);
    plb::AnalysisOptions ao;
    const plb::SceneAnalysis an = plb::analyse_scene(*dev, mesh, view, scene.light, ao);
    plb::StepSpec st = scene.steps[0];
    plb::apply_method_defaults(st);
    auto chart = plb::tone_chart(dev, paper->committed(), st.shading);
    double gap = 0;  // the chart's widest step between neighbouring values
    for (size_t i = 0; i + 1 < chart->entries.size(); ++i) gap = std::max(gap, chart->entries[i + 1].av - chart->entries[i].av);
    std::vector<float> I(size_t(W) * size_t(H));
    paper->read(PLB_FIELD_INTENSITY, I.data());
    std::vector<std::pair<double, double>> tone;  // (target mapped onto the chart, mean)
    for (const auto& ar : an.areas) {
      if (ar.cells < 2000) continue;
      // the interior: cells whose 7x7 neighbourhood is inside the area (the tip's clipped
      // border is lighter than the swatch's interior the chart measured)
      double sum = 0;
      size_t n = 0;
      const int bw = ar.x1 - ar.x0, bh = ar.y1 - ar.y0, r = 6;
      for (int y = r; y < bh - r; ++y)
        for (int x = r; x < bw - r; ++x) {
          bool inside = true;
          for (int dy = -r; dy <= r && inside; dy += r)
            for (int dx = -r; dx <= r && inside; dx += r) inside = ar.mask[size_t(y + dy) * size_t(bw) + size_t(x + dx)] != 0;
          if (!inside) continue;
          sum += I[size_t(ar.y0 + y) * size_t(W) + size_t(ar.x0 + x)];
          ++n;
        }
      if (n < 400) continue;
      const double mean = sum / double(n);
      const double target = chart->tone_for(ar.target, scene.light.ambient);
      // Tolerance: half the chart's widest step (the nearest value is taken) plus 0.06 for the
      // region's own paper patch, shape and stroke directions against the chart's swatch.
      INFO(model << " area target " << ar.target << " mean " << mean << " gap " << gap);
      CHECK(std::fabs(mean - target) <= 0.5 * gap + 0.06);
      tone.push_back({target, mean});
    }
    REQUIRE(tone.size() >= 3);
    for (const auto& a : tone)
      for (const auto& b : tone)
        if (a.first < b.first - gap) CHECK(a.second < b.second);  // a darker target is darker
  }
}

// Issue 23: the shading's spacings are lengths on the paper (cells of 127 dpi). A square of 12
// mm takes as many dabs at every dpi, each method's: the work follows the paper, not the tip's
// area. With the spacings in cells it took (dpi / 127)^2 times the dabs: 16 times at 508 dpi,
// and a chart at 2000 dpi on a 5 mm paper took 65 s instead of 3.5 s. Tolerance: a quarter
// either way, for the strokes and dabs rounded to whole counts at the square's borders.
TEST_CASE("the shading lays as many dabs on a square of paper at every dpi", "[render3d][shading][ranges]") {
  const std::pair<const char*, plb::ShadingMethod> methods[] = {
      {"mass", plb::ShadingMethod::Mass}, {"hatching", plb::ShadingMethod::Hatching},
      {"feathering", plb::ShadingMethod::Feathering}};
  for (const auto& [method, kind] : methods) {
    plb::StepSpec st;
    st.shading.method = kind;
    plb::apply_method_defaults(st);
    plb::Pencil pen;
    pen.pending = st.shading.pencil;
    pen.commit();
    plb::ToneEntry e;
    e.grade = st.shading.pencil.get_string("grade");
    e.pressure = 0.7;
    e.passes = 2;
    std::map<double, size_t> dabs;
    for (double dpi : {16.0, 64.0, 127.0, 508.0}) {
      const int S = int(std::lround(12 / 25.4 * dpi));
      plb::ShadedArea ar;
      ar.x0 = ar.y0 = 0;
      ar.x1 = ar.y1 = S;
      ar.mask.assign(size_t(S) * size_t(S), 1);
      ar.cells = size_t(S) * size_t(S);
      ar.centre = {S / 2.0, S / 2.0};
      ar.direction = {std::cos(0.7), std::sin(0.7)};
      plb::DabBatch b;
      const double r = plb::shading_tip_radius(pen.state(), dpi, st.shading.method);
      dabs[dpi] = plb::shade_area_dabs(b, ar, st.shading, e, pen, 1, r, dpi, 3);
      CHECK(dabs[dpi] == b.dabs.size());
    }
    INFO(method << ": dabs at 16, 64, 127 and 508 dpi: " << dabs[16] << ", " << dabs[64] << ", " << dabs[127] << ", " << dabs[508]);
    REQUIRE(dabs[127] > 100);
    for (double dpi : {16.0, 64.0, 508.0}) {
      CHECK(double(dabs[dpi]) >= 0.75 * double(dabs[127]));
      CHECK(double(dabs[dpi]) <= 1.25 * double(dabs[127]));
    }
  }
}

// At the low end of the dpi range a cell (2.5 mm at 10 dpi) is far coarser than the lead: the
// spacings as lengths keep the strokes as close as the lead is wide, so the chart still reaches a
// dark tone (with the spacings in cells the strokes lay 12 lead widths apart and the darkest
// entry was 0.965, a drawing near blank), and its swatch keeps to the 12.8 mm of 127 dpi (at 64
// cells, 163 mm, the chart took 44 s). The bound 0.6 is loose: 127 dpi reaches 0.29, 10 dpi 0.47.
TEST_CASE("a tone chart at 10 dpi still reaches a dark tone, on a swatch of 16 cells", "[render3d][chart][ranges]") {
  plb::ParamSet paper("paper");
  paper.set_float("dpi", 10);
  plb::StepSpec st;
  st.shading.method = plb::ShadingMethod::Mass;
  plb::apply_method_defaults(st);
  const auto chart = plb::tone_chart(plb::Device::open("reference"), paper, st.shading, false);
  INFO("darkest " << chart->entries.front().av << ", white " << chart->entries.back().av);
  CHECK(chart->entries.front().av < 0.6);
  CHECK(chart->swatch == 16);
}

TEST_CASE("shading strokes stay inside their region, dilated by the tip", "[render3d][clip][opencl]") {
  auto dev = opencl_device();
  const plb::Mesh m = plb::demo_mesh("parallelepipeds");
  plb::CameraSpec cam;
  const plb::View v = plb::make_view(cam, m, 200, 160);
  const plb::SceneAnalysis a = analyse(dev, m, v, true);
  REQUIRE(a.areas.size() >= 4);
  plb::ShadingSpec s;
  s.method = plb::ShadingMethod::Hatching;
  plb::StepSpec st;
  st.shading = s;
  plb::apply_method_defaults(st);
  plb::Pencil pen;
  pen.pending = st.shading.pencil;
  pen.commit();
  const double dpi = 100;
  for (const auto& ar : a.areas) {
    auto paper = make_paper(dev, {200, 160, "semi-rough", 1, dpi, 0.3, 500, 2000, 0.98});
    plb::ToneEntry e;
    e.grade = "HB";
    e.pressure = 0.8;
    e.passes = 2;
    plb::DabBatch b;
    // the tip's reach: half its largest extent, stretched by the slant (50 degrees)
    double r = 0;
    for (size_t i = 0; i + 1 < pen.state().polygon.size(); i += 2)
      r = std::max(r, std::hypot(pen.state().polygon[i], pen.state().polygon[i + 1]));
    r *= plb::tip_scale_cells(pen.state(), dpi, 1) / std::cos(50 * 3.14159265358979 / 180);
    plb::shade_area_dabs(b, ar, st.shading, e, pen, 1, r, dpi, 5);
    paper->apply(b);
    const auto G = field(*paper, PLB_FIELD_GRAPHITE);
    const int R = int(std::ceil(r)) + 1;  // + the grain corner a dab touches
    size_t outside = 0, inside = 0;
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 200; ++x) {
        if (G[size_t(y) * 200 + size_t(x)] <= 0) continue;
        bool near = false;
        for (int dy = -R; dy <= R && !near; ++dy)
          for (int dx = -R; dx <= R && !near; ++dx) {
            const int mx = x + dx - ar.x0, my = y + dy - ar.y0;
            if (dx * dx + dy * dy > R * R || mx < 0 || my < 0 || mx >= ar.x1 - ar.x0 || my >= ar.y1 - ar.y0) continue;
            near = ar.mask[size_t(my) * size_t(ar.x1 - ar.x0) + size_t(mx)] != 0;
          }
        (near ? inside : outside) += 1;
      }
    CHECK(inside > 0);
    CHECK(outside == 0);
  }
}

TEST_CASE("every assimp test model renders or gives a clear error", "[render3d][robust][opencl]") {
  std::vector<std::string> files;
  for (std::string dir : {"/usr/share/assimp/models/OBJ", "/usr/share/assimp/models/OBJ/invalid"}) {
    DIR* d = opendir(dir.c_str());
    if (!d) continue;
    while (dirent* e = readdir(d)) {
      std::string n = e->d_name;
      if (n.size() > 4 && (n.substr(n.size() - 4) == ".obj" || n.substr(n.size() - 4) == ".OBJ")) files.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  INFO("install Debian's assimp-testmodels package (.ci/install-deps does)");
  REQUIRE(files.size() >= 10);
  auto dev = opencl_device();
  size_t rendered = 0;
  for (const auto& f : files) {
    const plb::SceneSpec s = quick_scene(f, 64, "mass", 3, 1);
    std::string msg;
    const PlbError e = error_of([&] { plb::render_scene(dev, s, {}, nullptr); }, &msg);
    INFO(f << ": " << msg);
    CHECK((e == PLB_ERROR_NONE || ((e == PLB_ERROR_INVALID_ARGUMENT || e == PLB_ERROR_OUT_OF_RANGE ||
                                    e == PLB_ERROR_INVALID_OPERATION) && !msg.empty())));
    rendered += e == PLB_ERROR_NONE;
  }
  CHECK(rendered >= files.size() / 2);
}

TEST_CASE("the render report names the programs a render built and their time", "[render3d][opencl]") {
  // A render starts the programs it needs (visibility's, the fused kernel's for the paper, the
  // intensity readback) before it reads the model; on a device that has built none they are
  // built once, counted and timed in the report, and a second render builds none.
  auto dev = plb::Device::open("opencl");  // a context of its own
  const std::string cube = demo_obj("cube");
  plb::SceneSpec s = shading_scene(cube, "mass", 96);
  plb::RenderReport first, second;
  plb::render_scene(dev, s, {}, &first);
  INFO("first render: " << first.programs_built << " programs in " << first.build_seconds << " s");
  CHECK(first.programs_built == 3);
  CHECK(first.build_seconds > 0);
  CHECK(dev->program_builds() == 3);  // the programs started early are the ones the render used
  plb::render_scene(dev, s, {}, &second);
  CHECK(second.programs_built == 0);
  CHECK(second.build_seconds == 0);
  // a render that fails once its builds are under way leaves none running: cancelled as
  // visibility starts, just after the paper's programs were started (a fresh device again, so
  // that they are built, not found; each takes 0.1 s or more even from PoCL's cache)
  auto fresh = plb::Device::open("opencl");
  plb::RenderCallbacks cancel;
  cancel.progress = [](const std::string& stage, double) { return stage != "visibility"; };
  CHECK(error_of([&] { plb::render_scene(fresh, s, cancel, nullptr); }) == PLB_ERROR_CANCELLED);
  CHECK(fresh->builds_running() == 0);
  CHECK(fresh->program_builds() == 3);  // the three were started, and all have finished
}

TEST_CASE("hard scenes: camera inside the model, model behind the camera", "[render3d][robust][opencl]") {
  auto dev = opencl_device();
  const std::string cube = demo_obj("cube");
  plb::SceneSpec s = quick_scene(cube, 96, "hatching", 3, 1);
  s.camera.automatic = false;
  SECTION("inside: the walls around are drawn, clipped at the near plane") {
    s.camera.eye = {0.2, 0.1, 0.3};
    s.camera.target = {0, 0, -1};
    s.camera.fov = 100;
    plb::RenderReport rep;
    auto paper = plb::render_scene(dev, s, {}, &rep);
    CHECK(rep.visible_faces >= 3);
    const auto I = field(*paper, PLB_FIELD_INTENSITY);
    for (float v : I) REQUIRE((v >= 0 && v <= 1));
  }
  SECTION("behind: a clear error") {
    s.camera.eye = {0, 0, 5};
    s.camera.target = {0, 0, 10};
    std::string msg;
    CHECK(error_of([&] { plb::render_scene(dev, s, {}, nullptr); }, &msg) == PLB_ERROR_INVALID_OPERATION);
    CHECK(msg.find("camera") != std::string::npos);
  }
  SECTION("degenerate camera") {
    s.camera.eye = {0, 0, 5};
    s.camera.target = {0, 0, 5};
    CHECK(error_of([&] { plb::render_scene(dev, s, {}, nullptr); }) == PLB_ERROR_OUT_OF_RANGE);
  }
}

TEST_CASE("the same scene and seed give identical bytes; progress reports and cancels", "[render3d][determinism][opencl]") {
  auto dev = opencl_device();
  plb::SceneSpec s = plb::load_scene_file(std::string(PLB_SOURCE_DIR) + "/examples/scenes/church.json");
  s.paper_mm = plbtest::paper_mm_for(160, s.paper.get_float("dpi"));  // church.json: 150 dpi
  std::vector<double> fractions;
  plb::RenderCallbacks cb;
  cb.progress = [&](const std::string&, double f) {
    fractions.push_back(f);
    return true;
  };
  int frames = 0;
  cb.frame = [&](int, int, const std::string&, plb::Paper&) { ++frames; };
  auto a = plb::render_scene(dev, s, cb, nullptr);
  auto b = plb::render_scene(dev, s, {}, nullptr);
  const auto ia = field(*a, PLB_FIELD_INTENSITY), ib = field(*b, PLB_FIELD_INTENSITY);
  CHECK(std::memcmp(ia.data(), ib.data(), ia.size() * 4) == 0);
  CHECK(frames == int(s.steps.size()));
  REQUIRE(fractions.size() >= 3);
  for (size_t i = 0; i + 1 < fractions.size(); ++i) CHECK(fractions[i] <= fractions[i + 1]);
  CHECK(fractions.back() == 1.0);
  // another seed gives another drawing
  s.seed += 1;
  auto c = plb::render_scene(dev, s, {}, nullptr);
  CHECK(field(*c, PLB_FIELD_INTENSITY) != ia);
  // cancelling half-way
  plb::RenderCallbacks stop;
  stop.progress = [](const std::string&, double f) { return f < 0.5; };
  CHECK(error_of([&] { plb::render_scene(dev, s, stop, nullptr); }) == PLB_ERROR_CANCELLED);
}

TEST_CASE("scene files: errors name the element", "[render3d][scene]") {
  std::string msg;
  CHECK(error_of([&] { plb::parse_scene(R"({"model": "x.obj", "steps": [{"shading": {"method": "wash"}}]})", "."); }, &msg) ==
        PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg.find("steps[0]") != std::string::npos);
  CHECK(error_of([&] { plb::parse_scene(R"({"model": "x.obj", "steps": [{"shading": {"chart": {"size": 12}}}]})", "."); }, &msg) ==
        PLB_ERROR_OUT_OF_RANGE);
  CHECK(msg.find("steps[0].shading.chart.size") != std::string::npos);
  CHECK(error_of([&] { plb::parse_scene(R"({"model": "x.obj", "paper": {"texture": "silk"}})", "."); }, &msg) != PLB_ERROR_NONE);
  CHECK(msg.find("scene.paper.texture") != std::string::npos);
  CHECK(error_of([&] { plb::parse_scene(R"({"camera": {}})", "."); }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(error_of([&] { plb::parse_scene("{not json", "."); }) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(error_of([&] { plb::load_scene_file("no/such/scene.json"); }) == PLB_ERROR_IO);
  // every bundled scene parses and names an existing model
  for (const char* n : {"cube_mass", "cube_hatching", "cube_feathering", "parallelepipeds", "church", "desk", "chair"}) {
    INFO(n);
    plb::SceneSpec s = plb::load_scene_file(std::string(PLB_SOURCE_DIR) + "/examples/scenes/" + n + ".json");
    CHECK(std::ifstream(s.model).good());
  }
}

TEST_CASE("the bundled demo models are what the generator writes", "[render3d][models]") {
  for (const auto& name : plb::demo_model_names()) {
    const std::string fresh = demo_obj(name);
    std::ifstream a(fresh), b(std::string(PLB_SOURCE_DIR) + "/examples/scenes/" + name + ".obj");
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    INFO(name << ": run `plumbago models -o examples/scenes`");
    CHECK(sa.str() == sb.str());
  }
}

// Issue 12: the reference and PoCL choose the same strokes (visibility, charts and planning run on
// the host from the same inputs), so a whole render differs only where float and double
// deposits round apart. Measured at the church's own size (1024 px): 0.007% of pixels differ by
// more than 8/255, the largest difference is 13/255; the bound is 0.2% (the issue's figure).
TEST_CASE("the church on the reference and on PoCL differs only by rounding", "[render3d][devices][opencl]") {
  plb::SceneSpec s = plb::load_scene_file(std::string(PLB_SOURCE_DIR) + "/examples/scenes/church.json");
  auto a = plb::render_scene(opencl_device(), s, {}, nullptr);
  auto b = plb::render_scene(reference_device(), s, {}, nullptr);
  const auto ia = field(*a, PLB_FIELD_INTENSITY), ib = field(*b, PLB_FIELD_INTENSITY);
  REQUIRE(ia.size() == ib.size());
  size_t far = 0, drawn = 0;
  for (size_t i = 0; i < ia.size(); ++i) {
    // the 8-bit values an image file would hold
    const long qa = std::lround(std::clamp(ia[i], 0.f, 1.f) * 255), qb = std::lround(std::clamp(ib[i], 0.f, 1.f) * 255);
    if (std::labs(qa - qb) > 8) ++far;
    if (qb < 250) ++drawn;
  }
  INFO(far << " of " << ia.size() << " pixels differ by more than 8/255");
  CHECK(drawn > ia.size() / 10);  // the comparison is over a drawing, not a blank paper
  CHECK(double(far) <= 0.002 * double(ia.size()));
}
