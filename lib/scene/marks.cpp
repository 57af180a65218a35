#include "scene/marks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/geometry.h"
#include "core/random.h"
#include "model/grades.h"
#include "strokes/draw_item.h"

namespace plb {

namespace {

Vec2 rotate(Vec2 d, double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  return {c * d.x - s * d.y, s * d.x + c * d.y};
}

// The point size that makes a pencil's footprint across the path (the tip turned 90 degrees, so
// its x extent, widened by the slant) as wide as the line its sharpened point draws (the
// pencil's point_size, applied with the tip, then scales that line).
double line_point(const PencilState& s, double slant_deg) {
  double lo = 0, hi = 0;
  for (size_t i = 0; i + 1 < s.polygon.size(); i += 2) lo = std::min(lo, s.polygon[i]), hi = std::max(hi, s.polygon[i]);
  const double across_mm = std::max(hi - lo, 1e-3) * s.thickness_mm / std::cos(slant_deg * kPi / 180);
  return std::clamp(line_width_mm(s.grade) / across_mm, 0.0, 8.0);
}

// The character of a method's outline strokes (table 6.1) at pressure p, along a chain whose
// points lie at arc lengths `at`, drawn with a point of size `point` (line_point).
void outline_character(Character& ch, const OutlineSpec& o, const OutlineChain& c, const std::vector<double>& at,
                       double p, double point) {
  const OutlineStyle& style = outline_style(o.method);
  ch.rotation = Curve::constant(90);  // perpendicular with the path (table 6.1)
  ch.point = Curve::constant(point);
  if (o.method != OutlineMethod::Accented) {
    ch.pressure = Curve::constant(p);
  } else if (o.accent == Accent::Sine) {
    ch.pressure.kind = Curve::Kind::Wave;
    ch.pressure.wave = 4;
    ch.pressure.value = p * 0.75;
    ch.pressure.amplitude = 0.25 * p;
    ch.pressure.wavelength = std::min(0.5, 60 / at.back());  // a wave every 60 cells at most
  } else {  // heavier where the light is low, 1 - e(t): the pressure from 0.75 p (lit) to 1.1 p
             // (dark), and the line wider, from 0.75 to 1.5 times
    ch.pressure.kind = ch.point.kind = Curve::Kind::Linear;
    for (size_t i = 0; i < c.points.size(); ++i) {
      const double dark = std::clamp(1 - c.light[i], 0.0, 1.0);
      ch.pressure.knots.push_back({at[i] / at.back(), std::clamp((0.75 + 0.35 * dark) * p, 0.05, 1.0)});
      ch.point.knots.push_back({at[i] / at.back(), point * accent_width_scale(dark)});
    }
  }
  ch.pressure.noise = style.pressure_noise;
  ch.coefficients = Curve::constant(style.coefficients);
  ch.waviness = Curve::constant(style.waviness);
  ch.waviness.noise = style.waviness_noise;
  ch.waviness.turbulence = style.waviness_turbulence;
  ch.finger = Curve::constant(style.finger);
  ch.slant = Curve::constant(style.slant);
}

// The stroke's points: the chain's, or for sketchy strokes past the ends and offset sideways
// (by an offset that drifts from one end's to the other's). Overshoots scale with the chain's
// first and last pieces, as they did with a segment, at most 40 cells.
std::vector<Vec2> outline_points(const OutlineSpec& o, const OutlineChain& c, const std::vector<double>& at, uint32_t sd) {
  if (o.method != OutlineMethod::Sketchy) return c.points;
  const size_t n = c.points.size();
  const double len = at.back();
  const double f1 = o.offset * (2 * unit_hash(sd, 3, 0, 0) - 1), f2 = o.offset * (2 * unit_hash(sd, 4, 0, 0) - 1);
  std::vector<Vec2> out;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = c.points[i == 0 ? 0 : i - 1], q = c.points[i + 1 < n ? i + 1 : n - 1];
    const double l = std::max(std::hypot(q.x - p.x, q.y - p.y), 1e-12);
    const Vec2 nrm{-(q.y - p.y) / l, (q.x - p.x) / l};
    const double f = f1 + (f2 - f1) * at[i] / len;
    out.push_back({c.points[i].x + nrm.x * f, c.points[i].y + nrm.y * f});
  }
  const auto extend = [&](Vec2 end, Vec2 before, double piece, double h) {
    const double l = std::max(std::hypot(end.x - before.x, end.y - before.y), 1e-12);
    const double e = std::min(o.overshoot * piece * (0.5 + h) + 1, 40.0);
    return Vec2{end.x + (end.x - before.x) / l * e, end.y + (end.y - before.y) / l * e};
  };
  out.insert(out.begin(), extend(out[0], out[1], at[1], unit_hash(sd, 1, 0, 0)));
  out.push_back(extend(out.back(), out[out.size() - 2], at[n - 1] - at[n - 2], unit_hash(sd, 2, 0, 0)));
  return out;
}

// The stroke lightens the pressure by 1 - 0.3 fd (C_fd, docs/strokes.md). Shading pressed
// evenly (finger distance 0, mass) keeps the mean of the loose hand (0.55) that the line methods
// use, so a chart's pressure means the same lead for every method and only the unevenness goes.
double even_hand_scale(const ShadingStyle& style) { return (1 - 0.3 * 0.55) / (1 - 0.3 * style.finger); }

// A pass's mark across the area, its strokes along sd (the shading direction turned).
double spacing_cells(double spacing, double dpi) { return spacing * dpi / kSpacingDpi; }

MarkSpec area_mark(const ShadedArea& area, const ShadingSpec& s, Vec2 sd, double tip_radius, double dpi) {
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
  m.d = std::clamp(spacing_cells(s.spacing, dpi) / plen, 1e-4, 1.0);
  m.l = style.l;
  m.t1 = 1.0, m.t2 = 0.0;
  m.noise = style.noise;
  m.spacing = std::max(spacing_cells(s.dab_spacing, dpi), 0.05);
  m.clip_mask = area.mask;
  m.mask_width = bw, m.mask_height = bh;
  m.mask_x0 = area.x0, m.mask_y0 = area.y0;
  return m;
}

// The hand's pressure over a patch of shading, as a factor around 1: it wanders at the scale of
// the strokes (`scale` cells, and half of it), partly the same for every layer of the area (the
// hand comes back to the same places) and partly the layer's own.
double hand_pressure(double x, double y, double scale, double amount, uint32_t area_seed, uint32_t layer_seed) {
  const auto fbm = [&](uint32_t sd) {
    return 0.7 * isotropic_noise(x / scale, y / scale, sd) + 0.3 * isotropic_noise(2 * x / scale, 2 * y / scale, sd + 1);
  };
  return std::max(0.0, 1 + amount * (0.6 * fbm(area_seed) + 0.4 * fbm(layer_seed)));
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

std::vector<OutlineChain> outline_chains(const std::vector<VisibleSegment>& segments, unsigned edges) {
  // ends within 3 cells (visibility trims an edge's ends by a cell or two where it meets hidden
  // ones); turns below 60 degrees
  const double tol = 3, cos_turn = 0.5;
  std::vector<size_t> use;
  for (size_t i = 0; i < segments.size(); ++i) {
    const VisibleSegment& s = segments[i];
    if ((edges & edge_bit(s.kind)) && std::hypot(s.b.x - s.a.x, s.b.y - s.a.y) > 1e-9) use.push_back(i);
  }
  // the segments' ends in a grid of buckets of tol cells
  std::unordered_map<int64_t, std::vector<size_t>> grid;  // bucket -> 2 * (index into use) + end
  const auto bucket = [&](double x, double y) {
    return int64_t((uint64_t(int64_t(std::floor(y / tol))) << 32) ^ uint64_t(uint32_t(int32_t(std::floor(x / tol)))));
  };
  const auto end_of = [&](size_t e) { const VisibleSegment& s = segments[use[e / 2]]; return e % 2 ? s.b : s.a; };
  for (size_t e = 0; e < 2 * use.size(); ++e) grid[bucket(end_of(e).x, end_of(e).y)].push_back(e);
  std::vector<uint8_t> used(use.size(), 0);
  std::vector<OutlineChain> out;
  for (size_t u0 = 0; u0 < use.size(); ++u0) {
    if (used[u0]) continue;
    used[u0] = 1;
    const VisibleSegment& s0 = segments[use[u0]];
    std::vector<Vec2> pts{s0.a, s0.b};
    std::vector<double> light{s0.ea, s0.eb};
    EdgeKind kind_front = s0.kind, kind_back = s0.kind;
    size_t count = 1, first = use[u0];
    double length_of[kEdgeKinds] = {};  // per EdgeKind
    const auto add_length = [&](const VisibleSegment& s) { length_of[int(s.kind)] += std::hypot(s.b.x - s.a.x, s.b.y - s.a.y); };
    add_length(s0);
    for (int side = 0; side < 2; ++side) {
      for (;;) {
        const Vec2 p = side == 0 ? pts.back() : pts.front(), q = side == 0 ? pts[pts.size() - 2] : pts[1];
        const EdgeKind kind = side == 0 ? kind_back : kind_front;
        const double dl = std::max(std::hypot(p.x - q.x, p.y - q.y), 1e-12);
        const Vec2 dir{(p.x - q.x) / dl, (p.y - q.y) / dl};
        size_t best = SIZE_MAX;
        double best_cos = -2;
        for (int by = -1; by <= 1; ++by)
          for (int bx = -1; bx <= 1; ++bx) {
            const auto it = grid.find(bucket(p.x + tol * bx, p.y + tol * by));
            if (it == grid.end()) continue;
            for (size_t e : it->second) {
              if (used[e / 2]) continue;
              const Vec2 m = end_of(e), far = end_of(e ^ 1);
              if (std::hypot(m.x - p.x, m.y - p.y) > tol) continue;
              const double fl = std::max(std::hypot(far.x - m.x, far.y - m.y), 1e-12);
              const double c = (dir.x * (far.x - m.x) + dir.y * (far.y - m.y)) / fl;
              const bool both_silhouettes = kind == EdgeKind::Silhouette && segments[use[e / 2]].kind == EdgeKind::Silhouette;
              if ((c >= cos_turn || both_silhouettes) && c > best_cos) best_cos = c, best = e;
            }
          }
        if (best == SIZE_MAX) break;
        used[best / 2] = 1;
        ++count;
        const VisibleSegment& g = segments[use[best / 2]];
        add_length(g);
        first = std::min(first, use[best / 2]);
        const Vec2 far = end_of(best ^ 1);
        const double e_far = best % 2 ? g.ea : g.eb;
        if (side == 0) pts.push_back(far), light.push_back(e_far), kind_back = g.kind;
        else pts.insert(pts.begin(), far), light.insert(light.begin(), e_far), kind_front = g.kind;
      }
    }
    // slightly simplified: points within a third of a cell of the line through their neighbours go
    OutlineChain ch;
    ch.segments = count, ch.first = first;
    ch.kind = EdgeKind(std::max_element(length_of, length_of + kEdgeKinds) - length_of);
    for (size_t i = 0; i < pts.size(); ++i) {
      if (i > 0 && i + 1 < pts.size()) {
        const Vec2 a = ch.points.back(), b = pts[i + 1];
        const double l = std::hypot(b.x - a.x, b.y - a.y);
        if (l > 1e-9 && std::fabs((pts[i].x - a.x) * (b.y - a.y) - (pts[i].y - a.y) * (b.x - a.x)) / l < 1.0 / 3) continue;
      }
      ch.points.push_back(pts[i]), ch.light.push_back(light[i]);
    }
    out.push_back(std::move(ch));
  }
  return out;
}

size_t outline_dabs(DabBatch& batch, const std::vector<VisibleSegment>& segments, const OutlineSpec& o,
                    const std::vector<std::shared_ptr<Pencil>>& pencils, double pressure_scale, double dpi,
                    uint32_t seed) {
  if (o.method == OutlineMethod::None || pencils.empty()) return 0;
  size_t total = 0;
  for (const OutlineChain& ch : outline_chains(segments, o.edges)) {
    std::vector<double> at{0};  // arc length at each point
    for (size_t i = 1; i < ch.points.size(); ++i)
      at.push_back(at.back() + std::hypot(ch.points[i].x - ch.points[i - 1].x, ch.points[i].y - ch.points[i - 1].y));
    const double len = at.back();
    if (len < 1e-9 || !outline_chain_drawn(ch, line_width_cells(pencils.front()->state(), dpi))) continue;
    const int strokes = outline_passes(o);
    for (int k = 0; k < strokes; ++k) {
      const uint32_t sd = hash4(seed, uint32_t(ch.first), uint32_t(k), 811);
      DrawItem item;
      StrokeSpec& st = item.stroke;
      st.path = PathKind::Polyline;
      st.seed = sd;
      st.points = outline_points(o, ch, at, sd);
      const Pencil& pen = *pencils[size_t(k) % pencils.size()];
      const double slant = outline_style(o.method).slant;
      outline_character(st.character, o, ch, at, std::clamp(o.pressure * pressure_scale, 0.0, 1.0),
                        line_point(pen.state(), slant));
      // the hand lands and lifts over three line widths; dabs a thirtieth of the line's width
      // apart, so that every cell under the line takes as many dabs as under a worn point (a
      // sketch's light construction lines a sixth: they leave the paper unsaturated for the
      // lines and the tone that follow)
      const double width = line_width_cells(pen.state(), dpi);
      st.character.taper = 3 * width;
      st.spacing = std::clamp(width / (o.method == OutlineMethod::Sketchy ? 6 : 30), 0.05, 1.0);
      const size_t from = batch.strokes.size();
      total += add_draw_item(batch, item, pen.state(), pen.version());
      for (size_t r = from; r < batch.strokes.size(); ++r)
        batch.strokes[r].tag.kind = PLB_STROKE_OUTLINE, batch.strokes[r].tag.edge = int32_t(ch.kind);
    }
  }
  return total;
}

double line_width_cells(const PencilState& s, double dpi) { return line_width_mm(s.grade) * s.point_size * dpi / 25.4; }

int outline_passes(const OutlineSpec& o) { return o.method == OutlineMethod::Sketchy ? o.sketch_strokes : 2; }

bool outline_chain_drawn(const OutlineChain& c, double line_width) {
  double len = 0;
  for (size_t i = 1; i < c.points.size(); ++i) len += std::hypot(c.points[i].x - c.points[i - 1].x, c.points[i].y - c.points[i - 1].y);
  return len >= 2 * line_width && (c.kind != EdgeKind::Shadow || len >= 15 * line_width);
}

std::vector<uint8_t> line_band(const std::vector<VisibleSegment>& segments, const std::vector<LineSpec>& lines,
                               int width, int height) {
  std::vector<uint8_t> band(size_t(width) * size_t(height), 0);
  for (const LineSpec& l : lines)
    for (const VisibleSegment& s : segments) {
      // not along a cast shadow's outline: it bounds no area, and its islands of a few cells
      // would be left unshaded rings
      if (!(l.edges & edge_bit(s.kind)) || s.kind == EdgeKind::Shadow) continue;
      // half the line's width at each end (accented: at its lightness), and half a cell more
      const auto half = [&](double e) { return 0.5 * l.width * (l.accented ? accent_width_scale(1 - std::clamp(e, 0.0, 1.0)) : 1.0) + 0.5; };
      const double ra = half(s.ea), rb = half(s.eb), r = std::max(ra, rb);
      if (!std::isfinite(s.a.x + s.a.y + s.b.x + s.b.y + r)) continue;
      // the box of cells it reaches, clamped to the paper before it becomes an int
      const auto cell = [](double v, int n) { return int(std::clamp(v, -1.0, double(n))); };
      const int x0 = std::max(0, cell(std::floor(std::min(s.a.x, s.b.x) - r), width));
      const int x1 = std::min(width - 1, cell(std::ceil(std::max(s.a.x, s.b.x) + r), width));
      const int y0 = std::max(0, cell(std::floor(std::min(s.a.y, s.b.y) - r), height));
      const int y1 = std::min(height - 1, cell(std::ceil(std::max(s.a.y, s.b.y) + r), height));
      const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, len2 = dx * dx + dy * dy;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5 - s.a.x, py = y + 0.5 - s.a.y;
          const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
          const double ex = px - t * dx, ey = py - t * dy, rt = ra + (rb - ra) * t;
          if (ex * ex + ey * ey <= rt * rt) band[size_t(y) * size_t(width) + size_t(x)] = 1;
        }
    }
  return band;
}

std::vector<float> tone_pressure(const ShadedArea& area, const ToneEntry& entry, double white, double now,
                                 const std::function<double(double)>& tone_of_lighting) {
  if (area.lighting.empty()) return {};
  const int bw = area.x1 - area.x0, bh = area.y1 - area.y0;
  // the entry's transmittance at pressure scales 0, 0.2, .., 1, as the chart measured it
  std::vector<double> ps{0}, lt{0};
  for (size_t k = 0; k < entry.scaled_av.size(); ++k)
    ps.push_back(0.2 * double(k + 1)), lt.push_back(std::log(std::clamp(entry.scaled_av[k] / white, 1e-6, 1.0)));
  ps.push_back(1), lt.push_back(std::log(std::clamp(entry.av / white, 1e-6, 1.0)));
  for (size_t k = 1; k < lt.size(); ++k) lt[k] = std::min(lt[k], lt[k - 1]);  // monotone
  const auto scale_for = [&](double ln_need) {  // the lowest scale that lets through no more than need
    if (ln_need >= 0) return 0.0;
    for (size_t k = 1; k < lt.size(); ++k)
      if (lt[k] <= ln_need) {
        const double d = lt[k - 1] - lt[k];
        return d > 1e-12 ? ps[k - 1] + (ps[k] - ps[k - 1]) * (lt[k - 1] - ln_need) / d : ps[k];
      }
    return 1.0;
  };
  std::vector<float> s(area.mask.size(), -1.f);
  std::vector<size_t> front;
  for (size_t m = 0; m < s.size(); ++m)
    if (area.mask[m]) {
      const double need = std::clamp(tone_of_lighting(area.lighting[m]) / std::max(now, 1e-6), 1e-6, 1.0);
      s[m] = float(scale_for(std::log(need)));
      front.push_back(m);
    }
  // the rest of the box from its nearest masked cells, ring by ring
  while (!front.empty()) {
    std::vector<size_t> next;
    for (size_t m : front) {
      const int x = int(m % size_t(bw)), y = int(m / size_t(bw));
      for (int k = 0; k < 4; ++k) {
        const int nx = x + (k == 0) - (k == 1), ny = y + (k == 2) - (k == 3);
        if (nx < 0 || ny < 0 || nx >= bw || ny >= bh) continue;
        const size_t n = size_t(ny) * size_t(bw) + size_t(nx);
        if (s[n] < 0) s[n] = s[m], next.push_back(n);
      }
    }
    front.swap(next);
  }
  return s;
}

size_t shade_area_dabs(DabBatch& batch, const ShadedArea& area, const ShadingSpec& s, const ToneEntry& entry,
                       const Pencil& pencil, double pressure_scale, double tip_radius, double dpi, uint32_t seed,
                       int first_pass, const std::vector<float>* cell_pressure) {
  if (s.method == ShadingMethod::None || entry.passes <= 0 || area.cells == 0) return 0;
  const ShadingStyle& style = shading_style(s.method);
  size_t total = 0;
  for (int pass = std::max(first_pass, 0); pass < entry.passes; ++pass) {
    DrawItem item;
    item.is_mark = true;
    MarkSpec& m = item.mark;
    m = area_mark(area, s, rotate(area.direction, style.turns[size_t(pass % 8)]), tip_radius, dpi);
    m.seed = hash4(seed, uint32_t(pass), 0, 821);
    Character& ch = m.character;
    ch.pressure = Curve::constant(std::clamp(entry.pressure * pressure_scale, 0.0, 1.0) * even_hand_scale(style));
    ch.slant = Curve::constant(style.slant);
    ch.rotation = Curve::constant(90);
    ch.finger = Curve::constant(style.finger);
    ch.coefficients = Curve::constant(style.coefficients);
    ch.waviness = Curve::constant(style.waviness);
    ch.waviness.noise = 0.2;
    const size_t before = batch.dabs.size();
    StrokeTag tag;
    tag.region = area.region, tag.shadow = area.shadow ? 1 : 0;
    total += add_draw_item(batch, item, pencil.state(), pencil.version(), tag);
    // a smooth area's hand wanders half as much (its tone follows the form's gradation), and so
    // does a tone of few layers: there the strokes of one layer would show where it presses
    // lightly, and mass shows no direction
    const double patchiness = style.patchiness * (area.lighting.empty() ? 1.0 : 0.5) *
                              std::clamp(double(entry.passes) / 4, 0.4, 1.0);
    if (patchiness > 0)
      for (size_t d = before; d < batch.dabs.size(); ++d) {
        RawDab& r = batch.dabs[d];
        r.pressure = float(std::clamp(r.pressure * hand_pressure(r.x, r.y, std::max(4 * tip_radius, 1.0), patchiness, seed,
                                                                  hash4(seed, uint32_t(pass), 1, 833)), 0.0, 1.0));
      }
    if (cell_pressure && cell_pressure->size() == area.mask.size()) {
      // each dab pressed as the cell under it asks; a dab left with no pressure lays nothing
      // and is dropped (the cells lit enough already take no layer; its stroke is lifted there)
      const int bw = area.x1 - area.x0, bh = area.y1 - area.y0;
      std::vector<uint8_t> keep(batch.dabs.size() - before);
      for (size_t d = before; d < batch.dabs.size(); ++d) {
        RawDab& r = batch.dabs[d];
        const int x = std::clamp(int(std::floor(r.x)) - area.x0, 0, bw - 1), y = std::clamp(int(std::floor(r.y)) - area.y0, 0, bh - 1);
        r.pressure *= (*cell_pressure)[size_t(y) * size_t(bw) + size_t(x)];
        keep[d - before] = r.pressure > 0;
      }
      const size_t had = batch.dabs.size();
      batch.keep_dabs(before, keep);
      total -= had - batch.dabs.size();
    }
  }
  return total;
}

}  // namespace plb
