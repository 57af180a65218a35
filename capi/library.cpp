// The library as a whole: its version, the parameter table and the ranges of every field.
#include "model/params.h"
#include "scene/fields.h"
#include "entry.h"

extern "C" {

PLB_API int plbGetVersion(void) { return PLB_VERSION; }
PLB_API const char* plbGetVersionString(void) { return PLB_VERSION_STRING; }

PLB_API const char* plbGetParameterMarkdown(void) {
  static const std::string text = plb::params_markdown();
  return text.c_str();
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
