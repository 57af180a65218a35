#include "scene/mesh.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <map>
#include <regex>
#include <tiny_obj_loader.h>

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

namespace {
// The OBJ text as people write it, made plain for the reader (issue 12).
struct ObjText {
  std::string text;
  std::vector<size_t> line;            // per line of the text, the file's line it starts on
  std::vector<std::string> materials;  // the usemtl names, in the order they first appear
  bool mtllib = false;                 // the file names MTL files
};

// The reader learns the material names from a material library: a first line names this one,
// whose reader gives the names of the file's usemtl statements (MTL files are never read).
constexpr const char* kNamesLibrary = "plumbago-usemtl-names";

// Lines continued with a backslash are joined, face corners written "1//" (no texture, no
// normal) lose the slashes, a vertex coordinate that is not a finite number (nan, inf, which the
// reader takes for 0) is an error naming its line, and mtllib statements give way to one line
// naming the usemtl names (kNamesLibrary).
ObjText obj_as_written(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  ObjText o;
  std::string line, joined;
  size_t number = 0, first = 0;
  const auto bad_number = [&](const std::string& tok) {
    fail(PLB_ERROR_OUT_OF_RANGE, "model '" + path + "', line " + std::to_string(first) + ": vertex coordinate '" + tok +
                                     "' is not a finite number");
  };
  const auto emit = [&](const std::string& text) {
    o.text += text;
    o.text += '\n';
    o.line.push_back(first);
  };
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (joined.empty()) first = number;
    if (!line.empty() && line.back() == '\\') {
      line.back() = ' ';
      joined += line;
      continue;
    }
    joined += line;
    std::istringstream ls(joined);
    std::string head;
    ls >> head;
    if (head == "v" || head == "vn" || head == "vt") {
      for (std::string tok; ls >> tok;) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0' || !std::isfinite(v)) bad_number(tok);
      }
    } else if (head == "f") {
      std::string fixed = "f";
      for (std::string tok; ls >> tok;) {
        while (tok.size() > 1 && tok.back() == '/') tok.pop_back();  // "1//" and "1/" are vertex 1
        fixed += " " + tok;
      }
      joined = fixed;
    } else if (head == "mtllib") {
      o.mtllib = true;
      joined.clear();
    } else if (head.rfind("usemtl", 0) == 0) {
      // the reader's rule: the name is the first word after "usemtl"
      std::istringstream rest(joined.substr(joined.find("usemtl") + 6));
      std::string name;
      if ((rest >> name) && std::find(o.materials.begin(), o.materials.end(), name) == o.materials.end())
        o.materials.push_back(name);
    }
    emit(joined);
    joined.clear();
  }
  if (!joined.empty()) emit(joined);
  if (!o.materials.empty()) {
    o.text = std::string("mtllib ") + kNamesLibrary + "\n" + o.text;
    o.line.insert(o.line.begin(), 0);
  }
  return o;
}

// The reader's messages name lines of the text it was given ("line 12", "line: 12"); they are
// named again as the file's lines.
std::string file_lines(const std::string& message, const std::vector<size_t>& line) {
  static const std::regex number(R"((line:? )(\d{1,18}))");
  std::string out;
  auto rest = message.cbegin();
  for (std::sregex_iterator m(message.begin(), message.end(), number), end; m != end; ++m) {
    out.append(rest, (*m)[0].first);
    const unsigned long long n = std::stoull((*m)[2].str());
    out += (*m)[1].str() + std::to_string(n >= 1 && n <= line.size() && line[n - 1] > 0 ? line[n - 1] : n);
    rest = (*m)[0].second;
  }
  out.append(rest, message.cend());
  return out;
}
}  // namespace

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

Mesh load_obj(const std::string& path, UpAxis up) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(PLB_ERROR_IO, "cannot open model '" + path + "'");
  }
  // a regular file of bounded size: "/dev/zero" read one endless line into gigabytes
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(PLB_ERROR_IO, "model '" + path + "' is not a regular file");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec || bytes > kMaxModelBytes)
    fail(PLB_ERROR_OUT_OF_RANGE, "model '" + path + "' is " + std::to_string(bytes) + " bytes; at most " +
                                     std::to_string(kMaxModelBytes) + " (docs/scenes.md, limits)");
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  const ObjText obj = obj_as_written(path);
  std::istringstream text(obj.text);
  // MTL files are not read: a pencil drawing takes its tones from the light, so an MTL file
  // (missing, huge or hostile) has nothing to give; its use is noted. The names of the usemtl
  // statements are the materials, whose boundaries are drawn (EdgeKind::Material).
  struct Names : tinyobj::MaterialReader {
    const std::vector<std::string>& names;
    explicit Names(const std::vector<std::string>& n) : names(n) {}
    bool operator()(const std::string& library, std::vector<tinyobj::material_t>* out, std::map<std::string, int>* ids,
                    std::string*, std::string*) override {
      if (library != kNamesLibrary) return false;
      for (const std::string& n : names) {
        // value-initialised: material_t has no constructor, and copying its texture options
        // uninitialised loads invalid enum values (UBSan); zero is TEXTURE_TYPE_NONE
        tinyobj::material_t mat{};
        mat.name = n;
        ids->emplace(n, int(out->size()));
        out->push_back(mat);
      }
      return true;
    }
  } names(obj.materials);
  // triangulate = false: the original polygons are kept (their edges are the model's edges).
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &text, &names, false, false);
  if (!ok) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    fail(PLB_ERROR_INVALID_ARGUMENT,
         "model '" + path + "' could not be read: " + (err.empty() ? "malformed OBJ" : file_lines(err, obj.line)));
  }
  Mesh m;
  for (const auto& mat : materials) m.materials.push_back(mat.name);
  if (attrib.vertices.size() % 3) fail(PLB_ERROR_INVALID_ARGUMENT, "model '" + path + "': vertex array is not xyz triples");
  const size_t nv = attrib.vertices.size() / 3;
  for (size_t i = 0; i < nv; ++i)
    m.positions.push_back({attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]});
  size_t points = 0, lines = 0;
  for (const auto& s : shapes) {
    size_t total = 0;
    for (unsigned char c : s.mesh.num_face_vertices) total += c;
    if (total != s.mesh.indices.size())
      fail(PLB_ERROR_INVALID_ARGUMENT, "model '" + path + "', shape '" + s.name + "': face vertex counts add up to " +
                                           std::to_string(total) + " but there are " +
                                           std::to_string(s.mesh.indices.size()) + " indices");
    size_t k = 0;
    for (size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
      Face face;
      for (unsigned c = 0; c < s.mesh.num_face_vertices[f]; ++c, ++k) {
        const int idx = s.mesh.indices[k].vertex_index;
        if (idx < 0 || size_t(idx) >= nv)
          fail(PLB_ERROR_INVALID_ARGUMENT, "model '" + path + "', shape '" + s.name + "', face " + std::to_string(f) +
                                               ": vertex index " + std::to_string(idx) + " is outside 0.." +
                                               std::to_string(nv == 0 ? 0 : nv - 1));
        face.v.push_back(idx);
        // the file's normal at this corner, when it has a usable one
        const int ni = s.mesh.indices[k].normal_index;
        if (ni >= 0 && size_t(3 * ni + 2) < attrib.normals.size()) {
          const Vec3 n{attrib.normals[3 * size_t(ni)], attrib.normals[3 * size_t(ni) + 1], attrib.normals[3 * size_t(ni) + 2]};
          if (std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) && length(n) > 1e-12) face.vn.push_back(normalized(n));
        }
      }
      if (face.vn.size() != face.v.size()) face.vn.clear();  // all corners or none
      if (f < s.mesh.material_ids.size() && s.mesh.material_ids[f] >= 0 && size_t(s.mesh.material_ids[f]) < m.materials.size())
        face.material = s.mesh.material_ids[f];
      m.faces.push_back(std::move(face));
    }
    points += s.points.indices.size();
    lines += s.lines.num_line_vertices.size();
  }
  if (points) m.notices.push_back(std::to_string(points) + " point(s) in the file ignored");
  if (lines) m.notices.push_back(std::to_string(lines) + " line(s) in the file ignored");
  if (obj.mtllib) m.notices.push_back("material files (mtllib) not read: tones come from the light; usemtl names mark material edges");
  if (m.faces.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "model '" + path + "' has no faces");
  try {
    turn_up(m, up);
    m.finish();
  } catch (const Error& e) {
    fail(e.code(), "model '" + path + "': " + e.what());
  }
  return m;
}

void write_obj(const std::string& path, const std::vector<Vec3>& positions,
               const std::vector<std::vector<int>>& polygons, const std::string& comment) {
  std::ofstream o(path);
  if (!o) fail(PLB_ERROR_IO, "cannot write '" + path + "'");
  o << "# " << comment << "\n";
  o.precision(9);
  for (const Vec3& p : positions) o << "v " << p.x << ' ' << p.y << ' ' << p.z << "\n";
  for (const auto& f : polygons) {
    o << 'f';
    for (int i : f) o << ' ' << i + 1;
    o << "\n";
  }
  if (!o) fail(PLB_ERROR_IO, "writing '" + path + "' failed");
}

}  // namespace plb
