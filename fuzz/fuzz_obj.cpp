// Fuzz target: the OBJ loader (lib/scene/mesh.cpp, load_obj) on the input as a file, then what a
// render does with the model first, on a 48-cell paper: the automatic camera, visibility,
// regions, edges, areas and the default sketch's outline strokes.
#include "fuzz_util.h"
#include "scene_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = plbfuzz::write_file("model.obj", data, size);
  plb::Mesh mesh;
  try {
    mesh = plb::load_obj(path);
  } catch (const plb::Error& e) {
    if (!*e.what()) plbfuzz::broken("an error without a message");
    return 0;
  }
  plbfuzz::check_mesh(mesh);
  const plb::CameraSpec cam;
  const double aspect = plb::preferred_aspect(cam, mesh);
  if (!(aspect >= 0.5 && aspect <= 2)) plbfuzz::broken("the preferred aspect is outside [0.5, 2]");
  const int w = aspect >= 1 ? 48 : std::max(16, int(48 * aspect)), h = aspect >= 1 ? std::max(16, int(48 / aspect)) : 48;
  std::vector<plb::StepSpec> steps = plb::default_steps();
  for (auto& st : steps) plb::apply_method_defaults(st);
  plbfuzz::analyse_small(mesh, cam, plb::LightSpec{}, plb::AnalysisOptions{}, steps, w, h, 1);
  return 0;
}
