#include "scene/camera.h"

#include <algorithm>

#include "core/errors.h"
#include "core/geometry.h"
#include "core/number_text.h"

namespace plb {

namespace {
double rad(double deg) { return deg * kPi / 180; }

Vec3 centre(const Mesh& m) { return (m.lo + m.hi) * 0.5; }
double radius(const Mesh& m) { return std::max(0.5 * length(m.hi - m.lo), 1e-30); }

// Direction from the target towards the eye for an azimuth and elevation (y is up).
Vec3 orbit(double az, double el) {
  return {std::cos(rad(el)) * std::sin(rad(az)), std::sin(rad(el)), std::cos(rad(el)) * std::cos(rad(az))};
}

void basis(View& v, Vec3 forward, Vec3 up) {
  v.forward = normalized(forward);
  Vec3 r = cross(v.forward, up);
  if (length(r) < 1e-9 * length(up)) r = cross(v.forward, std::fabs(v.forward.z) < 0.9 ? Vec3{0, 0, -1} : Vec3{1, 0, 0});
  v.right = normalized(r);
  v.up = cross(v.right, v.forward);
}

// The extent of the model's vertices in window coordinates (divided by depth in perspective).
void window_extent(const View& v, const Mesh& m, double& umin, double& umax, double& vmin, double& vmax) {
  umin = vmin = 1e300;
  umax = vmax = -1e300;
  for (const Triangle& t : m.triangles)
    for (int i : t.v) {
      const Vec3 r = m.positions[size_t(i)] - v.eye;
      double d = dot(r, v.forward), u = dot(r, v.right), w = dot(r, v.up);
      if (v.perspective) {
        if (d < v.near_depth) continue;
        u /= d, w /= d;
      }
      umin = std::min(umin, u), umax = std::max(umax, u);
      vmin = std::min(vmin, w), vmax = std::max(vmax, w);
    }
  if (umin > umax) umin = -1, umax = 1, vmin = -1, vmax = 1;
}

// Sets the window to the extent grown to the paper's aspect, with a margin on each side.
void fit_window(View& v, double umin, double umax, double vmin, double vmax, double margin) {
  double wu = std::max(umax - umin, 1e-12), wv = std::max(vmax - vmin, 1e-12);
  const double aspect = double(v.width) / double(v.height);
  if (wu / wv < aspect) wu = wv * aspect;
  else wv = wu / aspect;
  const double grow = 1 / std::max(1 - 2 * margin, 0.05);
  const double cu = 0.5 * (umin + umax), cv = 0.5 * (vmin + vmax);
  v.u0 = cu - 0.5 * wu * grow, v.u1 = cu + 0.5 * wu * grow;
  v.v0 = cv - 0.5 * wv * grow, v.v1 = cv + 0.5 * wv * grow;
}

View orbit_view(const CameraSpec& cam, const Mesh& mesh, int width, int height) {
  View v;
  v.width = width, v.height = height;
  v.perspective = cam.perspective;
  const double R = radius(mesh);
  v.depth_scale = 2 * R;
  const Vec3 dir = orbit(cam.azimuth, cam.elevation);
  const double dist = cam.perspective ? R / std::sin(rad(std::clamp(cam.fov, 1.0, 170.0)) / 2) * 1.05 : 3 * R;
  v.eye = centre(mesh) + dir * dist;
  basis(v, dir * -1.0, {0, 1, 0});
  v.near_depth = cam.perspective ? 1e-3 * R : 0;
  double a, b, c, d;
  window_extent(v, mesh, a, b, c, d);
  fit_window(v, a, b, c, d, cam.margin);
  return v;
}
}  // namespace

double preferred_aspect(const CameraSpec& cam, const Mesh& mesh) {
  if (!cam.automatic) return 1.0;
  View v = orbit_view(cam, mesh, 1000, 1000);
  double a, b, c, d;
  window_extent(v, mesh, a, b, c, d);
  return std::clamp((b - a) / std::max(d - c, 1e-12), 0.5, 2.0);
}

View make_view(const CameraSpec& cam, const Mesh& mesh, int width, int height) {
  if (width < 1 || height < 1) fail(PLB_ERROR_OUT_OF_RANGE, "the view needs a paper of at least 1x1 cells");
  if (!std::isfinite(cam.azimuth) || !std::isfinite(cam.elevation) || !(cam.fov > 0 && cam.fov < 180) ||
      !(cam.margin >= 0 && cam.margin < 0.45))
    fail(PLB_ERROR_OUT_OF_RANGE, "camera: azimuth and elevation must be finite, fov in (0, 180), margin in [0, 0.45)");
  if (cam.automatic) return orbit_view(cam, mesh, width, height);
  View v;
  v.width = width, v.height = height;
  v.perspective = cam.perspective;
  v.depth_scale = 2 * radius(mesh);
  const Vec3 f = cam.target - cam.eye;
  for (double c : {cam.eye.x, cam.eye.y, cam.eye.z, cam.target.x, cam.target.y, cam.target.z, cam.up.x, cam.up.y, cam.up.z})
    if (!std::isfinite(c)) fail(PLB_ERROR_OUT_OF_RANGE, "camera: eye, target and up must be finite");
  if (!(length(f) > 0)) fail(PLB_ERROR_OUT_OF_RANGE, "camera: the eye is on the target");
  if (!(length(cross(normalized(f), normalized(cam.up))) > 1e-6))
    fail(PLB_ERROR_OUT_OF_RANGE, "camera: up must not be parallel to the view direction (or zero)");
  v.eye = cam.eye;
  basis(v, f, cam.up);
  const double aspect = double(width) / double(height);
  if (cam.perspective) {
    v.near_depth = 1e-3 * radius(mesh);
    const double t = std::tan(rad(cam.fov) / 2);
    v.u0 = -t * aspect, v.u1 = t * aspect, v.v0 = -t, v.v1 = t;
  } else {
    v.near_depth = 0;
    if (cam.ortho_height > 0) {
      // the paper's height against the model's size: below 1e-6 of it the model's coordinates
      // on the paper pass 1e6 cells per unit of the view, past what the float screen
      // coordinates resolve (at 1e-30 they reached 1e32)
      const double R = radius(mesh);
      if (cam.ortho_height < 1e-6 * R)
        fail(PLB_ERROR_OUT_OF_RANGE, "camera.height " + number_text(cam.ortho_height) +
                                         " is below 1e-6 of the model's radius (" + number_text(R) +
                                         "): the view would magnify it past what the renderer resolves");
      const double h = cam.ortho_height / 2;
      v.u0 = -h * aspect, v.u1 = h * aspect, v.v0 = -h, v.v1 = h;
    } else {
      double a, b, c, d;
      window_extent(v, mesh, a, b, c, d);
      fit_window(v, a, b, c, d, cam.margin);
    }
  }
  return v;
}

View light_view(Vec3 to_light, const Mesh& mesh, int side) {
  View v;
  v.width = v.height = side;
  v.perspective = false;
  const double R = radius(mesh);
  v.depth_scale = 2 * R;
  v.eye = centre(mesh) + normalized(to_light) * (3 * R);
  basis(v, to_light * -1.0, {0, 1, 0});
  v.near_depth = 0;
  double a, b, c, d;
  window_extent(v, mesh, a, b, c, d);
  fit_window(v, a, b, c, d, 0.01);
  return v;
}

Vec3 light_direction(const LightSpec& l, const View& view) {
  if (l.explicit_direction) {
    if (!(length(l.direction) > 0) || !std::isfinite(length(l.direction)))
      fail(PLB_ERROR_OUT_OF_RANGE, "light: direction must be a finite nonzero vector");
    return normalized(l.direction);
  }
  const Vec3 o = orbit(l.azimuth, l.elevation);  // x right, y up, z towards the viewer
  if (!l.relative_to_camera) return o;
  return normalized(view.right * o.x + view.up * o.y + view.forward * -o.z);
}

}  // namespace plb
