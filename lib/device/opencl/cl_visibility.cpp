// Visibility as the kernels of cl/raster.cl; reference/reference_visibility.cpp is the host's.
#include <algorithm>

#include "core/errors.h"
#include "device/opencl/cl_device.h"

namespace plb {

namespace {

constexpr size_t kCellGroup = 8;   // 8x8 work-items per group of the per-cell kernels
constexpr size_t kSampleGroup = 64;

// The write is not blocking: data must live until the queue finishes.
ClBuffer upload(ClContext& ctx, const void* data, size_t bytes) {
  ClBuffer b(ctx, std::max<size_t>(bytes, 4), CL_MEM_READ_ONLY);
  if (bytes) cl_check(clEnqueueWriteBuffer(ctx.queue, b.get(), CL_FALSE, 0, bytes, data, 0, nullptr, nullptr), "upload");
  return b;
}
template <class T>
ClBuffer upload(ClContext& ctx, const std::vector<T>& v) {
  return upload(ctx, v.data(), v.size() * sizeof(T));
}

// Runs a kernel with one work-item per cell of a width x height grid.
void enqueue_cells(ClContext& ctx, cl_kernel k, int width, int height, const char* what) {
  const size_t local[2] = {kCellGroup, kCellGroup};
  const size_t global[2] = {(size_t(width) + kCellGroup - 1) / kCellGroup * kCellGroup,
                            (size_t(height) + kCellGroup - 1) / kCellGroup * kCellGroup};
  cl_check(clEnqueueNDRangeKernel(ctx.queue, k, 2, nullptr, global, local, 0, nullptr, nullptr), what);
}

// Rasterises triangles into depth and face buffers on the device.
void raster(ClContext& ctx, const ScreenTriangles& t, const View& v, ClBuffer& depth, ClBuffer& face) {
  const Tiles tiles = bin(t, v.width, v.height);
  ClBuffer bt = upload(ctx, t.xyz), bf = upload(ctx, t.face);
  ClBuffer bs = upload(ctx, tiles.start), bl = upload(ctx, tiles.tris);
  const size_t n = size_t(v.width) * size_t(v.height);
  depth = ClBuffer(ctx, n * sizeof(float));
  face = ClBuffer(ctx, n * sizeof(int32_t));
  cl_kernel k = ctx.kernel(kRasterProgram, "", "plb_raster");
  set_args(k, bt, bf, bs, bl, cl_int(v.width), cl_int(v.height), cl_int(tiles.tiles_x),
           cl_int(v.perspective ? 1 : 0), depth, face);
  enqueue_cells(ctx, k, v.width, v.height, "enqueue plb_raster");
  cl_check(clFinish(ctx.queue), "plb_raster");  // the uploads above are released on return
}

std::vector<uint8_t> edge_visibility(ClContext& ctx, const VisibilityInput& in, const ClBuffer& depth,
                                     const ClBuffer& face) {
  const size_t ns = in.samples.size() / 3;
  std::vector<uint8_t> visible(ns, 0);
  if (!ns) return visible;
  if (in.sample_edge.size() != ns) fail(PLB_ERROR_INVALID_ARGUMENT, "every edge sample needs its edge");
  ClBuffer bs = upload(ctx, in.samples), be = upload(ctx, in.sample_edge), bf = upload(ctx, in.edge_faces);
  ClBuffer out(ctx, ns);
  cl_kernel k = ctx.kernel(kRasterProgram, "", "plb_edge_visible");
  set_args(k, bs, be, bf, cl_int(ns), depth, face, cl_int(in.view.width), cl_int(in.view.height), in.edge_tol,
           out);
  const size_t local = kSampleGroup, global = (ns + kSampleGroup - 1) / kSampleGroup * kSampleGroup;
  cl_check(clEnqueueNDRangeKernel(ctx.queue, k, 1, nullptr, &global, &local, 0, nullptr, nullptr),
           "enqueue plb_edge_visible");
  cl_check(clEnqueueReadBuffer(ctx.queue, out.get(), CL_TRUE, 0, ns, visible.data(), 0, nullptr, nullptr),
           "read edges");
  return visible;
}

std::vector<uint8_t> shadow_mask(ClContext& ctx, const VisibilityInput& in, const ClBuffer& depth,
                                 const ClBuffer& face) {
  ClBuffer sdepth, sface;
  raster(ctx, in.light_tris, in.light, sdepth, sface);
  const int w = in.view.width, h = in.view.height;
  const size_t cells = size_t(w) * size_t(h);
  const std::vector<float> p = shadow_params(in);  // lives until the blocking read below
  ClBuffer bp = upload(ctx, p), bn = upload(ctx, in.normals);
  ClBuffer out(ctx, cells);
  cl_kernel k = ctx.kernel(kRasterProgram, "", "plb_shadow");
  set_args(k, depth, face, cl_int(w), cl_int(h), cl_int(in.view.perspective ? 1 : 0), bp, sdepth,
           cl_int(in.light.width), bn, out);
  enqueue_cells(ctx, k, w, h, "enqueue plb_shadow");
  std::vector<uint8_t> shadow(cells);
  cl_check(clEnqueueReadBuffer(ctx.queue, out.get(), CL_TRUE, 0, cells, shadow.data(), 0, nullptr, nullptr),
           "read shadow");
  return shadow;
}

}  // namespace

VisibilityResult cl_visibility(ClContext& ctx, const VisibilityInput& in) {
  std::lock_guard<std::mutex> g(ctx.lock());
  VisibilityResult r;
  const int w = in.view.width, h = in.view.height;
  r.buf.width = w, r.buf.height = h;
  const size_t cells = size_t(w) * size_t(h);
  ClBuffer depth, face;
  raster(ctx, in.tris, in.view, depth, face);
  r.buf.depth.resize(cells);
  r.buf.face.resize(cells);
  cl_check(clEnqueueReadBuffer(ctx.queue, depth.get(), CL_FALSE, 0, cells * sizeof(float), r.buf.depth.data(), 0,
                               nullptr, nullptr),
           "read depth");
  cl_check(clEnqueueReadBuffer(ctx.queue, face.get(), CL_FALSE, 0, cells * sizeof(int32_t), r.buf.face.data(), 0,
                               nullptr, nullptr),
           "read faces");
  r.sample_visible = edge_visibility(ctx, in, depth, face);
  if (!in.shadows) {
    cl_check(clFinish(ctx.queue), "visibility");
    r.shadow = unshadowed_mask(r.buf);
    return r;
  }
  r.shadow = shadow_mask(ctx, in, depth, face);
  return r;
}

}  // namespace plb
