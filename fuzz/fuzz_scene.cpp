// Fuzz target: scene JSON as bytes (lib/scene/scene_json.cpp, parse_scene: the parser of
// plbRenderScene and plbRenderSceneJSON), checked as fuzz/scene_run.h says.
#include "scene_run.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  plbfuzz::init_scene_models();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  plbfuzz::check_scene_text(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
