// Rendering 3D polygonal models in pencil (chapter 6): visible edges drawn as outline strokes
// (6.2), visible regions and shadows shaded with mark-making matched to a tone value chart
// (6.3), in an ordered list of drawing steps (6.4).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "strokes/markmaking.h"
#include "scene/mesh.h"
#include "device/paper.h"
#include "model/params.h"
#include "scene/camera.h"
#include "scene/visibility.h"

namespace plb {

enum class EdgeKind : int { Boundary = 0, Crease = 1, Silhouette = 2, Polygon = 3, Shadow = 4 };
constexpr unsigned edge_bit(EdgeKind k) { return 1u << unsigned(k); }
constexpr unsigned kDefaultEdges = edge_bit(EdgeKind::Boundary) | edge_bit(EdgeKind::Crease) |
                                   edge_bit(EdgeKind::Silhouette) | edge_bit(EdgeKind::Shadow);
const char* edge_kind_name(EdgeKind k);

// ---- what a scene asks for -------------------------------------------------------------------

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

// ---- what the camera sees ----------------------------------------------------------------------

struct VisibleSegment {
  Vec2 a, b;          // paper cells
  double ea = 1, eb = 1;  // lightness at the ends (interpolated vertex lightness)
  EdgeKind kind;
  int edge = -1;      // index into Mesh::edges (-1 for shadow outlines)
};

// The cells of one region (merged coplanar faces), lit or in shadow, with their target tone.
struct ShadedArea {
  int region = 0;
  bool shadow = false;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box of the cells, half-open
  std::vector<uint8_t> mask;           // (x1 - x0) * (y1 - y0), 1 = in the area
  size_t cells = 0;
  Vec2 centre;                          // mean of the cells' centres
  Vec2 direction;                       // shading direction: the projected normal (unit)
  double target = 1;                    // target tone (Phong, flat shaded)
};

struct SceneAnalysis {
  View view;
  VisibilityResult vis;
  std::vector<int> region_of_face;   // -1 for degenerate faces
  int regions = 0;
  std::vector<EdgeKind> edge_kind;   // per Mesh::edges entry
  std::vector<VisibleSegment> segments;  // visible parts of edges, then shadow outlines
  std::vector<ShadedArea> areas;
  size_t visible_faces = 0, visible_regions = 0, visible_edges = 0;
  std::vector<double> face_tone;     // lit Phong value per face
  double seconds = 0;
};

struct AnalysisOptions {
  double crease_angle = 30, coplanar_angle = 1;
  bool shadows = true;
};

// Finds what the view sees: regions, classified edges and their visible segments, shadows and
// the shaded areas with target tones. Visibility runs on the device.
SceneAnalysis analyse_scene(const Device& device, const Mesh& mesh, const View& view,
                            const LightSpec& light, const AnalysisOptions& opt);

// ---- tone value chart (6.3.1) --------------------------------------------------------------

struct ToneEntry {
  double vmin = 0.9, vmax = 1, av = 0.95;  // 5th and 95th percentile and mean intensity
  std::string grade;                       // empty: the white of the paper
  double pressure = 0;
  int passes = 0;
};

struct ToneChart {
  std::vector<ToneEntry> entries;  // darkest first; the last is the white of the paper
  int swatch = 0;                  // swatch side (cells)
  std::vector<float> image;        // the swatches side by side (fig. 6.8), swatch x (n * swatch)
  // Returns the entry whose av is nearest to the target (targets beyond the ends clamp).
  size_t lookup(double target) const;
};

// Builds (or returns from the process-wide cache) the chart of a shading method on this paper
// (its parameters) with these pencils, by simulating swatches.
std::shared_ptr<const ToneChart> tone_chart(const std::shared_ptr<Device>& device, const ParamSet& paper,
                                            const ShadingSpec& shading);

// ---- strokes ---------------------------------------------------------------------------------

// Appends the outline strokes of the segments whose kind the step draws.
size_t outline_dabs(DabBatch& batch, const std::vector<VisibleSegment>& segments, const OutlineSpec& o,
                    const std::vector<std::shared_ptr<Pencil>>& pencils, double pressure_scale, uint32_t seed);
// Appends the shading of one area with a chart entry: entry.passes layers of the method's mark.
// Layers first_pass .. entry.passes - 1 only, when first_pass > 0 (the chart adds them one by one).
size_t shade_area_dabs(DabBatch& batch, const ShadedArea& area, const ShadingSpec& s, const ToneEntry& entry,
                       const Pencil& pencil, double pressure_scale, double tip_radius, uint32_t seed,
                       int first_pass = 0);

// ---- rendering ---------------------------------------------------------------------------------

struct RenderReport {
  size_t faces = 0, triangles = 0, edges = 0;
  size_t visible_faces = 0, regions = 0, visible_regions = 0, visible_edges = 0, segments = 0, areas = 0;
  size_t outline_dabs = 0, shading_dabs = 0;
  double visibility_seconds = 0, chart_seconds = 0, outline_seconds = 0, shading_seconds = 0, total_seconds = 0;
  int width = 0, height = 0;
  double grains = 0;        // grain updates of every dab applied
  size_t device_bytes = 0;  // the paper's memory at the end
  std::vector<std::string> notices;
};

struct RenderCallbacks {
  // Called with a stage name and the overall fraction done; returns false to cancel.
  std::function<bool(const std::string& stage, double fraction)> progress;
  // Called after each repetition of each step with its 0-based index and name.
  std::function<void(int step, int repeat, const std::string& name, Paper& paper)> frame;
};

// Renders the scene on a new paper of the device. Throws plb::Error (PLB_ERROR_CANCELLED when the
// progress callback says so).
std::unique_ptr<Paper> render_scene(const std::shared_ptr<Device>& device, const SceneSpec& scene,
                                    const RenderCallbacks& cb, RenderReport* report);

// Paper size for a scene: the longest side is scene.size; the other follows the aspect.
void scene_paper_size(const SceneSpec& scene, const Mesh& mesh, int& width, int& height);

}  // namespace plb
