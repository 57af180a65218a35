// Image-based pencil rendering (3.5.3, 4.4.2): the first stage draws an image's tone with a
// one-cell pencil; the second smudges it with a blender along the image's isophotes and lifts
// the highlights with the kneaded eraser. The thesis did the second stage by hand; here strokes
// are placed automatically from the image's structure.
#pragma once
#include <cstdint>
#include <vector>

#include "model/dab.h"
#include "device/paper.h"

namespace plb {

// Returns the pencil with its tip replaced by a square one cell wide at this dpi ("a pencil
// point with size equal to one pixel", 4.4.2).
PencilState one_cell_pencil(const PencilState& pencil, double dpi);

// Appends one pass of the first stage: at each cell a dab of the one-cell pencil with
// p = (now - i) * extra_pressure (clamped to [0,1]), in scan-line order, where `now` is the
// paper's tone before the pass (1 on white paper: the thesis's p = (1 - i) pa).
void image_tone_dabs(DabBatch& batch, const PencilState& one_cell, const std::vector<float>& intensity,
                     const std::vector<float>& now, int width, int height, double extra_pressure,
                     uint64_t version);

// The ranges of SmudgeOptions' spacing and length (cells).
constexpr double kMaxSmudgeSpacing = 1 << 20;  // one seed on the largest paper
constexpr double kMaxSmudgeLength = 1000;      // 40 times the default stroke

struct SmudgeOptions {
  double spacing = 6;         // cells between stroke seeds
  double length = 24;         // cells of a blender stroke (along the isophote, both ways)
  double blend_pressure = 0.3;  // blender pressure = i * this (4.4.2: p = i)
  double highlight = 0.95;    // the eraser works where its whole footprint is at least this light
  double erase_pressure = 0.6;  // eraser pressure = i * this
  int eraser_reach = 0;       // cells the eraser's footprint reaches from its centre
  uint32_t seed = 1;
};

// Appends the second stage: blender strokes along the isophotes of the (smoothed) image, then
// eraser strokes inside its highlights. eraser may be null (no lifting).
void image_smudge_dabs(DabBatch& batch, const PencilState& blender, const PencilState* eraser,
                       const std::vector<float>& intensity, int width, int height,
                       const SmudgeOptions& opt, uint64_t version);

// Appends a rubbing over the whole paper (frottage, fig. 3.28): parallel back-and-forth lines
// at 30 degrees, 2 cells apart, one dab per cell.
void rubbing_dabs(DabBatch& batch, const PencilState& pencil, int width, int height,
                  double pressure, uint64_t version);

// Checks an image's size for the pipeline (at least 2x2: one grain).
void check_image_size(int width, int height);

}  // namespace plb
