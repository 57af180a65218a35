// Polylines on the paper: Douglas-Peucker simplification, shared by the strokes as SVG and the
// scene's shadow outlines.
#pragma once
#include <vector>

#include "core/geometry.h"

namespace plb {

// Douglas-Peucker: the points within `tol` of the line through their kept neighbours go (of a
// closed run, whose ends meet, the distance to that end). The ends are always kept; fewer than 3
// points are returned as they are.
std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& p, double tol);

}  // namespace plb
