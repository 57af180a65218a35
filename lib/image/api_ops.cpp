#include "image/api_ops.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/errors.h"
#include "core/image_io.h"
#include "image/image_pipeline.h"
#include "image/metrics.h"
#include "image/tone_calibration.h"
#include "strokes/stroke_json.h"

namespace plb {

namespace {

void require_committed(const Paper& p) {
  if (!p.is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
}

std::vector<float> intensity_of(const Paper& p, const float* intensity, size_t count) {
  check_cells(p, intensity, count);
  std::vector<float> img(intensity, intensity + count);
  for (float v : img)
    if (!(v >= 0.f && v <= 1.f)) fail(PLB_ERROR_OUT_OF_RANGE, "intensities must be in [0, 1]");
  return img;
}

template <class T>
void read_quantised(Paper& p, T* dst, size_t count, float scale) {
  check_cells(p, dst, count);
  auto v = read_intensity(p);
  for (size_t i = 0; i < count; ++i) dst[i] = T(std::lround(v[i] * scale));
}

}  // namespace

void check_cells(const Paper& p, const void* dst, size_t count) {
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

int field_code(const PlbField& field) {
  int v = 0;
  static_assert(sizeof(PlbField) == sizeof(int), "PlbField is an int-sized enum");
  std::memcpy(&v, &field, sizeof v);
  return v;
}

void read_field_checked(Paper& p, int field, float* dst, size_t count) {
  check_cells(p, dst, count);
  if (field < 0 || field > int(PLB_FIELD_SATURATION)) fail(PLB_ERROR_OUT_OF_RANGE, "unknown field " + std::to_string(field));
  p.read(PlbField(field), dst);
}

void read_intensity8(Paper& p, uint8_t* dst, size_t count) { read_quantised(p, dst, count, 255.0f); }
void read_intensity16(Paper& p, uint16_t* dst, size_t count) { read_quantised(p, dst, count, 65535.0f); }

void set_heights_checked(Paper& p, const float* heights, size_t count) {
  if (!heights) fail(PLB_ERROR_INVALID_ARGUMENT, "heights is NULL");
  check_cells(p, heights, count);
  p.set_heights(std::vector<float>(heights, heights + count));
}

void read_tool_component(Paper& p, uint64_t tool, int field, float* dst, size_t count) {
  const int k = field == PLB_FIELD_GRAPHITE ? 0 : field == PLB_FIELD_CLAY ? 1 : field == PLB_FIELD_WAX ? 2 : -1;
  if (k < 0) fail(PLB_ERROR_OUT_OF_RANGE, "a tool buffer holds graphite, clay and wax only");
  if (!dst) fail(PLB_ERROR_INVALID_ARGUMENT, "the destination is NULL");
  int side = 0;
  auto buf = p.tool_buffer(tool, &side);
  if (count != size_t(side) * size_t(side))
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the buffer has " + std::to_string(side * side));
  for (size_t i = 0; i < count; ++i) dst[i] = buf[3 * i + size_t(k)];
}

PlbSaveOptions save_options_of(const PlbSaveOptions* options) {
  if (!options) return default_save_options();
  if (options->size < sizeof(PlbSaveOptions))
    fail(PLB_ERROR_INVALID_ARGUMENT, "PlbSaveOptions.size is too small: start from plbDefaultSaveOptions");
  return *options;
}

void save_intensity(Paper& p, const char* path, const PlbSaveOptions* options) {
  if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is NULL or empty");
  require_committed(p);
  const PlbSaveOptions o = save_options_of(options);
  write_intensity(path, p.width(), p.height(), read_intensity(p), o);
}

void save_fields(Paper& p, const char* path) {
  if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is NULL or empty");
  require_committed(p);
  // named as docs/look.md lists them, in PlbField's order
  const std::vector<std::pair<std::string, PlbField>> fields = {
      {"intensity", PLB_FIELD_INTENSITY}, {"height", PLB_FIELD_HEIGHT}, {"graphite", PLB_FIELD_GRAPHITE},
      {"clay", PLB_FIELD_CLAY},           {"wax", PLB_FIELD_WAX},       {"saturation", PLB_FIELD_SATURATION}};
  std::vector<std::string> names;
  std::vector<std::vector<float>> planes;
  for (const auto& [name, field] : fields) {
    names.push_back(name);
    planes.emplace_back(size_t(p.width()) * size_t(p.height()));
    p.read(field, planes.back().data());
  }
  write_exr_channels(path, p.width(), p.height(), names, planes);
}

std::function<void(int, int, const std::string&, Paper&)> frame_writer(const std::string& dir) {
  return [dir](int step, int repeat, const std::string&, Paper& paper) {
    char name[64];
    std::snprintf(name, sizeof name, "/step%02d_%02d.png", step + 1, repeat + 1);
    write_grey(dir + name, paper.width(), paper.height(), read_intensity(paper));
  };
}

void read_luminance_into(const char* path, int* width, int* height, float* dst, size_t count) {
  // the size alone from the header: a 68-byte file that claims 16384 x 16384 allocates nothing
  if (!dst) return image_dimensions(path, *width, *height);
  GreyImage img = read_luminance(path);
  *width = img.width;
  *height = img.height;
  if (!dst) return;
  if (count != img.pixels.size())
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the image has " + std::to_string(img.pixels.size()));
  std::copy(img.pixels.begin(), img.pixels.end(), dst);
}

double paper_number(const Paper& p, const std::string& n) {
  if (n == "width") return p.width();
  if (n == "height") return p.height();
  if (n == "memory_mb") return double(p.bytes()) / (1024.0 * 1024.0);
  if (n == "last_apply_dabs") return double(p.last_apply().dabs);
  if (n == "last_apply_grains") return double(p.last_apply().grains);
  if (n == "last_apply_seconds") return double(p.last_apply().seconds);
  if (n == "last_apply_launches") return double(p.last_apply().launches);
  return p.committed().get_number(n);
}

std::string paper_string(const Paper& p, const std::string& n) {
  if (n != "effects") return p.committed().get_string(n);
  require_committed(p);
  return p.effects();
}

void set_pencil_floats(Pencil& pencil, const std::string& n, const float* values, size_t count) {
  if (count && !values) fail(PLB_ERROR_INVALID_ARGUMENT, "values is NULL");
  if (count > 4096) fail(PLB_ERROR_INVALID_ARGUMENT, "too many values");
  pencil.pending.set_floats(n, std::vector<float>(values, values + count));
  if (n == "tip_polygon" && count) pencil.pending.set_string("tip", "custom");
}

void add_stroke_json(DabBatch& batch, const char* json, const PencilState& pen, uint64_t version) {
  DrawItem item = parse_draw_item(std::string(json));
  // expanded straight into the batch (no copy of the whole stroke); a failure takes back this
  // call's dabs
  const size_t before = batch.dabs.size();
  try {
    add_draw_item(batch, item, pen, version);
  } catch (...) {
    batch.truncate(before);
    throw;
  }
}

void draw_image_tone(Paper& p, const PencilState& pen, uint64_t version, const float* intensity,
                     size_t count, float extra) {
  require_committed(p);
  if (!std::isfinite(extra) || extra < 0.f || extra > 10.f)
    fail(PLB_ERROR_OUT_OF_RANGE, "extra pressure must be in [0, 10]");
  if (pen.is_tool()) fail(PLB_ERROR_INVALID_ARGUMENT, "the first stage needs a pencil, not a blender or eraser");
  auto img = intensity_of(p, intensity, count);
  DabBatch batch;
  auto one = one_cell_pencil(pen, p.committed().get_float("dpi"));
  // the tone the paper has now, blurred over the grain (sigma 1 cell): what is still missing
  std::vector<float> now(img.size());
  p.read(PLB_FIELD_INTENSITY, now.data());
  now = gaussian_blur(GreyView{p.width(), p.height(), now.data()}, 1.0);
  image_tone_dabs(batch, one, img, now, p.width(), p.height(), extra, version);
  p.apply(batch);
}

void draw_image(Paper& p, const PencilState& pen, uint64_t version, const PencilState* dark, uint64_t dark_version,
                const float* intensity, size_t count, PlbImageToneOptions* options) {
  require_committed(p);
  ImageToneOptions opt;
  if (options) {
    if (options->size < sizeof(PlbImageToneOptions))
      fail(PLB_ERROR_INVALID_ARGUMENT,
           "PlbImageToneOptions.size is too small: start from plbDefaultImageToneOptions");
    opt.extra_pressure = options->extraPressure;
    opt.passes = options->passes;
    opt.tooth = options->tooth;
    opt.calibrate = options->calibrate != 0;
  }
  if (pen.is_tool() || (dark && dark->is_tool()))
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbDrawImage: the first stage needs pencils, not a blender or eraser");
  auto img = intensity_of(p, intensity, count);
  const ImageToneReport r = draw_image_calibrated(p, pen, version, dark, dark_version, img, opt);
  if (options) {
    options->darkestPencil = float(r.darkest_pencil);
    options->darkest = float(r.darkest);
    options->darkLayer = r.dark_layer ? 1 : 0;
  }
}

PlbImageToneOptions default_image_tone_options() {
  ImageToneOptions d;
  PlbImageToneOptions o{};
  o.size = sizeof(PlbImageToneOptions);
  o.extraPressure = float(d.extra_pressure);
  o.passes = d.passes;
  o.tooth = float(d.tooth);
  o.calibrate = d.calibrate ? 1 : 0;
  o.darkestPencil = o.darkest = 1.f;
  return o;
}

void smudge_image(Paper& p, const PencilState& blender, const PencilState* eraser, uint64_t version,
                  const float* intensity, size_t count, const PlbSmudgeOptions* options) {
  require_committed(p);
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
  if (blender.tool != ToolKind::Tortillon && blender.tool != ToolKind::Stump)
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the blender must be a tortillon or a stump");
  if (eraser && eraser->tool != ToolKind::Eraser)
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the eraser must be an eraser");
  auto img = intensity_of(p, intensity, count);
  if (eraser) opt.eraser_reach = tool_radius(*eraser, p.committed().get_float("dpi"));
  DabBatch batch;
  image_smudge_dabs(batch, blender, eraser, img, p.width(), p.height(), opt, version);
  p.apply(batch);
}

void rub_paper(Paper& p, const PencilState& pen, uint64_t version, float pressure) {
  require_committed(p);
  if (!(pressure >= 0.f && pressure <= 1.f)) fail(PLB_ERROR_OUT_OF_RANGE, "pressure must be in [0, 1]");
  DabBatch batch;
  rubbing_dabs(batch, pen, p.width(), p.height(), pressure, version);
  p.apply(batch);
}

PlbSmudgeOptions default_smudge_options() {
  SmudgeOptions d;
  PlbSmudgeOptions o{};
  o.size = sizeof(PlbSmudgeOptions);
  o.spacing = float(d.spacing);
  o.length = float(d.length);
  o.blendPressure = float(d.blend_pressure);
  o.highlight = float(d.highlight);
  o.erasePressure = float(d.erase_pressure);
  o.seed = d.seed;
  return o;
}

}  // namespace plb
