#include "scene/spec.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "strokes/stroke_kinds.h"

namespace plb {

const char* edge_kind_name(EdgeKind k) { return edge_kind_label(int(k)); }

namespace {

void apply_outline_defaults(OutlineSpec& o) {
  const OutlineStyle& style = outline_style(o.method);
  if (o.pencils.empty())
    for (int i = 0; i < style.pencils; ++i) {
      ParamSet p("pencil");
      p.set_string("grade", style.grade[i]);
      p.set_string("tip", style.tip[i]);
      o.pencils.push_back(p);
    }
  if (o.pressure < 0) o.pressure = style.pressure;
}

void apply_shading_defaults(ShadingSpec& s) {
  const ShadingStyle& style = shading_style(s.method);
  if (!s.pencil.is_set("grade")) s.pencil.set_string("grade", style.grade);
  if (!s.pencil.is_set("tip")) s.pencil.set_string("tip", style.tip);
  if (!s.pencil.is_set("point_size")) s.pencil.set_float("point_size", style.point);
  if (s.spacing < 0) s.spacing = style.spacing;
}

}  // namespace

void apply_method_defaults(StepSpec& st) {
  OutlineSpec& o = st.outline;
  ShadingSpec& s = st.shading;
  apply_outline_defaults(o);
  apply_shading_defaults(s);
  check_field(Field::ShadingSpacing, s.spacing);
  check_field(Field::ShadingDabSpacing, s.dab_spacing);
  check_field(Field::ChartSize, s.chart.size);
  check_field(Field::ChartMaxPasses, s.chart.max_passes);
  check_field(Field::ChartPressure, s.chart.pressure);
  if (s.chart.grades.empty()) fail(PLB_ERROR_INVALID_ARGUMENT, "a grades chart needs at least one grade");
  check_field(Field::PressureScale, st.pressure_scale);
  check_field(Field::Repeat, st.repeat);
  check_field(Field::OutlineStrokes, o.sketch_strokes);
  check_field(Field::OutlineOvershoot, o.overshoot);
  check_field(Field::OutlineOffset, o.offset);
  check_field(Field::OutlinePressure, o.pressure);
}

void validate_scene(const SceneSpec& scene) {
  check_field(Field::CreaseAngle, scene.crease_angle);
  check_field(Field::CoplanarAngle, scene.coplanar_angle);
  const LightSpec& l = scene.light;
  check_field(Field::LightAmbient, l.ambient);
  check_field(Field::LightDiffuse, l.diffuse);
  check_field(Field::LightSpecular, l.specular);
  check_field(Field::LightShininess, l.shininess);
  check_field(Field::LightReflected, l.reflected);
  if (!std::isfinite(l.azimuth) || !std::isfinite(l.elevation))
    fail(PLB_ERROR_OUT_OF_RANGE, "light: azimuth and elevation must be finite");
  // every step times its repeats is one pass over the drawing: refused before any work
  size_t passes = 0;
  for (const StepSpec& st : scene.steps) passes += size_t(std::max(st.repeat, 1));
  if (scene.steps.size() > kMaxSteps || passes > kMaxStepPasses)
    fail(PLB_ERROR_OUT_OF_RANGE, "scene: " + std::to_string(scene.steps.size()) + " steps with " +
                                     std::to_string(passes) + " repetitions in all; at most " +
                                     std::to_string(kMaxSteps) + " steps and " + std::to_string(kMaxStepPasses) +
                                     " repetitions (docs/scenes.md, limits)");
}

std::vector<StepSpec> default_steps() {
  std::vector<StepSpec> s(3);
  s[0].name = "sketch";
  s[0].outline.method = OutlineMethod::Sketchy;
  s[0].outline.pressure = 0.35;
  s[1].name = "mass shading";
  s[1].shading.method = ShadingMethod::Mass;
  s[1].shading.chart.size = 7;
  s[2].name = "accents";
  s[2].outline.method = OutlineMethod::Accented;
  return s;
}

}  // namespace plb
