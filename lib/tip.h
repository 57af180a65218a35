// Pencil points (3.2.2) and the evaluation of the tip polygon for one dab (3.4.1).
#pragma once
#include <string>
#include <vector>

#include "params.h"

namespace plb {

// Slant is bounded so the stretch 1/cos(alpha) of the tip stays finite (at most 3.86).
constexpr double kMaxSlantDeg = 75.0;

// The committed state of a pencil, everything a dab needs.
struct PencilState {
  int grade = 10;
  std::vector<double> polygon;  // canonical tip, x0,y0,x1,y1,... in lead diameters
  double c = 1, cx = 0, cy = 0;  // main coefficient and its location (tip units)
  std::vector<double> ci;        // one per vertex
  double point_size = 1;
  double graphite = 0, clay = 0, wax = 0, bite = 0, damage = 0;
  double thickness_mm = 3;
};

// Returns the canonical polygon of "typical", "broad" or "chisel" (fig. 3.3).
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
PlacedTip place_tip(const PencilState& pencil, double dpi, double x, double y, double pressure,
                    double slant_deg, double rotation_deg);

}  // namespace plb
