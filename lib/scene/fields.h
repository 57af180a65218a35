// The numeric fields of a scene and of its drawing steps, declared once (docs/scenes.md): the
// JSON reader, the validation of specs built in code, the specs' defaults and the docs' tables
// all come from this table.
#pragma once
#include <array>
#include <cstddef>
#include <limits>
#include <string>

namespace plb {

enum class Field : int {
  CameraAzimuth, CameraElevation, CameraFov, CameraMargin, CameraHeight,
  LightAzimuth, LightElevation, LightAmbient, LightDiffuse, LightSpecular, LightShininess, LightReflected,
  PaperSize, PaperMm, PaperAspect, Seed, CreaseAngle, CoplanarAngle,
  PressureScale, Repeat,
  OutlinePressure, OutlineStrokes, OutlineOvershoot, OutlineOffset,
  ShadingSpacing, ShadingDabSpacing, ChartSize, ChartPressure, ChartMaxPasses,
};

struct FieldSpec {
  Field id;
  const char* group;    // the docs' section: "top level", "camera", "light", "steps", "outline", "shading"
  const char* name;     // JSON path inside the group's object ("paper.size", "chart.size")
  bool integer;
  double lo, hi;        // the range, inclusive
  bool zero_is_auto;    // 0 is accepted too: "automatic"
  double def;           // NaN: the method's default (tables 6.1, 6.2)
  const char* meaning;  // one line
};

constexpr double kByMethod = std::numeric_limits<double>::quiet_NaN();

// clang-format off
inline constexpr std::array<FieldSpec, 29> kFields{{
  {Field::CameraAzimuth, "camera", "azimuth", false, -3600, 3600, false, 35, "degrees around the vertical axis; 0 looks along -z"},
  {Field::CameraElevation, "camera", "elevation", false, -89.9, 89.9, false, 25, "degrees above the horizon"},
  {Field::CameraFov, "camera", "fov", false, 1, 170, false, 30, "vertical field of view (degrees), perspective"},
  {Field::CameraMargin, "camera", "margin", false, 0, 0.44, false, 0.06, "fraction of the paper left free on each side"},
  {Field::CameraHeight, "camera", "height", false, 0, 1e30, false, 0, "explicit orthographic: world height of the paper; 0 frames the model"},
  {Field::LightAzimuth, "light", "azimuth", false, -3600, 3600, false, -40, "where the light comes from (degrees)"},
  {Field::LightElevation, "light", "elevation", false, -90, 90, false, 45, "where the light comes from (degrees above the horizon)"},
  {Field::LightAmbient, "light", "ambient", false, 0, 1, false, 0.25, "ka"},
  {Field::LightDiffuse, "light", "diffuse", false, 0, 1, false, 0.75, "kd"},
  {Field::LightSpecular, "light", "specular", false, 0, 1, false, 0, "ks"},
  {Field::LightShininess, "light", "shininess", false, 1, 1000, false, 10, "n"},
  {Field::LightReflected, "light", "reflected", false, 0, 1, false, 0.4, "kr: reflected light along the shadow side's rim of a smooth form"},
  {Field::PaperSize, "top level", "paper.size", true, 16, 16384, true, 0, "longest side of the output image in pixels; 0 = the paper's cells"},
  {Field::PaperMm, "top level", "paper.size_mm", false, 5, 2000, false, 210, "longest side of the paper in mm (210: A5)"},
  {Field::PaperAspect, "top level", "paper.aspect", false, 0.1, 10, true, 0, "width / height; 0 = the shape of the model's projection"},
  {Field::Seed, "top level", "seed", true, 0, 4294967295.0, false, 1, "seeds every random choice of the strokes"},
  {Field::CreaseAngle, "top level", "crease_angle", false, 0, 180, false, 30, "adjacent faces meeting at more than this (degrees) make a crease"},
  {Field::CoplanarAngle, "top level", "coplanar_angle", false, 0, 45, false, 1, "adjacent faces closer than this (degrees) merge"},
  {Field::PressureScale, "steps", "pressure_scale", false, 0.01, 2, false, 1, "multiplies every pressure of the step"},
  {Field::Repeat, "steps", "repeat", true, 1, 100, false, 1, "repetitions of the step"},
  {Field::OutlinePressure, "outline", "pressure", false, 0, 1, false, kByMethod, "the stroke pressure"},
  {Field::OutlineStrokes, "outline", "strokes", true, 1, 8, false, 2, "sketchy: strokes per edge"},
  {Field::OutlineOvershoot, "outline", "overshoot", false, 0, 0.5, false, 0.05, "sketchy: fraction of the edge drawn past each end"},
  {Field::OutlineOffset, "outline", "offset", false, 0, 50, false, 1.5, "sketchy: largest sideways offset (cells)"},
  {Field::ShadingSpacing, "shading", "spacing", false, 0.25, 1000, false, kByMethod, "between strokes, in cells of 127 dpi (0.2 mm)"},
  {Field::ShadingDabSpacing, "shading", "dab_spacing", false, 0.25, 100, false, 2, "between dabs along a stroke, in cells of 127 dpi (0.2 mm)"},
  {Field::ChartSize, "shading", "chart.size", true, 3, 11, false, 11, "chart entries, the lightest being the white of the paper"},
  {Field::ChartPressure, "shading", "chart.pressure", false, 0.01, 1, false, 0.5, "pressure of a grades chart"},
  {Field::ChartMaxPasses, "shading", "chart.max_passes", true, 1, 16, false, 6, "most passes of one entry"},
}};
// clang-format on

constexpr const FieldSpec& field(Field f) { return kFields[size_t(f)]; }
constexpr bool fields_in_order() {
  for (size_t i = 0; i < kFields.size(); ++i)
    if (size_t(kFields[i].id) != i) return false;
  return true;
}
static_assert(fields_in_order(), "kFields is indexed by Field");

// Whether v is in the field's range (0 too where 0 means automatic; NaN never).
bool in_range(Field f, double v);
// "[16, 16384]", or "0 or [0.1, 10]" where 0 means automatic.
std::string range_text(Field f);
// Throws PLB_ERROR_OUT_OF_RANGE ("outline.pressure must be in [0, 1]") outside the range.
void check_field(Field f, double v);
// The path of a field in messages and in the C API: "paper.size", "repeat", "outline.pressure".
std::string field_path(const FieldSpec& s);
// Returns the field with this path, or nullptr.
const FieldSpec* find_field(const std::string& path);
// The range of a render's output size (pixels on the longest side), for the C API's options;
// the paper's cells on its longest side are held to the same range.
inline constexpr double kMinPaperSize = field(Field::PaperSize).lo, kMaxPaperSize = field(Field::PaperSize).hi;

}  // namespace plb
