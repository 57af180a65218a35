#include "strokes/draw_item.h"

#include "strokes/stroke_kinds.h"

namespace plb {

size_t add_draw_item(DabBatch& batch, const DrawItem& item, const PencilState& pencil, uint64_t version,
                     StrokeTag tag) {
  tag.kind = item.is_mark ? mark_stroke_kind(item.mark.kind) : PLB_STROKE_LINE;
  // a stroke opens where its first dab will go; an empty one is dropped when the next opens
  const auto open = [&] {
    if (!batch.strokes.empty() && batch.strokes.back().count == 0) batch.strokes.pop_back();
    batch.strokes.push_back({batch.dabs.size(), 0, tag});
  };
  auto emit = [&](const float* r, size_t n) {
    batch.add(pencil, version, r, n, 7);
    batch.strokes.back().count += n;
  };
  open();
  const size_t n = item.is_mark ? expand_mark(item.mark, emit, 4096, open) : expand_stroke(item.stroke, emit);
  if (batch.strokes.back().count == 0) batch.strokes.pop_back();
  return n;
}

}  // namespace plb
