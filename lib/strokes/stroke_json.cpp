#include "strokes/stroke_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/json_util.h"
#include "strokes/stroke_kinds.h"

namespace plb {

namespace {
using nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& what) { json_bad(where, what); }
double number(const json& j, const std::string& where, double lo, double hi) { return json_number(j, where, lo, hi); }

std::vector<Vec2> points(const json& j, const std::string& where) {
  if (!j.is_array()) bad(where, "expected an array of [x, y]");
  std::vector<Vec2> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const auto& p = j[i];
    const std::string w = where + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2) bad(w, "expected [x, y]");
    out.push_back({number(p[0], w + "[0]", -1e7, 1e7), number(p[1], w + "[1]", -1e7, 1e7)});
  }
  return out;
}

Curve curve(const json& j, const std::string& where, double lo, double hi) {
  Curve c;
  if (j.is_number()) return Curve::constant(number(j, where, lo, hi));
  if (j.is_array()) {  // piecewise linear: [[t, v], ...]
    c.kind = Curve::Kind::Linear;
    double last = -1;
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      if (!j[i].is_array() || j[i].size() != 2) bad(w, "expected [t, value]");
      double t = number(j[i][0], w + "[0]", 0, 1);
      if (t < last) bad(w, "t must not decrease");
      last = t;
      c.knots.push_back({t, number(j[i][1], w + "[1]", lo, hi)});
    }
    if (c.knots.empty()) bad(where, "a curve needs at least one [t, value]");
    return c;
  }
  if (!j.is_object()) bad(where, "expected a number, [[t, value], ...] or an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string w = where + "." + k;
    if (k == "value") c.value = number(*it, w, lo, hi);
    else if (k == "wave") {
      c.kind = Curve::Kind::Wave;
      c.wave = int(number(*it, w, 1, 4));
    } else if (k == "amplitude") c.amplitude = number(*it, w, -1e4, 1e4);
    else if (k == "wavelength") c.wavelength = number(*it, w, 1e-3, 1e4);
    else if (k == "noise") c.noise = number(*it, w, 0, 1e4);
    else if (k == "turbulence") c.turbulence = number(*it, w, 0, 1e4);
    else if (k == "knots") {
      Curve lin = curve(*it, w, lo, hi);
      c.kind = Curve::Kind::Linear;
      c.knots = lin.knots;
    } else bad(w, "unknown curve field (value, wave, amplitude, wavelength, noise, turbulence, knots)");
  }
  return c;
}

Character character(const json& j, const std::string& where) {
  Character ch;
  if (!j.is_object()) bad(where, "expected an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string w = where + "." + k;
    if (k == "pressure") ch.pressure = curve(*it, w, 0, 1);
    else if (k == "point") ch.point = curve(*it, w, 0, 8);
    else if (k == "coefficients") ch.coefficients = curve(*it, w, 0, 4);
    else if (k == "waviness") ch.waviness = curve(*it, w, 0, 100);
    else if (k == "waviness_function") ch.waviness_function = int(number(*it, w, 1, 3));
    else if (k == "waviness_wavelength") ch.waviness_wavelength = number(*it, w, 1, 1e5);
    else if (k == "finger") ch.finger = curve(*it, w, 0, 1);
    else if (k == "slant") ch.slant = curve(*it, w, 0, 75);
    else if (k == "rotation") ch.rotation = curve(*it, w, -3600, 3600);
    else if (k == "taper") ch.taper = number(*it, w, 0, 1e5);
    else bad(w, "unknown character parameter (pressure, point, coefficients, waviness, "
                "waviness_function, waviness_wavelength, finger, slant, rotation, taper)");
  }
  return ch;
}

// Pencil fields are read by whoever makes the pencil; they are allowed here.
bool pencil_field(const std::string& k) {
  return k == "tool" || k == "grade" || k == "tip" || k == "point_size" || k == "width_mm" || k == "t";
}
}  // namespace

DrawItem parse_draw_item(const json& j, const std::string& where) {
  if (!j.is_object()) bad(where, "expected an object");
  DrawItem item;
  const std::string type = j.contains("type") && j["type"].is_string() ? j["type"].get<std::string>() : "stroke";
  const StrokeKindSpec* kind = find_stroke_type(type);
  if (!kind) bad(where + ".type", "'" + type + "' is not " + name_list(stroke_type_names()));
  if (kind->mark < 0) {
    StrokeSpec& s = item.stroke;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& k = it.key();
      const std::string w = where + "." + k;
      if (k == "type" || pencil_field(k)) continue;
      if (k == "points") s.points = points(*it, w);
      else if (k == "curve") {
        std::string c = it->is_string() ? it->get<std::string>() : "";
        if (c == "bezier") s.path = PathKind::Bezier;
        else if (c == "bspline") s.path = PathKind::BSpline;
        else if (c == "polyline") s.path = PathKind::Polyline;
        else bad(w, "expected \"bezier\", \"bspline\" or \"polyline\"");
      } else if (k == "spacing") s.spacing = number(*it, w, 0.05, 1e4);
      else if (k == "seed") s.seed = uint32_t(number(*it, w, 0, 4294967295.0));
      else if (k == "character") s.character = character(*it, w);
      else bad(w, "unknown stroke field");
    }
    if (!j.contains("points")) bad(where, "a stroke needs \"points\"");
    return item;
  }
  item.is_mark = true;
  MarkSpec& m = item.mark;
  m.kind = MarkSpec::Kind(kind->mark);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string w = where + "." + k;
    if (k == "type" || pencil_field(k)) continue;
    if (k == "path") m.path = points(*it, w);
    else if (k == "extent") m.extent = number(*it, w, 0, 1e6);
    else if (k == "l") m.l = number(*it, w, 0, 1);
    else if (k == "theta") m.theta = number(*it, w, -360, 360);
    else if (k == "d") m.d = number(*it, w, 1e-4, 1);
    else if (k == "t1") m.t1 = number(*it, w, 0, 1);
    else if (k == "t2") m.t2 = number(*it, w, 0, 1);
    else if (k == "a") m.a = number(*it, w, 0, 1);
    else if (k == "b") m.b = number(*it, w, 0, 1);
    else if (k == "c") m.c = number(*it, w, 0, 1);
    else if (k == "noise") m.noise = number(*it, w, 0, 1);
    else if (k == "turbulence") m.turbulence = number(*it, w, 0, 1);
    else if (k == "spacing") m.spacing = number(*it, w, 0.05, 1e4);
    else if (k == "seed") m.seed = uint32_t(number(*it, w, 0, 4294967295.0));
    else if (k == "character") m.character = character(*it, w);
    else if (k == "clip") {
      for (const auto& p : points(*it, w)) {
        m.clip_polygon.push_back(p.x);
        m.clip_polygon.push_back(p.y);
      }
      if (m.clip_polygon.size() < 6) bad(w, "a clip polygon needs at least 3 points");
    } else bad(w, "unknown mark field");
  }
  if (m.path.size() < 2) bad(where, "a mark needs a \"path\" of at least 2 points");
  return item;
}

DrawItem parse_draw_item(const std::string& text) {
  return parse_draw_item(parse_json(text, "item"), "item");
}

void add_stroke_json(DabBatch& batch, const std::string& text, const PencilState& pen, uint64_t version) {
  const DrawItem item = parse_draw_item(text);
  // expanded straight into the batch (no copy of the whole stroke); a failure takes back this
  // call's dabs
  const size_t before = batch.dabs.size();
  try {
    add_draw_item(batch, item, pen, version);
  } catch (...) {
    batch.truncate(before);
    throw;
  }
}

}  // namespace plb
