/*
 * Visibility of a 3D model on the device (6.1.1): a depth and face-id buffer at the paper's
 * resolution, the visibility of sample points along the model's edges, and the shadow mask
 * from a shadow map. lib/device/reference/ has the host reference of each kernel and
 * lib/device/visibility.h describes the data. Built after cl/shared.h and cl/triangle.h.
 */

/* One work-item per cell: the nearest triangle of the cell's tile list covering the cell
   centre; ties in depth go to the smaller face id, so the result does not depend on order.
   tri: PLB_TRIANGLE_FLOATS per triangle (x, y, z per vertex; z = 1/depth in perspective, depth else). */
__kernel void plb_raster(__global const float* restrict tri, __global const int* restrict tri_face,
                         __global const int* restrict tile_start, __global const int* restrict tile_tris,
                         const int width, const int height, const int tiles_x, const int perspective,
                         __global float* restrict depth, __global int* restrict face) {
  const int x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height) return;
  const int t = (y / PLB_TILE) * tiles_x + x / PLB_TILE;
  const float px = x + 0.5f, py = y + 0.5f;
  float best = PLB_FAR_DEPTH;
  int best_face = -1;
  for (int k = tile_start[t]; k < tile_start[t + 1]; ++k) {
    const int i = tile_tris[k];
    __global const float* v = tri + PLB_TRIANGLE_FLOATS * i;
    float d;
    if (!plb_triangle_depth(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], px, py, perspective, &d))
      continue;
    const int f = tri_face[i];
    if (d < best || (d == best && f < best_face)) {
      best = d;
      best_face = f;
    }
  }
  depth[y * width + x] = best;
  face[y * width + x] = best_face;
}

/* One work-item per edge sample (x, y, depth): visible when a cell of its 3x3 neighbourhood
   shows one of the edge's own faces (edge_faces: two per edge, -1 for none), or else when the
   surfaces there are no nearer than the sample by more than tol plus their depth spread (which
   absorbs the slope of faces near the edge). Empty cells are not counted; a sample with only
   empty cells around it is visible. */
__kernel void plb_edge_visible(__global const float* restrict s, __global const int* restrict sample_edge,
                               __global const int* restrict edge_faces, const int count,
                               __global const float* restrict depth, __global const int* restrict face,
                               const int width, const int height, const float tol,
                               __global uchar* restrict out) {
  const int i = get_global_id(0);
  if (i >= count) return;
  const float x = s[3 * i], y = s[3 * i + 1], d = s[3 * i + 2];
  /* the range before the cast: a conversion of a float beyond int's range is undefined */
  if (!(x >= 0.0f && y >= 0.0f && x < (float)width && y < (float)height)) {
    out[i] = 0;
    return;
  }
  const int ix = (int)floor(x), iy = (int)floor(y);
  const int e = sample_edge[i];
  const int f0 = edge_faces[2 * e], f1 = edge_faces[2 * e + 1];
  float lo = PLB_FAR_DEPTH, hi = -PLB_FAR_DEPTH;
  int surfaces = 0, own = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int cx = ix + dx, cy = iy + dy;
      if (cx < 0 || cy < 0 || cx >= width || cy >= height) continue;
      const int c = cy * width + cx;
      const float v = depth[c];
      const int f = face[c];
      if (f >= 0 && (f == f0 || f == f1)) own = 1;
      if (v < PLB_FAR_DEPTH) {
        lo = min(lo, v);
        hi = max(hi, v);
        ++surfaces;
      }
    }
  out[i] = (uchar)(own || surfaces == 0 || d <= hi + tol + (hi - lo));
}

/* One work-item per cell: lit, in a cast shadow (the shadow map holds a nearer surface), facing
   away from the light, or empty paper. p: the PLB_SP_* numbers of cl/shared.h. */
static inline float3 plb_vec3(__constant float* q) { return (float3)(q[0], q[1], q[2]); }

__kernel void plb_shadow(__global const float* restrict depth, __global const int* restrict face,
                         const int width, const int height, const int perspective,
                         __constant float* p, __global const float* restrict smap, const int side,
                         __global const float* restrict normals, __global uchar* restrict out) {
  const int x = get_global_id(0), y = get_global_id(1);
  if (x >= width || y >= height) return;
  const int c = y * width + x;
  const int f = face[c];
  if (f < 0) {
    out[c] = PLB_SHADOW_EMPTY;
    return;
  }
  const float d = depth[c];
  __constant float* cam = p + PLB_SP_CAMERA;
  __constant float* lv = p + PLB_SP_LIGHT;
  const float3 eye = plb_vec3(cam + PLB_SP_EYE), rt = plb_vec3(cam + PLB_SP_RIGHT);
  const float3 up = plb_vec3(cam + PLB_SP_UP), fw = plb_vec3(cam + PLB_SP_FORWARD);
  const float u = cam[PLB_SP_U0] + (x + 0.5f) / width * (cam[PLB_SP_U1] - cam[PLB_SP_U0]);
  const float v = cam[PLB_SP_V1] - (y + 0.5f) / height * (cam[PLB_SP_V1] - cam[PLB_SP_V0]);
  const float3 P = perspective ? eye + (fw + rt * u + up * v) * d : eye + fw * d + rt * u + up * v;
  const float3 L = plb_vec3(p + PLB_SP_TO_LIGHT);
  float3 n = (float3)(normals[3 * f], normals[3 * f + 1], normals[3 * f + 2]);
  const float3 to_viewer = perspective ? eye - P : -fw;
  if (dot(n, to_viewer) < 0.0f) n = -n;
  const float nl = dot(n, L);
  if (nl <= 0.0f) {
    out[c] = PLB_SHADOW_FACING_AWAY;
    return;
  }
  const float3 leye = plb_vec3(lv + PLB_SP_EYE), lr = plb_vec3(lv + PLB_SP_RIGHT);
  const float3 lu = plb_vec3(lv + PLB_SP_UP), lf = plb_vec3(lv + PLB_SP_FORWARD);
  const float3 r = P - leye;
  const float sx = (dot(r, lr) - lv[PLB_SP_U0]) / (lv[PLB_SP_U1] - lv[PLB_SP_U0]) * side;
  const float sy = (lv[PLB_SP_V1] - dot(r, lu)) / (lv[PLB_SP_V1] - lv[PLB_SP_V0]) * side;
  const int inside = sx >= 0.0f && sy >= 0.0f && sx < (float)side && sy < (float)side;
  const int ix = inside ? (int)floor(sx) : 0, iy = inside ? (int)floor(sy) : 0;
  uchar res = PLB_SHADOW_LIT;
  if (inside) {
    const float slope = sqrt(max(1.0f - nl * nl, 0.0f)) / max(nl, 0.1f);
    const float bias = p[PLB_SP_BIAS] + p[PLB_SP_TEXEL] * (1.5f + 1.5f * slope);
    if (dot(r, lf) > smap[iy * side + ix] + bias) res = PLB_SHADOW_CAST;
  }
  out[c] = res;
}
