// Header-only C++ wrapper over the Plumbago C API. Copies retain, moves swap; failures throw
// plumbago::ApiError carrying the C error code and message.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "plumbago/plumbago.h"

namespace plumbago {

// The C error codes as a scoped enum (same values).
enum class ErrorCode : int {
  None = PLB_ERROR_NONE,
  Unknown = PLB_ERROR_UNKNOWN,
  InvalidArgument = PLB_ERROR_INVALID_ARGUMENT,
  InvalidHandle = PLB_ERROR_INVALID_HANDLE,
  UnknownParameter = PLB_ERROR_UNKNOWN_PARAMETER,
  WrongType = PLB_ERROR_WRONG_TYPE,
  OutOfRange = PLB_ERROR_OUT_OF_RANGE,
  InvalidOperation = PLB_ERROR_INVALID_OPERATION,
  OutOfMemory = PLB_ERROR_OUT_OF_MEMORY,
  NoDevice = PLB_ERROR_NO_DEVICE,
  BuildFailed = PLB_ERROR_BUILD_FAILED,
  IO = PLB_ERROR_IO,
  DeviceFailure = PLB_ERROR_DEVICE_FAILURE,
  Cancelled = PLB_ERROR_CANCELLED,
};

// Fields of the paper (same values as PlbField).
enum class Field : int {
  Intensity = PLB_FIELD_INTENSITY,
  Height = PLB_FIELD_HEIGHT,
  Graphite = PLB_FIELD_GRAPHITE,
  Clay = PLB_FIELD_CLAY,
  Wax = PLB_FIELD_WAX,
  Saturation = PLB_FIELD_SATURATION,
};

// Thrown by the wrapper when a C call fails.
class ApiError : public std::runtime_error {
 public:
  ApiError(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

namespace detail {
// A double as the float the C setters take, without the undefined behaviour of converting one
// beyond the float range: those become infinities, which the setters refuse as out of range.
inline float to_float(double v) {
  if (v > double(std::numeric_limits<float>::max())) return std::numeric_limits<float>::infinity();
  if (v < -double(std::numeric_limits<float>::max())) return -std::numeric_limits<float>::infinity();
  return float(v);  // NaN stays NaN
}
// Throws the device's pending error (or the device-less one when dev is NULL).
inline void throw_pending(PlbDevice dev) {
  const char* msg = nullptr;
  PlbError e = plbGetDeviceError(dev, &msg);
  if (e == PLB_ERROR_NONE && dev) e = plbGetDeviceError(nullptr, &msg);
  throw ApiError(ErrorCode(e == PLB_ERROR_NONE ? PLB_ERROR_UNKNOWN : e), msg ? msg : "");
}
inline void check(PlbError e, PlbDevice dev) {
  if (e != PLB_ERROR_NONE) throw_pending(dev);
}

// Reference-counted handle: copies retain, moves swap.
template <class H, void (*Retain)(H), void (*Release)(H)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(H h) : h_(h) {}
  Handle(const Handle& o) : h_(o.h_) {
    if (h_) Retain(h_);
  }
  Handle(Handle&& o) noexcept : h_(o.h_) { o.h_ = nullptr; }
  Handle& operator=(Handle o) noexcept {
    std::swap(h_, o.h_);
    return *this;
  }
  ~Handle() {
    if (h_) Release(h_);
  }
  H get() const { return h_; }
  explicit operator bool() const { return h_ != nullptr; }

 protected:
  H h_ = nullptr;
};
}  // namespace detail

class Device : public detail::Handle<PlbDevice, plbRetainDevice, plbReleaseDevice> {
 public:
  // Opens the best device ("auto": the best OpenCL device, else the host reference with a
  // notice), as Python's plumbago.Device() does.
  Device() : Device("auto") {}
  // Opens a device from a config string ("" = $PLUMBAGO_DEVICE or auto).
  explicit Device(const std::string& config) : Handle(plbNewDevice(config.c_str())) {
    if (!h_) detail::throw_pending(nullptr);
  }
  // Returns a string property ("name", "kind", "version", "notice").
  std::string string(const char* name) const {
    const char* s = plbGetDeviceString(h_, name);
    if (!s) detail::throw_pending(h_);
    return s;
  }
  // Returns an integer property ("compute_units", "global_memory_mb", ...).
  int64_t integer(const char* name) const {
    int64_t v = plbGetDeviceInt(h_, name);
    if (v < 0) detail::throw_pending(h_);
    return v;
  }
  // Returns and clears this thread's first unqueried error of the device (see plbGetDeviceError).
  ErrorCode take_error(std::string* message = nullptr) const {
    const char* msg = nullptr;
    const PlbError e = plbGetDeviceError(h_, &msg);
    if (message) *message = msg ? msg : "";
    return ErrorCode(e);
  }
  // Sets the function that sees the device's errors as they happen (nullptr removes it).
  void set_error_function(PlbErrorFunction f, void* user = nullptr) const { plbSetDeviceErrorFunction(h_, f, user); }

 private:
  // No device yet: what a default-made Paper holds until it is assigned one.
  explicit Device(std::nullptr_t) {}
  friend class Pencil;
  friend class Batch;
  friend class Paper;
};

// A device plbNewDevice can open: its config string and a one-line description.
struct DeviceInfo {
  std::string config, description;
};
// The devices plbNewDevice can open ("reference" included).
inline std::vector<DeviceInfo> devices() {
  std::vector<DeviceInfo> out;
  const int n = plbGetDeviceCount();
  for (int i = 0; i < n; ++i) {
    const char* config = plbGetDeviceConfig(i);
    if (!config) detail::throw_pending(nullptr);
    DeviceInfo d{config, ""};
    const char* description = plbGetDeviceDescription(i);
    if (!description) detail::throw_pending(nullptr);
    d.description = description;
    out.push_back(d);
  }
  return out;
}

inline int version() { return plbGetVersion(); }
inline std::string version_string() { return plbGetVersionString(); }
// The table of every object's parameters as Markdown (docs/parameters.md).
inline std::string parameter_markdown() { return plbGetParameterMarkdown(); }
// The sets of names the library knows (PlbNameSet), each from one table in the library.
enum class NameSet : int {
  PaperTexture = PLB_NAMES_PAPER_TEXTURE,
  PaperPreset = PLB_NAMES_PAPER_PRESET,
  Grade = PLB_NAMES_GRADE,
  Tool = PLB_NAMES_TOOL,
  Blender = PLB_NAMES_BLENDER,
  Tip = PLB_NAMES_TIP,
  StrokeKind = PLB_NAMES_STROKE_KIND,
  StrokeType = PLB_NAMES_STROKE_TYPE,
  EdgeKind = PLB_NAMES_EDGE_KIND,
  OutlineMethod = PLB_NAMES_OUTLINE_METHOD,
  OutlineAccent = PLB_NAMES_OUTLINE_ACCENT,
  ShadingMethod = PLB_NAMES_SHADING_METHOD,
  ChartApproach = PLB_NAMES_CHART_APPROACH,
};
// Every name of a set, in its table's order (for the enum-valued sets, index = value).
inline std::vector<std::string> names(NameSet set) {
  const int n = plbGetNameCount(PlbNameSet(set));
  if (n < 0) detail::throw_pending(nullptr);
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) {
    const char* name = plbGetName(PlbNameSet(set), i);
    if (!name) detail::throw_pending(nullptr);
    out.push_back(name);
  }
  return out;
}

// The range of a numeric field: ("paper", "dpi"), ("pencil", "c") or ("scene", "paper.size").
struct FieldRange {
  double min = 0, max = 0;
};
inline FieldRange field_range(const std::string& object, const std::string& name) {
  FieldRange r;
  detail::check(plbGetFieldRange(object.c_str(), name.c_str(), &r.min, &r.max), nullptr);
  return r;
}

// A grey image: width*height values, row-major, row 0 at the top.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<float> pixels;
};
// Returns the size of an image file without reading its pixels.
inline GreyImage image_size(const std::string& path) {
  GreyImage g;
  detail::check(plbReadImageLuminance(path.c_str(), &g.width, &g.height, nullptr, 0), nullptr);
  return g;
}
// Reads an image file's luminance (see plbReadImageLuminance).
inline GreyImage read_image(const std::string& path) {
  GreyImage g = image_size(path);
  g.pixels.resize(size_t(g.width) * size_t(g.height));
  detail::check(plbReadImageLuminance(path.c_str(), &g.width, &g.height, g.pixels.data(), g.pixels.size()), nullptr);
  return g;
}
// Writes width*height grey values in [0,1] to any format OpenImageIO writes (.png, .tif, .exr, .jpg, ...).
inline void write_image(const std::string& path, int width, int height, const std::vector<float>& values) {
  detail::check(plbWriteGreyImage(path.c_str(), width, height, values.data()), nullptr);
}

// plbSavePaperImageWithOptions' and plbWriteImage's options, from the defaults.
struct SaveOptions : PlbSaveOptions {
  SaveOptions() : PlbSaveOptions() { plbDefaultSaveOptions(this); }
};
// Writes width*height intensities with options: a bit depth, graphite as alpha or a tinted paper.
inline void write_image(const std::string& path, int width, int height, const std::vector<float>& intensity,
                        const PlbSaveOptions& options) {
  if (intensity.size() != size_t(width) * size_t(height))
    throw ApiError(ErrorCode::InvalidArgument, "the intensities are not width x height values");
  detail::check(plbWriteImage(path.c_str(), width, height, intensity.data(), &options), nullptr);
}

// What a drawing shows: specks, drawn area, blurred tone percentiles and, with a reference of
// the same size, the blurred tone error (plbMeasureImage).
inline PlbImageMetrics measure_image(const GreyImage& image, const GreyImage* reference = nullptr) {
  PlbImageMetrics m{};
  m.size = sizeof m;
  if (reference && (reference->width != image.width || reference->height != image.height))
    throw ApiError(ErrorCode::InvalidArgument, "the reference differs in size from the image");
  detail::check(plbMeasureImage(image.pixels.data(), image.width, image.height,
                                reference ? reference->pixels.data() : nullptr, &m),
                nullptr);
  return m;
}

// The direction strokes show in a window (plbMeasureAnisotropy).
struct Anisotropy {
  double ratio = 1, stroke_degrees = 0, second_ratio = 1, second_degrees = 0;
};
inline Anisotropy measure_anisotropy(const GreyImage& image, int x0, int y0, int size) {
  Anisotropy a;
  detail::check(plbMeasureAnisotropy(image.pixels.data(), image.width, image.height, x0, y0, size, &a.ratio,
                                     &a.stroke_degrees, &a.second_ratio, &a.second_degrees),
                nullptr);
  return a;
}
// The texture figures of a drawn tone in a window (plbMeasureTexture).
struct TextureFigures {
  double contrast = 0, beta = 0, blur_retention = 0;
};
inline TextureFigures measure_texture(const GreyImage& image, int x0, int y0, int size) {
  TextureFigures t;
  detail::check(plbMeasureTexture(image.pixels.data(), image.width, image.height, x0, y0, size, &t.contrast,
                                  &t.beta, &t.blur_retention),
                nullptr);
  return t;
}
// Writes the demo models as OBJ files into dir.
// Reads a whole regular file of at most max_bytes (plbReadFile).
inline std::string read_file(const std::string& path, size_t max_bytes) {
  std::string out;
  detail::check(plbReadFile(path.c_str(), max_bytes,
                            [](void* user, const void* data, size_t size) {
                              static_cast<std::string*>(user)->assign(static_cast<const char*>(data), size);
                            },
                            &out),
                nullptr);
  return out;
}
// Writes a file whole, through a temporary renamed over it (plbWriteFile).
inline void write_file(const std::string& path, const std::string& bytes) {
  detail::check(plbWriteFile(path.c_str(), bytes.data(), bytes.size()), nullptr);
}
inline void write_demo_models(const std::string& dir) { detail::check(plbWriteDemoModels(dir.c_str()), nullptr); }
// The cache on disk (plbGetCacheInfo): folder ("" when off), entries, bytes and bound.
struct CacheInfo {
  std::string folder;
  uint64_t files = 0, bytes = 0, limit_bytes = 0;
};
inline CacheInfo cache_info() {
  CacheInfo c;
  const char* folder = nullptr;
  detail::check(plbGetCacheInfo(&folder, &c.files, &c.bytes, &c.limit_bytes), nullptr);
  c.folder = folder ? folder : "";
  return c;
}
// Removes every entry of the cache on disk; returns how many (plbClearCache).
inline uint64_t clear_cache() {
  uint64_t n = 0;
  detail::check(plbClearCache(&n), nullptr);
  return n;
}

class Pencil : public detail::Handle<PlbPencil, plbRetainPencil, plbReleasePencil> {
 public:
  // Creates a pencil on the device (HB, typical point).
  explicit Pencil(const Device& d) : Handle(plbNewPencil(d.get())), dev_(d) {
    if (!h_) detail::throw_pending(d.get());
  }
  // Sets a parameter (takes effect at commit()); returns *this for chaining.
  Pencil& set(const char* name, int v) { return done(plbSetPencilInt(h_, name, v)); }
  Pencil& set(const char* name, float v) { return done(plbSetPencilFloat(h_, name, v)); }
  Pencil& set(const char* name, double v) { return set(name, detail::to_float(v)); }
  Pencil& set(const char* name, const char* v) { return done(plbSetPencilString(h_, name, v)); }
  Pencil& set(const char* name, const std::string& v) { return set(name, v.c_str()); }
  Pencil& set(const char* name, const std::vector<float>& v) {
    return done(plbSetPencilFloats(h_, name, v.data(), v.size()));
  }
  // Validates and applies the pending parameters.
  Pencil& commit() { return done(plbCommitPencil(h_)); }
  // Returns a committed float (or integer) parameter.
  float number(const char* name) const {
    const float v = plbGetPencilFloat(h_, name);
    if (v != v) detail::throw_pending(dev_.get());
    return v;
  }

 private:
  Pencil& done(PlbError e) {
    detail::check(e, dev_.get());
    return *this;
  }
  Device dev_{nullptr};
};

class Batch : public detail::Handle<PlbBatch, plbRetainBatch, plbReleaseBatch> {
 public:
  // Creates an empty batch.
  explicit Batch(const Device& d) : Handle(plbNewBatch(d.get())), dev_(d) {
    if (!h_) detail::throw_pending(d.get());
  }
  // Appends one dab (x, y in cells; pressure in [0,1]; slant, rotation in degrees). The names
  // are those of the C API and of Python's Batch: add_dab, add_dabs, add_stroke.
  Batch& add_dab(const Pencil& p, float x, float y, float pressure, float slant = 0, float rotation = 0) {
    detail::check(plbBatchAddDab(h_, p.get(), x, y, pressure, slant, rotation), dev_.get());
    return *this;
  }
  // Appends records of `stride` floats: x, y, pressure, slant, rotation, ...
  Batch& add_dabs(const Pencil& p, const float* records, size_t count, size_t stride = 5) {
    detail::check(plbBatchAddDabs(h_, p.get(), records, count, stride), dev_.get());
    return *this;
  }
  // Appends a stroke or mark described in JSON (docs/strokes.md).
  Batch& add_stroke(const Pencil& p, const std::string& json) {
    detail::check(plbBatchAddStrokeJSON(h_, p.get(), json.c_str()), dev_.get());
    return *this;
  }
  // The names of 0.1.0, kept so that programs written against it still build.
  [[deprecated("use add_dab")]] Batch& add(const Pencil& p, float x, float y, float pressure, float slant = 0,
                                           float rotation = 0) {
    return add_dab(p, x, y, pressure, slant, rotation);
  }
  [[deprecated("use add_dabs")]] Batch& add(const Pencil& p, const float* records, size_t count, size_t stride = 5) {
    return add_dabs(p, records, count, stride);
  }
  [[deprecated("use add_stroke")]] Batch& add_json(const Pencil& p, const std::string& json) { return add_stroke(p, json); }
  size_t size() const { return plbGetBatchSize(h_); }
  void clear() { detail::check(plbClearBatch(h_), dev_.get()); }
  // The batch's dabs as data.
  std::vector<PlbDab> dabs() const {
    std::vector<PlbDab> d(size());
    detail::check(plbGetBatchDabs(h_, 0, d.data(), d.size()), dev_.get());
    return d;
  }
  // The batch's strokes (their firstDab index dabs()).
  std::vector<PlbStroke> strokes() const {
    std::vector<PlbStroke> s(plbGetBatchStrokeCount(h_));
    detail::check(plbGetBatchStrokes(h_, 0, s.data(), s.size()), dev_.get());
    return s;
  }

 private:
  Device dev_{nullptr};
};

class Paper : public detail::Handle<PlbPaper, plbRetainPaper, plbReleasePaper> {
 public:
  Paper() = default;
  // Creates a paper of width x height cells (set parameters, then commit()).
  Paper(const Device& d, int width, int height)
      : Handle(plbNewPaper(d.get(), width, height)), dev_(d), w_(width), h_cells_(height) {
    if (!h_) detail::throw_pending(d.get());
  }
  // Takes over a paper handle the C API returned (plbRenderScene).
  Paper(const Device& d, PlbPaper adopted) : Handle(adopted), dev_(d) {
    w_ = int(number("width"));
    h_cells_ = int(number("height"));
  }
  Paper& set(const char* name, int v) { return done(plbSetPaperInt(h_, name, v)); }
  Paper& set(const char* name, float v) { return done(plbSetPaperFloat(h_, name, v)); }
  Paper& set(const char* name, double v) { return set(name, detail::to_float(v)); }
  Paper& set(const char* name, const char* v) { return done(plbSetPaperString(h_, name, v)); }
  Paper& set(const char* name, const std::string& v) { return set(name, v.c_str()); }
  // Validates and applies the pending parameters (the first commit makes the heights).
  Paper& commit() { return done(plbCommitPaper(h_)); }
  Paper& clear() { return done(plbClearPaper(h_)); }
  // Applies a batch of dabs in order.
  Paper& apply(const Batch& b) { return done(plbApplyBatch(h_, b.get())); }
  // Returns a field, width*height floats, row-major.
  std::vector<float> read(Field f) const {
    std::vector<float> v(size_t(w_) * size_t(h_cells_));
    detail::check(plbReadPaperField(h_, PlbField(f), v.data(), v.size()), dev_.get());
    return v;
  }
  // Returns the intensity quantised to 8 bits.
  std::vector<uint8_t> read8() const {
    std::vector<uint8_t> v(size_t(w_) * size_t(h_cells_));
    detail::check(plbReadPaperIntensity8(h_, v.data(), v.size()), dev_.get());
    return v;
  }
  // Returns the intensity quantised to 16 bits.
  std::vector<uint16_t> read16() const {
    std::vector<uint16_t> v(size_t(w_) * size_t(h_cells_));
    detail::check(plbReadPaperIntensity16(h_, v.data(), v.size()), dev_.get());
    return v;
  }
  // Returns a committed parameter or a property ("width", "memory_mb", "last_apply_dabs", ...).
  float number(const char* name) const {
    const float v = plbGetPaperFloat(h_, name);
    if (v != v) detail::throw_pending(dev_.get());
    return v;
  }
  // Returns a committed string parameter or "effects".
  std::string string(const char* name) const {
    const char* s = plbGetPaperString(h_, name);
    if (!s) detail::throw_pending(dev_.get());
    return s;
  }
  // Writes the intensity to any format OpenImageIO writes (.png, .tif, .exr, .jpg, ...).
  void save(const std::string& path) const { detail::check(plbSavePaperImage(h_, path.c_str()), dev_.get()); }
  // Writes the intensity with options (bits, alpha, tint).
  void save(const std::string& path, const PlbSaveOptions& options) const {
    detail::check(plbSavePaperImageWithOptions(h_, path.c_str(), &options), dev_.get());
  }
  // Writes every field as a named channel of one OpenEXR file.
  void save_fields(const std::string& path) const { detail::check(plbSavePaperFields(h_, path.c_str()), dev_.get()); }
  // Replaces the heights (width*height values in [0,1]) and clears the lead.
  Paper& set_heights(const std::vector<float>& h) {
    return done(plbSetPaperHeights(h_, h.data(), h.size()));
  }
  // Returns one component of a blender's or eraser's buffer (side*side values; empty if none).
  std::vector<float> tool_buffer(const Pencil& tool, Field f = Field::Graphite, int* side = nullptr) const {
    int s = plbGetToolBufferSide(h_, tool.get());
    if (s < 0) detail::throw_pending(dev_.get());
    if (side) *side = s;
    std::vector<float> v(size_t(s) * size_t(s));
    if (s) detail::check(plbReadToolBuffer(h_, tool.get(), PlbField(f), v.data(), v.size()), dev_.get());
    return v;
  }
  // Empties a tool's buffer on this paper.
  Paper& clear_tool_buffer(const Pencil& tool) { return done(plbClearToolBuffer(h_, tool.get())); }
  // First stage of image-based rendering (see plbDrawImageTone).
  Paper& draw_image_tone(const Pencil& pencil, const std::vector<float>& intensity, float extra_pressure = 0.7f) {
    return done(plbDrawImageTone(h_, pencil.get(), intensity.data(), intensity.size(), extra_pressure));
  }
  // The calibrated first stage (see plbDrawImage); dark may be null; options (may be null) get
  // what was reached.
  Paper& draw_image(const Pencil& pencil, const Pencil* dark, const std::vector<float>& intensity,
                    PlbImageToneOptions* options = nullptr) {
    return done(plbDrawImage(h_, pencil.get(), dark ? dark->get() : nullptr, intensity.data(), intensity.size(),
                             options));
  }
  // Second stage (see plbSmudgeImage); eraser may be null.
  Paper& smudge_image(const Pencil& blender, const Pencil* eraser, const std::vector<float>& intensity,
                      const PlbSmudgeOptions* options = nullptr) {
    return done(plbSmudgeImage(h_, blender.get(), eraser ? eraser->get() : nullptr, intensity.data(),
                               intensity.size(), options));
  }
  // Rubs the pencil over the whole paper (frottage).
  Paper& rub(const Pencil& pencil, float pressure) { return done(plbRubPaper(h_, pencil.get(), pressure)); }
  int width() const { return w_; }
  int height() const { return h_cells_; }

 private:
  Paper& done(PlbError e) {
    detail::check(e, dev_.get());
    return *this;
  }
  Device dev_{nullptr};
  int w_ = 0, h_cells_ = 0;
};

// The smudging stage's defaults.
inline PlbSmudgeOptions default_smudge_options() {
  PlbSmudgeOptions o;
  plbDefaultSmudgeOptions(&o);
  return o;
}

// The calibrated first stage's defaults.
inline PlbImageToneOptions default_image_tone_options() {
  PlbImageToneOptions o;
  plbDefaultImageToneOptions(&o);
  return o;
}

// plbWriteStrokesSVG's options, from the defaults.
struct SvgOptions : PlbSvgOptions {
  SvgOptions() : PlbSvgOptions() { plbDefaultSvgOptions(this); }
};

// Strokes with their dabs: a batch's, or a render's gathered as it draws (RenderOptions::record).
struct StrokeSet {
  std::vector<PlbStroke> strokes;
  std::vector<PlbDab> dabs;
  std::vector<std::string> step_names;  // a render's, by step

  // Appends strokes whose firstDab index d[0, m), renumbered into this set's dabs.
  void append(const PlbStroke* s, size_t n, const PlbDab* d, size_t m) {
    const uint64_t base = dabs.size();
    dabs.insert(dabs.end(), d, d + m);
    for (size_t i = 0; i < n; ++i) {
      PlbStroke k = s[i];
      k.firstDab += base;
      strokes.push_back(k);
    }
  }
  void append(const Batch& b) {
    const std::vector<PlbStroke> s = b.strokes();
    const std::vector<PlbDab> d = b.dabs();
    append(s.data(), s.size(), d.data(), d.size());
  }
  // A PlbStrokesFunction that appends to the StrokeSet user points to.
  static int gather(void* user, const char* step_name, const PlbStroke* s, size_t n, const PlbDab* d, size_t m) {
    try {
      StrokeSet& set = *static_cast<StrokeSet*>(user);
      set.append(s, n, d, m);
      for (size_t i = 0; i < n; ++i) {
        const size_t step = s[i].step >= 0 ? size_t(s[i].step) : 0;
        if (s[i].step >= 0 && set.step_names.size() <= step) set.step_names.resize(step + 1);
        if (s[i].step >= 0 && step_name) set.step_names[step] = step_name;
      }
      return 1;
    } catch (...) {  // nothing may be thrown through the C library: the render is cancelled
      return 0;
    }
  }
  // Writes the strokes as SVG on a paper of width x height cells at dpi (plbWriteStrokesSVG),
  // the step names as layer labels.
  void write_svg(const std::string& path, int width, int height, float dpi, bool millimetres = false) const {
    SvgOptions o;
    o.millimetres = millimetres ? 1 : 0;
    std::vector<const char*> names;
    for (const auto& n : step_names) names.push_back(n.c_str());
    o.stepNames = names.empty() ? nullptr : names.data();
    o.stepNameCount = names.size();
    detail::check(plbWriteStrokesSVG(path.c_str(), width, height, dpi, strokes.data(), strokes.size(), dabs.data(),
                                     dabs.size(), &o),
                  nullptr);
  }
};

// plbRenderScene's options, from the defaults.
struct RenderOptions : PlbRenderOptions {
  RenderOptions() : PlbRenderOptions() { plbDefaultRenderOptions(this); }
  // Gathers the render's strokes into `set` (which must outlive the render).
  void record(StrokeSet& set) {
    strokes = StrokeSet::gather;
    strokesUserPtr = &set;
  }
};

// What a render found and did (PlbRenderReport, size set).
struct RenderReport : PlbRenderReport {
  RenderReport() : PlbRenderReport() { size = sizeof(PlbRenderReport); }
  // The report as JSON (plbGetRenderReportJSON).
  std::string json() const {
    const char* s = plbGetRenderReportJSON(this);
    if (!s) detail::throw_pending(nullptr);
    return s;
  }
};

// A paper's intensity (width x height cells) resampled to out_width x out_height pixels as a
// scanner reads it (plbScanIntensity: area mean when smaller, linear when larger).
inline std::vector<float> scan_intensity(const std::vector<float>& intensity, int width, int height, int out_width,
                                         int out_height) {
  if (intensity.size() != size_t(width) * size_t(height))
    throw ApiError(ErrorCode::InvalidArgument, "the intensities are not width x height values");
  std::vector<float> out(out_width > 0 && out_height > 0 ? size_t(out_width) * size_t(out_height) : 0);
  detail::check(plbScanIntensity(intensity.data(), width, height, out.data(), out_width, out_height), nullptr);
  return out;
}
// A render's output image: its paper scanned to the report's output size.
inline std::vector<float> render_output(const Paper& paper, const PlbRenderReport& report) {
  return scan_intensity(paper.read(Field::Intensity), paper.width(), paper.height(), report.outputWidth,
                        report.outputHeight);
}

// Renders a scene file (.json) or OBJ model into a new paper; report may be null.
inline Paper render_scene(const Device& d, const std::string& path, const PlbRenderOptions* options = nullptr,
                          RenderReport* report = nullptr) {
  PlbPaper raw = nullptr;
  detail::check(plbRenderScene(d.get(), path.c_str(), options, &raw, report), d.get());
  return Paper(d, raw);
}
// As render_scene, from scene JSON text (relative model paths from base_dir).
inline Paper render_scene_json(const Device& d, const std::string& json, const std::string& base_dir,
                               const PlbRenderOptions* options = nullptr, RenderReport* report = nullptr) {
  PlbPaper raw = nullptr;
  detail::check(plbRenderSceneJSON(d.get(), json.c_str(), base_dir.c_str(), options, &raw, report), d.get());
  return Paper(d, raw);
}
// Builds a scene step's tone value chart, writes its image (unless image is empty) and returns
// it as text.
inline std::string tone_chart(const Device& d, const std::string& scene, int step, const std::string& image = "") {
  const char* table = nullptr;
  detail::check(plbMakeToneChart(d.get(), scene.c_str(), step, image.empty() ? nullptr : image.c_str(), &table), d.get());
  return table;
}

}  // namespace plumbago
