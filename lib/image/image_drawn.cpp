#include "image/image_drawn.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "image/image_pipeline.h"
#include "image/metrics.h"
#include "model/tip.h"
#include "strokes/draw_item.h"

namespace plb {

namespace {
constexpr double kDeg = kPi / 180;

// The character's point size that makes the pencil's footprint `mm` wide at this dpi.
double point_for(const PencilState& pen, double dpi, double mm) {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (size_t i = 0; i + 1 < pen.polygon.size(); i += 2) {
    x0 = std::min(x0, pen.polygon[i]), x1 = std::max(x1, pen.polygon[i]);
    y0 = std::min(y0, pen.polygon[i + 1]), y1 = std::max(y1, pen.polygon[i + 1]);
  }
  const double cells = tip_scale_cells(pen, dpi, 1) * std::max(x1 - x0, y1 - y0);
  return cells > 1e-9 ? std::clamp(mm * dpi / 25.4 / cells, 0.01, 8.0) : 1.0;
}

// Pressure tapering from `ends` at both ends to `p` over `taper` of the stroke (a fraction).
Curve tapered(double p, double ends, double taper) {
  Curve c;
  c.kind = Curve::Kind::Linear;
  taper = std::clamp(taper, 0.01, 0.5);
  c.knots = {{0, p * ends}, {taper, p}, {1 - taper, p}, {1, p * ends}};
  if (taper >= 0.5) c.knots = {{0, p * ends}, {0.5, p}, {1, p * ends}};
  return c;
}

size_t cell_of(const RawDab& d, int w, int h) {
  return size_t(std::clamp(int(std::floor(d.y)), 0, h - 1)) * size_t(w) + size_t(std::clamp(int(std::floor(d.x)), 0, w - 1));
}

// One stroke of a hatching layer or an edge line, appended to the batch; each of its dabs then
// pressed by scale(cell) times its own, and dropped where that leaves no pressure.
template <class Scale>
void add_stroke(DabBatch& batch, const std::vector<Vec2>& path, const Character& ch, uint32_t seed,
                const PencilState& pen, uint64_t version, int32_t kind, int w, int h, const Scale& scale,
                double spacing = 1) {
  DrawItem item;
  item.stroke.path = PathKind::Polyline;
  item.stroke.points = path;
  item.stroke.spacing = spacing;
  item.stroke.seed = seed;
  item.stroke.character = ch;
  StrokeTag tag;
  tag.kind = kind;
  const size_t before = batch.dabs.size();
  add_draw_item(batch, item, pen, version, tag);
  std::vector<uint8_t> keep(batch.dabs.size() - before);
  for (size_t d = before; d < batch.dabs.size(); ++d) {
    RawDab& r = batch.dabs[d];
    r.pressure = float(std::clamp(double(r.pressure) * scale(cell_of(r, w, h)), 0.0, 1.0));
    keep[d - before] = r.pressure > 0.005f;
  }
  batch.keep_dabs(before, keep);
}

Character base_character(double point, double slant) {
  Character ch;
  ch.point = Curve::constant(point);
  ch.slant = Curve::constant(slant);
  ch.rotation = Curve::constant(90);
  ch.finger = Curve::constant(0.5);
  return ch;
}

// The edges as lines: pressure from the edge's mean strength, each dab heavier or lighter with
// the gradient under it, tapering over about 1.5 mm at the ends.
void draw_edges(Paper& p, const PencilState& pen, uint64_t version, const std::vector<float>& img,
                const DrawnImageOptions& opt) {
  const int w = p.width(), h = p.height();
  const double dpi = p.committed().get_float("dpi");
  std::vector<float> gx, gy, mag;
  smoothed_gradient(img, w, h, opt.edges.sigma, gx, gy, mag);
  const Character ch = base_character(point_for(pen, dpi, opt.line_mm), 10);
  DabBatch batch;
  uint32_t k = 0;
  for (const EdgeLine& l : edge_lines(img, w, h, opt.edges)) {
    Character c = ch;
    const double strength = std::max(l.strength, 1e-6);
    const double pl = opt.line_pressure * std::clamp(strength / (1.5 * opt.edges.high), 0.4, 1.0);
    c.pressure = tapered(pl, 0.15, 1.5 * dpi / 25.4 / l.length);
    add_stroke(batch, l.points, c, hash4(opt.seed, k++, 3, 2201), pen, version, PLB_STROKE_LINE, w, h,
               [&](size_t cell) { return std::clamp(mag[cell] / strength, 0.6, 1.4); },
               // dabs a thirtieth of the line's width apart, as the outlines of a render (a thin
               // point laid one cell apart takes too few dabs per cell to be darker than the tone)
               std::max(0.05, opt.line_mm * dpi / 25.4 / 30));
  }
  if (!batch.dabs.empty()) p.apply(batch);
}

// The layers: threshold on the (blurred) image below which a layer covers, its turn from the
// isophotes and its fixed direction where the image is flat (degrees). Later layers repeat the
// last two over every cell still too light.
struct Layer {
  double below, turn, fixed;
};
constexpr Layer kLayers[] = {{0.97, 0, 45}, {0.62, 90, 135}, {0.45, 45, 90}, {0.3, -45, 0}, {0.2, 0, 60}, {0.12, 90, 150}};
constexpr double kMaxTurnCos = 0.82;  // cos 35 degrees
constexpr double kDarkBelow = 0.35;  // strokes over darker targets take the dark pencil
constexpr double kToneSigma = 1.2;   // the blur (cells) over which the tone still missing is measured
constexpr int kNamedLayers = int(sizeof(kLayers) / sizeof(kLayers[0]));

// The tone still missing per cell as a share of the tone now, 1 - target / now (a layer darkens
// by a factor), both blurred over about a hatching period.
std::vector<float> missing(Paper& p, const std::vector<float>& target_blur) {
  std::vector<float> now(target_blur.size());
  p.read(PLB_FIELD_INTENSITY, now.data());
  now = gaussian_blur(GreyView{p.width(), p.height(), now.data()}, kToneSigma);
  for (size_t c = 0; c < now.size(); ++c) now[c] = 1 - target_blur[c] / std::max(now[c], 1e-3f);
  return now;
}
}  // namespace

Vec2 HatchField::direction(double x, double y, double turn, double fixed) const {
  const size_t c = size_t(std::clamp(int(y), 0, h - 1)) * size_t(w) + size_t(std::clamp(int(x), 0, w - 1));
  const double ct = std::cos(2 * turn), st = std::sin(2 * turn), wt = weight[c];
  const double vx = wt * (c2[c] * ct - s2[c] * st) + (1 - wt) * std::cos(2 * fixed);
  const double vy = wt * (c2[c] * st + s2[c] * ct) + (1 - wt) * std::sin(2 * fixed);
  const double a = std::hypot(vx, vy) > 1e-9 ? 0.5 * std::atan2(vy, vx) : fixed;
  return Vec2{std::cos(a), std::sin(a)};
}

HatchField hatch_field(const std::vector<float>& img, int w, int h) {
  std::vector<float> gx, gy, mag;
  smoothed_gradient(img, w, h, 1.5, gx, gy, mag);
  // the structure tensor, smoothed over the scale of a few strokes
  std::vector<float> jxx(img.size()), jxy(img.size()), jyy(img.size());
  for (size_t c = 0; c < img.size(); ++c) jxx[c] = gx[c] * gx[c], jxy[c] = gx[c] * gy[c], jyy[c] = gy[c] * gy[c];
  const auto blur = [&](const std::vector<float>& v) { return gaussian_blur(GreyView{w, h, v.data()}, 4.0); };
  jxx = blur(jxx), jxy = blur(jxy), jyy = blur(jyy);
  HatchField f;
  f.w = w, f.h = h;
  f.c2.resize(img.size()), f.s2.resize(img.size()), f.weight.resize(img.size());
  constexpr double kFlat = 0.006;  // |grad| per cell below which the fixed direction takes over
  constexpr double kEdge = 0.02;   // and from twice this on, the gradient of an edge
  for (size_t c = 0; c < img.size(); ++c) {
    const double a = jxx[c] - jyy[c], b = 2 * jxy[c], m = std::hypot(a, b);
    // the isophote is across the gradient: its double angle is the gradient's turned by pi
    f.c2[c] = m > 1e-12 ? float(-a / m) : 1.f;
    f.s2[c] = m > 1e-12 ? float(-b / m) : 0.f;
    // strokes follow the form where the image shades gently; near a step (gradients of an edge)
    // they keep the fixed direction and cross it, to be lifted there by their cells' pressure
    const double g = std::sqrt(m), edge = std::clamp((g - kEdge) / kEdge, 0.0, 1.0);
    f.weight[c] = float(std::clamp(g / kFlat - 0.5, 0.0, 1.0) * (1 - edge));
  }
  return f;
}

std::vector<std::vector<Vec2>> hatch_paths(const HatchField& f, double turn, double fixed, double spacing,
                                           double length, uint32_t seed) {
  const Vec2 d{std::cos(fixed), std::sin(fixed)}, n{-d.y, d.x};
  const double cx = f.w / 2.0, cy = f.h / 2.0, reach = std::hypot(f.w, f.h) / 2 + length;
  std::vector<std::vector<Vec2>> paths;
  uint32_t j = 0;
  // each layer's lattice shifted across its strokes, so a layer in the same direction as an
  // earlier one lays its strokes between the earlier ones rather than on them
  for (double v = -reach + unit_hash(seed, 0, 1, 2206) * spacing; v <= reach; v += spacing, ++j) {
    const double stagger = unit_hash(seed, j, 0, 2207) * length;
    uint32_t i = 0;
    for (double u = -reach - stagger; u <= reach; u += length, ++i) {
      // a hand spaces its strokes by eye: each one up to a third of the spacing off the lattice
      const double vj = v + (unit_hash(seed, j, i, 2211) - 0.5) * (2.0 / 3.0) * spacing;
      const double sx = cx + u * d.x + vj * n.x, sy = cy + u * d.y + vj * n.y;
      // seeds up to half a stroke outside the paper too: their strokes reach into its margins
      if (std::max({-sx, -sy, sx - f.w, sy - f.h}) > length / 2) continue;
      const double half = 0.5 * length * (0.8 + 0.3 * unit_hash(seed, j, i, 2208));
      std::vector<Vec2> side[2];
      for (int s = 0; s < 2; ++s) {
        double x = sx, y = sy;
        Vec2 prev = s ? Vec2{-d.x, -d.y} : d, first{};
        for (int step = 0; step < int(half); ++step) {
          Vec2 t = f.direction(x, y, turn, fixed);
          if (t.x * prev.x + t.y * prev.y < 0) t = Vec2{-t.x, -t.y};  // the field has no sign
          if (step == 0) first = t;
          // a stroke ends where the field turns it far from where it set out: streamlines that
          // bend into a strong edge's band would otherwise bunch along it and leave gaps
          if (t.x * first.x + t.y * first.y < kMaxTurnCos) break;
          prev = t;
          x += t.x, y += t.y;
          if (x >= 0 && y >= 0 && x < f.w && y < f.h) side[s].push_back(Vec2{x, y});
        }
      }
      std::vector<Vec2> path(side[1].rbegin(), side[1].rend());
      if (sx >= 0 && sy >= 0 && sx < f.w && sy < f.h) path.push_back(Vec2{sx, sy});
      path.insert(path.end(), side[0].begin(), side[0].end());
      if (path.size() >= 3) paths.push_back(std::move(path));
    }
  }
  return paths;
}

ImageToneReport draw_image_drawn(Paper& p, const PencilState& pencil, uint64_t version, const PencilState* dark,
                                 uint64_t dark_version, const std::vector<float>& img, const DrawnImageOptions& opt) {
  const int w = p.width(), h = p.height();
  check_image_size(w, h);
  const double dpi = p.committed().get_float("dpi"), cells = dpi / 25.4;
  const HatchField f = hatch_field(img, w, h);
  const std::vector<float> target = gaussian_blur(GreyView{w, h, img.data()}, kToneSigma);
  ImageToneReport rep;
  for (int k = 0; k < opt.max_layers; ++k) {
    const Layer& l = kLayers[k < kNamedLayers ? k : (k % 3 == 2)];  // corrections: mostly the first direction
    const double below = k < kNamedLayers ? l.below : 1.0;
    const std::vector<float> miss = missing(p, target);
    std::vector<float> press(miss.size(), 0.f);
    size_t active = 0;
    for (size_t c = 0; c < miss.size(); ++c)
      if (target[c] < below && miss[c] > (k < kNamedLayers ? 0.f : 0.03f))
        press[c] = float(std::clamp(opt.gain * miss[c], 0.0, 1.0)), active += press[c] > 0.02f;
    if (k >= kNamedLayers && active < miss.size() / 500) break;  // all but a few cells are as dark as asked
    const Character ch = base_character(point_for(pencil, dpi, opt.hatch_mm), 15);
    const Character dark_ch = dark ? base_character(point_for(*dark, dpi, opt.hatch_mm), 15) : ch;
    DabBatch batch;
    uint32_t s = 0;
    for (const std::vector<Vec2>& path :
         hatch_paths(f, l.turn * kDeg, l.fixed * kDeg, opt.hatch_spacing_mm * cells, opt.stroke_mm * cells, hash4(opt.seed, uint32_t(k), 0, 2209))) {
      ++s;
      // the stroke's cells that take this layer, and their mean target: a stroke in the darks
      // the pencil cannot reach is laid with the softer one
      double sum = 0;
      size_t n = 0;
      for (const Vec2& q : path) {
        const size_t c = size_t(std::min(int(q.y), h - 1)) * size_t(w) + size_t(std::min(int(q.x), w - 1));
        if (press[c] > 0.f) sum += target[c], ++n;
      }
      if (n == 0) continue;
      const bool use_dark = dark && sum / double(n) < kDarkBelow;
      rep.dark_layer = rep.dark_layer || use_dark;
      Character c = use_dark ? dark_ch : ch;
      c.pressure = tapered(1.0, 0.35, 0.15);
      add_stroke(batch, path, c, hash4(opt.seed, uint32_t(k), s, 2210), use_dark ? *dark : pencil,
                 use_dark ? dark_version : version, PLB_STROKE_HATCHING, w, h,
                 [&](size_t cell) { return double(press[cell]); });
    }
    if (!batch.dabs.empty()) p.apply(batch);
  }
  // the lines last, so that the tone the hatching matches is the hatching's own (lines drawn
  // first would leave a light halo along them)
  draw_edges(p, pencil, version, img, opt);
  std::vector<float> out(img.size());
  p.read(PLB_FIELD_INTENSITY, out.data());
  const std::vector<float> b = gaussian_blur(GreyView{w, h, out.data()}, 2.0);
  rep.darkest = rep.darkest_pencil = *std::min_element(b.begin(), b.end());
  return rep;
}

}  // namespace plb
