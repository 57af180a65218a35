// Measures of a drawn line (issue 22): how wide and how dark a drawing's lines are where they
// should be, and where they break or knot. The lines are given as polylines in pixels (e.g. a
// render's visible edges projected on the paper); the image is intensities in [0, 1].
#pragma once
#include <cstddef>
#include <vector>

#include "core/geometry.h"
#include "image/metrics.h"

namespace plb {

struct LineOptions {
  double step = 2;          // pixels between samples along a line
  double end_margin = 6;    // pixels left out at each end of a line (corners, where lines meet)
  double reach = 10;        // the profile runs this far to each side of the line
  double core = 2.5;        // the line's darkest point is looked for within this of the line
  double beside = 5;        // the tone beside the line: the median of the profile beyond this
  double along = 1.5;       // each profile is the mean of profiles from -along to +along
  double gap_fade = 0.5;    // a sample is part of a gap where the line's darkest tone is lighter
                            // than the line's median tone within gap_window by more than this
                            // share of the median depth (the line fades by half: not drawn there)
  double gap_window = 32;   // pixels each side along the line: the line's own tone there (its
                            // weight may follow the light; a gap is a hole, not a lighter stretch)
};

struct LineFigures {
  size_t samples = 0;
  double width = 0;        // median width at half depth, pixels
  double depth = 0;        // median depth: the tone beside (its darker side) minus the line's
  double line_tone = 0;    // median of the line's darkest tone per sample
  double longest_gap = 0;  // the longest run of samples in a gap (gap_fade), pixels
  double knot = 0;         // how much darker the darkest knots are: median line tone minus
                           // its 1st percentile
};

// Samples every polyline (points in pixels, x to the right, y down; pixel centres at i + 0.5)
// across its direction with bilinear interpolation. Lines shorter than twice end_margin are
// skipped; samples whose profile leaves the image are skipped.
LineFigures line_figures(const GreyView& img, const std::vector<std::vector<Vec2>>& lines,
                         const LineOptions& opt = {});

}  // namespace plb
