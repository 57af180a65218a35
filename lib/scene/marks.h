// The strokes of a drawing step: outline strokes along visible segments (6.2) and the shading
// marks of one area (6.3.2).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "device/paper.h"
#include "model/dab.h"
#include "scene/analysis.h"
#include "scene/spec.h"
#include "scene/tone_chart.h"

namespace plb {

// A committed pencil from parameters, with another grade where `grade` is not empty.
std::shared_ptr<Pencil> make_pencil(const ParamSet& base, const std::string& grade);
// Half the tip's largest extent in cells, stretched by the slant of the method's marks.
double shading_tip_radius(const PencilState& pencil, double dpi, ShadingMethod method);
// Appends the outline strokes of the segments whose kind the step draws.
size_t outline_dabs(DabBatch& batch, const std::vector<VisibleSegment>& segments, const OutlineSpec& o,
                    const std::vector<std::shared_ptr<Pencil>>& pencils, double pressure_scale, uint32_t seed);
// Appends the shading of one area with a chart entry: entry.passes layers of the method's mark.
// Layers first_pass .. entry.passes - 1 only, when first_pass > 0 (the chart adds them one by one).
size_t shade_area_dabs(DabBatch& batch, const ShadedArea& area, const ShadingSpec& s, const ToneEntry& entry,
                       const Pencil& pencil, double pressure_scale, double tip_radius, uint32_t seed,
                       int first_pass = 0);

}  // namespace plb
