// Strokes and marks described in JSON (docs/strokes.md): the format of stroke files and of
// plbBatchAddStrokeJSON. Errors name the element (for example "points[2]").
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "strokes/draw_item.h"

namespace plb {

// Parses one stroke or mark; `where` prefixes error messages. Throws PLB_ERROR_INVALID_ARGUMENT
// (or OUT_OF_RANGE for values outside their ranges).
DrawItem parse_draw_item(const nlohmann::json& j, const std::string& where);
// Parses one item from JSON text.
DrawItem parse_draw_item(const std::string& text);
// Parses a stroke or mark (JSON text) and appends its dabs; on failure the batch's dabs are as
// before.
void add_stroke_json(DabBatch& batch, const std::string& text, const PencilState& pen, uint64_t version);

}  // namespace plb
