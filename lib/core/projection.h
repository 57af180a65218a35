// A resolved camera projection: world points to paper cells and depths, and back. Shared by
// the 3D front end, which makes it, and the devices' visibility, which rasterises with it.
#pragma once
#include <algorithm>

#include "core/geometry.h"

namespace plb {

// A resolved view: a world point maps to paper cells (x right, y down) and a depth.
struct View {
  int width = 0, height = 0;
  bool perspective = true;
  Vec3 eye, right, up, forward;
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // window in the image plane (tangent units, or world)
  double near_depth = 0;                   // faces are clipped at this depth
  double depth_scale = 1;                  // the model's size, for tolerances
  // Window coordinates of a view-space point (perspective divides by the depth d).
  void to_cells(double u, double v, double& x, double& y) const {
    x = (u - u0) / (u1 - u0) * width;
    y = (v1 - v) / (v1 - v0) * height;
  }
  // Projects a world point: cells and depth along the view axis. False behind the near plane.
  bool project(Vec3 p, double& x, double& y, double& d) const {
    const Vec3 r = p - eye;
    d = dot(r, forward);
    double u = dot(r, right), v = dot(r, up);
    if (perspective) {
      if (d < near_depth) {
        x = y = 0;
        return false;
      }
      u /= d, v /= d;
    }
    to_cells(u, v, x, y);
    return d >= near_depth;
  }
  // As project, for a point known to be at or beyond the near plane (clipped vertices that
  // rounding put a hair in front of it are projected at the near plane).
  void project_clipped(Vec3 p, double& x, double& y, double& d) const {
    const Vec3 r = p - eye;
    d = std::max(dot(r, forward), near_depth);
    double u = dot(r, right), v = dot(r, up);
    if (perspective) u /= d, v /= d;
    to_cells(u, v, x, y);
  }
  // The world point seen at cell position (x, y) at depth d.
  Vec3 unproject(double x, double y, double d) const {
    const double u = u0 + x / width * (u1 - u0), v = v1 - y / height * (v1 - v0);
    if (perspective) return eye + (forward + right * u + up * v) * d;
    return eye + forward * d + right * u + up * v;
  }
  // Unit vector from a world point towards the viewer.
  Vec3 to_viewer(Vec3 p) const { return perspective ? normalized(eye - p) : forward * -1.0; }
};

}  // namespace plb
