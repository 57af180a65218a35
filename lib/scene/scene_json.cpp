#include "scene/scene_json.h"


#include "core/errors.h"
#include "core/safe_file.h"
#include "model/params_json.h"
#include "strokes/stroke_kinds.h"

namespace plb {

namespace {
using nlohmann::json;

Vec3 vec3(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) json_bad(where, "expected [x, y, z]");
  return {json_number(j[0], where + "[0]", -1e30, 1e30), json_number(j[1], where + "[1]", -1e30, 1e30),
          json_number(j[2], where + "[2]", -1e30, 1e30)};
}

std::string text(const json& j, const std::string& where) {
  if (!j.is_string()) json_bad(where, "expected a string");
  return j.get<std::string>();
}

bool boolean(const json& j, const std::string& where) {
  if (!j.is_boolean()) json_bad(where, "expected true or false");
  return j.get<bool>();
}

void object(const json& j, const std::string& where) {
  if (!j.is_object()) json_bad(where, "expected an object");
}

// Calls field(key, where.key, value) for each field of the object j, in order (an error naming
// `where` when j is not an object).
template <class F>
void each_field(const json& j, const std::string& where, F&& field) {
  object(j, where);
  for (auto it = j.begin(); it != j.end(); ++it) field(it.key(), where + "." + it.key(), *it);
}

// A number in the field's range (fields.h); 0 too where 0 means automatic.
double number(const json& j, const std::string& where, Field f) {
  const FieldSpec& s = field(f);
  if (s.zero_is_auto && j.is_number() && j.get<double>() == 0) return 0;
  return json_number(j, where, s.lo, s.hi);
}

// A method by name; errors name the step (`step_where`), as they always have.
template <class E>
E method(const json& j, const std::string& where, const std::string& step_where) {
  const std::string name = text(j, where);
  try {
    return parse_method<E>(name);
  } catch (const Error& e) {
    fail(e.code(), step_where + ": " + e.what());
  }
}

CameraSpec camera(const json& j, const std::string& where) {
  CameraSpec c;
  each_field(j, where, [&](const std::string& k, const std::string& w, const json& v) {
    if (k == "projection") {
      const std::string p = text(v, w);
      if (p != "perspective" && p != "orthographic") json_bad(w, "expected \"perspective\" or \"orthographic\"");
      c.perspective = p == "perspective";
    } else if (k == "azimuth") c.azimuth = number(v, w, Field::CameraAzimuth);
    else if (k == "elevation") c.elevation = number(v, w, Field::CameraElevation);
    else if (k == "fov") c.fov = number(v, w, Field::CameraFov);
    else if (k == "margin") c.margin = number(v, w, Field::CameraMargin);
    else if (k == "eye") c.eye = vec3(v, w), c.automatic = false;
    else if (k == "target") c.target = vec3(v, w), c.automatic = false;
    else if (k == "up") c.up = vec3(v, w);
    else if (k == "height") c.ortho_height = number(v, w, Field::CameraHeight);
    else json_bad(w, "unknown camera field (projection, azimuth, elevation, fov, margin, eye, target, up, height)");
  });
  if (!c.automatic && (!j.contains("eye") || !j.contains("target")))
    json_bad(where, "an explicit camera needs both \"eye\" and \"target\"");
  return c;
}

LightSpec light(const json& j, const std::string& where) {
  LightSpec l;
  each_field(j, where, [&](const std::string& k, const std::string& w, const json& v) {
    if (k == "azimuth") l.azimuth = number(v, w, Field::LightAzimuth);
    else if (k == "elevation") l.elevation = number(v, w, Field::LightElevation);
    else if (k == "relative_to") {
      const std::string r = text(v, w);
      if (r != "camera" && r != "world") json_bad(w, "expected \"camera\" or \"world\"");
      l.relative_to_camera = r == "camera";
    } else if (k == "direction") l.direction = vec3(v, w), l.explicit_direction = true;
    else if (k == "ambient") l.ambient = number(v, w, Field::LightAmbient);
    else if (k == "diffuse") l.diffuse = number(v, w, Field::LightDiffuse);
    else if (k == "specular") l.specular = number(v, w, Field::LightSpecular);
    else if (k == "shininess") l.shininess = number(v, w, Field::LightShininess);
    else if (k == "reflected") l.reflected = number(v, w, Field::LightReflected);
    else if (k == "shadows") l.shadows = boolean(v, w);
    else json_bad(w, "unknown light field (azimuth, elevation, relative_to, direction, ambient, diffuse, specular, "
                     "shininess, reflected, shadows)");
  });
  return l;
}

unsigned edge_set(const json& j, const std::string& where) {
  if (!j.is_array()) json_bad(where, "expected an array of edge kinds");
  unsigned m = 0;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string k = text(j[i], where + "[" + std::to_string(i) + "]");
    bool found = false;
    for (int e = 0; e <= int(kLastEdgeKind); ++e)
      if (k == edge_kind_name(EdgeKind(e))) m |= edge_bit(EdgeKind(e)), found = true;
    if (k == "all") m |= kAllEdges, found = true;
    if (!found)
      json_bad(where + "[" + std::to_string(i) + "]",
               "unknown edge kind '" + k + "' (" + name_choices(edge_kind_names(), ", ") + ", all)");
  }
  return m;
}

ParamSet pencil(const json& j, const std::string& where) {
  ParamSet p("pencil");
  if (j.is_string()) p.set_string("grade", text(j, where));  // a grade alone
  else json_params(p, j, where);
  return p;
}

// A step's outline or shading: its method's name alone, or an object whose other fields
// field(spec, key, where.key, value) reads.
template <class Spec, class Method, class F>
Spec method_or_fields(const json& j, const std::string& where, const std::string& step_where, F&& field) {
  Spec spec;
  if (j.is_string()) {
    spec.method = method<Method>(j, where, step_where);
    return spec;
  }
  each_field(j, where, [&](const std::string& k, const std::string& w, const json& v) {
    if (k == "method") spec.method = method<Method>(v, w, step_where);
    else field(spec, k, w, v);
  });
  return spec;
}

OutlineSpec outline(const json& j, const std::string& where, const std::string& step_where) {
  const auto field = [&](OutlineSpec& o, const std::string& k, const std::string& w, const json& v) {
    if (k == "accent") o.accent = method<Accent>(v, w, step_where);
    else if (k == "pencil") o.pencils = {pencil(v, w)};
    else if (k == "pencils") {
      if (!v.is_array() || v.empty()) json_bad(w, "expected a non-empty array of pencils");
      for (size_t i = 0; i < v.size(); ++i) o.pencils.push_back(pencil(v[i], w + "[" + std::to_string(i) + "]"));
    } else if (k == "edges") o.edges = edge_set(v, w);
    else if (k == "pressure") o.pressure = number(v, w, Field::OutlinePressure);
    else if (k == "strokes") o.sketch_strokes = int(number(v, w, Field::OutlineStrokes));
    else if (k == "overshoot") o.overshoot = number(v, w, Field::OutlineOvershoot);
    else if (k == "offset") o.offset = number(v, w, Field::OutlineOffset);
    else json_bad(w, "unknown outline field (method, accent, pencil, pencils, edges, pressure, strokes, overshoot, offset)");
  };
  return method_or_fields<OutlineSpec, OutlineMethod>(j, where, step_where, field);
}

ShadingSpec shading(const json& j, const std::string& where, const std::string& step_where) {
  const auto field = [&](ShadingSpec& s, const std::string& k, const std::string& w, const json& v) {
    if (k == "pencil") s.pencil = pencil(v, w);
    else if (k == "spacing") s.spacing = number(v, w, Field::ShadingSpacing);
    else if (k == "dab_spacing") s.dab_spacing = number(v, w, Field::ShadingDabSpacing);
    else if (k == "chart") {
      object(v, w);
      for (auto c = v.begin(); c != v.end(); ++c) {
        const std::string wc = w + "." + c.key();
        if (c.key() == "approach") s.chart.approach = method<ChartApproach>(*c, wc, step_where);
        else if (c.key() == "size") s.chart.size = int(number(*c, wc, Field::ChartSize));
        else if (c.key() == "pressure") s.chart.pressure = number(*c, wc, Field::ChartPressure);
        else if (c.key() == "max_passes") s.chart.max_passes = int(number(*c, wc, Field::ChartMaxPasses));
        else if (c.key() == "grades") {
          if (!c->is_array() || c->empty()) json_bad(wc, "expected a non-empty array of grades");
          s.chart.grades.clear();
          for (size_t i = 0; i < c->size(); ++i) {
            const std::string g = text((*c)[i], wc + "[" + std::to_string(i) + "]");
            ParamSet probe("pencil");
            try {
              probe.set_string("grade", g);
            } catch (const Error& e) {
              fail(e.code(), wc + "[" + std::to_string(i) + "]: " + e.what());
            }
            s.chart.grades.push_back(g);
          }
        } else json_bad(wc, "unknown chart field (approach, size, pressure, max_passes, grades)");
      }
    } else json_bad(w, "unknown shading field (method, pencil, spacing, dab_spacing, chart)");
  };
  return method_or_fields<ShadingSpec, ShadingMethod>(j, where, step_where, field);
}

StepSpec step(const json& j, const std::string& where) {
  StepSpec s;
  each_field(j, where, [&](const std::string& k, const std::string& w, const json& v) {
    if (k == "name") s.name = text(v, w);
    else if (k == "outline") s.outline = outline(v, w, where);
    else if (k == "shading") s.shading = shading(v, w, where);
    else if (k == "pressure_scale") s.pressure_scale = number(v, w, Field::PressureScale);
    else if (k == "repeat") s.repeat = int(number(v, w, Field::Repeat));
    else json_bad(w, "unknown step field (name, outline, shading, pressure_scale, repeat)");
  });
  return s;  // the method defaults are applied by render_scene
}
}  // namespace

SceneSpec parse_scene(const std::string& body, const std::string& base_dir) {
  const json j = parse_json(body, "scene");
  SceneSpec s;
  each_field(j, "scene", [&](const std::string& k, const std::string& w, const json& v) {
    if (k == "model") s.model = text(v, w);
    else if (k == "up") {
      try {
        s.up = parse_up_axis(text(v, w));
      } catch (const Error& e) {
        json_bad(w, e.what());
      }
    }
    else if (k == "camera") s.camera = camera(v, w);
    else if (k == "light") s.light = light(v, w);
    else if (k == "paper") {
      object(v, w);
      json rest = json::object();
      for (auto p = v.begin(); p != v.end(); ++p) {
        if (p.key() == "size") s.size = int(number(*p, w + ".size", Field::PaperSize));
        else if (p.key() == "size_mm") s.paper_mm = number(*p, w + ".size_mm", Field::PaperMm);
        else if (p.key() == "aspect") s.aspect = number(*p, w + ".aspect", Field::PaperAspect);
        else rest[p.key()] = *p;
      }
      json_params(s.paper, rest, w);
    } else if (k == "seed") s.seed = uint32_t(number(v, w, Field::Seed));
    else if (k == "crease_angle") s.crease_angle = number(v, w, Field::CreaseAngle);
    else if (k == "coplanar_angle") s.coplanar_angle = number(v, w, Field::CoplanarAngle);
    else if (k == "steps") {
      if (!v.is_array() || v.empty()) json_bad(w, "expected a non-empty array of steps");
      for (size_t i = 0; i < v.size(); ++i) s.steps.push_back(step(v[i], w + "[" + std::to_string(i) + "]"));
    } else if (k == "comment" || k == "title") {
      // free text for people
    } else json_bad(w, "unknown scene field (model, up, camera, light, paper, seed, crease_angle, coplanar_angle, steps)");
  });
  if (s.model.empty()) json_bad("scene", "a scene needs a \"model\" (an OBJ file)");
  if (!base_dir.empty() && s.model[0] != '/') s.model = base_dir + "/" + s.model;
  if (s.steps.empty()) s.steps = default_steps();
  return s;
}

std::string scene_folder(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

SceneSpec load_scene_file(const std::string& path) {
  const std::string text = read_file(path, "scene", kMaxSceneBytes);
  try {
    return parse_scene(text, scene_folder(path));
  } catch (const Error& e) {
    fail(e.code(), path + ": " + e.what());
  }
}

SceneSpec default_scene(const std::string& model_path) {
  SceneSpec s;
  s.model = model_path;
  s.steps = default_steps();
  return s;
}

}  // namespace plb
