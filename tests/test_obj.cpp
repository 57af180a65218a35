// OBJ as people write it (issue 12, part 2): faces with holes written as one polygon bridged to
// the hole, models made with another up axis, and the usemtl names as material edges.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "scene/demo_models.h"
#include "scene/render.h"
#include "scene/scene_json.h"
#include "support.h"

using namespace plbtest;
using plb::Vec3;

namespace {

std::string temp_file(const std::string& name, const std::string& text) { return write_text("obj_" + name, text); }

double triangle_area(const plb::Mesh& m, const plb::Triangle& t) {
  const Vec3 a = m.positions[size_t(t.v[0])], b = m.positions[size_t(t.v[1])], c = m.positions[size_t(t.v[2])];
  return 0.5 * plb::length(plb::cross(b - a, c - a));
}

// Whether p lies in the closed triangle (all points in one plane).
bool covers(const plb::Mesh& m, const plb::Triangle& t, Vec3 p) {
  const Vec3 a = m.positions[size_t(t.v[0])], b = m.positions[size_t(t.v[1])], c = m.positions[size_t(t.v[2])];
  const Vec3 n = plb::cross(b - a, c - a);
  return plb::dot(plb::cross(b - a, p - a), n) >= 0 && plb::dot(plb::cross(c - b, p - b), n) >= 0 &&
         plb::dot(plb::cross(a - c, p - c), n) >= 0;
}

int edge_between(const plb::Mesh& m, Vec3 p, Vec3 q) {
  for (size_t e = 0; e < m.edges.size(); ++e) {
    const Vec3 a = m.positions[size_t(m.edges[e].a)], b = m.positions[size_t(m.edges[e].b)];
    if ((plb::length(a - p) < 1e-12 && plb::length(b - q) < 1e-12) || (plb::length(a - q) < 1e-12 && plb::length(b - p) < 1e-12))
      return int(e);
  }
  return -1;
}

plb::SceneAnalysis analyse(const plb::Mesh& m, const plb::View& v) {
  plb::LightSpec light;
  light.shadows = false;
  plb::AnalysisOptions o;
  o.shadows = false;
  return plb::analyse_scene(*reference_device(), m, v, light, o);
}

// Seen from +z, orthographic, framing the model.
plb::View front_view(const plb::Mesh& m, int size) {
  plb::CameraSpec cam;
  cam.automatic = false;
  cam.perspective = false;
  cam.eye = {0, 0, 10};
  cam.target = {0, 0, 0};
  return plb::make_view(cam, m, size, size);
}

// A 4 x 4 square with a 2 x 2 square hole, centred on the origin in the plane z = 0, written as
// exporters write it: one polygon, the outline (counter-clockwise) from corner 1, a bridge to the
// hole's corner 5, the hole the other way round, and back along the bridge to corner 1.
const char* kBridgedSquare =
    "v -2 -2 0\nv 2 -2 0\nv 2 2 0\nv -2 2 0\n"
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
    "f 1 2 3 4 1 5 8 7 6 5\n";

}  // namespace

TEST_CASE("a face with a hole written as one bridged polygon is drawn with its hole", "[obj][holes]") {
  const plb::Mesh m = plb::load_obj(temp_file("bridged.obj", kBridgedSquare));
  REQUIRE(m.faces.size() == 1);
  double area = 0;
  for (const plb::Triangle& t : m.triangles) {
    area += triangle_area(m, t);
    CHECK_FALSE(covers(m, t, {0, 0, 0}));  // the hole's centre
  }
  // before: the ear clipping took the slit's twin corners for obstacles and cut "the most convex
  // corner" instead, covering the hole (area 16 or more). 1e-9: sums of a few exact products.
  CHECK(area == Approx(16.0 - 4.0).epsilon(1e-9));
  CHECK(m.faces[0].area == Approx(12.0).epsilon(1e-9));
  CHECK(m.triangles.size() == 8);  // outline 4 + hole 4 corners: 4 + 4 triangles
  // the edges: the outline's 4 and the hole's 4, each with the face once; the bridge is none
  CHECK(m.edges.size() == 8);
  for (const plb::Edge& e : m.edges) CHECK(e.faces.size() == 1);
  CHECK(edge_between(m, {-2, -2, 0}, {-1, -1, 0}) < 0);
  const Vec3 hole[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  std::vector<int> hole_edges;
  for (int k = 0; k < 4; ++k) hole_edges.push_back(edge_between(m, hole[k], hole[(k + 1) % 4]));
  for (int e : hole_edges) REQUIRE(e >= 0);

  // seen from the front: the hole shows the paper, its border is drawn, the bridge is not
  const plb::View view = front_view(m, 64);
  const plb::SceneAnalysis a = analyse(m, view);
  double x = 0, y = 0, d = 0;
  REQUIRE(view.project({0, 0, 0}, x, y, d));
  CHECK(a.vis.buf.face[size_t(y) * size_t(view.width) + size_t(x)] == -1);
  REQUIRE(view.project({1.5, 0, 0}, x, y, d));  // the frame beside the hole is the face
  CHECK(a.vis.buf.face[size_t(y) * size_t(view.width) + size_t(x)] == 0);
  std::set<int> drawn;
  for (const plb::VisibleSegment& s : a.segments)
    if ((plb::kDefaultEdges & plb::edge_bit(s.kind)) && s.edge >= 0) drawn.insert(s.edge);
  for (int e : hole_edges) {
    CHECK(a.edge_kind[size_t(e)] == plb::EdgeKind::Boundary);
    CHECK(drawn.count(e) == 1);
  }
  CHECK(drawn.size() == 8);  // the outline and the hole: nothing along the bridge
}

TEST_CASE("a slit that leads nowhere (a spike out of the outline and back) covers nothing", "[obj][holes]") {
  // the square 0..4 with a spike from its corner (0, 0) out to (-1, -1) and back: before, the
  // spike's twin corners let ears outside the square be cut (area 16 + 4)
  const plb::Mesh m = plb::load_obj(temp_file("spike.obj", "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nv -1 -1 0\nf 1 2 3 4 1 5\n"));
  double area = 0;
  for (const plb::Triangle& t : m.triangles) {
    area += triangle_area(m, t);
    CHECK_FALSE(covers(m, t, {-0.5, -0.25, 0}));
  }
  CHECK(area == Approx(16.0).epsilon(1e-9));
  CHECK(m.triangles.size() == 2);
  CHECK(m.edges.size() == 4);  // the spike is walked both ways: not an edge
}

TEST_CASE("bridged polygons: holes of many shapes, bridges from any corner, tilted planes", "[obj][holes]") {
  // An n-gon of radius 10 around a hole, an m-gon of radius 3, joined by a bridge from outline
  // corner i to the hole's corner nearest in angle (so the bridge crosses nothing), in a plane
  // tilted out of the axes. The triangles must cover the outline minus the hole exactly once:
  // their areas sum to it (an overlap or a covered hole adds area) and none covers the centre.
  const double pi = 3.14159265358979323846;
  const Vec3 u = plb::normalized({1, 0.3, -0.2}), w = plb::normalized(plb::cross(u, {0.1, 1, 0.4}));
  const Vec3 v = plb::cross(w, u);
  const auto at = [&](double r, double t) { return u * (r * std::cos(t)) + v * (r * std::sin(t)) + Vec3{5, -2, 1}; };
  int cases = 0;
  for (int n = 3; n <= 9; ++n)
    for (int mh = 3; mh <= 7; ++mh)
      for (int i = 0; i < n; ++i) {
        std::vector<Vec3> poly;
        const double spin = 0.37 * mh;  // the hole turned against the outline
        for (int k = 0; k <= n; ++k) poly.push_back(at(10, 2 * pi * ((i + k) % n) / n));  // ends at corner i again
        const double ti = 2 * pi * i / n;
        int j = 0;
        double best = 1e9;
        for (int k = 0; k < mh; ++k) {
          const double dt = std::fabs(std::remainder(spin + 2 * pi * k / mh - ti, 2 * pi));
          if (dt < best) best = dt, j = k;
        }
        for (int k = 0; k <= mh; ++k) poly.push_back(at(3, spin + 2 * pi * ((j - k + mh) % mh) / mh));  // clockwise
        // the outline's corner i closes the walk (written once more: the bridge back)
        const std::vector<int> t = plb::triangulate_polygon(poly, w);
        double area = 0;
        plb::Mesh m;
        m.positions = poly;
        bool centre = false;
        for (size_t k = 0; k + 2 < t.size(); k += 3) {
          const plb::Triangle tri{{t[k], t[k + 1], t[k + 2]}, 0};
          area += triangle_area(m, tri);
          centre = centre || covers(m, tri, at(0, 0));
        }
        const double want = 0.5 * n * 100 * std::sin(2 * pi / n) - 0.5 * mh * 9 * std::sin(2 * pi / mh);
        INFO("outline " << n << ", hole " << mh << ", bridge from corner " << i);
        CHECK(area == Approx(want).epsilon(1e-9));
        CHECK_FALSE(centre);
        CHECK(t.size() == 3 * size_t(n + mh));  // n + m corners, one hole: n + m triangles
        ++cases;
      }
  CHECK(cases == 5 * (3 + 4 + 5 + 6 + 7 + 8 + 9));
}

TEST_CASE("bridged polygons: two holes in a concave outline, in a file", "[obj][holes]") {
  // an L-shaped outline (area 10 x 4 + 4 x 4 = 56) with two 2 x 2 holes, each bridged from an
  // outline corner
  const std::string text =
      "v 0 0 0\nv 10 0 0\nv 10 4 0\nv 4 4 0\nv 4 8 0\nv 0 8 0\n"
      "v 1 1 0\nv 3 1 0\nv 3 3 0\nv 1 3 0\n"
      "v 7 1 0\nv 9 1 0\nv 9 3 0\nv 7 3 0\n"
      "f 1 7 10 9 8 7 1 2 12 11 14 13 12 2 3 4 5 6\n";
  const plb::Mesh m = plb::load_obj(temp_file("two_holes.obj", text));
  double area = 0;
  for (const plb::Triangle& t : m.triangles) {
    area += triangle_area(m, t);
    CHECK_FALSE(covers(m, t, {2, 2, 0}));
    CHECK_FALSE(covers(m, t, {8, 2, 0}));
    CHECK_FALSE(covers(m, t, {6, 6, 0}));  // the notch of the L
  }
  CHECK(area == Approx(56.0 - 8.0).epsilon(1e-9));
  CHECK(m.edges.size() == 6 + 4 + 4);  // neither bridge is an edge
}

TEST_CASE("up axis: a Z-up or X-up model turned up is the Y-up model", "[obj][up][opencl]") {
  // the demo chair (Y-up, standing on y = 0, its back on one side) written the other ways: the
  // turn maps Z-up (x, y, z) to (x, z, -y) and X-up to (-y, x, z), so the file has (x, -z, y) and
  // (y, -x, z). Quarter turns only move and negate numbers: the results are exactly equal.
  const std::string y_up = "obj_chair_y.obj";
  plb::write_demo_model(y_up, "chair");
  std::ifstream in(y_up);
  std::string z_text, x_text;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string head, a, b, c;
    ls >> head;
    if (head == "v" && (ls >> a >> b >> c)) {
      const auto neg = [](const std::string& s) { return s[0] == '-' ? s.substr(1) : "-" + s; };
      z_text += "v " + a + " " + neg(c) + " " + b + "\n";
      x_text += "v " + b + " " + neg(a) + " " + c + "\n";
    } else {
      z_text += line + "\n";
      x_text += line + "\n";
    }
  }
  const std::string z_up = temp_file("chair_z.obj", z_text), x_up = temp_file("chair_x.obj", x_text);
  const plb::Mesh a = plb::load_obj(y_up), b = plb::load_obj(z_up, plb::UpAxis::Z), c = plb::load_obj(x_up, plb::UpAxis::X);
  REQUIRE(b.positions.size() == a.positions.size());
  bool same_b = true, same_c = true;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    same_b = same_b && b.positions[i].x == a.positions[i].x && b.positions[i].y == a.positions[i].y && b.positions[i].z == a.positions[i].z;
    same_c = same_c && c.positions[i].x == a.positions[i].x && c.positions[i].y == a.positions[i].y && c.positions[i].z == a.positions[i].z;
  }
  CHECK(same_b);
  CHECK(same_c);
  const plb::Mesh b_as_y = plb::load_obj(z_up);
  CHECK(b_as_y.hi.z - b_as_y.lo.z == Approx(a.hi.y - a.lo.y));  // as written, the chair's height is along z

  // rendered: the scene's "up" gives the same drawing, byte for byte; left as y, another one
  auto dev = opencl_device();
  const auto render = [&](const std::string& model, const std::string& up) {
    plb::SceneSpec s = quick_scene(model, 64, "mass", 3, 1);
    const plb::SceneSpec parsed = plb::parse_scene("{\"model\": \"" + model + "\", \"up\": \"" + up + "\"}", "");
    s.up = parsed.up;
    auto paper = plb::render_scene(dev, s, {}, nullptr);
    return field(*paper, PLB_FIELD_INTENSITY);
  };
  const std::vector<float> ia = render(y_up, "y");
  CHECK(render(z_up, "z") == ia);
  CHECK(render(z_up, "auto") == ia);  // it stands on z = 0 only
  CHECK(render(z_up, "y") != ia);

  // auto: the axis of the one coordinate plane the model stands on, else y
  std::string why;
  plb::Mesh raw;
  raw.faces.resize(1);
  raw.faces[0].v = {0, 1, 2, 3, 4, 5, 6, 7};
  const auto box = [&](Vec3 lo, Vec3 hi) {
    raw.positions.clear();
    for (int k = 0; k < 8; ++k) raw.positions.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    return plb::automatic_up(raw, &why);
  };
  CHECK(box({-1, -1, 0}, {1, 1, 5}) == plb::UpAxis::Z);
  CHECK(why == "the model stands on the plane z = 0");
  CHECK(box({0, -1, -1}, {5, 1, 1}) == plb::UpAxis::X);
  CHECK(box({-1, 0, -1}, {1, 5, 1}) == plb::UpAxis::Y);
  CHECK(box({-1, -1, -1}, {1, 1, 1}) == plb::UpAxis::Y);  // on no plane
  CHECK(why == "the model stands on none of the planes x = 0, y = 0, z = 0");
  CHECK(box({0, 0, 0}, {1, 2, 3}) == plb::UpAxis::Y);  // on three: not told apart
  CHECK(box({-1, -1, 1e-7}, {1, 1, 5}) == plb::UpAxis::Z);  // within 1e-6 of the diagonal
  CHECK(box({-1, -1, 1e-4}, {1, 1, 5}) == plb::UpAxis::Y);
  // auto keeps every bundled model as it is
  for (const auto& name : plb::demo_model_names()) {
    INFO(name);
    const plb::Mesh m = plb::load_obj(std::string(PLB_SOURCE_DIR) + "/examples/scenes/" + name + ".obj", plb::UpAxis::Auto);
    REQUIRE(!m.notices.empty());
    CHECK(m.notices.back().rfind("up axis (auto): y, as ", 0) == 0);
  }
  const plb::Mesh noted = plb::load_obj(z_up, plb::UpAxis::Auto);
  REQUIRE(!noted.notices.empty());
  CHECK(noted.notices.back() == "up axis (auto): z, as the model stands on the plane z = 0");

  // names
  std::string msg;
  CHECK(error_of([&] { plb::parse_scene(R"({"model": "x.obj", "up": "w"})", "."); }, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(msg.find("scene.up") != std::string::npos);
  CHECK(msg.find("x, y, z or auto") != std::string::npos);
  CHECK(error_of([&] { plb::parse_scene(R"({"model": "x.obj", "up": 2})", "."); }) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plb::parse_scene(R"({"model": "x.obj"})", ".").up == plb::UpAxis::Y);  // the default: as before
}

TEST_CASE("usemtl names: the boundary between two materials is a material edge", "[obj][materials]") {
  // two coplanar unit squares sharing the edge from (1, 0) to (1, 1)
  const std::string quads = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n";
  const auto shared_kind = [](const plb::Mesh& m, plb::SceneAnalysis* out = nullptr) {
    const int e = edge_between(m, {1, 0, 0}, {1, 1, 0});
    REQUIRE(e >= 0);
    REQUIRE(m.edges[size_t(e)].faces.size() == 2);
    plb::SceneAnalysis a = analyse(m, front_view(m, 64));
    const plb::EdgeKind k = a.edge_kind[size_t(e)];
    if (out) *out = std::move(a);
    return k;
  };
  SECTION("different materials: a material edge, drawn by default; the faces stay one region") {
    const plb::Mesh m = plb::load_obj(temp_file("two_materials.obj", "mtllib paint.mtl\n" + quads +
                                                                          "usemtl red\nf 1 2 5 4\nusemtl blue\nf 2 3 6 5\n"));
    REQUIRE(m.materials == std::vector<std::string>{"red", "blue"});
    CHECK(m.faces[0].material == 0);
    CHECK(m.faces[1].material == 1);
    plb::SceneAnalysis a;
    CHECK(shared_kind(m, &a) == plb::EdgeKind::Material);
    CHECK(a.regions == 1);  // tones come from the light: one shaded area
    // seen, and drawn as outline: the class is in the default set, and alone it gives a stroke
    const int e = edge_between(m, {1, 0, 0}, {1, 1, 0});
    int segments = 0;
    for (const plb::VisibleSegment& s : a.segments) segments += s.edge == e && s.kind == plb::EdgeKind::Material;
    CHECK(segments > 0);
    CHECK((plb::kDefaultEdges & plb::edge_bit(plb::EdgeKind::Material)) != 0);
    CHECK(plb::outline_chains(a.segments, plb::edge_bit(plb::EdgeKind::Material)).size() == 1);
    // the notice says what is read and what is not
    REQUIRE(!m.notices.empty());
    CHECK(m.notices.front() == "material files (mtllib) not read: tones come from the light; usemtl names mark material edges");
  }
  SECTION("the same material, or none: a polygon edge, not drawn by default") {
    const plb::Mesh same = plb::load_obj(temp_file("one_material.obj", quads + "usemtl red\nf 1 2 5 4\nusemtl red\nf 2 3 6 5\n"));
    CHECK(same.materials == std::vector<std::string>{"red"});
    CHECK(shared_kind(same) == plb::EdgeKind::Polygon);
    CHECK((plb::kDefaultEdges & plb::edge_bit(plb::EdgeKind::Polygon)) == 0);
    const plb::Mesh none = plb::load_obj(temp_file("no_material.obj", quads + "f 1 2 5 4\nf 2 3 6 5\n"));
    CHECK(none.materials.empty());
    CHECK(shared_kind(none) == plb::EdgeKind::Polygon);
    CHECK(none.notices.empty());
    // a named material beside faces that name none is a boundary too
    const plb::Mesh half = plb::load_obj(temp_file("half_material.obj", quads + "f 1 2 5 4\nusemtl red\nf 2 3 6 5\n"));
    CHECK(shared_kind(half) == plb::EdgeKind::Material);
  }
  SECTION("a crease between materials stays a crease") {
    const plb::Mesh m = plb::load_obj(temp_file("folded.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 1\nv 2 1 1\n"
                                                              "usemtl a\nf 1 2 3 4\nusemtl b\nf 2 5 6 3\n"));
    CHECK(shared_kind(m) == plb::EdgeKind::Crease);
  }
  SECTION("scenes choose the class like the others") {
    const plb::SceneSpec s = plb::parse_scene(R"({"model": "x.obj", "steps": [
        {"outline": {"method": "uniform", "edges": ["material"]}},
        {"outline": {"method": "uniform", "edges": ["all"]}},
        {"outline": {"method": "uniform", "edges": ["boundary", "crease"]}}]})", ".");
    CHECK(s.steps[0].outline.edges == plb::edge_bit(plb::EdgeKind::Material));
    CHECK((s.steps[1].outline.edges & plb::edge_bit(plb::EdgeKind::Material)) != 0);
    CHECK(s.steps[1].outline.edges == plb::kAllEdges);
    CHECK((s.steps[2].outline.edges & plb::edge_bit(plb::EdgeKind::Material)) == 0);
    std::string msg;
    CHECK(error_of([&] { plb::parse_scene(R"({"model": "x.obj", "steps": [{"outline": {"edges": ["paint"]}}]})", "."); },
                   &msg) == PLB_ERROR_INVALID_ARGUMENT);
    CHECK(msg.find("material") != std::string::npos);
  }
  SECTION("the reader's errors name the file's lines") {
    // line 3 of the file: the line naming the materials that the reader is given first does not
    // shift it (before the renaming: "line 4"), nor does a line continued with a backslash
    // ("line 2")
    std::string msg;
    CHECK(error_of([&] { plb::load_obj(temp_file("bad_face.obj", "usemtl red\nv 0 0 0\nf 1 1 0\n")); }, &msg) ==
          PLB_ERROR_INVALID_ARGUMENT);
    CHECK(msg.find("line 3") != std::string::npos);
    CHECK(error_of([&] { plb::load_obj(temp_file("bad_face2.obj", "v 0 0 0 \\\n1\nf 1 1 0\n")); }, &msg) ==
          PLB_ERROR_INVALID_ARGUMENT);
    CHECK(msg.find("line 3") != std::string::npos);
  }
}
