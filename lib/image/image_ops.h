// The image-based stages applied to a committed paper, with the checks of their pencils and
// values: the first stage (3.5.3) uncalibrated and calibrated, smudging and lifting (4.4.2) and
// frottage (fig. 3.28). `intensity` holds the paper's cells (width*height: `count`) in [0, 1],
// checked after the pencils and values.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "device/paper.h"
#include "image/image_pipeline.h"
#include "image/tone_calibration.h"
#include "model/dab.h"

namespace plb {

// One pass of the first stage with the pencil's one-cell point: p = (now - i) * extra_pressure,
// where `now` is the paper's tone blurred over the grain. extra_pressure in [0, 10].
void draw_image_tone(Paper& p, const PencilState& pen, uint64_t version, const float* intensity, size_t count,
                     double extra_pressure);
// The calibrated first stage (plbDrawImage): draw_image_calibrated with its pencils checked.
ImageToneReport draw_image(Paper& p, const PencilState& pen, uint64_t version, const PencilState* dark,
                           uint64_t dark_version, const float* intensity, size_t count, const ImageToneOptions& opt);
// The second stage: a tortillon or stump along the isophotes, then (eraser not null) an eraser
// in the highlights, which reach as far as the eraser's footprint.
void smudge_image(Paper& p, const PencilState& blender, const PencilState* eraser, uint64_t version,
                  const float* intensity, size_t count, SmudgeOptions opt);
// A rubbing over the whole paper; pressure in [0, 1].
void rub_paper(Paper& p, const PencilState& pen, uint64_t version, double pressure);

}  // namespace plb
