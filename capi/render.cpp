// 3D models in pencil (chapter 6): renders, the render report, tone charts, demo models.
#include "core/disk_cache.h"
#include "scene/demo_models.h"
#include "scene/render_request.h"
#include "scene/report.h"
#include "scene/scan.h"
#include "scene/scene_json.h"
#include "entry.h"

using namespace plb;
using namespace plb::capi;

namespace {

// What the last report filled on this thread points into.
ReportBuffers& report_buffers() {
  static thread_local ReportBuffers b;
  return b;
}

void render_into(PlbDeviceImpl& dev, SceneSpec scene, const PlbRenderOptions* opt, PlbPaper* out,
                     PlbRenderReport* report) {
  if (!out) fail(PLB_ERROR_INVALID_ARGUMENT, "outPaper must not be NULL");
  *out = nullptr;
  if (report && report->size < kReportSize010)
    fail(PLB_ERROR_INVALID_ARGUMENT, "PlbRenderReport.size must be sizeof(PlbRenderReport)");
  apply_render_options(scene, opt);
  RenderCallbacks cb;
  cb.progress = progress_of(opt);
  cb.strokes = strokes_of(opt);
  if (opt && opt->framesDir && *opt->framesDir) cb.frame = frame_writer(opt->framesDir, scene.size);
  RenderReport rep;
  auto impl = std::make_unique<PlbPaperImpl>();
  impl->paper = render_scene(dev.device, scene, cb, &rep);
  *out = publish(std::move(impl), &dev);
  if (report) export_report(rep, *report, report_buffers());
}

}  // namespace

extern "C" {

PLB_API void plbDefaultRenderOptions(PlbRenderOptions* o) {
  if (!o) return record_error(nullptr, PLB_ERROR_INVALID_ARGUMENT, "plbDefaultRenderOptions: options is NULL");
  *o = PlbRenderOptions{};
  o->size = sizeof(PlbRenderOptions);
  o->seed = -1;
}

PLB_API PlbError plbScanIntensity(const float* intensity, int width, int height, float* out, int outWidth,
                                  int outHeight) {
  return code("plbScanIntensity", [&] {
    if (!intensity || !out) fail(PLB_ERROR_INVALID_ARGUMENT, "intensity and out must not be NULL");
    if (width < 1 || height < 1 || outWidth < 1 || outHeight < 1 || width > 65536 || height > 65536 ||
        outWidth > 65536 || outHeight > 65536)
      fail(PLB_ERROR_OUT_OF_RANGE, "plbScanIntensity: the sizes must be in [1, 65536]");
    const std::vector<float> cells(intensity, intensity + size_t(width) * size_t(height));
    const std::vector<float> scanned = scan_intensity(cells, width, height, outWidth, outHeight);
    std::copy(scanned.begin(), scanned.end(), out);
  });
}

PLB_API PlbError plbRenderScene(PlbDevice d, const char* path, const PlbRenderOptions* options, PlbPaper* outPaper,
                                PlbRenderReport* report) {
  return code("plbRenderScene", [&](PlbDeviceImpl& dev) {
    SceneSpec scene = scene_from_path(path);
    if (confine_files(options)) confine_scene_files(scene, scene_folder(path));
    render_into(dev, std::move(scene), options, outPaper, report);
  }, d);
}

PLB_API PlbError plbRenderSceneJSON(PlbDevice d, const char* json, const char* baseDir, const PlbRenderOptions* options,
                                    PlbPaper* outPaper, PlbRenderReport* report) {
  return code("plbRenderSceneJSON", [&](PlbDeviceImpl& dev) {
    if (!json) fail(PLB_ERROR_INVALID_ARGUMENT, "the scene JSON is NULL");
    SceneSpec scene = parse_scene(json, baseDir ? baseDir : "");
    if (confine_files(options)) confine_scene_files(scene, baseDir ? baseDir : "");
    render_into(dev, std::move(scene), options, outPaper, report);
  }, d);
}

PLB_API const char* plbGetRenderReportJSON(const PlbRenderReport* report) {
  return value("plbGetRenderReportJSON", (const char*)nullptr, [&] {
    if (!report || report->size < kReportSize010)
      fail(PLB_ERROR_INVALID_ARGUMENT, "plbGetRenderReportJSON: the report is NULL or its size is too small");
    return returned<Text::ReportJSON>(report_json(import_report(*report)));
  });
}

PLB_API PlbError plbMakeToneChart(PlbDevice d, const char* scenePath, int step, const char* imagePath,
                                  const char** outTable) {
  return code("plbMakeToneChart", [&](PlbDeviceImpl& dev) {
    auto chart = step_tone_chart(dev.device, scene_from_path(scenePath), step);
    if (imagePath && *imagePath) write_chart_image(*chart, imagePath);
    const char* table = returned<Text::Chart>(tone_chart_text(*chart));
    if (outTable) *outTable = table;
  }, d);
}

PLB_API PlbError plbGetCacheInfo(const char** folder, uint64_t* files, uint64_t* bytes, uint64_t* limitBytes) {
  return code("plbGetCacheInfo", [&] {
    const DiskCacheInfo info = disk_cache_info();
    const char* f = returned<Text::CacheFolder>(info.folder);
    if (folder) *folder = f;
    if (files) *files = info.files;
    if (bytes) *bytes = info.bytes;
    if (limitBytes) *limitBytes = info.limit_bytes;
  });
}

PLB_API PlbError plbClearCache(uint64_t* removed) {
  return code("plbClearCache", [&] {
    const uint64_t n = disk_cache_clear();
    if (removed) *removed = n;
  });
}

PLB_API PlbError plbWriteDemoModels(const char* dir) {
  return code("plbWriteDemoModels", [&] {
    if (!dir || !*dir) fail(PLB_ERROR_INVALID_ARGUMENT, "the folder is NULL or empty");
    write_demo_models(dir);
  });
}

}  // extern "C"
