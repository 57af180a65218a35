#include "image/image_ops.h"

#include <cmath>

#include "core/errors.h"
#include "device/paper_io.h"
#include "image/image_drawn.h"
#include "image/metrics.h"

namespace plb {

namespace {
// The caller's intensities for the paper's cells, each in [0, 1].
std::vector<float> image_of(const Paper& p, const float* intensity, size_t count) {
  check_cells(p, intensity, count);
  std::vector<float> img(intensity, intensity + count);
  for (float v : img)
    if (!(v >= 0.f && v <= 1.f)) fail(PLB_ERROR_OUT_OF_RANGE, "intensities must be in [0, 1]");
  return img;
}
}  // namespace

void draw_image_tone(Paper& p, const PencilState& pen, uint64_t version, const float* intensity, size_t count,
                     double extra) {
  require_committed(p);
  if (!std::isfinite(extra) || extra < 0 || extra > 10) fail(PLB_ERROR_OUT_OF_RANGE, "extra pressure must be in [0, 10]");
  if (pen.is_tool()) fail(PLB_ERROR_INVALID_ARGUMENT, "the first stage needs a pencil, not a blender or eraser");
  const std::vector<float> img = image_of(p, intensity, count);
  DabBatch batch;
  auto one = one_cell_pencil(pen, p.committed().get_float("dpi"));
  // the tone the paper has now, blurred over the grain (sigma 1 cell): what is still missing
  std::vector<float> now(img.size());
  p.read(PLB_FIELD_INTENSITY, now.data());
  now = gaussian_blur(GreyView{p.width(), p.height(), now.data()}, 1.0);
  image_tone_dabs(batch, one, img, now, p.width(), p.height(), extra, version);
  p.apply(batch);
}

ImageToneReport draw_image(Paper& p, const PencilState& pen, uint64_t version, const PencilState* dark,
                           uint64_t dark_version, const float* intensity, size_t count, const ImageToneOptions& opt) {
  require_committed(p);
  if (pen.is_tool() || (dark && dark->is_tool()))
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbDrawImage: the first stage needs pencils, not a blender or eraser");
  const std::vector<float> img = image_of(p, intensity, count);
  if (opt.drawn) return draw_image_drawn(p, pen, version, dark, dark_version, img);
  return draw_image_calibrated(p, pen, version, dark, dark_version, img, opt);
}

void smudge_image(Paper& p, const PencilState& blender, const PencilState* eraser, uint64_t version,
                  const float* intensity, size_t count, SmudgeOptions opt) {
  require_committed(p);
  if (blender.tool != ToolKind::Tortillon && blender.tool != ToolKind::Stump)
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the blender must be a tortillon or a stump");
  if (eraser && eraser->tool != ToolKind::Eraser)
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the eraser must be an eraser");
  const std::vector<float> img = image_of(p, intensity, count);
  if (eraser) opt.eraser_reach = tool_radius(*eraser, p.committed().get_float("dpi"));
  DabBatch batch;
  image_smudge_dabs(batch, blender, eraser, img, p.width(), p.height(), opt, version);
  p.apply(batch);
}

void rub_paper(Paper& p, const PencilState& pen, uint64_t version, double pressure) {
  require_committed(p);
  if (!(pressure >= 0 && pressure <= 1)) fail(PLB_ERROR_OUT_OF_RANGE, "pressure must be in [0, 1]");
  DabBatch batch;
  rubbing_dabs(batch, pen, p.width(), p.height(), pressure, version);
  p.apply(batch);
}

}  // namespace plb
