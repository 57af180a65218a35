// Line choice (issue 22): which visible segments the outline draws, as an artist chooses them.
// The lines that carry the form come first (silhouettes, boundaries, strong creases, material
// and shadow edges); a line running side by side with a line already kept, closer on the paper
// than the lead can draw them apart, is merged into it (its crowded stretch goes), and what is
// left of a chain shorter than a few line widths goes. On a simple model every line is far from
// the others and all are kept as they are.
#pragma once
#include <cstdint>
#include <vector>

#include "model/params.h"
#include "scene/analysis.h"
#include "scene/mesh.h"
#include "scene/spec.h"

namespace plb {

struct LineChoice {
  double width = 3;           // the lead's line width on the paper, cells
  double spacing = 2;         // widths between side-by-side parallel lines: closer ones merge
  double weak_spacing = 4;    // the same for weak creases (below strong_angle)
  double strong_angle = 60;   // degrees between the faces' normals that make a crease strong
  double min_chain = 4;       // widths: a connected group of lines shorter than this goes
  double min_room = 1;        // widths: a line (not a silhouette or boundary) beside a region
                              // narrower than this (see segment_room) goes
  double ink = 0.05;          // the share of a region's cells that lines inside it may cover
                              // (material edges, ...; silhouettes and boundaries are not counted)
  double parallel_angle = 25; // degrees: lines turned less than this from each other are parallel
  unsigned edges = kAllEdges; // the kinds chosen among (edge_bit mask); others pass unchanged
};

// The width of the lead's line (mm) that line choice counts with when no step names a pencil
// (else the widest line_width_cells of the steps' outline pencils): at the paper's dpi,
// kLineWidthMm * dpi / 25.4 cells (2.95 at 150 dpi).
constexpr double kLineWidthMm = 0.5;

// How much a segment carries the form: silhouettes and boundaries most, then strong creases
// (sharper first), material and shadow edges, weak creases, polygon edges last.
double line_importance(const VisibleSegment& s, const Mesh& mesh, const LineChoice& c);

// The room lines have on the paper.
struct LineRoom {
  // per segment: the room of the narrower region beside it, twice the region's cells over the
  // length of the visible lines around it (a strip's width; half a square's side); huge for
  // shadow outlines and edges of no region
  std::vector<double> room;
  std::vector<int> inner;     // per segment: the region both its faces are in, else -1
  std::vector<double> cells;  // per region: its cells on the paper
  // per segment: a silhouette inside the figure (a fold: the model on both sides of it), which
  // ranks below the figure's outline and counts in its region's ink
  std::vector<uint8_t> fold;
};
LineRoom segment_room(const std::vector<VisibleSegment>& segments, const Mesh& mesh, const SceneAnalysis& an);

// The segments to draw, in their original order: each segment whole, or the parts of it that are
// not crowded by a more important line (ends' lightness interpolated), tiny groups dropped, and
// with `room` (segment_room) the lines beside too narrow regions dropped and the lines inside a
// region kept, most important first, while they cover at most `ink` of its cells.
std::vector<VisibleSegment> choose_lines(const std::vector<VisibleSegment>& segments, const Mesh& mesh,
                                         const LineChoice& c, const LineRoom* room = nullptr);

// choose_lines of the analysis' segments among the kinds the scene's steps draw, with lines as
// wide as the widest the steps' outline pencils draw (kLineWidthMm without one) at the paper's
// dpi ("dpi" of the paper's parameters) and the room of segment_room; the segments unchanged
// when no step draws an outline. When nothing is dropped or cut, the result equals the
// analysis' segments (the same strokes, the same seeds).
std::vector<VisibleSegment> choose_scene_lines(const SceneAnalysis& an, const Mesh& mesh, const SceneSpec& scene,
                                               const ParamSet& paper);

}  // namespace plb
