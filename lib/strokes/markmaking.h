// The mark-making primitive (5.2): hatching, zigzag and feathering strokes laid along a path
// P(t) across a region, each a stroke primitive with the mark's character function, optionally
// clipped to a region.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "plumbago/plumbago.h"
#include "strokes/stroke.h"

namespace plb {

// The mark kinds (5.2), one row each: the enumerator, the name (a stroke file's "type", the SVG
// layers "marks: name" and "shading: name", plbGetName's) and the PlbStrokeKind its strokes
// carry. A new kind is a row here, its case in mark_strokes and its value in plumbago.h.
#define PLB_MARK_KINDS(X)                          \
  X(Hatching, "hatching", PLB_STROKE_HATCHING)     \
  X(Zigzag, "zigzag", PLB_STROKE_ZIGZAG)           \
  X(Feathering, "feathering", PLB_STROKE_FEATHERING)

struct MarkSpec {
#define PLB_MARK_ENUMERATOR(e, name, stroke_kind) e,
  enum class Kind { PLB_MARK_KINDS(PLB_MARK_ENUMERATOR) } kind = Kind::Hatching;
#undef PLB_MARK_ENUMERATOR
  std::vector<Vec2> path;   // P(t): one or more segments across the region
  double extent = 40;       // the region's extent along the shading direction (cells)
  // Table 6.2 ranges, as fractions of the region (docs/model.md): l of the extent, d of the
  // path's length; theta (degrees) turns the strokes from the shading direction, which is
  // perpendicular to the path.
  double l = 0.95, theta = 0, d = 0.1;
  double t1 = 0.9, t2 = 0.1;           // zigzag: turning points along the strokes
  double a = 0.2, b = 0.6, c = 0.25;   // feathering: turning points a, b; break c
  double noise = 0;                    // relative noise on l, theta, d, t1, t2, a, b, c
  double turbulence = 0;               // relative turbulence on the same, varying smoothly
  double spacing = 1;                  // cells between dabs along each stroke
  Character character;
  uint32_t seed = 1;
  // Clip region: a polygon (x0, y0, x1, y1, ...), and/or a cell mask (nonzero = inside).
  std::vector<double> clip_polygon;
  std::vector<uint8_t> clip_mask;
  int mask_width = 0, mask_height = 0;
  int mask_x0 = 0, mask_y0 = 0;  // the paper cell of the mask's first entry
};

// The strokes of a mark as paths (2 or more points each), before the character function.
std::vector<std::vector<Vec2>> mark_strokes(const MarkSpec& m);

// Expands a mark into dab records of 7 floats, stroke by stroke, in chunks (see expand_stroke);
// dabs whose centre lies outside the clip region are dropped. `piece`, if set, is called before
// the first dab of each run of consecutive dabs the clip kept: one stroke of the hand, as the
// clip lifts the pencil between them. Returns the number of dabs.
size_t expand_mark(const MarkSpec& m, const std::function<void(const float*, size_t)>& emit,
                   size_t chunk = 4096, const std::function<void()>& piece = nullptr);

// Whether (x, y) is inside the mark's clip region (always true without one).
bool inside_clip(const MarkSpec& m, double x, double y);

}  // namespace plb
