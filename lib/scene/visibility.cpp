#include "scene/visibility.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "device/opencl/opencl_device.h"

namespace plb {

namespace {

constexpr int kTile = 16;  // cl/raster.cl's PLB_TILE

// Sutherland-Hodgman against depth >= near in view space.
std::vector<Vec3> clip_near(const std::array<Vec3, 3>& p, const View& v) {
  std::vector<Vec3> out;
  for (int i = 0; i < 3; ++i) {
    const Vec3 &a = p[size_t(i)], &b = p[size_t((i + 1) % 3)];
    const double da = dot(a - v.eye, v.forward) - v.near_depth, db = dot(b - v.eye, v.forward) - v.near_depth;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

struct Tiles {
  int tiles_x = 0, tiles_y = 0;
  std::vector<int32_t> start, tris;
};

// Lists, for each 16x16 tile, the triangles whose bounding box meets it (in triangle order).
Tiles bin(const ScreenTriangles& t, int width, int height) {
  Tiles b;
  b.tiles_x = (width + kTile - 1) / kTile;
  b.tiles_y = (height + kTile - 1) / kTile;
  const size_t nt = size_t(b.tiles_x) * size_t(b.tiles_y);
  std::vector<int32_t> count(nt + 1, 0);
  auto range = [&](size_t i, int& x0, int& x1, int& y0, int& y1) {
    const float* v = &t.xyz[9 * i];
    const double lx = std::min({v[0], v[3], v[6]}), hx = std::max({v[0], v[3], v[6]});
    const double ly = std::min({v[1], v[4], v[7]}), hy = std::max({v[1], v[4], v[7]});
    if (hx < 0 || hy < 0 || lx >= width || ly >= height) return false;
    x0 = int(std::max(0.0, lx)) / kTile, x1 = std::min(int(std::min(hx, double(width - 1))) / kTile, b.tiles_x - 1);
    y0 = int(std::max(0.0, ly)) / kTile, y1 = std::min(int(std::min(hy, double(height - 1))) / kTile, b.tiles_y - 1);
    return true;
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      b.start.assign(nt + 1, 0);
      for (size_t i = 0; i < nt; ++i) b.start[i + 1] = b.start[i] + count[i];
      b.tris.assign(size_t(b.start[nt]), 0);
      std::fill(count.begin(), count.end(), 0);
    }
    for (size_t i = 0; i < t.size(); ++i) {
      int x0, x1, y0, y1;
      if (!range(i, x0, x1, y0, y1)) continue;
      for (int ty = y0; ty <= y1; ++ty)
        for (int tx = x0; tx <= x1; ++tx) {
          const size_t k = size_t(ty) * size_t(b.tiles_x) + size_t(tx);
          if (pass == 1) b.tris[size_t(b.start[k] + count[k])] = int32_t(i);
          ++count[k];
        }
    }
    if (pass == 0) {
      double total = 0;
      for (size_t i = 0; i < nt; ++i) total += count[i];
      if (total > 2e9) fail(PLB_ERROR_OUT_OF_MEMORY, "the model's triangles cover too many tiles to rasterise");
    }
  }
  return b;
}

void raster_host(const ScreenTriangles& t, bool perspective, DepthBuffer& out) {
  const int w = out.width, h = out.height;
  out.depth.assign(size_t(w) * size_t(h), kFarDepth);
  out.face.assign(size_t(w) * size_t(h), -1);
  std::vector<double> best(size_t(w) * size_t(h), double(kFarDepth));
  for (size_t i = 0; i < t.size(); ++i) {
    const float* v = &t.xyz[9 * i];
    const double x0 = v[0], y0 = v[1], x1 = v[3], y1 = v[4], x2 = v[6], y2 = v[7];
    const int bx0 = int(std::max(0.0, std::floor(std::min({x0, x1, x2}) - 0.5)));
    const int by0 = int(std::max(0.0, std::floor(std::min({y0, y1, y2}) - 0.5)));
    const int bx1 = int(std::min(double(w - 1), std::ceil(std::max({x0, x1, x2}))));
    const int by1 = int(std::min(double(h - 1), std::ceil(std::max({y0, y1, y2}))));
    for (int y = by0; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = (x2 - x1) * (py - y1) - (y2 - y1) * (px - x1);
        const double w1 = (x0 - x2) * (py - y2) - (y0 - y2) * (px - x2);
        const double w2 = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0);
        const double area = w0 + w1 + w2;
        if (area == 0) continue;
        const double l0 = w0 / area, l1 = w1 / area, l2 = w2 / area;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * v[2] + l1 * v[5] + l2 * v[8];
        const double d = perspective ? 1 / z : z;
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

// The 37 numbers of plb_shadow's p: camera, light view, direction to the light, biases.
std::vector<float> shadow_params(const VisibilityInput& in) {
  std::vector<float> p;
  for (const View* v : {&in.view, &in.light}) {
    for (Vec3 q : {v->eye, v->right, v->up, v->forward}) p.insert(p.end(), {float(q.x), float(q.y), float(q.z)});
    p.insert(p.end(), {float(v->u0), float(v->u1), float(v->v0), float(v->v1)});
  }
  p.insert(p.end(), {float(in.to_light.x), float(in.to_light.y), float(in.to_light.z), in.shadow_bias,
                     float((in.light.u1 - in.light.u0) / in.light.width)});
  return p;
}

}  // namespace

ScreenTriangles project_triangles(const Mesh& mesh, const View& view) {
  ScreenTriangles out;
  for (const Triangle& t : mesh.triangles) {
    std::array<Vec3, 3> p{mesh.positions[size_t(t.v[0])], mesh.positions[size_t(t.v[1])], mesh.positions[size_t(t.v[2])]};
    std::vector<Vec3> poly = clip_near(p, view);
    if (poly.size() < 3) continue;
    std::vector<float> q;
    for (const Vec3& w : poly) {
      double x, y, d;
      view.project_clipped(w, x, y, d);
      q.insert(q.end(), {float(x), float(y), float(view.perspective ? 1 / d : d)});
    }
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      out.xyz.insert(out.xyz.end(), q.begin(), q.begin() + 3);
      out.xyz.insert(out.xyz.end(), q.begin() + long(3 * k), q.begin() + long(3 * k + 6));
      out.face.push_back(t.face);
    }
  }
  for (float c : out.xyz)
    if (!std::isfinite(c)) fail(PLB_ERROR_OUT_OF_RANGE, "the model projects to coordinates beyond float range");
  return out;
}

VisibilityResult compute_visibility_host(const VisibilityInput& in) {
  VisibilityResult r;
  r.buf.width = in.view.width, r.buf.height = in.view.height;
  raster_host(in.tris, in.view.perspective, r.buf);
  const int w = r.buf.width, h = r.buf.height;
  const size_t ns = in.samples.size() / 3;
  r.sample_visible.assign(ns, 0);
  for (size_t i = 0; i < ns; ++i) {
    const double x = in.samples[3 * i], y = in.samples[3 * i + 1], d = in.samples[3 * i + 2];
    const int ix = int(std::floor(x)), iy = int(std::floor(y));
    if (!(x >= 0 && y >= 0 && ix < w && iy < h)) continue;
    double lo = kFarDepth, hi = -double(kFarDepth);
    int surfaces = 0;
    bool own = false;
    const int e = in.sample_edge[i], f0 = in.edge_faces[2 * size_t(e)], f1 = in.edge_faces[2 * size_t(e) + 1];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = ix + dx, cy = iy + dy;
        if (cx < 0 || cy < 0 || cx >= w || cy >= h) continue;
        const size_t c = size_t(cy) * size_t(w) + size_t(cx);
        const double v = r.buf.depth[c];
        const int f = r.buf.face[c];
        if (f >= 0 && (f == f0 || f == f1)) own = true;
        if (v < kFarDepth) lo = std::min(lo, v), hi = std::max(hi, v), ++surfaces;
      }
    r.sample_visible[i] = uint8_t(own || surfaces == 0 || d <= hi + in.edge_tol + (hi - lo));
  }
  r.shadow.assign(size_t(w) * size_t(h), kLit);
  for (size_t c = 0; c < r.shadow.size(); ++c)
    if (r.buf.face[c] < 0) r.shadow[c] = kEmpty;
  if (!in.shadows) return r;
  DepthBuffer smap;
  smap.width = in.light.width, smap.height = in.light.height;
  raster_host(in.light_tris, false, smap);
  const std::vector<float> p = shadow_params(in);
  const double texel = p[36];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t c = size_t(y) * size_t(w) + size_t(x);
      const int f = r.buf.face[c];
      if (f < 0) continue;
      const Vec3 P = in.view.unproject(x + 0.5, y + 0.5, r.buf.depth[c]);
      Vec3 n{in.normals[3 * size_t(f)], in.normals[3 * size_t(f) + 1], in.normals[3 * size_t(f) + 2]};
      if (dot(n, in.view.perspective ? in.view.eye - P : in.view.forward * -1.0) < 0) n = n * -1.0;
      const double nl = dot(n, in.to_light);
      if (nl <= 0) {
        r.shadow[c] = kFacingAway;
        continue;
      }
      const Vec3 q = P - in.light.eye;
      const double sx = (dot(q, in.light.right) - in.light.u0) / (in.light.u1 - in.light.u0) * smap.width;
      const double sy = (in.light.v1 - dot(q, in.light.up)) / (in.light.v1 - in.light.v0) * smap.height;
      const int ix = int(std::floor(sx)), iy = int(std::floor(sy));
      if (ix < 0 || iy < 0 || ix >= smap.width || iy >= smap.height) continue;
      const double slope = std::sqrt(std::max(1 - nl * nl, 0.0)) / std::max(nl, 0.1);
      const double bias = in.shadow_bias + texel * (1.5 + 1.5 * slope);
      if (dot(q, in.light.forward) > smap.depth[size_t(iy) * size_t(smap.width) + size_t(ix)] + bias) r.shadow[c] = kCastShadow;
    }
  return r;
}

VisibilityResult compute_visibility(const Device& device, const VisibilityInput& in) {
  if (device.is_reference()) return compute_visibility_host(in);
  ClContext& ctx = *device.cl();
  std::lock_guard<std::mutex> g(ctx.lock());
  const std::string defines = "#define PLB_RASTER 1";
  VisibilityResult r;
  const int w = in.view.width, h = in.view.height;
  r.buf.width = w, r.buf.height = h;
  const size_t cells = size_t(w) * size_t(h);
  auto upload = [&](const void* data, size_t bytes) {
    ClBuffer b(ctx, std::max<size_t>(bytes, 4), CL_MEM_READ_ONLY);
    if (bytes) cl_check(clEnqueueWriteBuffer(ctx.queue, b.get(), CL_FALSE, 0, bytes, data, 0, nullptr, nullptr), "upload");
    return b;
  };
  // Rasterises triangles into depth/face buffers on the device; returns them.
  auto raster = [&](const ScreenTriangles& t, const View& v, ClBuffer& depth, ClBuffer& face) {
    const Tiles tiles = bin(t, v.width, v.height);
    ClBuffer bt = upload(t.xyz.data(), t.xyz.size() * 4), bf = upload(t.face.data(), t.face.size() * 4);
    ClBuffer bs = upload(tiles.start.data(), tiles.start.size() * 4), bl = upload(tiles.tris.data(), tiles.tris.size() * 4);
    const size_t n = size_t(v.width) * size_t(v.height);
    depth = ClBuffer(ctx, n * 4);
    face = ClBuffer(ctx, n * 4);
    cl_kernel k = ctx.kernel(defines, "plb_raster");
    cl_uint a = 0;
    for (const ClBuffer* b : {&bt, &bf, &bs, &bl}) set_arg(k, a++, *b);
    set_arg(k, a++, cl_int(v.width));
    set_arg(k, a++, cl_int(v.height));
    set_arg(k, a++, cl_int(tiles.tiles_x));
    set_arg(k, a++, cl_int(v.perspective ? 1 : 0));
    set_arg(k, a++, depth);
    set_arg(k, a++, face);
    const size_t local[2] = {8, 8};
    const size_t global[2] = {size_t((v.width + 7) / 8 * 8), size_t((v.height + 7) / 8 * 8)};
    cl_check(clEnqueueNDRangeKernel(ctx.queue, k, 2, nullptr, global, local, 0, nullptr, nullptr), "enqueue plb_raster");
    cl_check(clFinish(ctx.queue), "plb_raster");  // the uploads above are released on return
  };
  ClBuffer depth, face;
  raster(in.tris, in.view, depth, face);
  r.buf.depth.resize(cells);
  r.buf.face.resize(cells);
  cl_check(clEnqueueReadBuffer(ctx.queue, depth.get(), CL_FALSE, 0, cells * 4, r.buf.depth.data(), 0, nullptr, nullptr), "read depth");
  cl_check(clEnqueueReadBuffer(ctx.queue, face.get(), CL_FALSE, 0, cells * 4, r.buf.face.data(), 0, nullptr, nullptr), "read faces");
  const size_t ns = in.samples.size() / 3;
  r.sample_visible.assign(ns, 0);
  if (ns) {
    if (in.sample_edge.size() != ns) fail(PLB_ERROR_INVALID_ARGUMENT, "every edge sample needs its edge");
    ClBuffer bs = upload(in.samples.data(), in.samples.size() * 4);
    ClBuffer be = upload(in.sample_edge.data(), ns * 4), bf = upload(in.edge_faces.data(), in.edge_faces.size() * 4);
    ClBuffer out(ctx, ns);
    cl_kernel k = ctx.kernel(defines, "plb_edge_visible");
    cl_uint a = 0;
    set_arg(k, a++, bs);
    set_arg(k, a++, be);
    set_arg(k, a++, bf);
    set_arg(k, a++, cl_int(ns));
    set_arg(k, a++, depth);
    set_arg(k, a++, face);
    set_arg(k, a++, cl_int(w));
    set_arg(k, a++, cl_int(h));
    set_arg(k, a++, in.edge_tol);
    set_arg(k, a++, out);
    const size_t local = 64, global = (ns + 63) / 64 * 64;
    cl_check(clEnqueueNDRangeKernel(ctx.queue, k, 1, nullptr, &global, &local, 0, nullptr, nullptr), "enqueue plb_edge_visible");
    cl_check(clEnqueueReadBuffer(ctx.queue, out.get(), CL_TRUE, 0, ns, r.sample_visible.data(), 0, nullptr, nullptr), "read edges");
  }
  if (!in.shadows) {
    cl_check(clFinish(ctx.queue), "visibility");
    r.shadow.assign(cells, kLit);
    for (size_t c = 0; c < cells; ++c)
      if (r.buf.face[c] < 0) r.shadow[c] = kEmpty;
    return r;
  }
  ClBuffer sdepth, sface;
  raster(in.light_tris, in.light, sdepth, sface);
  const std::vector<float> p = shadow_params(in);
  ClBuffer bp = upload(p.data(), p.size() * 4), bn = upload(in.normals.data(), in.normals.size() * 4);
  ClBuffer out(ctx, cells);
  cl_kernel k = ctx.kernel(defines, "plb_shadow");
  cl_uint a = 0;
  set_arg(k, a++, depth);
  set_arg(k, a++, face);
  set_arg(k, a++, cl_int(w));
  set_arg(k, a++, cl_int(h));
  set_arg(k, a++, cl_int(in.view.perspective ? 1 : 0));
  set_arg(k, a++, bp);
  set_arg(k, a++, sdepth);
  set_arg(k, a++, cl_int(in.light.width));
  set_arg(k, a++, bn);
  set_arg(k, a++, out);
  const size_t local[2] = {8, 8};
  const size_t global[2] = {size_t((w + 7) / 8 * 8), size_t((h + 7) / 8 * 8)};
  cl_check(clEnqueueNDRangeKernel(ctx.queue, k, 2, nullptr, global, local, 0, nullptr, nullptr), "enqueue plb_shadow");
  r.shadow.resize(cells);
  cl_check(clEnqueueReadBuffer(ctx.queue, out.get(), CL_TRUE, 0, cells, r.shadow.data(), 0, nullptr, nullptr), "read shadow");
  return r;
}

}  // namespace plb
