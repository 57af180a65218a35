// The nineteen pencil grades of table 3.2 and the per-grade functions of 3.2 and 3.4.
#pragma once
#include <string>

#include "core/names.h"

namespace plb {

constexpr int kGradeCount = 19;

struct Grade {
  const char* name;
  double graphite, clay, wax;  // G_p, C_p, W_p (table 3.2; 7B clay read as 0.07)
};

// Returns grade i (0 = 9H ... 18 = 8B).
const Grade& grade(int i);
// The grades' names, 9H to 8B (the "grade" parameter's choices).
NameList grade_names();
// Returns the index of a grade name ("2B" -> 12), or -1.
int grade_index(const std::string& name);
// Returns the lead thickness in mm: linear from 2 mm (9H) to 4 mm (8B) (3.2.1).
double lead_thickness_mm(int i);
// Returns the width in mm of the line a sharpened point of grade i draws: linear from 0.3 mm (9H)
// to 0.7 mm (8B), 0.52 mm at HB (docs/model.md, "Lines"). A wooden pencil's 2-4 mm lead is
// sharpened to a cone whose worn tip meets the paper over about this width.
double line_width_mm(int i);
// Returns the default bite adjustment ba(P_d) = 0.15 + 0.85 i/18 (docs/model.md).
double default_bite_adjustment(int i);
// Returns the default damage adjustment da(P_d) = 1 - 0.95 i/18 (docs/model.md).
double default_damage_adjustment(int i);

}  // namespace plb
