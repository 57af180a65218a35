// Pencil points (3.2.2) and the evaluation of the tip polygon for one dab (3.4.1).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/names.h"
#include "model/params.h"
#include "cl/shared.h"

namespace plb {

// Slant is bounded so the stretch 1/cos(alpha) of the tip stays finite (at most 3.86).
constexpr double kMaxSlantDeg = 75.0;

// What a tool does to the paper (the kernels' PLB_TOOL_* of cl/shared.h).
enum class ToolKind : int { Pencil = PLB_TOOL_PENCIL, Tortillon = PLB_TOOL_TORTILLON, Stump = PLB_TOOL_STUMP, Eraser = PLB_TOOL_ERASER };

// One tool kind, a value of the pencil's "tool" parameter.
struct ToolSpec {
  const char* name;
  ToolKind kind;
  const char* tip;     // the tip it takes when "tip" is unset
  double width_mm;     // its width when width_mm is 0 (blenders and erasers, 4.3.1)
  double t;            // blenders: t when unset (eqs. 4.6, 4.7)
  bool blends;         // a blender (4.3): moves lead rather than laying or lifting it
  const char* layer;   // the SVG layer of its strokes; nullptr: the stroke's kind decides
};
// The tool kinds, indexed by ToolKind (= PlbTool): the one table the "tool" parameter's choices,
// the C API's name set (Python's Tool), the SVG layers and the fuzz dictionaries follow.
const std::vector<ToolSpec>& tool_specs();
NameList tool_names();
// The tools that blend (tortillon, stump).
NameList blender_names();

// One canonical point (figs. 3.3, 4.2), a value of the pencil's "tip" parameter.
struct TipShape {
  const char* name;
  std::vector<double> polygon;  // x0,y0,x1,y1,...: pencils in lead diameters, tools in widths
};
const std::vector<TipShape>& tip_shapes();
// The "tip" parameter's values: the canonical points, then "custom" (tip_polygon's).
NameList tip_names();

// The committed state of a pencil, blender or eraser: everything a dab needs.
struct PencilState {
  uint64_t id = 0;  // the tool object's identity: a blender's buffer belongs to it
  ToolKind tool = ToolKind::Pencil;
  double width_mm = 0;  // blenders and erasers: width at full pressure
  double plr_lift = 0.7, plr_deposit = 0.5, t = 0.2;
  bool is_tool() const { return tool != ToolKind::Pencil; }
  int grade = 10;
  std::vector<double> polygon;  // canonical tip, x0,y0,x1,y1,... in lead diameters
  double c = 1, cx = 0, cy = 0;  // main coefficient and its location (tip units)
  std::vector<double> ci;        // one per vertex
  double point_size = 1;
  bool zero_area = false;  // the polygon encloses nothing (all vertices collinear)
  double graphite = 0, clay = 0, wax = 0, bite = 0, damage = 0;
  double thickness_mm = 3;
};

// Returns the canonical polygon of a tip_shapes() name (throws plb::Error for another).
std::vector<double> canonical_tip(const std::string& name);
// Validates a pencil's parameters and returns its state (throws plb::Error).
PencilState make_pencil_state(const ParamSet& params);

// A tip placed on the paper: vertices in cells, with pressure values p*c_i, and c's point.
struct PlacedTip {
  std::vector<double> xy;  // x0,y0,...
  std::vector<double> value;
  double cx = 0, cy = 0, cvalue = 0;
};
// Evaluates the tip for one dab (3.4.1, eq. 3.1): scale by the point size and lead thickness
// at the paper's dpi, stretch along the lean by 1/cos(slant), rotate by rotation, move to (x, y).
// Blenders and erasers (4.3.1) ignore the slant and scale with the pressure instead.
// size scales the polygon and coefficients scales c and the c_i (each capped at 1), so a
// stroke's character function can vary them along the stroke (5.1).
PlacedTip place_tip(const PencilState& pencil, double dpi, double x, double y, double pressure,
                    double slant_deg, double rotation_deg, double size = 1, double coefficients = 1);
// Returns the tip's scale in cells at this pressure (the polygon is in these units).
double tip_scale_cells(const PencilState& pencil, double dpi, double pressure);
// A blender's or eraser's footprint scales with pressure: 0.5 + 0.5 p of its width (4.3.1).
inline double tool_pressure_scale(double p) { return 0.5 + 0.5 * p; }

}  // namespace plb
