#include "model/grades.h"

namespace plb {

namespace {
// Table 3.2 as printed, except 7B clay = 0.07: the printed 0.73 makes the row sum to 1.65,
// and every other row sums to about 1 with clay falling steadily towards 8B.
const Grade kGrades[kGradeCount] = {
    {"9H", 0.41, 0.53, 0.05}, {"8H", 0.44, 0.50, 0.05}, {"7H", 0.47, 0.47, 0.05},
    {"6H", 0.50, 0.45, 0.05}, {"5H", 0.52, 0.42, 0.05}, {"4H", 0.55, 0.39, 0.05},
    {"3H", 0.58, 0.36, 0.05}, {"2H", 0.60, 0.34, 0.05}, {"H", 0.63, 0.31, 0.05},
    {"F", 0.66, 0.28, 0.05},  {"HB", 0.68, 0.26, 0.05}, {"B", 0.71, 0.23, 0.05},
    {"2B", 0.74, 0.20, 0.05}, {"3B", 0.76, 0.18, 0.05}, {"4B", 0.79, 0.15, 0.05},
    {"5B", 0.82, 0.12, 0.05}, {"6B", 0.84, 0.10, 0.05}, {"7B", 0.87, 0.07, 0.05},
    {"8B", 0.90, 0.04, 0.05},
};
}  // namespace

const Grade& grade(int i) { return kGrades[i < 0 ? 0 : (i >= kGradeCount ? kGradeCount - 1 : i)]; }

NameList grade_names() {
  NameList n;
  for (const Grade& g : kGrades) n.push_back(g.name);
  return n;
}

int grade_index(const std::string& name) {
  for (int i = 0; i < kGradeCount; ++i)
    if (name == kGrades[i].name) return i;
  return -1;
}

double lead_thickness_mm(int i) { return 2.0 + 2.0 * double(i) / double(kGradeCount - 1); }
double line_width_mm(int i) { return 0.3 + 0.4 * double(i) / double(kGradeCount - 1); }
double default_bite_adjustment(int i) { return 0.15 + 0.85 * double(i) / double(kGradeCount - 1); }
double default_damage_adjustment(int i) { return 1.0 - 0.95 * double(i) / double(kGradeCount - 1); }

}  // namespace plb
