#include "scene/render_request.h"

#include <cctype>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/errors.h"
#include "core/image_io.h"
#include "device/paper.h"
#include "device/paper_io.h"
#include "scene/demo_models.h"
#include "scene/fields.h"
#include "scene/scan.h"
#include "scene/scene_json.h"

namespace plb {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  std::string end = s.substr(s.size() - tail.size());
  for (char& c : end) c = char(std::tolower((unsigned char)c));
  return end == tail;
}
}  // namespace

SceneSpec scene_from_path(const char* path) {
  if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the scene path is NULL or empty");
  const std::string p(path);
  return ends_with(p, ".obj") ? default_scene(p) : load_scene_file(p);
}

void apply_render_options(SceneSpec& scene, const PlbRenderOptions* opt) {
  if (!opt) return;
  if (opt->size < kRenderOptionsSize010)
    fail(PLB_ERROR_INVALID_ARGUMENT, "PlbRenderOptions.size is too small: start from plbDefaultRenderOptions");
  const auto has = [opt](size_t offset, size_t bytes) { return opt->size >= offset + bytes; };
  if (opt->paperSize != 0) {
    if (!in_range(Field::PaperSize, opt->paperSize))
      fail(PLB_ERROR_OUT_OF_RANGE, "paperSize (the output's pixels) must be in " + range_text(Field::PaperSize));
    scene.size = opt->paperSize;
  }
  if (has(offsetof(PlbRenderOptions, paperMm), sizeof opt->paperMm) && opt->paperMm != 0) {
    if (!in_range(Field::PaperMm, opt->paperMm))
      fail(PLB_ERROR_OUT_OF_RANGE, "paperMm (the paper's longest side in mm) must be 0 or in " + range_text(Field::PaperMm));
    scene.paper_mm = opt->paperMm;
  }
  if (opt->dpi != 0) scene.paper.set_float("dpi", opt->dpi);
  if (opt->seed >= 0) {
    if (opt->seed > 4294967295LL) fail(PLB_ERROR_OUT_OF_RANGE, "seed must be below 2^32");
    scene.seed = uint32_t(opt->seed);
  }
  if (has(offsetof(PlbRenderOptions, up), sizeof opt->up) && opt->up) {
    try {
      scene.up = parse_up_axis(opt->up);
    } catch (const Error& e) {
      fail(e.code(), std::string("PlbRenderOptions.up: ") + e.what());
    }
  }
}

bool confine_files(const PlbRenderOptions* opt) {
  return opt && opt->size >= offsetof(PlbRenderOptions, confineFiles) + sizeof opt->confineFiles && opt->confineFiles;
}

void confine_scene_files(SceneSpec& scene, const std::string& base) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(base.empty() ? "." : base, ec), ec);
  // the file's real path when it lies inside the root, else ""
  const auto inside = [&](const std::string& p) -> std::string {
    if (p.empty() || ec) return "";
    std::error_code e2;
    const fs::path full = fs::path(p).is_absolute() ? fs::path(p) : root / p;
    const fs::path real = fs::weakly_canonical(full, e2);
    if (e2) return "";
    const fs::path rel = real.lexically_relative(root);
    if (rel.empty() || *rel.begin() == ".." || rel.is_absolute()) return "";
    return real.string();
  };
  const std::string model = inside(scene.model);
  if (model.empty()) fail(PLB_ERROR_IO, "cannot read the model");
  scene.model = model;
  if (scene.paper.is_set("height_image") && !scene.paper.get_string("height_image").empty()) {
    const std::string h = inside(scene.paper.get_string("height_image"));
    if (h.empty()) fail(PLB_ERROR_IO, "cannot read the paper's height image");
    scene.paper.set_string("height_image", h);
  }
  scene.confined = true;
}

decltype(RenderCallbacks::progress) progress_of(const PlbRenderOptions* opt) {
  if (!opt || !opt->progress) return {};
  PlbProgressFunction f = opt->progress;
  void* user = opt->progressUserPtr;
  return [f, user](const std::string& stage, double frac) { return f(user, stage.c_str(), frac) != 0; };
}

decltype(RenderCallbacks::strokes) strokes_of(const PlbRenderOptions* opt) {
  if (!opt || opt->size < offsetof(PlbRenderOptions, strokesUserPtr) + sizeof(void*) || !opt->strokes) return {};
  PlbStrokesFunction f = opt->strokes;
  void* user = opt->strokesUserPtr;
  return [f, user](const DabBatch& b, const std::string& name) {
    std::vector<PlbDab> dabs(b.dabs.size());
    for (size_t i = 0; i < dabs.size(); ++i) dabs[i] = public_dab(b, i);
    std::vector<PlbStroke> strokes;
    strokes.reserve(b.strokes.size());
    for (const StrokeRun& r : b.strokes) strokes.push_back(public_stroke(r));
    return f(user, name.c_str(), strokes.data(), strokes.size(), dabs.data(), dabs.size()) != 0;
  };
}

decltype(RenderCallbacks::frame) frame_writer(const std::string& dir, int size) {
  return [dir, size](int step, int repeat, const std::string&, Paper& paper) {
    char name[64];
    std::snprintf(name, sizeof name, "/step%02d_%02d.png", step + 1, repeat + 1);
    int w, h;
    output_size(size, paper.width(), paper.height(), w, h);
    write_grey(dir + name, w, h, scan_intensity(read_intensity(paper), paper.width(), paper.height(), w, h));
  };
}

std::shared_ptr<const ToneChart> step_tone_chart(const std::shared_ptr<Device>& device,
                                                 const SceneSpec& scene, int step) {
  if (step < 0 || size_t(step) >= scene.steps.size())
    fail(PLB_ERROR_OUT_OF_RANGE, "the scene has no step " + std::to_string(step + 1) + " (index " + std::to_string(step) +
                                     "; it has " + std::to_string(scene.steps.size()) + " steps, counted from 1)");
  StepSpec st = scene.steps[size_t(step)];
  apply_method_defaults(st);  // parsed scenes leave them to the renderer
  if (st.shading.method == ShadingMethod::None) fail(PLB_ERROR_INVALID_OPERATION, "step " + std::to_string(step + 1) + " (index " + std::to_string(step) + ") does no shading");
  Paper probe(device, 16, 16);  // validates the paper's parameters
  probe.pending = scene.paper;
  probe.commit();
  return tone_chart(device, probe.committed(), st.shading);
}

std::string tone_chart_text(const ToneChart& chart) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << "# entry vmin vmax av grade pressure passes\n";
  for (size_t i = 0; i < chart.entries.size(); ++i) {
    const ToneEntry& e = chart.entries[i];
    o << i << ' ' << e.vmin << ' ' << e.vmax << ' ' << e.av << ' ' << (e.grade.empty() ? "paper" : e.grade) << ' '
      << e.pressure << ' ' << e.passes << "\n";
  }
  return o.str();
}

void write_chart_image(const ToneChart& chart, const std::string& path) {
  write_grey(path, chart.swatch * int(chart.entries.size()), chart.swatch, chart.image);
}

void write_demo_models(const std::string& dir) {
  for (const auto& name : demo_model_names()) write_demo_model(dir + "/" + name + ".obj", name);
}

}  // namespace plb
