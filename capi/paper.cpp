// Papers: parameters, commit, read-outs, heights and tool buffers. Every call holds the paper's
// lock.
#include <algorithm>
#include <string>
#include <vector>

#include "device/paper_io.h"
#include "checks.h"
#include "entry.h"

using namespace plb;
using namespace plb::capi;

namespace {

void check_path(const char* path) {
  if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is NULL or empty");
}

// Component of a tool buffer: graphite 0, clay 1, wax 2.
int tool_component_of(int field) {
  const int k = field == PLB_FIELD_GRAPHITE ? 0 : field == PLB_FIELD_CLAY ? 1 : field == PLB_FIELD_WAX ? 2 : -1;
  if (k < 0) fail(PLB_ERROR_OUT_OF_RANGE, "a tool buffer holds graphite, clay and wax only");
  return k;
}

void read_tool_buffer(Paper& p, uint64_t tool, int field, float* dst, size_t count) {
  const int k = tool_component_of(field);
  if (!dst) fail(PLB_ERROR_INVALID_ARGUMENT, "the destination is NULL");
  int side = 0;
  const std::vector<float> values = tool_component(p, tool, k, &side);
  if (count != values.size())
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the buffer has " + std::to_string(side * side));
  std::copy(values.begin(), values.end(), dst);
}

void save_image(Paper& p, const char* path, const PlbSaveOptions* options) {
  check_path(path);
  require_committed(p);
  save_intensity(p, path, save_options_of(options));
}

}  // namespace

extern "C" {

PLB_API PlbPaper plbNewPaper(PlbDevice d, int width, int height) {
  return value("plbNewPaper", PlbPaper(nullptr), [&](PlbDeviceImpl& dev) {
    auto impl = std::make_unique<PlbPaperImpl>();
    impl->paper = std::make_unique<Paper>(dev.device, width, height);
    return publish(std::move(impl), &dev);
  }, d);
}
PLB_RETAIN_RELEASE(Paper)

PLB_API PlbError plbSetPaperInt(PlbPaper h, const char* name, int v) {
  return set_param("plbSetPaperInt", h, name, [&](PlbPaperImpl& o, const std::string& n) { o.paper->pending.set_int(n, v); });
}

PLB_API PlbError plbSetPaperFloat(PlbPaper h, const char* name, float v) {
  return set_param("plbSetPaperFloat", h, name, [&](PlbPaperImpl& o, const std::string& n) { o.paper->pending.set_float(n, double(v)); });
}

PLB_API PlbError plbSetPaperString(PlbPaper h, const char* name, const char* v) {
  return set_param("plbSetPaperString", h, name, [&](PlbPaperImpl& o, const std::string& n) {
    if (!v) fail(PLB_ERROR_INVALID_ARGUMENT, "the string value is NULL");
    o.paper->pending.set_string(n, v);
  });
}

PLB_API const char* plbGetPaperString(PlbPaper h, const char* name) {
  return locked_value("plbGetPaperString", (const char*)nullptr, [&](PlbPaperImpl& o) {
    return returned<Text::Paper>(paper_string(*o.paper, checked_name(name)));
  }, h);
}

PLB_API float plbGetPaperFloat(PlbPaper h, const char* name) {
  return locked_value("plbGetPaperFloat", float(NAN), [&](PlbPaperImpl& o) {
    return float(paper_number(*o.paper, checked_name(name)));
  }, h);
}

PLB_API PlbError plbCommitPaper(PlbPaper h) {
  return paper_call("plbCommitPaper", h, [](Paper& p, auto&&...) { p.commit(); });
}

PLB_API PlbError plbClearPaper(PlbPaper h) {
  return paper_call("plbClearPaper", h, [](Paper& p, auto&&...) { p.clear(); });
}

PLB_API PlbError plbReadPaperField(PlbPaper h, PlbField field, float* dst, size_t count) {
  return paper_call("plbReadPaperField", h, [&](Paper& p, auto&&...) {
    check_cells(p, dst, count);
    const int f = field_code(field);
    if (f < 0 || f > int(PLB_FIELD_SATURATION)) fail(PLB_ERROR_OUT_OF_RANGE, "unknown field " + std::to_string(f));
    p.read(PlbField(f), dst);
  });
}

PLB_API PlbError plbSetPaperHeights(PlbPaper h, const float* heights, size_t count) {
  return paper_call("plbSetPaperHeights", h, [&](Paper& p, auto&&...) {
    if (!heights) fail(PLB_ERROR_INVALID_ARGUMENT, "heights is NULL");
    check_cells(p, heights, count);
    p.set_heights(std::vector<float>(heights, heights + count));
  });
}

PLB_API int plbGetToolBufferSide(PlbPaper h, PlbPencil t) {
  return value("plbGetToolBufferSide", -1, [](PlbPaperImpl& o, PlbPencilImpl& tool) {
    std::lock_guard<std::mutex> g(o.mutex);
    int side = 0;
    o.paper->tool_buffer(tool.pencil.id(), &side);
    return side;
  }, h, t);
}

PLB_API PlbError plbReadToolBuffer(PlbPaper h, PlbPencil t, PlbField field, float* dst, size_t count) {
  return paper_call("plbReadToolBuffer", h, [&](Paper& p, PlbPencilImpl& tool, auto&&...) {
    read_tool_buffer(p, tool.pencil.id(), field_code(field), dst, count);
  }, t);
}

PLB_API PlbError plbClearToolBuffer(PlbPaper h, PlbPencil t) {
  return paper_call("plbClearToolBuffer", h, [](Paper& p, PlbPencilImpl& tool, auto&&...) {
    p.clear_tool_buffer(tool.pencil.id());
  }, t);
}

PLB_API PlbError plbReadPaperIntensity8(PlbPaper h, uint8_t* dst, size_t count) {
  return paper_call("plbReadPaperIntensity8", h, [&](Paper& p, auto&&...) {
    check_cells(p, dst, count);
    read_intensity8(p, dst);
  });
}

PLB_API PlbError plbReadPaperIntensity16(PlbPaper h, uint16_t* dst, size_t count) {
  return paper_call("plbReadPaperIntensity16", h, [&](Paper& p, auto&&...) {
    check_cells(p, dst, count);
    read_intensity16(p, dst);
  });
}

PLB_API PlbError plbSavePaperImage(PlbPaper h, const char* path) {
  return paper_call("plbSavePaperImage", h, [&](Paper& p, auto&&...) { save_image(p, path, nullptr); });
}

PLB_API PlbError plbSavePaperImageWithOptions(PlbPaper h, const char* path, const PlbSaveOptions* options) {
  return paper_call("plbSavePaperImageWithOptions", h, [&](Paper& p, auto&&...) { save_image(p, path, options); });
}

PLB_API PlbError plbSavePaperFields(PlbPaper h, const char* path) {
  return paper_call("plbSavePaperFields", h, [&](Paper& p, auto&&...) {
    check_path(path);
    save_fields(p, path);
  });
}

}  // extern "C"
