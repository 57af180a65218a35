// What a scene asks for (chapter 6): camera, light, paper, and the ordered drawing steps (6.4)
// with their outline (6.2, table 6.1) and shading (6.3, table 6.2) methods.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "model/params.h"
#include "scene/camera.h"

namespace plb {

enum class EdgeKind : int { Boundary = 0, Crease = 1, Silhouette = 2, Polygon = 3, Shadow = 4 };
constexpr unsigned edge_bit(EdgeKind k) { return 1u << unsigned(k); }
constexpr unsigned kDefaultEdges = edge_bit(EdgeKind::Boundary) | edge_bit(EdgeKind::Crease) |
                                   edge_bit(EdgeKind::Silhouette) | edge_bit(EdgeKind::Shadow);
const char* edge_kind_name(EdgeKind k);

struct ChartSpec {
  std::string approach = "single";  // "single": one pencil, p = 1 - av; "grades": 6B ... 6H
  int size = 11;                    // entries, 3..11; the lightest is the white of the paper
  double pressure = 0.5;            // "grades": the constant pressure
  int max_passes = 6;               // passes of the darkest entry
  std::vector<std::string> grades{"6B", "4B", "2B", "HB", "2H", "4H", "6H"};  // "grades"
};

struct OutlineSpec {
  std::string method = "none";      // uniform | accented | sketchy | none
  std::string accent = "lightness"; // accented: "lightness" (p = 1 - e(t)) or "sine" (w4)
  std::vector<ParamSet> pencils;    // sketchy cycles through them; others use the first
  unsigned edges = kDefaultEdges;
  double pressure = -1;             // < 0: the method's default (table 6.1)
  int sketch_strokes = 2;           // sketchy: strokes per edge
  double overshoot = 0.05;          // sketchy: fraction of the edge drawn past each end
  double offset = 1.5;              // sketchy: largest sideways offset (cells)
};

struct ShadingSpec {
  std::string method = "none";      // mass | hatching | crosshatching | feathering | none
  ParamSet pencil{"pencil"};        // the pencil of the "single" chart (grade, tip, ...)
  ChartSpec chart;
  double spacing = -1;              // cells between strokes; < 0: the method's default
  double dab_spacing = 2;           // cells between dabs along a stroke
};

struct StepSpec {
  std::string name;
  OutlineSpec outline;
  ShadingSpec shading;
  double pressure_scale = 1;        // scales every pressure of the step
  int repeat = 1;
};

struct SceneSpec {
  std::string model;                // OBJ path (relative paths: to the scene file)
  CameraSpec camera;
  LightSpec light;
  ParamSet paper{"paper"};
  int size = 1024;                  // longest side of the paper in cells
  double aspect = 0;                // width / height; 0 = the model's projected shape
  double crease_angle = 30;         // degrees
  double coplanar_angle = 1;        // degrees: adjacent faces closer than this merge
  uint32_t seed = 1;
  std::vector<StepSpec> steps;
};

// Returns the default drawing steps (an outline, mass shading, an accented outline).
std::vector<StepSpec> default_steps();
// Fills in a method's defaults of tables 6.1 and 6.2 (pencils, spacing, pressure).
void apply_method_defaults(StepSpec& step);

}  // namespace plb
