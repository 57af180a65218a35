// The host reference of cl/raster.cl in double precision.
#include <algorithm>
#include <cmath>

#include "device/reference/reference_device.h"
#include "model/model_host.h"  // PLB_REAL = double for cl/triangle.h
#include "cl/triangle.h"

namespace plb {

namespace {

void raster_host(const ScreenTriangles& t, bool perspective, DepthBuffer& out) {
  const int w = out.width, h = out.height;
  out.depth.assign(size_t(w) * size_t(h), kFarDepth);
  out.face.assign(size_t(w) * size_t(h), -1);
  std::vector<double> best(size_t(w) * size_t(h), double(kFarDepth));
  for (size_t i = 0; i < t.size(); ++i) {
    const float* v = &t.xyz[PLB_TRIANGLE_FLOATS * i];
    const double x0 = v[0], y0 = v[1], x1 = v[3], y1 = v[4], x2 = v[6], y2 = v[7];
    // the box, clamped to the paper before any cast (coordinates may be huge or not finite: an
    // orthographic camera of height 1e-30 puts them near 1e32)
    const int bx0 = clamp_to_int(std::floor(std::min({x0, x1, x2}) - 0.5), 0, w);
    const int by0 = clamp_to_int(std::floor(std::min({y0, y1, y2}) - 0.5), 0, h);
    const int bx1 = clamp_to_int(std::ceil(std::max({x0, x1, x2})), -1, w - 1);
    const int by1 = clamp_to_int(std::ceil(std::max({y0, y1, y2})), -1, h - 1);
    for (int y = by0; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x) {
        double d;
        if (!plb_triangle_depth(x0, y0, v[2], x1, y1, v[5], x2, y2, v[8], x + 0.5, y + 0.5, perspective, &d))
          continue;
        const size_t c = size_t(y) * size_t(w) + size_t(x);
        const int f = t.face[i];
        if (d < best[c] || (d == best[c] && f < out.face[c])) {
          best[c] = d;
          out.face[c] = f;
        }
      }
  }
  for (size_t c = 0; c < best.size(); ++c) out.depth[c] = float(std::min(best[c], double(kFarDepth)));
}

// plb_edge_visible.
std::vector<uint8_t> edge_visibility_host(const VisibilityInput& in, const DepthBuffer& buf) {
  const int w = buf.width, h = buf.height;
  const size_t ns = in.samples.size() / 3;
  std::vector<uint8_t> out(ns, 0);
  for (size_t i = 0; i < ns; ++i) {
    const double x = in.samples[3 * i], y = in.samples[3 * i + 1], d = in.samples[3 * i + 2];
    if (!(x >= 0 && y >= 0 && x < w && y < h)) continue;  // before the cast (x may be huge or NaN)
    const int ix = int(std::floor(x)), iy = int(std::floor(y));
    double lo = kFarDepth, hi = -double(kFarDepth);
    int surfaces = 0;
    bool own = false;
    const int e = in.sample_edge[i], f0 = in.edge_faces[2 * size_t(e)], f1 = in.edge_faces[2 * size_t(e) + 1];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = ix + dx, cy = iy + dy;
        if (cx < 0 || cy < 0 || cx >= w || cy >= h) continue;
        const size_t c = size_t(cy) * size_t(w) + size_t(cx);
        const double v = buf.depth[c];
        const int f = buf.face[c];
        if (f >= 0 && (f == f0 || f == f1)) own = true;
        if (v < kFarDepth) lo = std::min(lo, v), hi = std::max(hi, v), ++surfaces;
      }
    out[i] = uint8_t(own || surfaces == 0 || d <= hi + in.edge_tol + (hi - lo));
  }
  return out;
}

// plb_shadow over a mask that already holds kLit and kEmpty.
void shadow_host(const VisibilityInput& in, const DepthBuffer& buf, std::vector<uint8_t>& shadow) {
  DepthBuffer smap;
  smap.width = in.light.width, smap.height = in.light.height;
  raster_host(in.light_tris, false, smap);
  const std::vector<float> p = shadow_params(in);
  const double texel = p[PLB_SP_TEXEL];
  const int w = buf.width, h = buf.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * size_t(w) + size_t(x);
      const int f = buf.face[c];
      if (f < 0) continue;
      const Vec3 P = in.view.unproject(x + 0.5, y + 0.5, buf.depth[c]);
      Vec3 n{in.normals[3 * size_t(f)], in.normals[3 * size_t(f) + 1], in.normals[3 * size_t(f) + 2]};
      if (dot(n, in.view.perspective ? in.view.eye - P : in.view.forward * -1.0) < 0) n = n * -1.0;
      const double nl = dot(n, in.to_light);
      if (nl <= 0) {
        shadow[c] = kFacingAway;
        continue;
      }
      const Vec3 q = P - in.light.eye;
      const double sx = (dot(q, in.light.right) - in.light.u0) / (in.light.u1 - in.light.u0) * smap.width;
      const double sy = (in.light.v1 - dot(q, in.light.up)) / (in.light.v1 - in.light.v0) * smap.height;
      if (!(sx >= 0 && sy >= 0 && sx < smap.width && sy < smap.height)) continue;  // before the cast
      const int ix = int(std::floor(sx)), iy = int(std::floor(sy));
      const double slope = std::sqrt(std::max(1 - nl * nl, 0.0)) / std::max(nl, 0.1);
      const double bias = in.shadow_bias + texel * (1.5 + 1.5 * slope);
      if (dot(q, in.light.forward) > smap.depth[size_t(iy) * size_t(smap.width) + size_t(ix)] + bias) shadow[c] = kCastShadow;
    }
}

}  // namespace

VisibilityResult compute_visibility_host(const VisibilityInput& in) {
  VisibilityResult r;
  r.buf.width = in.view.width, r.buf.height = in.view.height;
  raster_host(in.tris, in.view.perspective, r.buf);
  r.sample_visible = edge_visibility_host(in, r.buf);
  r.shadow = unshadowed_mask(r.buf);
  if (in.shadows) shadow_host(in, r.buf, r.shadow);
  return r;
}

}  // namespace plb
