// The strokes of a drawing step: outline strokes along visible segments (6.2) and the shading
// marks of one area (6.3.2).
#pragma once
#include <cstdint>
#include <functional>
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
// A chain of visible segments that meet end to end (within 3 cells, turning by less than 60
// degrees, or any turn between silhouette segments): one stroke along the chain.
struct OutlineChain {
  std::vector<Vec2> points;     // along the chain, slightly simplified
  std::vector<double> light;    // lightness at each point (accented outlines)
  size_t segments = 0;          // the segments it joins
  size_t first = 0;             // index of its first segment (seeds)
  EdgeKind kind = EdgeKind::Boundary;  // the kind of edge along most of its length
};
// Chains the segments whose kind is in `edges` (edge_bit mask).
std::vector<OutlineChain> outline_chains(const std::vector<VisibleSegment>& segments, unsigned edges);
// Appends the outline strokes of the segments whose kind the step draws: one stroke per chain
// (sketchy: sketch_strokes per chain).
size_t outline_dabs(DabBatch& batch, const std::vector<VisibleSegment>& segments, const OutlineSpec& o,
                    const std::vector<std::shared_ptr<Pencil>>& pencils, double pressure_scale, double dpi,
                    uint32_t seed);
// The width in cells of the line a pencil's sharpened point draws (line_width_mm of its grade,
// times its point_size), and how much wider an accented line is where the light is low (dark =
// 1 - lightness in [0, 1]): from 0.75 times (lit) to 1.5 times (dark).
double line_width_cells(const PencilState& s, double dpi);
inline double accent_width_scale(double dark) { return 0.75 + 0.75 * dark; }

// The strokes an outline draws along each chain: a sketch's sketch_strokes; every other method
// goes over its line twice (each pass with its own wobble and pressure noise): twice the lead
// per cell, enough that the paper's tooth no longer breaks the line (docs/model.md, Lines).
int outline_passes(const OutlineSpec& o);

// Whether outline_dabs draws a chain with lines of this width (cells): a chain shorter than two
// widths would be a dot, not a line, and a cast shadow's outline shorter than fifteen is the rim
// of an island of a few cells of shadow (the shadow map's own speckle on a curved surface);
// drawn, both are dark specks.
bool outline_chain_drawn(const OutlineChain& c, double line_width);

// The lines a drawing lays: the edges an outline step draws and its line's width in cells.
struct LineSpec {
  unsigned edges = 0;
  double width = 0;
  bool accented = false;
};
// The cells those lines cover (1), a band along every visible segment of each line's kinds, as
// wide as its line and half a cell more on each side, on a paper of width x height cells.
// Shading leaves these cells to the lines: in this model lead laid over lead takes little (the
// saturation of 3.4.4), so shading under or over a line would leave it no darker than the tone
// beside it (docs/model.md, "Lines").
std::vector<uint8_t> line_band(const std::vector<VisibleSegment>& segments, const std::vector<LineSpec>& lines,
                               int width, int height);
// The shading's spacings are lengths on the paper, given in cells of kSpacingDpi (0.2 mm): on a
// paper of `dpi` they lie spacing * dpi / kSpacingDpi cells apart (dabs never closer than the
// strokes' 0.05 cells), as the lead's width does, so a square of paper takes as many dabs at
// every resolution and the drawing keeps its tones (at 2000 dpi, with spacings in cells, every
// cell took 250 times the dabs of 127 dpi; at 10 dpi the strokes lay 12 lead widths apart and
// the darkest tone a chart reached was 0.965).
constexpr double kSpacingDpi = 127;
double spacing_cells(double spacing, double dpi);
// Appends the shading of one area with a chart entry: entry.passes layers of the method's mark.
// Layers first_pass .. entry.passes - 1 only, when first_pass > 0 (the chart adds them one by one).
// With `cell_pressure` (aligned with the area's mask), each dab's pressure is scaled by the
// value of the cell under it: the tone follows a smooth region's lighting.
size_t shade_area_dabs(DabBatch& batch, const ShadedArea& area, const ShadingSpec& s, const ToneEntry& entry,
                       const Pencil& pencil, double pressure_scale, double tip_radius, double dpi, uint32_t seed,
                       int first_pass = 0, const std::vector<float>* cell_pressure = nullptr);
// The pressure scale per cell of a smooth area (empty for a flat one) laid with `entry` (the
// layer its darkest cell needs): a cell whose tone should be t on paper of tone `now` needs
// the transmittance t / now; the scale is read off what the chart measured of the entry at
// lower pressures (entry.scaled_av), interpolated in log transmittance. Cells outside the mask
// take the nearest cell's value (dabs at the mask's rim).
std::vector<float> tone_pressure(const ShadedArea& area, const ToneEntry& entry, double white, double now,
                                 const std::function<double(double)>& tone_of_lighting);

}  // namespace plb
