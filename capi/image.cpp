// Image files and image-based rendering (3.5.3, 4.4.2): tone, smudging, frottage.
#include <algorithm>
#include <vector>

#include "core/image_io.h"
#include "core/safe_file.h"
#include "device/paper_io.h"
#include "image/image_ops.h"
#include "image/metrics.h"
#include "checks.h"
#include "entry.h"

using namespace plb;
using namespace plb::capi;

namespace {
void check_measured_size(int width, int height) {
  if (width < 1 || height < 1 || int64_t(width) * int64_t(height) > (int64_t(1) << 28))
    fail(PLB_ERROR_OUT_OF_RANGE, "the image to measure must have 1 to 2^28 pixels, not " + std::to_string(width) + "x" +
                                     std::to_string(height));
}

// Reads an image's size and, when dst is not NULL, its luminance (count must be width*height).
void read_luminance_into(const char* path, int* width, int* height, float* dst, size_t count) {
  // the size alone from the header: a 68-byte file that claims 16384 x 16384 allocates nothing
  if (!dst) return image_dimensions(path, *width, *height);
  GreyImage img = read_luminance(path);
  *width = img.width;
  *height = img.height;
  if (count != img.pixels.size())
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the image has " + std::to_string(img.pixels.size()));
  std::copy(img.pixels.begin(), img.pixels.end(), dst);
}

// One field of a C options struct and its library twin, copied either way.
template <class C, class L>
void pass(C& c, L& lib, bool to_c) {
  if (to_c) c = C(lib);
  else lib = L(c);
}

// The inputs of PlbImageToneOptions beside ImageToneOptions's, and PlbSmudgeOptions beside
// SmudgeOptions, each field once.
void tone_fields(PlbImageToneOptions& c, ImageToneOptions& lib, bool to_c) {
  pass(c.extraPressure, lib.extra_pressure, to_c);
  pass(c.passes, lib.passes, to_c);
  pass(c.tooth, lib.tooth, to_c);
  pass(c.calibrate, lib.calibrate, to_c);
  pass(c.drawn, lib.drawn, to_c);
}
void smudge_fields(PlbSmudgeOptions& c, SmudgeOptions& lib, bool to_c) {
  pass(c.spacing, lib.spacing, to_c);
  pass(c.length, lib.length, to_c);
  pass(c.blendPressure, lib.blend_pressure, to_c);
  pass(c.highlight, lib.highlight, to_c);
  pass(c.erasePressure, lib.erase_pressure, to_c);
  pass(c.seed, lib.seed, to_c);
}

// The library's options from the caller's C struct (NULL: the defaults), its size checked.
template <class L, class C>
L options_of(const C* options, void (*fields)(C&, L&, bool), const char* name, const char* defaults) {
  L lib;
  if (!options) return lib;
  check_size(*options, name, defaults);
  C c = *options;
  fields(c, lib, false);
  return lib;
}
// The library's defaults in C form.
template <class C, class L>
C c_defaults(void (*fields)(C&, L&, bool)) {
  L lib;
  C c{};
  c.size = sizeof(C);
  fields(c, lib, true);
  return c;
}

// A pencil or tool of another device than the paper's is refused, as plbBatchAddDab refuses it.
void same_device(const PlbPencilImpl* pen, const PlbPaperImpl& paper, const char* what) {
  if (pen && pen->owner->device != paper.owner->device)
    fail(PLB_ERROR_INVALID_OPERATION, std::string(what) + " and the paper belong to different devices");
}
// A pencil's committed state and version, copied under its own lock (two handles of one call
// may be the same pencil, so each is locked alone, one at a time).
PencilState snapshot(PlbPencilImpl& pen, uint64_t* version = nullptr) {
  std::lock_guard<std::mutex> g(pen.mutex);
  if (version) *version = pen.pencil.version();
  return pen.pencil.state();
}
}  // namespace

extern "C" {

PLB_API PlbError plbReadImageLuminance(const char* path, int* width, int* height, float* dst, size_t count) {
  return code("plbReadImageLuminance", [&] {
    if (!path || !width || !height) fail(PLB_ERROR_INVALID_ARGUMENT, "path, width and height must not be NULL");
    read_luminance_into(path, width, height, dst, count);
  });
}

PLB_API PlbError plbWriteGreyImage(const char* path, int width, int height, const float* values) {
  return code("plbWriteGreyImage", [&] {
    if (!path || !*path || !values) fail(PLB_ERROR_INVALID_ARGUMENT, "path and values must not be NULL");
    if (width < 1 || height < 1) fail(PLB_ERROR_INVALID_ARGUMENT, "the image needs at least 1x1 pixels");
    write_grey(path, width, height, std::vector<float>(values, values + size_t(width) * size_t(height)));
  });
}

PLB_API PlbError plbReadFile(const char* path, size_t maxBytes, PlbBytesFunction func, void* userPtr) {
  return code("plbReadFile", [&] {
    if (!path || !func) fail(PLB_ERROR_INVALID_ARGUMENT, "path and func must not be NULL");
    const std::string bytes = read_file(path, "file", maxBytes);
    func(userPtr, bytes.data(), bytes.size());
  });
}

PLB_API PlbError plbWriteFile(const char* path, const void* data, size_t size) {
  return code("plbWriteFile", [&] {
    if (!path || (!data && size)) fail(PLB_ERROR_INVALID_ARGUMENT, "path and data must not be NULL");
    write_file(path, std::string(static_cast<const char*>(data), size));
  });
}

PLB_API void plbDefaultSaveOptions(PlbSaveOptions* o) {
  if (o) *o = default_save_options();
  else record_error(nullptr, PLB_ERROR_INVALID_ARGUMENT, "plbDefaultSaveOptions: options is NULL");
}

PLB_API PlbError plbWriteImage(const char* path, int width, int height, const float* intensity,
                               const PlbSaveOptions* options) {
  return code("plbWriteImage", [&] {
    if (!path || !*path || !intensity) fail(PLB_ERROR_INVALID_ARGUMENT, "path and intensity must not be NULL");
    if (width < 1 || height < 1 || int64_t(width) * int64_t(height) > int64_t(kMaxImagePixels))
      fail(PLB_ERROR_INVALID_ARGUMENT, "the image needs 1x1 to 2^28 pixels");
    const PlbSaveOptions o = save_options_of(options);
    write_intensity(path, width, height, std::vector<float>(intensity, intensity + size_t(width) * size_t(height)), o);
  });
}

PLB_API PlbError plbMeasureImage(const float* image, int width, int height, const float* reference,
                                 PlbImageMetrics* m) {
  return code("plbMeasureImage", [&] {
    if (!image || !m) fail(PLB_ERROR_INVALID_ARGUMENT, "plbMeasureImage: image and metrics must not be NULL");
    if (m->size < sizeof(PlbImageMetrics))
      fail(PLB_ERROR_INVALID_ARGUMENT, "PlbImageMetrics.size is too small: set it to sizeof(PlbImageMetrics)");
    check_measured_size(width, height);
    const GreyView img{width, height, image};
    const SpeckCount s = count_specks(img);
    const size_t size = m->size;
    *m = PlbImageMetrics{};
    m->size = size;
    m->specks = s.specks;
    m->drawnMegapixels = double(s.drawn_pixels) * 1e-6;
    m->specksPerMegapixel = s.per_megapixel;
    const ToneError e = tone_error(img, reference ? GreyView{width, height, reference} : img);
    m->p5 = e.out_p5, m->p95 = e.out_p95;
    if (reference) {
      m->toneError = e.mean, m->toneErrorMax = e.max;
      m->referenceP5 = e.ref_p5, m->referenceP95 = e.ref_p95;
    }
  });
}

PLB_API PlbError plbMeasureAnisotropy(const float* image, int width, int height, int x0, int y0, int size,
                                      double* ratio, double* strokeDegrees, double* secondRatio,
                                      double* secondDegrees) {
  return code("plbMeasureAnisotropy", [&] {
    if (!image || !ratio || !strokeDegrees || !secondRatio || !secondDegrees)
      fail(PLB_ERROR_INVALID_ARGUMENT, "plbMeasureAnisotropy: a NULL argument");
    check_measured_size(width, height);
    const Anisotropy a = anisotropy(GreyView{width, height, image}, x0, y0, size);
    *ratio = a.ratio, *strokeDegrees = a.stroke_deg, *secondRatio = a.second_ratio, *secondDegrees = a.second_deg;
  });
}

PLB_API PlbError plbMeasureTexture(const float* image, int width, int height, int x0, int y0, int size,
                                   double* contrast, double* spectralSlope, double* blurRetention) {
  return code("plbMeasureTexture", [&] {
    if (!image || !contrast || !spectralSlope || !blurRetention)
      fail(PLB_ERROR_INVALID_ARGUMENT, "plbMeasureTexture: a NULL argument");
    check_measured_size(width, height);
    const TextureFigures t = texture_figures(GreyView{width, height, image}, x0, y0, size);
    *contrast = t.contrast, *spectralSlope = t.beta, *blurRetention = t.blur_retention;
  });
}

PLB_API void plbDefaultSmudgeOptions(PlbSmudgeOptions* o) {
  if (o) *o = c_defaults(smudge_fields);
  else record_error(nullptr, PLB_ERROR_INVALID_ARGUMENT, "plbDefaultSmudgeOptions: options is NULL");
}

PLB_API PlbError plbDrawImageTone(PlbPaper h, PlbPencil hp, const float* intensity, size_t count, float extra) {
  return paper_call("plbDrawImageTone", h, [&](Paper& p, PlbPencilImpl& pen, PlbPaperImpl& o) {
    same_device(&pen, o, "the pencil");
    std::lock_guard<std::mutex> gp(pen.mutex);
    draw_image_tone(p, pen.pencil.state(), pen.pencil.version(), intensity, count, extra);
  }, hp);
}

PLB_API void plbDefaultImageToneOptions(PlbImageToneOptions* o) {
  if (!o) return record_error(nullptr, PLB_ERROR_INVALID_ARGUMENT, "plbDefaultImageToneOptions: options is NULL");
  *o = c_defaults(tone_fields);
  o->darkestPencil = o->darkest = 1.f;
}

PLB_API PlbError plbDrawImage(PlbPaper h, PlbPencil hp, PlbPencil hd, const float* intensity, size_t count,
                              PlbImageToneOptions* options) {
  return paper_call("plbDrawImage", h, [&](Paper& p, PlbPencilImpl& pen, PlbPencilImpl* dark, PlbPaperImpl& o) {
    same_device(&pen, o, "the pencil");
    same_device(dark, o, "the dark pencil");
    uint64_t version = 0, dark_version = 0;
    const PencilState ps = snapshot(pen, &version);
    const PencilState ds = dark ? snapshot(*dark, &dark_version) : PencilState{};
    require_committed(p);
    const auto opt = options_of(options, tone_fields, "PlbImageToneOptions", "plbDefaultImageToneOptions");
    const ImageToneReport r =
        draw_image(p, ps, version, dark ? &ds : nullptr, dark_version, intensity, count, opt);
    if (options) {
      options->darkestPencil = float(r.darkest_pencil);
      options->darkest = float(r.darkest);
      options->darkLayer = r.dark_layer ? 1 : 0;
    }
  }, hp, maybe(hd));
}

PLB_API PlbError plbSmudgeImage(PlbPaper h, PlbPencil hb, PlbPencil he, const float* intensity, size_t count,
                                const PlbSmudgeOptions* options) {
  return paper_call("plbSmudgeImage", h, [&](Paper& p, PlbPencilImpl& blender, PlbPencilImpl* eraser, PlbPaperImpl& o) {
    same_device(&blender, o, "the blender");
    same_device(eraser, o, "the eraser");
    uint64_t version = 0;
    const PencilState bl = snapshot(blender, &version);
    const PencilState er = eraser ? snapshot(*eraser) : PencilState{};
    require_committed(p);
    const auto opt = options_of(options, smudge_fields, "PlbSmudgeOptions", "plbDefaultSmudgeOptions");
    smudge_image(p, bl, eraser ? &er : nullptr, version, intensity, count, opt);
  }, hb, maybe(he));
}

PLB_API PlbError plbRubPaper(PlbPaper h, PlbPencil hp, float pressure) {
  return paper_call("plbRubPaper", h, [&](Paper& p, PlbPencilImpl& pen, PlbPaperImpl& o) {
    same_device(&pen, o, "the pencil");
    std::lock_guard<std::mutex> gp(pen.mutex);
    rub_paper(p, pen.pencil.state(), pen.pencil.version(), pressure);
  }, hp);
}

}  // extern "C"
