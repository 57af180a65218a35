#include "scene/marks.h"

#include <algorithm>
#include <cmath>

#include "core/geometry.h"
#include "core/random.h"
#include "strokes/draw_item.h"

namespace plb {

namespace {

Vec2 rotate(Vec2 d, double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  return {c * d.x - s * d.y, s * d.x + c * d.y};
}

// The character of a method's outline strokes (table 6.1) at pressure p.
void outline_character(Character& ch, const OutlineSpec& o, const VisibleSegment& s, double p) {
  const OutlineStyle& style = outline_style(o.method);
  ch.rotation = Curve::constant(90);  // perpendicular with the path (table 6.1)
  if (o.method != OutlineMethod::Accented) {
    ch.pressure = Curve::constant(p);
  } else if (o.accent == Accent::Sine) {
    ch.pressure.kind = Curve::Kind::Wave;
    ch.pressure.wave = 4;
    ch.pressure.value = p * 0.75;
    ch.pressure.amplitude = 0.25 * p;
    ch.pressure.wavelength = 0.5;
  } else {  // p(t) = 1 - e(t), scaled by the step
    ch.pressure.kind = Curve::Kind::Linear;
    ch.pressure.knots = {{0.0, std::clamp((1 - s.ea) * p / 0.8, 0.05, 1.0)},
                         {1.0, std::clamp((1 - s.eb) * p / 0.8, 0.05, 1.0)}};
  }
  ch.pressure.noise = style.pressure_noise;
  ch.coefficients = Curve::constant(style.coefficients);
  ch.waviness = Curve::constant(style.waviness);
  ch.waviness.noise = style.waviness_noise;
  ch.waviness.turbulence = style.waviness_turbulence;
  ch.finger = Curve::constant(style.finger);
  ch.slant = Curve::constant(style.slant);
}

// The stroke's ends: the segment's, or for sketchy strokes past the ends and offset sideways.
std::vector<Vec2> outline_points(const OutlineSpec& o, const VisibleSegment& s, double len, uint32_t sd) {
  if (o.method != OutlineMethod::Sketchy) return {s.a, s.b};
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const Vec2 t{dx / len, dy / len}, nrm{-t.y, t.x};
  const double o1 = o.overshoot * len * (0.5 + unit_hash(sd, 1, 0, 0)) + 1;
  const double o2 = o.overshoot * len * (0.5 + unit_hash(sd, 2, 0, 0)) + 1;
  const double f1 = o.offset * (2 * unit_hash(sd, 3, 0, 0) - 1), f2 = o.offset * (2 * unit_hash(sd, 4, 0, 0) - 1);
  return {{s.a.x - t.x * o1 + nrm.x * f1, s.a.y - t.y * o1 + nrm.y * f1},
          {s.b.x + t.x * o2 + nrm.x * f2, s.b.y + t.y * o2 + nrm.y * f2}};
}

// The stroke lightens the pressure by 1 - 0.3 fd (C_fd, docs/strokes.md). Shading pressed
// evenly (finger distance 0, mass) keeps the mean of the loose hand (0.55) that the line methods
// use, so a chart's pressure means the same lead for every method and only the unevenness goes.
double even_hand_scale(const ShadingStyle& style) { return (1 - 0.3 * 0.55) / (1 - 0.3 * style.finger); }

// A pass's mark across the area, its strokes along sd (the shading direction turned).
MarkSpec area_mark(const ShadedArea& area, const ShadingSpec& s, Vec2 sd, double tip_radius) {
  const ShadingStyle& style = shading_style(s.method);
  const int bw = area.x1 - area.x0, bh = area.y1 - area.y0;
  const Vec2 pd{-sd.y, sd.x};  // the path runs across the shading direction (6.3.2 b)
  double smin = 1e300, smax = -1e300, tmin = 1e300, tmax = -1e300;
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      if (!area.mask[size_t(y) * size_t(bw) + size_t(x)]) continue;
      const double rx = area.x0 + x + 0.5 - area.centre.x, ry = area.y0 + y + 0.5 - area.centre.y;
      const double u = rx * sd.x + ry * sd.y, v = rx * pd.x + ry * pd.y;
      smin = std::min(smin, u), smax = std::max(smax, u), tmin = std::min(tmin, v), tmax = std::max(tmax, v);
    }
  const double margin = tip_radius + 1;
  const double smid = 0.5 * (smin + smax);
  const Vec2 c{area.centre.x + sd.x * smid, area.centre.y + sd.y * smid};
  MarkSpec m;
  m.kind = style.mark;
  m.path = {{c.x + pd.x * (tmin - margin), c.y + pd.y * (tmin - margin)}, {c.x + pd.x * (tmax + margin), c.y + pd.y * (tmax + margin)}};
  const double plen = tmax - tmin + 2 * margin;
  // A zigzag's consecutive legs meet at its turns: at a fraction u along a leg, the gaps between
  // legs are 2u and 2(1 - u) times the spacing, which would pair the legs up into stripes near
  // the area's border. Its legs span three times the area's extent, so that the area lies in
  // their middle third, where the gaps stay within 2/3 and 4/3 of the spacing; the rest is
  // clipped before it reaches the paper.
  const double reach = style.mark == MarkSpec::Kind::Zigzag ? 3 : 1;
  m.extent = reach * (smax - smin) + 2 * margin;
  m.d = std::clamp(s.spacing / plen, 1e-4, 1.0);
  m.l = style.l;
  m.t1 = 1.0, m.t2 = 0.0;
  m.noise = style.noise;
  m.spacing = s.dab_spacing;
  m.clip_mask = area.mask;
  m.mask_width = bw, m.mask_height = bh;
  m.mask_x0 = area.x0, m.mask_y0 = area.y0;
  return m;
}

// Half the tip's largest extent in cells (stretched by the slant).
double tip_radius_cells(const PencilState& s, double dpi, double slant_deg) {
  double r = 0;
  for (size_t i = 0; i + 1 < s.polygon.size(); i += 2) r = std::max(r, std::hypot(s.polygon[i], s.polygon[i + 1]));
  return r * tip_scale_cells(s, dpi, 1.0) / std::cos(slant_deg * kPi / 180);
}

}  // namespace

std::shared_ptr<Pencil> make_pencil(const ParamSet& base, const std::string& grade) {
  auto p = std::make_shared<Pencil>();
  p->pending = base;
  if (!grade.empty()) p->pending.set_string("grade", grade);
  p->commit();
  return p;
}

double shading_tip_radius(const PencilState& s, double dpi, ShadingMethod method) {
  return tip_radius_cells(s, dpi, shading_style(method).slant);
}

size_t outline_dabs(DabBatch& batch, const std::vector<VisibleSegment>& segments, const OutlineSpec& o,
                    const std::vector<std::shared_ptr<Pencil>>& pencils, double pressure_scale, uint32_t seed) {
  if (o.method == OutlineMethod::None || pencils.empty()) return 0;
  size_t total = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    const VisibleSegment& s = segments[i];
    if (!(o.edges & edge_bit(s.kind))) continue;
    const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) continue;
    const int strokes = o.method == OutlineMethod::Sketchy ? o.sketch_strokes : 1;
    for (int k = 0; k < strokes; ++k) {
      const uint32_t sd = hash4(seed, uint32_t(i), uint32_t(k), 811);
      DrawItem item;
      StrokeSpec& st = item.stroke;
      st.path = PathKind::Polyline;
      st.spacing = 1;
      st.seed = sd;
      st.points = outline_points(o, s, len, sd);
      outline_character(st.character, o, s, std::clamp(o.pressure * pressure_scale, 0.0, 1.0));
      const Pencil& pen = *pencils[size_t(k) % pencils.size()];
      total += add_draw_item(batch, item, pen.state(), pen.version());
    }
  }
  return total;
}

size_t shade_area_dabs(DabBatch& batch, const ShadedArea& area, const ShadingSpec& s, const ToneEntry& entry,
                       const Pencil& pencil, double pressure_scale, double tip_radius, uint32_t seed,
                       int first_pass) {
  if (s.method == ShadingMethod::None || entry.passes <= 0 || area.cells == 0) return 0;
  const ShadingStyle& style = shading_style(s.method);
  size_t total = 0;
  for (int pass = std::max(first_pass, 0); pass < entry.passes; ++pass) {
    DrawItem item;
    item.is_mark = true;
    MarkSpec& m = item.mark;
    m = area_mark(area, s, rotate(area.direction, style.turns[size_t(pass % 8)]), tip_radius);
    m.seed = hash4(seed, uint32_t(pass), 0, 821);
    Character& ch = m.character;
    ch.pressure = Curve::constant(std::clamp(entry.pressure * pressure_scale, 0.0, 1.0) * even_hand_scale(style));
    ch.slant = Curve::constant(style.slant);
    ch.rotation = Curve::constant(90);
    ch.finger = Curve::constant(style.finger);
    ch.coefficients = Curve::constant(style.coefficients);
    ch.waviness = Curve::constant(style.waviness);
    ch.waviness.noise = 0.2;
    total += add_draw_item(batch, item, pencil.state(), pencil.version());
  }
  return total;
}

}  // namespace plb
