// The C API: every entry point checks its handles and arguments, runs inside one try/catch,
// and turns exceptions into PlbError codes, so nothing but an error code crosses the boundary.
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "handles.h"
#include "core/image_io.h"
#include "image/image_pipeline.h"
#include "model/params.h"
#include "strokes/stroke_json.h"
#include "scene/demo_models.h"
#include "scene/render.h"
#include "scene/scene_json.h"

using namespace plb;

namespace {

// A reference held for the duration of one call.
template <class T>
class Ref {
 public:
  Ref(const void* handle, Tag tag, const char* what)
      : p_(static_cast<T*>(acquire(handle, tag, what))) {}
  ~Ref() { release_ref(p_); }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  explicit operator bool() const { return p_ != nullptr; }
  T* operator->() const { return p_; }
  T* get() const { return p_; }

 private:
  T* p_;
};

template <class T>
PlbDeviceImpl* owner_of(T* o) { return o ? o->owner : nullptr; }

#define PLB_TRY try {
#define PLB_CATCH(dev, result)                                                  \
  }                                                                             \
  catch (const plb::Error& e) {                                                 \
    record_error(dev, e.code(), e.what());                                      \
    return result(e.code());                                                    \
  }                                                                             \
  catch (const std::bad_alloc&) {                                               \
    record_error(dev, PLB_ERROR_OUT_OF_MEMORY, "out of host memory");           \
    return result(PLB_ERROR_OUT_OF_MEMORY);                                     \
  }                                                                             \
  catch (const std::exception& e) {                                             \
    record_error(dev, PLB_ERROR_UNKNOWN, std::string("internal error: ") + e.what()); \
    return result(PLB_ERROR_UNKNOWN);                                           \
  }                                                                             \
  catch (...) {                                                                 \
    record_error(dev, PLB_ERROR_UNKNOWN, "internal error");                     \
    return result(PLB_ERROR_UNKNOWN);                                           \
  }

#define AS_CODE(c) (c)
#define AS_NULL(c) nullptr
#define AS_VOID(c)
#define AS_NAN(c) NAN
#define AS_MINUS1(c) (-1)
#define AS_ZERO(c) 0

std::string checked_name(const char* name) {
  if (!name) fail(PLB_ERROR_INVALID_ARGUMENT, "the parameter name is NULL");
  return name;
}

thread_local std::string t_string;  // storage for strings returned to C

}  // namespace

extern "C" {

PLB_API int plbGetVersion(void) { return PLB_VERSION; }
PLB_API const char* plbGetVersionString(void) { return PLB_VERSION_STRING; }

PLB_API const char* plbGetParameterMarkdown(void) {
  static const std::string text = params_markdown();
  return text.c_str();
}

PLB_API PlbError plbReadImageLuminance(const char* path, int* width, int* height, float* dst,
                                       size_t count) {
  PLB_TRY
  if (!path || !width || !height) fail(PLB_ERROR_INVALID_ARGUMENT, "path, width and height must not be NULL");
  GreyImage img = read_luminance(path);
  *width = img.width;
  *height = img.height;
  if (dst) {
    if (count != img.pixels.size())
      fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                           " values; the image has " + std::to_string(img.pixels.size()));
    std::copy(img.pixels.begin(), img.pixels.end(), dst);
  }
  return PLB_ERROR_NONE;
  PLB_CATCH(nullptr, AS_CODE)
}

PLB_API PlbError plbWriteGreyImage(const char* path, int width, int height, const float* values) {
  PLB_TRY
  if (!path || !*path || !values) fail(PLB_ERROR_INVALID_ARGUMENT, "path and values must not be NULL");
  if (width < 1 || height < 1) fail(PLB_ERROR_INVALID_ARGUMENT, "the image needs at least 1x1 pixels");
  write_grey(path, width, height, std::vector<float>(values, values + size_t(width) * size_t(height)));
  return PLB_ERROR_NONE;
  PLB_CATCH(nullptr, AS_CODE)
}

// ---- devices -----------------------------------------------------------------------------

PLB_API int plbGetDeviceCount(void) {
  PLB_TRY
  return int(Device::list().size());
  PLB_CATCH(nullptr, AS_ZERO)
}

namespace {
const char* device_entry(int index, bool config) {
  auto l = Device::list();
  if (index < 0 || index >= int(l.size()))
    fail(PLB_ERROR_OUT_OF_RANGE, "device index " + std::to_string(index) + " is out of range");
  t_string = config ? l[size_t(index)].config : l[size_t(index)].description;
  return t_string.c_str();
}
}  // namespace

PLB_API const char* plbGetDeviceConfig(int index) {
  PLB_TRY
  return device_entry(index, true);
  PLB_CATCH(nullptr, AS_NULL)
}

PLB_API const char* plbGetDeviceDescription(int index) {
  PLB_TRY
  return device_entry(index, false);
  PLB_CATCH(nullptr, AS_NULL)
}

PLB_API PlbDevice plbNewDevice(const char* config) {
  PLB_TRY
  auto impl = std::make_unique<PlbDeviceImpl>();
  impl->device = Device::open(config ? config : "");
  register_object(impl.get());
  return impl.release();
  PLB_CATCH(nullptr, AS_NULL)
}

PLB_API void plbRetainDevice(PlbDevice d) { retain_handle(d, Tag::Device, "plbRetainDevice"); }
PLB_API void plbReleaseDevice(PlbDevice d) { release_handle(d, Tag::Device, "plbReleaseDevice"); }

PLB_API PlbError plbGetDeviceError(PlbDevice d, const char** outMessage) {
  if (!d) return take_error(nullptr, outMessage);
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbGetDeviceError");
  if (!dev) return take_error(nullptr, outMessage);
  return take_error(dev.get(), outMessage);
}

PLB_API void plbSetDeviceErrorFunction(PlbDevice d, PlbErrorFunction func, void* userPtr) {
  if (!d) {
    set_global_error_function(func, userPtr);
    return;
  }
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbSetDeviceErrorFunction");
  if (!dev) return;
  std::lock_guard<std::mutex> g(dev->callback_mutex);
  dev->callback = func;
  dev->callback_user = userPtr;
}

PLB_API const char* plbGetDeviceString(PlbDevice d, const char* name) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbGetDeviceString");
  if (!dev) return nullptr;
  PLB_TRY
  const std::string n = checked_name(name);
  const Device& x = *dev->device;
  std::string v;
  if (n == "name") v = x.name;
  else if (n == "kind") v = x.kind;
  else if (n == "version") v = x.version;
  else if (n == "notice") v = x.notice;
  else fail(PLB_ERROR_UNKNOWN_PARAMETER, "devices have no string property '" + n + "'");
  t_string = v;
  return t_string.c_str();
  PLB_CATCH(dev.get(), AS_NULL)
}

PLB_API int64_t plbGetDeviceInt(PlbDevice d, const char* name) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbGetDeviceInt");
  if (!dev) return -1;
  PLB_TRY
  const std::string n = checked_name(name);
  const Device& x = *dev->device;
  if (n == "compute_units") return x.compute_units;
  if (n == "global_memory_mb") return int64_t(x.global_mem >> 20);
  if (n == "max_allocation_mb") return int64_t(x.max_alloc >> 20);
  if (n == "program_builds") return x.program_builds();
  if (n == "last_build_us") return int64_t(x.last_build_seconds() * 1e6);
  fail(PLB_ERROR_UNKNOWN_PARAMETER, "devices have no integer property '" + n + "'");
  PLB_CATCH(dev.get(), AS_MINUS1)
}

// ---- pencils -----------------------------------------------------------------------------

PLB_API PlbPencil plbNewPencil(PlbDevice d) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbNewPencil");
  if (!dev) return nullptr;
  PLB_TRY
  auto impl = std::make_unique<PlbPencilImpl>();
  impl->owner = dev.get();
  dev->refs.fetch_add(1);  // the pencil's reference to its device
  register_object(impl.get());
  return impl.release();
  PLB_CATCH(dev.get(), AS_NULL)
}
PLB_API void plbRetainPencil(PlbPencil p) { retain_handle(p, Tag::Pencil, "plbRetainPencil"); }
PLB_API void plbReleasePencil(PlbPencil p) { release_handle(p, Tag::Pencil, "plbReleasePencil"); }

#define PLB_PARAM_SETTER(Fn, Impl, TagV, Field, Type, Call)                      \
  PLB_API PlbError Fn(Impl* h, const char* name, Type value) {                   \
    Ref<Impl> o(h, TagV, #Fn);                                                   \
    if (!o) return PLB_ERROR_INVALID_HANDLE;                                     \
    PLB_TRY                                                                      \
    const std::string n = checked_name(name);                                    \
    std::lock_guard<std::mutex> g(o->mutex);                                     \
    Call;                                                                        \
    return PLB_ERROR_NONE;                                                       \
    PLB_CATCH(owner_of(o.get()), AS_CODE)                                        \
  }

PLB_PARAM_SETTER(plbSetPencilInt, PlbPencilImpl, Tag::Pencil, pencil, int,
                 o->pencil.pending.set_int(n, value))
PLB_PARAM_SETTER(plbSetPencilFloat, PlbPencilImpl, Tag::Pencil, pencil, float,
                 o->pencil.pending.set_float(n, double(value)))
PLB_PARAM_SETTER(plbSetPencilString, PlbPencilImpl, Tag::Pencil, pencil, const char*,
                 if (!value) fail(PLB_ERROR_INVALID_ARGUMENT, "the string value is NULL");
                 o->pencil.pending.set_string(n, value))
PLB_PARAM_SETTER(plbSetPaperInt, PlbPaperImpl, Tag::Paper, paper, int,
                 o->paper->pending.set_int(n, value))
PLB_PARAM_SETTER(plbSetPaperFloat, PlbPaperImpl, Tag::Paper, paper, float,
                 o->paper->pending.set_float(n, double(value)))
PLB_PARAM_SETTER(plbSetPaperString, PlbPaperImpl, Tag::Paper, paper, const char*,
                 if (!value) fail(PLB_ERROR_INVALID_ARGUMENT, "the string value is NULL");
                 o->paper->pending.set_string(n, value))

PLB_API PlbError plbSetPencilFloats(PlbPencil h, const char* name, const float* values,
                                    size_t count) {
  Ref<PlbPencilImpl> o(h, Tag::Pencil, "plbSetPencilFloats");
  if (!o) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  const std::string n = checked_name(name);
  if (count && !values) fail(PLB_ERROR_INVALID_ARGUMENT, "values is NULL");
  if (count > 4096) fail(PLB_ERROR_INVALID_ARGUMENT, "too many values");
  std::lock_guard<std::mutex> g(o->mutex);
  o->pencil.pending.set_floats(n, std::vector<float>(values, values + count));
  if (n == "tip_polygon" && count) o->pencil.pending.set_string("tip", "custom");
  return PLB_ERROR_NONE;
  PLB_CATCH(owner_of(o.get()), AS_CODE)
}

PLB_API float plbGetPencilFloat(PlbPencil h, const char* name) {
  Ref<PlbPencilImpl> o(h, Tag::Pencil, "plbGetPencilFloat");
  if (!o) return NAN;
  PLB_TRY
  std::lock_guard<std::mutex> g(o->mutex);
  return float(o->pencil.committed().get_number(checked_name(name)));
  PLB_CATCH(owner_of(o.get()), AS_NAN)
}

PLB_API PlbError plbCommitPencil(PlbPencil h) {
  Ref<PlbPencilImpl> o(h, Tag::Pencil, "plbCommitPencil");
  if (!o) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  std::lock_guard<std::mutex> g(o->mutex);
  o->pencil.commit();
  return PLB_ERROR_NONE;
  PLB_CATCH(owner_of(o.get()), AS_CODE)
}

// ---- paper -------------------------------------------------------------------------------

PLB_API PlbPaper plbNewPaper(PlbDevice d, int width, int height) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbNewPaper");
  if (!dev) return nullptr;
  PLB_TRY
  auto impl = std::make_unique<PlbPaperImpl>();
  impl->paper = std::make_unique<Paper>(dev->device, width, height);
  impl->owner = dev.get();
  dev->refs.fetch_add(1);
  register_object(impl.get());
  return impl.release();
  PLB_CATCH(dev.get(), AS_NULL)
}
PLB_API void plbRetainPaper(PlbPaper p) { retain_handle(p, Tag::Paper, "plbRetainPaper"); }
PLB_API void plbReleasePaper(PlbPaper p) { release_handle(p, Tag::Paper, "plbReleasePaper"); }

PLB_API const char* plbGetPaperString(PlbPaper h, const char* name) {
  Ref<PlbPaperImpl> o(h, Tag::Paper, "plbGetPaperString");
  if (!o) return nullptr;
  PLB_TRY
  static thread_local std::string out;
  const std::string n = checked_name(name);
  std::lock_guard<std::mutex> g(o->mutex);
  if (n == "effects") {
    if (!o->paper->is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
    out = o->paper->effects();
  } else {
    out = o->paper->committed().get_string(n);
  }
  return out.c_str();
  PLB_CATCH(owner_of(o.get()), AS_NULL)
}

PLB_API float plbGetPaperFloat(PlbPaper h, const char* name) {
  Ref<PlbPaperImpl> o(h, Tag::Paper, "plbGetPaperFloat");
  if (!o) return NAN;
  PLB_TRY
  const std::string n = checked_name(name);
  std::lock_guard<std::mutex> g(o->mutex);
  if (n == "width") return float(o->paper->width());
  if (n == "height") return float(o->paper->height());
  if (n == "memory_mb") return float(double(o->paper->bytes()) / (1024.0 * 1024.0));
  if (n == "last_apply_dabs") return float(o->paper->last_apply().dabs);
  if (n == "last_apply_grains") return float(o->paper->last_apply().grains);
  if (n == "last_apply_seconds") return float(o->paper->last_apply().seconds);
  if (n == "last_apply_launches") return float(o->paper->last_apply().launches);
  return float(o->paper->committed().get_number(n));
  PLB_CATCH(owner_of(o.get()), AS_NAN)
}

#define PLB_PAPER_CALL(Fn, ...)                    \
  Ref<PlbPaperImpl> o(h, Tag::Paper, Fn);            \
  if (!o) return PLB_ERROR_INVALID_HANDLE;           \
  PLB_TRY                                            \
  std::lock_guard<std::mutex> g(o->mutex);           \
  __VA_ARGS__;                                       \
  return PLB_ERROR_NONE;                             \
  PLB_CATCH(owner_of(o.get()), AS_CODE)

PLB_API PlbError plbCommitPaper(PlbPaper h) { PLB_PAPER_CALL("plbCommitPaper", o->paper->commit()) }
PLB_API PlbError plbClearPaper(PlbPaper h) { PLB_PAPER_CALL("plbClearPaper", o->paper->clear()) }

namespace {
void check_count(const Paper& p, const void* dst, size_t count) {
  if (!dst) fail(PLB_ERROR_INVALID_ARGUMENT, "the destination is NULL");
  const size_t need = size_t(p.width()) * size_t(p.height());
  if (count != need)
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the paper has " + std::to_string(need) + " cells");
}
std::vector<float> read_intensity(Paper& p) {
  std::vector<float> v(size_t(p.width()) * size_t(p.height()));
  p.read(PLB_FIELD_INTENSITY, v.data());
  return v;
}
}  // namespace

PLB_API PlbError plbReadPaperField(PlbPaper h, PlbField field, float* dst, size_t count) {
  PLB_PAPER_CALL("plbReadPaperField", {
    check_count(*o->paper, dst, count);
    if (int(field) < 0 || int(field) > int(PLB_FIELD_SATURATION))
      fail(PLB_ERROR_OUT_OF_RANGE, "unknown field " + std::to_string(int(field)));
    o->paper->read(field, dst);
  })
}

PLB_API PlbError plbSetPaperHeights(PlbPaper h, const float* heights, size_t count) {
  PLB_PAPER_CALL("plbSetPaperHeights", {
    if (!heights) fail(PLB_ERROR_INVALID_ARGUMENT, "heights is NULL");
    check_count(*o->paper, heights, count);
    o->paper->set_heights(std::vector<float>(heights, heights + count));
  })
}

PLB_API int plbGetToolBufferSide(PlbPaper h, PlbPencil t) {
  Ref<PlbPaperImpl> o(h, Tag::Paper, "plbGetToolBufferSide");
  if (!o) return -1;
  Ref<PlbPencilImpl> tool(t, Tag::Pencil, "plbGetToolBufferSide");
  if (!tool) return -1;
  PLB_TRY
  std::lock_guard<std::mutex> g(o->mutex);
  int side = 0;
  o->paper->tool_buffer(tool->pencil.id(), &side);
  return side;
  PLB_CATCH(owner_of(o.get()), AS_MINUS1)
}

PLB_API PlbError plbReadToolBuffer(PlbPaper h, PlbPencil t, PlbField field, float* dst, size_t count) {
  Ref<PlbPencilImpl> tool(t, Tag::Pencil, "plbReadToolBuffer");
  if (!tool) return PLB_ERROR_INVALID_HANDLE;
  PLB_PAPER_CALL("plbReadToolBuffer", {
    int k = field == PLB_FIELD_GRAPHITE ? 0 : field == PLB_FIELD_CLAY ? 1 : field == PLB_FIELD_WAX ? 2 : -1;
    if (k < 0) fail(PLB_ERROR_OUT_OF_RANGE, "a tool buffer holds graphite, clay and wax only");
    if (!dst) fail(PLB_ERROR_INVALID_ARGUMENT, "the destination is NULL");
    int side = 0;
    auto buf = o->paper->tool_buffer(tool->pencil.id(), &side);
    if (count != size_t(side) * size_t(side))
      fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                           " values; the buffer has " + std::to_string(side * side));
    for (size_t i = 0; i < count; ++i) dst[i] = buf[3 * i + size_t(k)];
  })
}

PLB_API PlbError plbClearToolBuffer(PlbPaper h, PlbPencil t) {
  Ref<PlbPencilImpl> tool(t, Tag::Pencil, "plbClearToolBuffer");
  if (!tool) return PLB_ERROR_INVALID_HANDLE;
  PLB_PAPER_CALL("plbClearToolBuffer", o->paper->clear_tool_buffer(tool->pencil.id()))
}

PLB_API PlbError plbReadPaperIntensity8(PlbPaper h, uint8_t* dst, size_t count) {
  PLB_PAPER_CALL("plbReadPaperIntensity8", {
    check_count(*o->paper, dst, count);
    auto v = read_intensity(*o->paper);
    for (size_t i = 0; i < count; ++i) dst[i] = uint8_t(std::lround(v[i] * 255.0f));
  })
}

PLB_API PlbError plbReadPaperIntensity16(PlbPaper h, uint16_t* dst, size_t count) {
  PLB_PAPER_CALL("plbReadPaperIntensity16", {
    check_count(*o->paper, dst, count);
    auto v = read_intensity(*o->paper);
    for (size_t i = 0; i < count; ++i) dst[i] = uint16_t(std::lround(v[i] * 65535.0f));
  })
}

PLB_API PlbError plbSavePaperImage(PlbPaper h, const char* path) {
  PLB_PAPER_CALL("plbSavePaperImage", {
    if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is NULL or empty");
    if (!o->paper->is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
    write_grey(path, o->paper->width(), o->paper->height(), read_intensity(*o->paper));
  })
}

// ---- batches -----------------------------------------------------------------------------

PLB_API PlbBatch plbNewBatch(PlbDevice d) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbNewBatch");
  if (!dev) return nullptr;
  PLB_TRY
  auto impl = std::make_unique<PlbBatchImpl>();
  impl->owner = dev.get();
  dev->refs.fetch_add(1);
  register_object(impl.get());
  return impl.release();
  PLB_CATCH(dev.get(), AS_NULL)
}
PLB_API void plbRetainBatch(PlbBatch b) { retain_handle(b, Tag::Batch, "plbRetainBatch"); }
PLB_API void plbReleaseBatch(PlbBatch b) { release_handle(b, Tag::Batch, "plbReleaseBatch"); }

PLB_API PlbError plbBatchAddDabs(PlbBatch hb, PlbPencil hp, const float* records, size_t count,
                                 size_t stride) {
  Ref<PlbBatchImpl> b(hb, Tag::Batch, "plbBatchAddDabs");
  if (!b) return PLB_ERROR_INVALID_HANDLE;
  Ref<PlbPencilImpl> p(hp, Tag::Pencil, "plbBatchAddDabs");
  if (!p) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  if (b->owner != p->owner && b->owner->device != p->owner->device)
    fail(PLB_ERROR_INVALID_OPERATION, "the pencil and the batch belong to different devices");
  std::lock_guard<std::mutex> gp(p->mutex);
  std::lock_guard<std::mutex> gb(b->mutex);
  b->batch.add(p->pencil.state(), p->pencil.version(), records, count, stride);
  return PLB_ERROR_NONE;
  PLB_CATCH(owner_of(b.get()), AS_CODE)
}

PLB_API PlbError plbBatchAddDab(PlbBatch hb, PlbPencil hp, float x, float y, float pressure,
                                float slant, float rotation) {
  const float r[5] = {x, y, pressure, slant, rotation};
  return plbBatchAddDabs(hb, hp, r, 1, 5);
}

PLB_API PlbError plbBatchAddStrokeJSON(PlbBatch hb, PlbPencil hp, const char* json) {
  Ref<PlbBatchImpl> b(hb, Tag::Batch, "plbBatchAddStrokeJSON");
  if (!b) return PLB_ERROR_INVALID_HANDLE;
  Ref<PlbPencilImpl> p(hp, Tag::Pencil, "plbBatchAddStrokeJSON");
  if (!p) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  if (!json) fail(PLB_ERROR_INVALID_ARGUMENT, "the JSON text is NULL");
  if (b->owner != p->owner && b->owner->device != p->owner->device)
    fail(PLB_ERROR_INVALID_OPERATION, "the pencil and the batch belong to different devices");
  DrawItem item = parse_draw_item(std::string(json));
  PencilState pen;
  uint64_t version = 0;
  {
    std::lock_guard<std::mutex> gp(p->mutex);
    pen = p->pencil.state();
    version = p->pencil.version();
  }
  // Expanded straight into the batch, chunk by chunk (no copy of the whole stroke); a failure
  // takes back what this call added.
  std::lock_guard<std::mutex> gb(b->mutex);
  const size_t before = b->batch.dabs.size();
  try {
    add_draw_item(b->batch, item, pen, version);
  } catch (...) {
    b->batch.dabs.resize(before);
    throw;
  }
  return PLB_ERROR_NONE;
  PLB_CATCH(owner_of(b.get()), AS_CODE)
}

PLB_API size_t plbGetBatchSize(PlbBatch hb) {
  Ref<PlbBatchImpl> b(hb, Tag::Batch, "plbGetBatchSize");
  if (!b) return 0;
  std::lock_guard<std::mutex> g(b->mutex);
  return b->batch.dabs.size();
}

PLB_API PlbError plbClearBatch(PlbBatch hb) {
  Ref<PlbBatchImpl> b(hb, Tag::Batch, "plbClearBatch");
  if (!b) return PLB_ERROR_INVALID_HANDLE;
  std::lock_guard<std::mutex> g(b->mutex);
  b->batch.clear();
  return PLB_ERROR_NONE;
}

PLB_API PlbError plbApplyBatch(PlbPaper h, PlbBatch hb) {
  Ref<PlbBatchImpl> b(hb, Tag::Batch, "plbApplyBatch");
  if (!b) return PLB_ERROR_INVALID_HANDLE;
  PLB_PAPER_CALL("plbApplyBatch", {
    if (b->owner->device != o->owner->device)
      fail(PLB_ERROR_INVALID_OPERATION, "the batch and the paper belong to different devices");
    std::lock_guard<std::mutex> gb(b->mutex);
    o->paper->apply(b->batch);
  })
}

// ---- image-based rendering ---------------------------------------------------------------

PLB_API void plbDefaultSmudgeOptions(PlbSmudgeOptions* o) {
  if (!o) {
    record_error(nullptr, PLB_ERROR_INVALID_ARGUMENT, "plbDefaultSmudgeOptions: options is NULL");
    return;
  }
  SmudgeOptions d;
  o->size = sizeof(PlbSmudgeOptions);
  o->spacing = float(d.spacing);
  o->length = float(d.length);
  o->blendPressure = float(d.blend_pressure);
  o->highlight = float(d.highlight);
  o->erasePressure = float(d.erase_pressure);
  o->seed = d.seed;
}

namespace {
std::vector<float> intensity_of(const Paper& p, const float* intensity, size_t count) {
  check_count(p, intensity, count);
  std::vector<float> img(intensity, intensity + count);
  for (float v : img)
    if (!(v >= 0.f && v <= 1.f)) fail(PLB_ERROR_OUT_OF_RANGE, "intensities must be in [0, 1]");
  return img;
}
void require_tool(const PlbPencilImpl& t, bool want_tool, const char* what) {
  const auto& s = t.pencil.state();
  bool ok = want_tool ? (s.tool == ToolKind::Tortillon || s.tool == ToolKind::Stump) : !s.is_tool();
  if (!ok) fail(PLB_ERROR_INVALID_ARGUMENT, std::string(what));
}
}  // namespace

PLB_API PlbError plbDrawImageTone(PlbPaper h, PlbPencil hp, const float* intensity, size_t count,
                                  float extra) {
  Ref<PlbPencilImpl> pen(hp, Tag::Pencil, "plbDrawImageTone");
  if (!pen) return PLB_ERROR_INVALID_HANDLE;
  PLB_PAPER_CALL("plbDrawImageTone", {
    if (!o->paper->is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
    if (!std::isfinite(extra) || extra < 0.f || extra > 10.f)
      fail(PLB_ERROR_OUT_OF_RANGE, "extra pressure must be in [0, 10]");
    std::lock_guard<std::mutex> gp(pen->mutex);
    require_tool(*pen.get(), false, "the first stage needs a pencil, not a blender or eraser");
    auto img = intensity_of(*o->paper, intensity, count);
    DabBatch batch;
    auto one = one_cell_pencil(pen->pencil.state(), o->paper->committed().get_float("dpi"));
    image_tone_dabs(batch, one, img, o->paper->width(), o->paper->height(), extra, pen->pencil.version());
    o->paper->apply(batch);
  })
}

PLB_API PlbError plbSmudgeImage(PlbPaper h, PlbPencil hb, PlbPencil he, const float* intensity,
                                size_t count, const PlbSmudgeOptions* options) {
  Ref<PlbPencilImpl> blender(hb, Tag::Pencil, "plbSmudgeImage");
  if (!blender) return PLB_ERROR_INVALID_HANDLE;
  std::unique_ptr<Ref<PlbPencilImpl>> eraser;
  if (he) {
    eraser = std::make_unique<Ref<PlbPencilImpl>>(he, Tag::Pencil, "plbSmudgeImage");
    if (!*eraser) return PLB_ERROR_INVALID_HANDLE;
  }
  PLB_PAPER_CALL("plbSmudgeImage", {
    if (!o->paper->is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
    SmudgeOptions opt;
    if (options) {
      if (options->size < sizeof(PlbSmudgeOptions))
        fail(PLB_ERROR_INVALID_ARGUMENT, "PlbSmudgeOptions.size is too small: start from plbDefaultSmudgeOptions");
      opt.spacing = options->spacing;
      opt.length = options->length;
      opt.blend_pressure = options->blendPressure;
      opt.highlight = options->highlight;
      opt.erase_pressure = options->erasePressure;
      opt.seed = options->seed;
    }
    // copy each tool's state under its own lock, one at a time (they may be the same handle)
    PencilState bl, er;
    uint64_t version = 0;
    {
      std::lock_guard<std::mutex> gb(blender->mutex);
      require_tool(*blender.get(), true, "plbSmudgeImage: the blender must be a tortillon or a stump");
      bl = blender->pencil.state();
      version = blender->pencil.version();
    }
    if (eraser) {
      std::lock_guard<std::mutex> ge((*eraser)->mutex);
      er = (*eraser)->pencil.state();
      if (er.tool != ToolKind::Eraser) fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the eraser must be an eraser");
    }
    auto img = intensity_of(*o->paper, intensity, count);
    DabBatch batch;
    image_smudge_dabs(batch, bl, eraser ? &er : nullptr, img, o->paper->width(), o->paper->height(),
                      opt, version);
    o->paper->apply(batch);
  })
}

PLB_API PlbError plbRubPaper(PlbPaper h, PlbPencil hp, float pressure) {
  Ref<PlbPencilImpl> pen(hp, Tag::Pencil, "plbRubPaper");
  if (!pen) return PLB_ERROR_INVALID_HANDLE;
  PLB_PAPER_CALL("plbRubPaper", {
    if (!o->paper->is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
    if (!(pressure >= 0.f && pressure <= 1.f)) fail(PLB_ERROR_OUT_OF_RANGE, "pressure must be in [0, 1]");
    std::lock_guard<std::mutex> gp(pen->mutex);
    DabBatch batch;
    rubbing_dabs(batch, pen->pencil.state(), o->paper->width(), o->paper->height(), pressure,
                 pen->pencil.version());
    o->paper->apply(batch);
  })
}

}  // extern "C"

// ---- 3D models -----------------------------------------------------------------------------

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  std::string end = s.substr(s.size() - tail.size());
  for (char& c : end) c = char(std::tolower((unsigned char)c));
  return end == tail;
}

SceneSpec scene_from_path(const char* path) {
  if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the scene path is NULL or empty");
  const std::string p(path);
  return ends_with(p, ".obj") ? default_scene(p) : load_scene_file(p);
}

void apply_render_options(SceneSpec& scene, const PlbRenderOptions* opt) {
  if (!opt) return;
  if (opt->size < sizeof(PlbRenderOptions))
    fail(PLB_ERROR_INVALID_ARGUMENT, "PlbRenderOptions.size is too small: start from plbDefaultRenderOptions");
  if (opt->paperSize != 0) {
    if (opt->paperSize < 16 || opt->paperSize > 16384) fail(PLB_ERROR_OUT_OF_RANGE, "paperSize must be 0 or in [16, 16384]");
    scene.size = opt->paperSize;
  }
  if (opt->dpi != 0) scene.paper.set_float("dpi", opt->dpi);
  if (opt->seed >= 0) {
    if (opt->seed > 4294967295LL) fail(PLB_ERROR_OUT_OF_RANGE, "seed must be below 2^32");
    scene.seed = uint32_t(opt->seed);
  }
}

thread_local std::string t_notices, t_chart_table;

PlbError render_into(Ref<PlbDeviceImpl>& dev, SceneSpec scene, const PlbRenderOptions* opt, PlbPaper* out,
                     PlbRenderReport* report) {
  if (!out) fail(PLB_ERROR_INVALID_ARGUMENT, "outPaper must not be NULL");
  *out = nullptr;
  if (report && report->size < sizeof(PlbRenderReport))
    fail(PLB_ERROR_INVALID_ARGUMENT, "PlbRenderReport.size must be sizeof(PlbRenderReport)");
  apply_render_options(scene, opt);
  RenderCallbacks cb;
  if (opt && opt->progress) {
    PlbProgressFunction f = opt->progress;
    void* user = opt->progressUserPtr;
    cb.progress = [f, user](const std::string& stage, double frac) { return f(user, stage.c_str(), frac) != 0; };
  }
  if (opt && opt->framesDir && *opt->framesDir) {
    const std::string dir = opt->framesDir;
    cb.frame = [dir](int step, int repeat, const std::string&, Paper& paper) {
      char name[64];
      std::snprintf(name, sizeof name, "/step%02d_%02d.png", step + 1, repeat + 1);
      write_grey(dir + name, paper.width(), paper.height(), read_intensity(paper));
    };
  }
  RenderReport rep;
  std::unique_ptr<Paper> paper = render_scene(dev->device, scene, cb, &rep);
  auto impl = std::make_unique<PlbPaperImpl>();
  impl->paper = std::move(paper);
  impl->owner = dev.get();
  dev->refs.fetch_add(1);
  register_object(impl.get());
  *out = impl.release();
  if (report) {
    const size_t size = report->size;
    *report = PlbRenderReport{};
    report->size = size;
    report->width = rep.width, report->height = rep.height;
    report->faces = rep.faces, report->triangles = rep.triangles, report->edges = rep.edges;
    report->visibleFaces = rep.visible_faces, report->regions = rep.regions, report->visibleRegions = rep.visible_regions;
    report->visibleEdges = rep.visible_edges, report->segments = rep.segments, report->areas = rep.areas;
    report->outlineDabs = rep.outline_dabs, report->shadingDabs = rep.shading_dabs;
    report->visibilitySeconds = rep.visibility_seconds, report->chartSeconds = rep.chart_seconds;
    report->outlineSeconds = rep.outline_seconds, report->shadingSeconds = rep.shading_seconds;
    report->totalSeconds = rep.total_seconds;
    t_notices.clear();
    for (const auto& n : rep.notices) t_notices += n + "\n";
    report->notices = t_notices.c_str();
    report->grains = uint64_t(rep.grains);
    report->deviceBytes = rep.device_bytes;
  }
  return PLB_ERROR_NONE;
}

}  // namespace

extern "C" {

PLB_API void plbDefaultRenderOptions(PlbRenderOptions* o) {
  if (!o) return;
  *o = PlbRenderOptions{};
  o->size = sizeof(PlbRenderOptions);
  o->seed = -1;
}

PLB_API PlbError plbRenderScene(PlbDevice d, const char* path, const PlbRenderOptions* options, PlbPaper* outPaper,
                                PlbRenderReport* report) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbRenderScene");
  if (!dev) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  return render_into(dev, scene_from_path(path), options, outPaper, report);
  PLB_CATCH(dev.get(), AS_CODE)
}

PLB_API PlbError plbRenderSceneJSON(PlbDevice d, const char* json, const char* baseDir, const PlbRenderOptions* options,
                                    PlbPaper* outPaper, PlbRenderReport* report) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbRenderSceneJSON");
  if (!dev) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  if (!json) fail(PLB_ERROR_INVALID_ARGUMENT, "the scene JSON is NULL");
  return render_into(dev, parse_scene(json, baseDir ? baseDir : ""), options, outPaper, report);
  PLB_CATCH(dev.get(), AS_CODE)
}

PLB_API PlbError plbMakeToneChart(PlbDevice d, const char* scenePath, int step, const char* imagePath,
                                  const char** outTable) {
  Ref<PlbDeviceImpl> dev(d, Tag::Device, "plbMakeToneChart");
  if (!dev) return PLB_ERROR_INVALID_HANDLE;
  PLB_TRY
  SceneSpec scene = scene_from_path(scenePath);
  if (step < 0 || size_t(step) >= scene.steps.size())
    fail(PLB_ERROR_OUT_OF_RANGE, "the scene has no step " + std::to_string(step));
  StepSpec st = scene.steps[size_t(step)];
  if (st.shading.method == "none") fail(PLB_ERROR_INVALID_OPERATION, "step " + std::to_string(step) + " does no shading");
  ParamSet paper = scene.paper;
  Paper probe(dev->device, 16, 16);  // validates the paper's parameters
  probe.pending = paper;
  probe.commit();
  auto chart = tone_chart(dev->device, probe.committed(), st.shading);
  if (imagePath && *imagePath)
    write_grey(imagePath, chart->swatch * int(chart->entries.size()), chart->swatch, chart->image);
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "# entry vmin vmax av grade pressure passes\n";
  for (size_t i = 0; i < chart->entries.size(); ++i) {
    const ToneEntry& e = chart->entries[i];
    o << i << ' ' << e.vmin << ' ' << e.vmax << ' ' << e.av << ' ' << (e.grade.empty() ? "paper" : e.grade) << ' '
      << e.pressure << ' ' << e.passes << "\n";
  }
  t_chart_table = o.str();
  if (outTable) *outTable = t_chart_table.c_str();
  return PLB_ERROR_NONE;
  PLB_CATCH(dev.get(), AS_CODE)
}

PLB_API PlbError plbWriteDemoModels(const char* dir) {
  PLB_TRY
  if (!dir || !*dir) fail(PLB_ERROR_INVALID_ARGUMENT, "the folder is NULL or empty");
  for (const auto& name : demo_model_names()) write_demo_model(std::string(dir) + "/" + name + ".obj", name);
  return PLB_ERROR_NONE;
  PLB_CATCH(nullptr, AS_CODE)
}

}  // extern "C"
