// OBJ files: the text as people write it made plain for tinyobjloader, the model read from it
// (polygons kept, the file's normals and usemtl names) and models written as OBJ.
#include "scene/mesh.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <tiny_obj_loader.h>

#include "core/errors.h"
#include "core/safe_file.h"

namespace plb {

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
ObjText obj_as_written(const std::string& path, const InputFile& file) {
  std::ifstream in(file.name(), std::ios::binary);  // the checked file itself, streamed (a copy would double a 1 GiB model)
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

// MTL files are not read: a pencil drawing takes its tones from the light, so an MTL file
// (missing, huge or hostile) has nothing to give; its use is noted. The names of the usemtl
// statements are the materials, whose boundaries are drawn (EdgeKind::Material).
struct UsemtlNames : tinyobj::MaterialReader {
  const std::vector<std::string>& names;
  explicit UsemtlNames(const std::vector<std::string>& n) : names(n) {}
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
};

// What the reader makes of the text.
struct ObjData {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
};

ObjData read_obj(const std::string& path, const ObjText& obj) {
  ObjData d;
  std::string warn, err;
  std::istringstream text(obj.text);
  UsemtlNames names(obj.materials);
  // triangulate = false: the original polygons are kept (their edges are the model's edges).
  const bool ok = tinyobj::LoadObj(&d.attrib, &d.shapes, &d.materials, &warn, &err, &text, &names, false, false);
  if (!ok) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    fail(PLB_ERROR_INVALID_ARGUMENT,
         "model '" + path + "' could not be read: " + (err.empty() ? "malformed OBJ" : file_lines(err, obj.line)));
  }
  return d;
}

// Appends the faces of one shape: vertex indices checked, the file's normals where every corner
// has a usable one, the usemtl material.
void add_shape_faces(Mesh& m, const tinyobj::shape_t& s, const tinyobj::attrib_t& attrib, const std::string& path) {
  const size_t nv = m.positions.size();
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
}

}  // namespace

Mesh load_obj(const std::string& path, UpAxis up) {
  // a regular file of bounded size ("/dev/zero" read one endless line into gigabytes)
  const ObjText obj = obj_as_written(path, InputFile(path, "model", kMaxModelBytes));
  const ObjData d = read_obj(path, obj);
  Mesh m;
  for (const auto& mat : d.materials) m.materials.push_back(mat.name);
  if (d.attrib.vertices.size() % 3) fail(PLB_ERROR_INVALID_ARGUMENT, "model '" + path + "': vertex array is not xyz triples");
  const size_t nv = d.attrib.vertices.size() / 3;
  for (size_t i = 0; i < nv; ++i)
    m.positions.push_back({d.attrib.vertices[3 * i], d.attrib.vertices[3 * i + 1], d.attrib.vertices[3 * i + 2]});
  size_t points = 0, lines = 0;
  for (const auto& s : d.shapes) {
    add_shape_faces(m, s, d.attrib, path);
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
  std::ostringstream o;
  o << "# " << comment << "\n";
  o.precision(9);
  for (const Vec3& p : positions) o << "v " << p.x << ' ' << p.y << ' ' << p.z << "\n";
  for (const auto& f : polygons) {
    o << 'f';
    for (int i : f) o << ' ' << i + 1;
    o << "\n";
  }
  write_file(path, o.str());
}

}  // namespace plb
