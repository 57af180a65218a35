// The nineteen pencil grades of table 3.2 and the per-grade functions of 3.2 and 3.4.
#pragma once
#include <string>

namespace plb {

constexpr int kGradeCount = 19;
#define PLB_GRADE_NAMES \
  "9H|8H|7H|6H|5H|4H|3H|2H|H|F|HB|B|2B|3B|4B|5B|6B|7B|8B"
constexpr const char* kGradeChoices = PLB_GRADE_NAMES;

struct Grade {
  const char* name;
  double graphite, clay, wax;  // G_p, C_p, W_p (table 3.2; 7B clay read as 0.07)
};

// Returns grade i (0 = 9H ... 18 = 8B).
const Grade& grade(int i);
// Returns the index of a grade name ("2B" -> 12), or -1.
int grade_index(const std::string& name);
// Returns the lead thickness in mm: linear from 2 mm (9H) to 4 mm (8B) (3.2.1).
double lead_thickness_mm(int i);
// Returns the default bite adjustment ba(P_d) = 0.15 + 0.85 i/18 (docs/model.md).
double default_bite_adjustment(int i);
// Returns the default damage adjustment da(P_d) = 1 - 0.95 i/18 (docs/model.md).
double default_damage_adjustment(int i);

}  // namespace plb
