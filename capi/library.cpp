// The library as a whole: its version and the parameter table.
#include "model/params.h"
#include "entry.h"

extern "C" {

PLB_API int plbGetVersion(void) { return PLB_VERSION; }
PLB_API const char* plbGetVersionString(void) { return PLB_VERSION_STRING; }

PLB_API const char* plbGetParameterMarkdown(void) {
  static const std::string text = plb::params_markdown();
  return text.c_str();
}

}  // extern "C"
