// The scene check shared by the scene fuzz targets (fuzz_scene: scene JSON as bytes; fuzz_ranges:
// scenes whose numbers come from the field tables): parse_scene, then every check a render makes
// before it works (method defaults, the scene's limits, the paper's parameters, the pencils) and
// the cheap stages on a paper scaled down to 48 cells: camera, visibility, analysis, each step's
// outline and shading strokes. Models are read from the bundled demo models only (written to the
// scratch folder once, loaded once), height images from the scratch folder only: the OBJ and
// image targets fuzz the loaders, and a fuzzed path must not read the machine's files.
#pragma once
#include <map>

#include "fuzz_util.h"
#include "core/image_io.h"
#include "scene/demo_models.h"
#include "scene/scene_json.h"
#include "scene_check.h"

namespace plbfuzz {

inline std::map<std::string, plb::Mesh>& scene_models() {
  static std::map<std::string, plb::Mesh> m;
  return m;
}

// Writes and loads the demo models and a height image into the scratch folder.
inline void init_scene_models() {
  const std::string dir = scratch_dir();
  for (const auto& name : plb::demo_model_names()) {
    const std::string path = dir + "/" + name + ".obj";
    plb::write_demo_model(path, name);
    scene_models()[path] = plb::load_obj(path);
  }
  // a height image for "texture": "image"
  plb::write_grey(dir + "/tooth.png", 4, 4, std::vector<float>(16, 0.5f));
}

// Checks a scene's text; returns whether parse_scene and the scene's checks accepted it (the
// render's later errors aside).
inline bool check_scene_text(const std::string& text) {
  using namespace plb;
  const std::string dir = scratch_dir();
  SceneSpec scene;
  try {
    scene = parse_scene(text, dir);
    for (auto& st : scene.steps) apply_method_defaults(st);
    validate_scene(scene);
  } catch (const Error& e) {
    if (!*e.what()) broken("an error without a message");
    return false;
  }
  const auto model = scene_models().find(scene.model);
  if (model == scene_models().end()) return true;  // not a demo model: not read (see above)
  const Mesh& mesh = model->second;
  try {
    int W = 0, H = 0;
    scene_paper_size(scene, mesh, W, H);
    if (W < 16 || H < 16 || W > 16384 || H > 16384) broken("a paper size outside the scene's range");
    // the paper's parameters, checked as the render's paper checks them; a height image is
    // read only as a bare file name in the scratch folder ("tooth.png" there is a real one)
    ParamSet paper = scene.paper;
    const std::string hi = paper.is_set("height_image") ? paper.get_string("height_image") : "";
    if (hi.find('/') == std::string::npos) {
      if (!hi.empty()) paper.set_string("height_image", dir + "/" + hi);
      Paper probe(reference_device(), 16, 16);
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
    analyse_small(mesh, scene.camera, scene.light, ao, steps, w, h, scene.seed);
  } catch (const Error& e) {
    if (!*e.what()) broken("an error without a message");
  }
  return true;
}

}  // namespace plbfuzz
