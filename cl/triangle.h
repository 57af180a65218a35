/*
 * The cover test of a projected triangle, written once for cl/raster.cl (PLB_REAL = float) and
 * its host reference lib/device/reference/reference_visibility.cpp (PLB_REAL = double).
 */
#ifndef PLB_TRIANGLE_H
#define PLB_TRIANGLE_H

/* Twice the signed area of (a, b, p): the barycentric weight of the third vertex. */
PLB_INLINE PLB_REAL plb_edge_fn(PLB_REAL ax, PLB_REAL ay, PLB_REAL bx, PLB_REAL by, PLB_REAL px,
                                PLB_REAL py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/* Whether the triangle (xi, yi, zi; z = 1/depth in perspective, depth else) covers (px, py);
   if so *d is its depth there. */
PLB_INLINE int plb_triangle_depth(PLB_REAL x0, PLB_REAL y0, PLB_REAL z0, PLB_REAL x1, PLB_REAL y1,
                                  PLB_REAL z1, PLB_REAL x2, PLB_REAL y2, PLB_REAL z2, PLB_REAL px,
                                  PLB_REAL py, int perspective, PLB_REAL* d) {
  const PLB_REAL w0 = plb_edge_fn(x1, y1, x2, y2, px, py);
  const PLB_REAL w1 = plb_edge_fn(x2, y2, x0, y0, px, py);
  const PLB_REAL w2 = plb_edge_fn(x0, y0, x1, y1, px, py);
  const PLB_REAL area = w0 + w1 + w2;
  if (area == (PLB_REAL)0) return 0;
  const PLB_REAL l0 = w0 / area, l1 = w1 / area, l2 = w2 / area;
  if (l0 < (PLB_REAL)0 || l1 < (PLB_REAL)0 || l2 < (PLB_REAL)0) return 0;
  const PLB_REAL z = l0 * z0 + l1 * z1 + l2 * z2;
  *d = perspective ? (PLB_REAL)1 / z : z;
  return 1;
}

#endif
