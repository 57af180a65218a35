// One stroke or mark ready to draw, and its expansion into dabs (no JSON needed).
#pragma once
#include <cstddef>
#include <cstdint>

#include "model/dab.h"
#include "strokes/markmaking.h"
#include "strokes/stroke.h"

namespace plb {

struct DrawItem {
  bool is_mark = false;
  StrokeSpec stroke;
  MarkSpec mark;
};

// Expands an item into the batch with the pencil, and records its strokes (DabBatch::strokes:
// a stroke is one; a mark one per stroke piece its clip keeps), tagged with `tag` and the
// item's kind; returns the number of dabs.
size_t add_draw_item(DabBatch& batch, const DrawItem& item, const PencilState& pencil, uint64_t version,
                     StrokeTag tag = {});

}  // namespace plb
