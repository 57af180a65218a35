#include "device/visibility.h"

#include <algorithm>

#include "core/errors.h"
#include "core/geometry.h"

namespace plb {

Tiles bin(const ScreenTriangles& t, int width, int height) {
  Tiles b;
  b.tiles_x = (width + PLB_TILE - 1) / PLB_TILE;
  b.tiles_y = (height + PLB_TILE - 1) / PLB_TILE;
  const size_t nt = size_t(b.tiles_x) * size_t(b.tiles_y);
  std::vector<int32_t> count(nt + 1, 0);
  auto range = [&](size_t i, int& x0, int& x1, int& y0, int& y1) {
    const float* v = &t.xyz[PLB_TRIANGLE_FLOATS * i];
    const double lx = std::min({v[0], v[3], v[6]}), hx = std::max({v[0], v[3], v[6]});
    const double ly = std::min({v[1], v[4], v[7]}), hy = std::max({v[1], v[4], v[7]});
    // off the paper, or not finite (NaN compares false): no tile
    if (!(hx >= 0 && hy >= 0 && lx < width && ly < height)) return false;
    x0 = clamp_to_int(lx, 0, width - 1) / PLB_TILE, x1 = std::min(clamp_to_int(hx, 0, width - 1) / PLB_TILE, b.tiles_x - 1);
    y0 = clamp_to_int(ly, 0, height - 1) / PLB_TILE, y1 = std::min(clamp_to_int(hy, 0, height - 1) / PLB_TILE, b.tiles_y - 1);
    return true;
  };
  // Pass 0 counts the triangles of each tile, pass 1 lists them.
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

std::vector<float> shadow_params(const VisibilityInput& in) {
  std::vector<float> p;
  for (const View* v : {&in.view, &in.light}) {  // PLB_SP_CAMERA, then PLB_SP_LIGHT
    for (Vec3 q : {v->eye, v->right, v->up, v->forward}) p.insert(p.end(), {float(q.x), float(q.y), float(q.z)});
    p.insert(p.end(), {float(v->u0), float(v->u1), float(v->v0), float(v->v1)});
  }
  p.insert(p.end(), {float(in.to_light.x), float(in.to_light.y), float(in.to_light.z), in.shadow_bias,
                     float((in.light.u1 - in.light.u0) / in.light.width)});
  return p;
}

std::vector<uint8_t> unshadowed_mask(const DepthBuffer& buf) {
  std::vector<uint8_t> s(buf.face.size(), kLit);
  for (size_t c = 0; c < s.size(); ++c)
    if (buf.face[c] < 0) s[c] = kEmpty;
  return s;
}

}  // namespace plb
