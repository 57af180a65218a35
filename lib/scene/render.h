// Rendering a 3D polygonal model in pencil (chapter 6): visible edges drawn as outline strokes
// (6.2), visible regions and shadows shaded with mark-making matched to a tone value chart
// (6.3), in an ordered list of drawing steps (6.4).
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "device/paper.h"
#include "scene/analysis.h"
#include "scene/marks.h"
#include "scene/report.h"
#include "scene/spec.h"
#include "scene/tone_chart.h"

namespace plb {

struct RenderCallbacks {
  // Called with a stage name and the overall fraction done; returns false to cancel.
  std::function<bool(const std::string& stage, double fraction)> progress;
  // Called after each repetition of each step with its 0-based index and name.
  std::function<void(int step, int repeat, const std::string& name, Paper& paper)> frame;
  // Called with each batch of the drawing steps before it is applied (its strokes tagged with
  // their step); returns false to cancel.
  std::function<bool(const DabBatch& batch, const std::string& step_name)> strokes;
};

// Renders the scene on a new paper of the device. Throws plb::Error (PLB_ERROR_CANCELLED when the
// progress callback says so).
std::unique_ptr<Paper> render_scene(const std::shared_ptr<Device>& device, const SceneSpec& scene,
                                    const RenderCallbacks& cb, RenderReport* report);

// Paper size for a scene: the longest side is scene.size; the other follows the aspect.
void scene_paper_size(const SceneSpec& scene, const Mesh& mesh, int& width, int& height);

}  // namespace plb
