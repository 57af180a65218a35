#include "strokes/draw_item.h"

namespace plb {

size_t add_draw_item(DabBatch& batch, const DrawItem& item, const PencilState& pencil, uint64_t version) {
  auto emit = [&](const float* r, size_t n) { batch.add(pencil, version, r, n, 7); };
  return item.is_mark ? expand_mark(item.mark, emit) : expand_stroke(item.stroke, emit);
}

}  // namespace plb
