// Pencils (and blenders, erasers): parameters and commit.
#include <vector>

#include "device/paper_io.h"
#include "entry.h"

using namespace plb;
using namespace plb::capi;

extern "C" {

PLB_API PlbPencil plbNewPencil(PlbDevice d) {
  return new_object<PlbPencilImpl>("plbNewPencil", d);
}
PLB_RETAIN_RELEASE(Pencil)

PLB_API PlbError plbSetPencilInt(PlbPencil h, const char* name, int v) {
  return set_param("plbSetPencilInt", h, name, [&](PlbPencilImpl& o, const std::string& n) { o.pencil.pending.set_int(n, v); });
}

PLB_API PlbError plbSetPencilFloat(PlbPencil h, const char* name, float v) {
  return set_param("plbSetPencilFloat", h, name, [&](PlbPencilImpl& o, const std::string& n) { o.pencil.pending.set_float(n, double(v)); });
}

PLB_API PlbError plbSetPencilString(PlbPencil h, const char* name, const char* v) {
  return set_param("plbSetPencilString", h, name, [&](PlbPencilImpl& o, const std::string& n) {
    if (!v) fail(PLB_ERROR_INVALID_ARGUMENT, "the string value is NULL");
    o.pencil.pending.set_string(n, v);
  });
}

PLB_API PlbError plbSetPencilFloats(PlbPencil h, const char* name, const float* values, size_t count) {
  return set_param("plbSetPencilFloats", h, name, [&](PlbPencilImpl& o, const std::string& n) {
    if (count && !values) fail(PLB_ERROR_INVALID_ARGUMENT, "values is NULL");
    if (count > 4096) fail(PLB_ERROR_INVALID_ARGUMENT, "too many values");
    set_pencil_floats(o.pencil, n, std::vector<float>(values, values + count));
  });
}

PLB_API float plbGetPencilFloat(PlbPencil h, const char* name) {
  return locked_value("plbGetPencilFloat", float(NAN), [&](PlbPencilImpl& o) {
    return float(o.pencil.committed().get_number(checked_name(name)));
  }, h);
}

PLB_API PlbError plbCommitPencil(PlbPencil h) {
  return locked("plbCommitPencil", [](PlbPencilImpl& o) { o.pencil.commit(); }, h);
}

}  // extern "C"
