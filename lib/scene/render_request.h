// What the C API's render and tone chart entry points ask of the scene layer: the scene from a
// path, the caller's overrides (PlbRenderOptions) and a step's tone chart with its text.
#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "device/device.h"
#include "plumbago/plumbago.h"
#include "scene/render.h"
#include "scene/spec.h"
#include "scene/tone_chart.h"

namespace plb {

// The size of PlbRenderOptions in 0.1.0 (before strokes): options of that size are read up to it.
constexpr size_t kRenderOptionsSize010 = offsetof(PlbRenderOptions, up);

// A scene file (JSON) or, for .obj (any case), the default scene of that model.
SceneSpec scene_from_path(const char* path);
// Applies the options' output size, paper size (mm), dpi, seed and up axis (NULL: none); validates them. A size
// that stops before a later field leaves that field at its default.
void apply_render_options(SceneSpec& scene, const PlbRenderOptions* options);
// Whether the options ask for confined files (PlbRenderOptions.confineFiles).
bool confine_files(const PlbRenderOptions* options);
// Confines the scene's files to `base`: the model and the paper's height image (relative paths
// taken from base) must lie inside it once symbolic links are resolved, else PLB_ERROR_IO
// "cannot read the model" (or "... the paper's height image"), which names no path.
void confine_scene_files(SceneSpec& scene, const std::string& base);
// The progress callback of the options (empty when there is none).
decltype(RenderCallbacks::progress) progress_of(const PlbRenderOptions* options);
// The strokes callback of the options, handing out each batch's strokes and dabs in C form
// (empty when there is none, or the options are of 0.1.0, which had none).
decltype(RenderCallbacks::strokes) strokes_of(const PlbRenderOptions* options);
// A render frame callback writing dir/stepSS_RR.png (step and repeat from 1), the paper scanned
// to the output's size (`size` pixels on the longest side, 0: the paper's cells).
decltype(RenderCallbacks::frame) frame_writer(const std::string& dir, int size);
// The tone value chart of a scene's step (0-based), on the scene's paper.
std::shared_ptr<const ToneChart> step_tone_chart(const std::shared_ptr<Device>& device,
                                                 const SceneSpec& scene, int step);
// The chart as text: a header, then "entry vmin vmax av grade pressure passes" per line.
std::string tone_chart_text(const ToneChart& chart);

// Writes the chart's swatches side by side (fig. 6.8).
void write_chart_image(const ToneChart& chart, const std::string& path);
// Writes the demo models as dir/<name>.obj.
void write_demo_models(const std::string& dir);

}  // namespace plb
