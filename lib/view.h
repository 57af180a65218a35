// Camera and light of a 3D scene (6.1.1): perspective or orthographic, explicit or framed
// automatically around the model; a directional light with ambient.
#pragma once
#include <algorithm>
#include <string>

#include "mesh.h"

namespace plb {

struct CameraSpec {
  bool perspective = true;
  bool automatic = true;          // frame the whole model from azimuth and elevation
  double azimuth = 35, elevation = 25;  // degrees; azimuth 0 looks along -z, 90 along -x
  double fov = 30;                // vertical field of view (degrees), perspective
  double margin = 0.06;           // fraction of the paper left free on each side (automatic)
  Vec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};  // explicit camera
  double ortho_height = 0;        // explicit orthographic: world height of the paper (0 = auto)
};

struct LightSpec {
  bool relative_to_camera = true;  // azimuth/elevation in the camera's frame (else world)
  double azimuth = -40, elevation = 45;  // where the light comes from (degrees)
  bool explicit_direction = false;
  Vec3 direction{0, 1, 0};  // towards the light, when explicit
  double ambient = 0.25, diffuse = 0.75, specular = 0, shininess = 10;
  bool shadows = true;
};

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

// Returns the aspect (width / height) the automatic camera would like for the model, in
// [0.5, 2]: the shape of its projection.
double preferred_aspect(const CameraSpec& cam, const Mesh& mesh);
// Resolves the camera for a paper of width x height cells. Throws PLB_ERROR_OUT_OF_RANGE for a
// degenerate explicit camera (eye on the target, up along the view).
View make_view(const CameraSpec& cam, const Mesh& mesh, int width, int height);
// An orthographic view along -light covering the model: the shadow map's view.
View light_view(Vec3 to_light, const Mesh& mesh, int side);
// The unit vector towards the light in world coordinates.
Vec3 light_direction(const LightSpec& light, const View& view);

}  // namespace plb
