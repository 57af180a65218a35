// What a scene asks for (chapter 6): camera, light, paper, and the ordered drawing steps (6.4)
// with their outline (6.2, table 6.1) and shading (6.3, table 6.2) methods.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/params.h"
#include "scene/camera.h"
#include "scene/fields.h"
#include "scene/methods.h"

namespace plb {

// Limits of a scene, checked before any work (docs/scenes.md): steps, and steps times their
// repeats (each repetition is a pass of outline and shading over the whole drawing).
constexpr size_t kMaxSteps = 64;
constexpr size_t kMaxStepPasses = 256;

// Material: between faces of different materials (the OBJ file's usemtl names).
enum class EdgeKind : int { Boundary = 0, Crease = 1, Silhouette = 2, Polygon = 3, Shadow = 4, Material = 5 };
constexpr EdgeKind kLastEdgeKind = EdgeKind::Material;
constexpr int kEdgeKinds = int(kLastEdgeKind) + 1;
constexpr unsigned edge_bit(EdgeKind k) { return 1u << unsigned(k); }
constexpr unsigned kAllEdges = (edge_bit(kLastEdgeKind) << 1) - 1;
constexpr unsigned kDefaultEdges = kAllEdges & ~edge_bit(EdgeKind::Polygon);
const char* edge_kind_name(EdgeKind k);

struct ChartSpec {
  ChartApproach approach = ChartApproach::Single;
  int size = int(field(Field::ChartSize).def);  // the lightest entry is the white of the paper
  double pressure = field(Field::ChartPressure).def;  // grades: the constant pressure
  int max_passes = int(field(Field::ChartMaxPasses).def);  // passes of the darkest entry
  std::vector<std::string> grades{"6B", "4B", "2B", "HB", "2H", "4H", "6H"};  // "grades"
};

struct OutlineSpec {
  OutlineMethod method = OutlineMethod::None;
  Accent accent = Accent::Lightness;
  std::vector<ParamSet> pencils;    // sketchy cycles through them; others use the first
  unsigned edges = kDefaultEdges;
  double pressure = -1;             // < 0: the method's default (table 6.1)
  int sketch_strokes = int(field(Field::OutlineStrokes).def);
  double overshoot = field(Field::OutlineOvershoot).def;
  double offset = field(Field::OutlineOffset).def;
};

struct ShadingSpec {
  ShadingMethod method = ShadingMethod::None;
  ParamSet pencil{"pencil"};        // the pencil of the single-pencil chart (grade, tip, ...)
  ChartSpec chart;
  double spacing = -1;              // between strokes (cells of 127 dpi); < 0: the method's default
  double dab_spacing = field(Field::ShadingDabSpacing).def;
};

struct StepSpec {
  std::string name;
  OutlineSpec outline;
  ShadingSpec shading;
  double pressure_scale = field(Field::PressureScale).def;  // scales every pressure of the step
  int repeat = int(field(Field::Repeat).def);
};

struct SceneSpec {
  std::string model;                // OBJ path (relative paths: to the scene file)
  bool confined = false;            // the model and height image were confined (confine_scene_files)
  UpAxis up = UpAxis::Y;            // the model's axis that is turned to +y before the camera
  CameraSpec camera;
  LightSpec light;
  ParamSet paper{"paper"};
  double paper_mm = field(Field::PaperMm).def;  // longest side of the paper in mm
  int size = int(field(Field::PaperSize).def);  // longest side of the output in pixels; 0 = the paper's cells
  double aspect = field(Field::PaperAspect).def;  // width / height; 0 = the model's projected shape
  double crease_angle = field(Field::CreaseAngle).def;
  double coplanar_angle = field(Field::CoplanarAngle).def;
  uint32_t seed = uint32_t(field(Field::Seed).def);
  std::vector<StepSpec> steps;
};

// Returns the default drawing steps (a sketch, mass shading, an accented outline); their
// method defaults are not applied yet (render_scene applies them).
std::vector<StepSpec> default_steps();
// Fills in a method's defaults of tables 6.1 and 6.2 (pencils, spacing, pressure) and checks the
// step's fields (PLB_ERROR_OUT_OF_RANGE). render_scene calls it once per step.
void apply_method_defaults(StepSpec& step);
// Checks the scene's fields that render_scene uses before any work.
void validate_scene(const SceneSpec& scene);

}  // namespace plb
