// The library as a whole: its version, the parameter table, the ranges of every field and the
// sets of names.
#include "model/grades.h"
#include "model/paper_texture.h"
#include "model/params.h"
#include "model/tip.h"
#include "scene/fields.h"
#include "scene/methods.h"
#include "strokes/stroke_kinds.h"
#include "entry.h"

namespace {
// The names of a set, from the table that owns it.
plb::NameList names_of(int set) {
  switch (set) {
    case PLB_NAMES_PAPER_TEXTURE: return plb::paper_texture_names();
    case PLB_NAMES_PAPER_PRESET: return plb::paper_preset_names();
    case PLB_NAMES_GRADE: return plb::grade_names();
    case PLB_NAMES_TOOL: return plb::tool_names();
    case PLB_NAMES_BLENDER: return plb::blender_names();
    case PLB_NAMES_TIP: return plb::tip_names();
    case PLB_NAMES_STROKE_KIND: return plb::stroke_kind_names();
    case PLB_NAMES_STROKE_TYPE: return plb::stroke_type_names();
    case PLB_NAMES_EDGE_KIND: return plb::edge_kind_names();
    case PLB_NAMES_OUTLINE_METHOD: return plb::method_names<plb::OutlineMethod>();
    case PLB_NAMES_OUTLINE_ACCENT: return plb::method_names<plb::Accent>();
    case PLB_NAMES_SHADING_METHOD: return plb::method_names<plb::ShadingMethod>();
    case PLB_NAMES_CHART_APPROACH: return plb::method_names<plb::ChartApproach>();
    default: plb::fail(PLB_ERROR_OUT_OF_RANGE, "no name set " + std::to_string(set));
  }
}
}  // namespace

extern "C" {

PLB_API int plbGetVersion(void) { return PLB_VERSION; }
PLB_API const char* plbGetVersionString(void) { return PLB_VERSION_STRING; }

PLB_API const char* plbGetParameterMarkdown(void) {
  static const std::string text = plb::params_markdown();
  return text.c_str();
}

PLB_API int plbGetNameCount(PlbNameSet set) {
  return plb::capi::guarded(nullptr, -1, [&] { return int(names_of(set).size()); });
}

PLB_API const char* plbGetName(PlbNameSet set, int index) {
  return plb::capi::guarded(nullptr, (const char*)nullptr, [&] {
    const plb::NameList names = names_of(set);
    if (index < 0 || size_t(index) >= names.size())
      plb::fail(PLB_ERROR_OUT_OF_RANGE, "name set " + std::to_string(int(set)) + " has no name " + std::to_string(index));
    return names[size_t(index)];
  });
}

PLB_API PlbError plbGetFieldRange(const char* object, const char* name, double* minValue, double* maxValue) {
  return plb::capi::guarded(nullptr, PLB_ERROR_NONE, [&] {
    if (!object || !name || !minValue || !maxValue) plb::fail(PLB_ERROR_INVALID_ARGUMENT, "plbGetFieldRange: a NULL argument");
    const std::string obj = object, n = name;
    if (obj == "scene") {
      const plb::FieldSpec* f = plb::find_field(n);
      if (!f) plb::fail(PLB_ERROR_UNKNOWN_PARAMETER, "no scene field '" + n + "' (docs/scenes.md lists them)");
      *minValue = f->lo, *maxValue = f->hi;
      return PLB_ERROR_NONE;
    }
    const plb::ParamSpec* p = plb::find_param(obj, n);
    if (!p) plb::fail(PLB_ERROR_UNKNOWN_PARAMETER, "no parameter '" + obj + "." + n + "'");
    if (p->type == plb::ParamType::String) plb::fail(PLB_ERROR_WRONG_TYPE, obj + "." + n + " is not a number");
    *minValue = p->min, *maxValue = p->max;
    return PLB_ERROR_NONE;
  });
}

}  // extern "C"
