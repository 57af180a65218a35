// Polylines on the paper: Douglas-Peucker simplification, shared by the strokes as SVG and the
// scene's shadow outlines.
#pragma once
#include <vector>

#include "core/geometry.h"

namespace plb {

// How a run whose ends meet (a closed loop: its chord has no length) measures its points: by
// their distance to that end (Distance), or as lying on the chord, so that the run collapses to
// its ends (Collapse: what the scene's shadow outlines have always done; measuring them would
// change the renders).
enum class ClosedRuns { Distance, Collapse };

// Douglas-Peucker: the points within `tol` of the line through their kept neighbours go. The ends
// are always kept; fewer than 3 points are returned as they are.
std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& p, double tol, ClosedRuns closed = ClosedRuns::Distance);

}  // namespace plb
