// Scene files (docs/scenes.md): model, camera, light, paper and drawing steps in JSON. Errors
// name the element ("steps[1].shading.chart.size").
#pragma once
#include <string>

#include "scene/render.h"

namespace plb {

// Parses a scene from JSON text; relative model paths are taken relative to base_dir.
SceneSpec parse_scene(const std::string& text, const std::string& base_dir);
// Reads and parses a scene file (PLB_ERROR_IO when it cannot be read).
SceneSpec load_scene_file(const std::string& path);
// The folder a scene file's relative paths are taken from: "." for a bare name, "/" at the root.
std::string scene_folder(const std::string& path);
// The scene of `plumbago render model.obj`: automatic camera and light, default steps.
SceneSpec default_scene(const std::string& model_path);

}  // namespace plb
