// Fuzz target: scene JSON (lib/scene/scene_json.cpp, parse_scene: the parser of plbRenderScene and
// plbRenderSceneJSON), then every check a render makes before it works (method defaults, the
// scene's limits, the paper's parameters, the pencils) and the cheap stages on a paper scaled
// down to 48 cells: camera, visibility, analysis, each step's outline and shading strokes.
// Models are read from the bundled demo models only (written to the scratch folder once, loaded
// once), height images from the scratch folder only: the OBJ and image targets fuzz the
// loaders, and a fuzzed path must not read the machine's files.
#include <map>

#include "fuzz_util.h"
#include "core/image_io.h"
#include "scene/demo_models.h"
#include "scene/scene_json.h"
#include "scene_check.h"

namespace {
std::map<std::string, plb::Mesh>& models() {
  static std::map<std::string, plb::Mesh> m;
  return m;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::string dir = plbfuzz::scratch_dir();
  for (const auto& name : plb::demo_model_names()) {
    const std::string path = dir + "/" + name + ".obj";
    plb::write_demo_model(path, name);
    models()[path] = plb::load_obj(path);
  }
  // a height image for "texture": "image"
  plb::write_grey(dir + "/tooth.png", 4, 4, std::vector<float>(16, 0.5f));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plb;
  const std::string dir = plbfuzz::scratch_dir();
  SceneSpec scene;
  try {
    scene = parse_scene(std::string(reinterpret_cast<const char*>(data), size), dir);
    for (auto& st : scene.steps) apply_method_defaults(st);
    validate_scene(scene);
  } catch (const Error& e) {
    if (!*e.what()) plbfuzz::broken("an error without a message");
    return 0;
  }
  const auto model = models().find(scene.model);
  if (model == models().end()) return 0;  // not a demo model: not read (see above)
  const Mesh& mesh = model->second;
  try {
    int W = 0, H = 0;
    scene_paper_size(scene, mesh, W, H);
    if (W < 16 || H < 16 || W > 16384 || H > 16384) plbfuzz::broken("a paper size outside the scene's range");
    // the paper's parameters, checked as the render's paper checks them; a height image is
    // read only as a bare file name in the scratch folder ("tooth.png" there is a real one)
    ParamSet paper = scene.paper;
    const std::string hi = paper.is_set("height_image") ? paper.get_string("height_image") : "";
    if (hi.find('/') == std::string::npos) {
      if (!hi.empty()) paper.set_string("height_image", dir + "/" + hi);
      Paper probe(plbfuzz::reference_device(), 16, 16);
      probe.pending = paper;
      probe.commit();
    }
    for (const StepSpec& st : scene.steps) {
      for (const auto& p : st.outline.pencils) make_pencil(p, "");
      make_pencil(st.shading.pencil, "");
    }
    const double k = 48.0 / std::max(W, H);
    const int w = std::max(8, int(W * k)), h = std::max(8, int(H * k));
    AnalysisOptions ao;
    ao.crease_angle = scene.crease_angle, ao.coplanar_angle = scene.coplanar_angle, ao.shadows = scene.light.shadows;
    // the strokes of the first four steps (a long list repeats the same methods)
    const std::vector<StepSpec> steps(scene.steps.begin(), scene.steps.begin() + long(std::min<size_t>(scene.steps.size(), 4)));
    plbfuzz::analyse_small(mesh, scene.camera, scene.light, ao, steps, w, h, scene.seed);
  } catch (const Error& e) {
    if (!*e.what()) plbfuzz::broken("an error without a message");
  }
  return 0;
}
