#include "image/image_ops.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "device/paper_io.h"
#include "image/metrics.h"

namespace plb {

namespace {
void require_cells(const Paper& p, const std::vector<float>& img) {
  const size_t need = size_t(p.width()) * size_t(p.height());
  if (img.size() != need)
    fail(PLB_ERROR_INVALID_ARGUMENT, "the image holds " + std::to_string(img.size()) + " values; the paper has " +
                                         std::to_string(need) + " cells");
}
}  // namespace

void draw_image_tone(Paper& p, const PencilState& pen, uint64_t version, const std::vector<float>& img,
                     double extra) {
  require_committed(p);
  if (!std::isfinite(extra) || extra < 0 || extra > 10) fail(PLB_ERROR_OUT_OF_RANGE, "extra pressure must be in [0, 10]");
  if (pen.is_tool()) fail(PLB_ERROR_INVALID_ARGUMENT, "the first stage needs a pencil, not a blender or eraser");
  require_cells(p, img);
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
                           uint64_t dark_version, const std::vector<float>& img, const ImageToneOptions& opt) {
  require_committed(p);
  if (pen.is_tool() || (dark && dark->is_tool()))
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbDrawImage: the first stage needs pencils, not a blender or eraser");
  require_cells(p, img);
  return draw_image_calibrated(p, pen, version, dark, dark_version, img, opt);
}

void smudge_image(Paper& p, const PencilState& blender, const PencilState* eraser, uint64_t version,
                  const std::vector<float>& img, SmudgeOptions opt) {
  require_committed(p);
  if (blender.tool != ToolKind::Tortillon && blender.tool != ToolKind::Stump)
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the blender must be a tortillon or a stump");
  if (eraser && eraser->tool != ToolKind::Eraser)
    fail(PLB_ERROR_INVALID_ARGUMENT, "plbSmudgeImage: the eraser must be an eraser");
  require_cells(p, img);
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
