// Strokes and marks described in JSON (docs/strokes.md): the format of stroke files and of
// plbBatchAddStrokeJSON. Errors name the element (for example "points[2]").
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "model/dab.h"
#include "strokes/markmaking.h"
#include "strokes/stroke.h"

namespace plb {

struct DrawItem {
  bool is_mark = false;
  StrokeSpec stroke;
  MarkSpec mark;
};

// Parses one stroke or mark; `where` prefixes error messages. Throws PLB_ERROR_INVALID_ARGUMENT
// (or OUT_OF_RANGE for values outside their ranges).
DrawItem parse_draw_item(const nlohmann::json& j, const std::string& where);
// Parses one item from JSON text.
DrawItem parse_draw_item(const std::string& text);
// Expands an item into the batch with the pencil; returns the number of dabs.
size_t add_draw_item(DabBatch& batch, const DrawItem& item, const PencilState& pencil, uint64_t version);

}  // namespace plb
