#include "scene/fields.h"

#include <cmath>

#include "core/errors.h"
#include "core/number_text.h"

namespace plb {

bool in_range(Field f, double v) {
  const FieldSpec& s = field(f);
  return (s.zero_is_auto && v == 0) || (v >= s.lo && v <= s.hi);
}

std::string range_text(Field f) {
  const FieldSpec& s = field(f);
  return std::string(s.zero_is_auto ? "0 or [" : "[") + number_text(s.lo) + ", " + number_text(s.hi) + "]";
}

std::string field_path(const FieldSpec& s) {
  const std::string group = s.group;
  return group == "top level" || group == "steps" ? s.name : group + "." + s.name;
}

void check_field(Field f, double v) {
  if (!in_range(f, v)) fail(PLB_ERROR_OUT_OF_RANGE, field_path(field(f)) + " must be in " + range_text(f));
}

const FieldSpec* find_field(const std::string& path) {
  for (const FieldSpec& s : kFields)
    if (field_path(s) == path) return &s;
  return nullptr;
}

}  // namespace plb
