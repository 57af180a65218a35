#include "model/tip.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "model/grades.h"
#include "core/geometry.h"

namespace plb {

namespace {

// Regular-ish outline through nv points on an ellipse of radii (rx, ry).
std::vector<double> ellipse(int nv, double rx, double ry) {
  std::vector<double> v;
  for (int i = 0; i < nv; ++i) {
    double a = 2 * kPi * (i + 0.5) / nv;
    v.push_back(rx * std::cos(a));
    v.push_back(ry * std::sin(a));
  }
  return v;
}

double signed_area(const std::vector<double>& p) {
  double a = 0;
  size_t n = p.size() / 2;
  for (size_t i = 0; i < n; ++i) {
    size_t j = (i + 1) % n;
    a += p[2 * i] * p[2 * j + 1] - p[2 * j] * p[2 * i + 1];
  }
  return 0.5 * a;
}

// Point in polygon (even-odd), for validating c's location.
bool inside_polygon(const std::vector<double>& p, double x, double y) {
  bool in = false;
  size_t n = p.size() / 2;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    double xi = p[2 * i], yi = p[2 * i + 1], xj = p[2 * j], yj = p[2 * j + 1];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}
}  // namespace

const std::vector<TipShape>& tip_shapes() {
  // Sizes are in lead diameters. A typical (conical) point meets the paper with a small round
  // area; a broad point is worn flat into a wide oval; a chisel point is a thin straight edge.
  // Blenders and the eraser are in units of their width (fig. 4.2): a tortillon's tapered tip
  // touches with a small pointed oval, a stump with a round end, a kneaded eraser with a
  // flattened, irregular blob.
  static const std::vector<TipShape> table = {
      {"typical", ellipse(10, 0.22, 0.22)},
      {"broad", ellipse(12, 0.45, 0.26)},
      {"chisel", {-0.5, -0.03, -0.44, -0.07, 0.44, -0.07, 0.5, -0.03, 0.5, 0.03, 0.44, 0.07, -0.44, 0.07, -0.5, 0.03}},
      {"tortillon", {0.5, 0.0, 0.3, 0.16, 0.0, 0.24, -0.3, 0.2, -0.46, 0.0, -0.3, -0.2, 0.0, -0.24, 0.3, -0.16}},
      {"stump", ellipse(12, 0.5, 0.5)},
      {"kneaded", {0.5, 0.05, 0.38, 0.32, 0.1, 0.46, -0.2, 0.42, -0.45, 0.25, -0.5, -0.05, -0.35, -0.35, -0.05, -0.45,
                   0.25, -0.4, 0.45, -0.22}},
  };
  return table;
}

NameList tip_names() {
  NameList n = row_names(tip_shapes());
  n.push_back("custom");
  return n;
}

std::vector<double> canonical_tip(const std::string& name) {
  if (const TipShape* t = find_row(tip_shapes(), name)) return t->polygon;
  fail(PLB_ERROR_OUT_OF_RANGE, "unknown tip shape '" + name + "'");
}

const std::vector<ToolSpec>& tool_specs() {
  static const std::vector<ToolSpec> table = {
      {"pencil", ToolKind::Pencil, "typical", 12, 0.2, false, nullptr},
      {"tortillon", ToolKind::Tortillon, "tortillon", 4, 0.2, true, "blender"},
      {"stump", ToolKind::Stump, "stump", 10, 0.5, true, "blender"},
      {"eraser", ToolKind::Eraser, "kneaded", 12, 0.2, false, "eraser"},
  };
  return table;
}

NameList tool_names() { return row_names(tool_specs()); }
NameList blender_names() { return row_names(tool_specs(), [](const ToolSpec& t) { return t.blends; }); }

namespace {
const ToolSpec& tool_of(const std::string& name) {
  if (const ToolSpec* t = find_row(tool_specs(), name)) return *t;
  fail(PLB_ERROR_OUT_OF_RANGE, "unknown tool '" + name + "' (" + name_list(tool_names()) + ")");
}

// The tip polygon: the named or custom shape; tools default to their own.
void set_tip_polygon(const ParamSet& params, PencilState& s) {
  std::string tip = params.get_string("tip");
  if (!params.is_set("tip") && s.is_tool()) tip = tool_specs()[size_t(s.tool)].tip;
  if (tip == "custom") {
    const auto& poly = params.get_floats("tip_polygon");
    if (poly.size() < 6 || poly.size() % 2)
      fail(PLB_ERROR_INVALID_OPERATION,
           "tip = custom needs tip_polygon with at least 3 vertices (an even count of values)");
    s.polygon.assign(poly.begin(), poly.end());
    // refused at commit (issue 12): a tip without area drew nothing, silently
    double extent = 0;
    for (double v : s.polygon) extent = std::max(extent, std::fabs(v));
    if (!(std::fabs(signed_area(s.polygon)) > 1e-12 * std::max(extent * extent, 1e-30)))
      fail(PLB_ERROR_INVALID_ARGUMENT, "tip_polygon has no area (its vertices are repeated or on one line)");
  } else {
    s.polygon = canonical_tip(tip);
  }
}

// Zero-area flag and the main coefficient's location.
void set_tip_centre(const ParamSet& params, PencilState& s) {
  const size_t nv = s.polygon.size() / 2;
  // The main coefficient sits at the centroid unless placed; a polygon of zero area has no
  // centroid, so the vertex mean stands in (such a tip deposits nothing anyway).
  double area = signed_area(s.polygon);
  double extent = 0;
  for (double v : s.polygon) extent = std::max(extent, std::fabs(v));
  s.zero_area = std::fabs(area) <= 1e-12 * std::max(extent * extent, 1e-30);
  double mx = 0, my = 0;
  for (size_t i = 0; i < nv; ++i) {
    mx += s.polygon[2 * i] / double(nv);
    my += s.polygon[2 * i + 1] / double(nv);
  }
  s.cx = mx;
  s.cy = my;
  if (std::fabs(area) > 1e-12) {
    double ax = 0, ay = 0;
    for (size_t i = 0; i < nv; ++i) {
      size_t j = (i + 1) % nv;
      double cr = s.polygon[2 * i] * s.polygon[2 * j + 1] - s.polygon[2 * j] * s.polygon[2 * i + 1];
      ax += (s.polygon[2 * i] + s.polygon[2 * j]) * cr;
      ay += (s.polygon[2 * i + 1] + s.polygon[2 * j + 1]) * cr;
    }
    s.cx = ax / (6 * area);
    s.cy = ay / (6 * area);
  }
  const auto& loc = params.get_floats("c_location");
  if (!loc.empty()) {
    if (loc.size() != 2) fail(PLB_ERROR_INVALID_ARGUMENT, "c_location takes 2 values (x, y)");
    if (!inside_polygon(s.polygon, loc[0], loc[1]))
      fail(PLB_ERROR_OUT_OF_RANGE, "c_location lies outside the tip polygon");
    s.cx = loc[0];
    s.cy = loc[1];
  }
}
}  // namespace

PencilState make_pencil_state(const ParamSet& params) {
  PencilState s;
  const ToolSpec& tool = tool_of(params.get_string("tool"));
  s.tool = tool.kind;
  s.grade = grade_index(params.get_string("grade"));
  if (s.grade < 0) fail(PLB_ERROR_OUT_OF_RANGE, "unknown grade " + params.get_string("grade"));
  set_tip_polygon(params, s);
  set_tip_centre(params, s);
  const size_t nv = s.polygon.size() / 2;
  s.c = params.get_float("c");
  const auto& civ = params.get_floats("ci_vertices");
  if (!civ.empty() && civ.size() != nv)
    fail(PLB_ERROR_INVALID_OPERATION, "ci_vertices has " + std::to_string(civ.size()) +
                                          " values but the tip has " + std::to_string(nv) +
                                          " vertices");
  s.ci.assign(nv, params.get_float("ci"));
  for (size_t i = 0; i < civ.size(); ++i) s.ci[i] = civ[i];
  s.point_size = params.get_float("point_size");
  const Grade& g = grade(s.grade);
  s.graphite = g.graphite;
  s.clay = g.clay;
  s.wax = g.wax;
  const auto& bt = params.get_floats("ba_table");
  const auto& dt = params.get_floats("da_table");
  if (!bt.empty() && bt.size() != size_t(kGradeCount))
    fail(PLB_ERROR_INVALID_OPERATION, "ba_table needs 19 values (9H..8B)");
  if (!dt.empty() && dt.size() != size_t(kGradeCount))
    fail(PLB_ERROR_INVALID_OPERATION, "da_table needs 19 values (9H..8B)");
  s.bite = bt.empty() ? default_bite_adjustment(s.grade) : bt[s.grade];
  s.damage = dt.empty() ? default_damage_adjustment(s.grade) : dt[s.grade];
  s.thickness_mm = lead_thickness_mm(s.grade);
  s.width_mm = params.get_float("width_mm") > 0 ? params.get_float("width_mm") : tool.width_mm;
  s.plr_lift = params.get_float("plr_lift");
  s.plr_deposit = params.get_float("plr_deposit");
  s.t = params.is_set("t") ? params.get_float("t") : tool.t;
  return s;
}

double tip_scale_cells(const PencilState& pencil, double dpi, double pressure) {
  if (pencil.is_tool())
    return pencil.point_size * pencil.width_mm * dpi / 25.4 * tool_pressure_scale(pressure);
  return pencil.point_size * pencil.thickness_mm * dpi / 25.4;
}

PlacedTip place_tip(const PencilState& pencil, double dpi, double x, double y, double pressure,
                    double slant_deg, double rotation_deg, double size, double coefficients) {
  const double scale = tip_scale_cells(pencil, dpi, pressure) * size;
  const double stretch = pencil.is_tool() ? 1.0 : 1.0 / std::cos(slant_deg * kPi / 180.0);  // fig. 3.11
  const double cb = std::cos(rotation_deg * kPi / 180.0), sb = std::sin(rotation_deg * kPi / 180.0);
  auto place = [&](double u, double v, double& ox, double& oy) {
    double lx = u * scale * stretch, ly = v * scale;
    ox = x + cb * lx - sb * ly;
    oy = y + sb * lx + cb * ly;
  };
  PlacedTip t;
  const size_t nv = pencil.polygon.size() / 2;
  t.xy.resize(2 * nv);
  t.value.resize(nv);
  for (size_t i = 0; i < nv; ++i) {
    place(pencil.polygon[2 * i], pencil.polygon[2 * i + 1], t.xy[2 * i], t.xy[2 * i + 1]);
    t.value[i] = pressure * std::min(1.0, pencil.ci[i] * coefficients);  // eq. 3.1
  }
  place(pencil.cx, pencil.cy, t.cx, t.cy);
  t.cvalue = pressure * std::min(1.0, pencil.c * coefficients);
  return t;
}

}  // namespace plb
