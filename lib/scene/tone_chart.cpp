#include "scene/tone_chart.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "core/disk_cache.h"
#include "core/errors.h"
#include "core/geometry.h"
#include "core/number_text.h"
#include "model/grades.h"
#include "scene/marks.h"

namespace plb {

namespace {

std::string param_key(const ParamSet& p, const char* object) {
  std::ostringstream o;
  o.precision(17);
  for (const ParamSpec& s : param_table()) {
    if (std::string(s.object) != object) continue;
    o << s.name << '=';
    switch (s.type) {
      case ParamType::Int:
      case ParamType::Float: o << p.get_number(s.name); break;
      case ParamType::String: o << p.get_string(s.name); break;
      case ParamType::Floats:
        for (float f : p.get_floats(s.name)) o << f << ',';
        break;
    }
    o << ';';
  }
  return o.str();
}

// What makes charts of one device differ: the paper, the pencil, the method and the chart.
std::string chart_key(const ParamSet& paper, const ShadingSpec& shading) {
  const ChartSpec& cs = shading.chart;
  std::ostringstream key;
  key.precision(17);
  key << param_key(paper, "paper") << '|' << param_key(shading.pencil, "pencil") << '|' << method_name(shading.method)
      << ' ' << shading.spacing << ' ' << shading.dab_spacing << '|' << method_name(cs.approach) << ' ' << cs.size << ' '
      << cs.pressure << ' ' << cs.max_passes;
  for (const auto& g : cs.grades) key << ' ' << g;
  return key.str();
}

// A swatch on the scene's paper and what is measured on it: large against the tip, measured
// inside, away from the clipped border.
constexpr int kMaxSwatch = 256;
struct Swatch {
  int S, inner;
  double r;    // the tip's radius (cells)
  double dpi;  // the paper's
  Paper paper;
  ShadedArea area;
  std::vector<float> I;

  // 64 cells at 127 dpi (12.8 mm) and above; below, the same 12.8 mm, but never fewer than 16
  // cells to measure: the shading's spacings are lengths, so a swatch of 64 cells at 10 dpi
  // (163 mm) took 160 times the dabs of one at 127 dpi (44 s of charts for a 10-dpi render)
  static double min_side(double dpi) { return std::max(16.0, std::ceil(64 * std::min(dpi, kSpacingDpi) / kSpacingDpi)); }

  Swatch(const std::shared_ptr<Device>& device, const ParamSet& params, double tip_radius)
      : S(int(std::clamp(std::ceil(6 * tip_radius), min_side(params.get_float("dpi")), double(kMaxSwatch)))),
        inner(int(std::ceil(tip_radius)) + 1),
        r(tip_radius), dpi(params.get_float("dpi")), paper(device, S, S), I(size_t(S) * size_t(S)) {
    paper.pending = params;
    paper.commit();
    area.x0 = area.y0 = 0;
    area.x1 = area.y1 = S;
    area.mask.assign(size_t(S) * size_t(S), 1);
    area.cells = size_t(S) * size_t(S);
    area.centre = {S / 2.0, S / 2.0};
    area.direction = {std::cos(40 * kPi / 180), std::sin(40 * kPi / 180)};
  }

  void measure(ToneEntry& e) {
    paper.read(PLB_FIELD_INTENSITY, I.data());
    std::vector<float> v;
    double sum = 0;
    for (int y = inner; y < S - inner; ++y)
      for (int x = inner; x < S - inner; ++x) {
        v.push_back(I[size_t(y) * size_t(S) + size_t(x)]);
        sum += v.back();
      }
    std::sort(v.begin(), v.end());
    e.av = sum / double(v.size());
    e.vmin = v[v.size() / 20];
    e.vmax = v[v.size() - 1 - v.size() / 20];
  }
};

using Pencils = std::map<std::string, std::shared_ptr<Pencil>>;

// Candidates: series of passes laid one at a time on a clean swatch, each pass measured
// (6.3.1: darker values take more passes).
void series(Swatch& sw, const ShadingSpec& shading, Pencils& pencils, const std::string& grade, double p,
            std::vector<ToneEntry>& candidates) {
  ToneEntry e;
  e.grade = grade;
  e.pressure = p;
  auto& pen = pencils[grade];
  if (!pen) pen = make_pencil(shading.pencil, grade);
  sw.paper.clear();
  for (int np = 1; np <= shading.chart.max_passes; ++np) {
    e.passes = np;
    DabBatch b;
    shade_area_dabs(b, sw.area, shading, e, *pen, 1.0, sw.r, sw.dpi, 0x51a7c4u, np - 1);
    sw.paper.apply(b);
    sw.measure(e);
    candidates.push_back(e);
  }
}

std::vector<ToneEntry> candidates(Swatch& sw, const ShadingSpec& shading, Pencils& pencils, int n, double top) {
  const ChartSpec& cs = shading.chart;
  std::vector<ToneEntry> out;
  if (cs.approach == ChartApproach::Single) {
    // one pencil; the pressure of a value is p = 1 - av (6.3.1 a), for values spread over the
    // range, and full pressure for the darkest
    const std::string grade = shading.pencil.get_string("grade");
    for (int k = 0; k < n; ++k)
      series(sw, shading, pencils, grade, std::clamp(1 - (0.1 + (top - 0.1) * k / std::max(n - 1, 1)), 0.05, 1.0), out);
    series(sw, shading, pencils, grade, 1.0, out);
  } else {
    // grades from the softest to the hardest (whatever order the scene lists), one pressure
    std::vector<std::string> grades = cs.grades;
    std::stable_sort(grades.begin(), grades.end(),
                     [](const std::string& x, const std::string& y) { return grade_index(x) > grade_index(y); });
    grades.erase(std::unique(grades.begin(), grades.end()), grades.end());
    for (const auto& g : grades) series(sw, shading, pencils, g, cs.pressure, out);
    // the light end: the hardest grade held more lightly, as an artist lays the lightest values
    // (the palette only; the chart's entries keep one pressure)
    for (double f : {0.5, 0.25}) series(sw, shading, pencils, grades.back(), cs.pressure * f, out);
  }
  if (out.empty()) fail(PLB_ERROR_INVALID_OPERATION, "the chart's pencils leave no tone on this paper");
  return out;
}

// Values evenly spread from the darkest to `top`, each the candidate nearest to its target
// among those darker than the value before: the chart is monotone by what was measured.
std::vector<ToneEntry> pick_entries(const std::vector<ToneEntry>& candidates, double white, int n, double top,
                                    bool single) {
  double dark = 1;
  for (const auto& c : candidates) dark = std::min(dark, c.av);
  std::vector<ToneEntry> entries;
  double lighter = white;
  for (int k = n - 1; k >= 0; --k) {
    const double target = dark + (std::max(top, dark) - dark) * (n > 1 ? double(k) / double(n - 1) : 0);
    // distance to the target; with one pencil, also to the rule p = 1 - av; then fewer passes
    const auto cost = [&](const ToneEntry& c) {
      return std::fabs(c.av - target) + (single ? 0.1 * std::fabs(c.pressure - (1 - c.av)) : 0) + 1e-4 * c.passes;
    };
    const ToneEntry* best = nullptr;
    for (const auto& c : candidates)
      if (c.av < lighter - 0.003 && (!best || cost(c) < cost(*best))) best = &c;
    if (!best) break;  // the pencils reach no darker value: a shorter chart
    entries.insert(entries.begin(), *best);
    lighter = best->av;
  }
  return entries;
}

// The chart as an image: each entry's swatch again, side by side (fig. 6.8).
// A chart may hold fewer entries than asked (the pencils reach no darker value): the image has
// one swatch per entry it holds, the white last.
void chart_image(ToneChart& chart, Swatch& sw, const ShadingSpec& shading, Pencils& pencils, float white) {
  const int S = sw.S, size = int(chart.entries.size()), n = size - 1;
  chart.image.assign(size_t(S) * size_t(S) * size_t(size), white);
  for (int i = 0; i < n; ++i) {
    const ToneEntry& e = chart.entries[size_t(i)];
    sw.paper.clear();
    DabBatch b;
    shade_area_dabs(b, sw.area, shading, e, *pencils[e.grade], 1.0, sw.r, sw.dpi, 0x51a7c4u);
    sw.paper.apply(b);
    sw.paper.read(PLB_FIELD_INTENSITY, sw.I.data());
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x)
        chart.image[size_t(y) * size_t(S) * size_t(size) + size_t(i) * size_t(S) + size_t(x)] = sw.I[size_t(y) * size_t(S) + size_t(x)];
  }
}

std::shared_ptr<const ToneChart> build_chart(const std::shared_ptr<Device>& device, const ParamSet& paper,
                                             const ShadingSpec& shading, bool pressure_scales) {
  auto chart = std::make_shared<ToneChart>();
  const double dpi = paper.get_float("dpi");
  const double r = shading_tip_radius(make_pencil(shading.pencil, "")->state(), dpi, shading.method);
  // the swatch (at most kMaxSwatch cells) must keep a measured inside of 16 cells or more past
  // the tip's reach from its border: at 3600 dpi the tip passed the whole swatch, which left
  // nothing to measure (a crash), and near it charts took minutes on a 16-cell paper
  constexpr double kMaxRadius = (kMaxSwatch - 16) / 2.0 - 1;
  if (!(r <= kMaxRadius))
    fail(PLB_ERROR_OUT_OF_RANGE, "at " + number_text(dpi) + " dpi the shading's tip is " + number_text(std::round(2 * r)) +
                                     " cells across, too wide for the tone chart's swatch of " +
                                     std::to_string(kMaxSwatch) + " cells: use at most " +
                                     number_text(std::floor(dpi * kMaxRadius / r)) + " dpi for this pencil");
  Swatch sw(device, paper, r);
  chart->swatch = sw.S;
  Pencils pencils;
  ToneEntry white;
  sw.paper.clear();
  sw.measure(white);
  white.passes = 0;
  const int n = shading.chart.size - 1;  // simulated entries; the last one is the white of the paper
  const double top = std::min(0.92, white.av - 0.02);
  const std::vector<ToneEntry> cands = candidates(sw, shading, pencils, n, top);
  const bool single = shading.chart.approach == ChartApproach::Single;
  std::vector<ToneEntry> one_pressure;  // a chart of grades shows its one pressure
  for (const auto& c : cands)
    if (single || c.pressure == shading.chart.pressure) one_pressure.push_back(c);
  chart->entries = pick_entries(one_pressure, white.av, n, top, single);
  // each entry at lower pressures, for the tone of a smooth region's cells
  for (ToneEntry& e : chart->entries) {
    if (!pressure_scales) break;
    for (int k = 1; k <= 4; ++k) {
      sw.paper.clear();
      DabBatch b;
      shade_area_dabs(b, sw.area, shading, e, *pencils[e.grade], 0.2 * k, sw.r, sw.dpi, 0x51a7c4u);
      sw.paper.apply(b);
      ToneEntry m;
      sw.measure(m);
      e.scaled_av.push_back(m.av);
    }
  }
  chart->entries.push_back(white);
  chart->palette = cands;
  chart->palette.push_back(white);
  std::stable_sort(chart->palette.begin(), chart->palette.end(),
                   [](const ToneEntry& a, const ToneEntry& b) { return a.av < b.av; });
  chart_image(*chart, sw, shading, pencils, float(white.av));
  return chart;
}

}  // namespace

size_t ToneChart::lookup(double target) const {
  size_t best = 0;
  double err = 1e300;
  for (size_t i = 0; i < entries.size(); ++i) {
    const double e = std::fabs(entries[i].av - target);
    if (e < err) err = e, best = i;
  }
  return best;
}

const ToneEntry& ToneChart::nearest(double target) const {
  const std::vector<ToneEntry>& from = palette.empty() ? entries : palette;
  size_t best = 0;
  for (size_t i = 1; i < from.size(); ++i)
    if (std::fabs(from[i].av - target) < std::fabs(from[best].av - target)) best = i;
  return from[best];
}

double tonal_target(double lighting, double ambient, double dark, double white) {
  const double t = ambient < 1 ? std::clamp((lighting - ambient) / (1 - ambient), 0.0, 1.0) : 1.0;
  return dark + (white - dark) * t;
}

double ToneChart::tone_for(double lighting, double ambient) const {
  return tonal_target(lighting, ambient, entries.front().av, entries.back().av);
}

namespace {

// A chart as bytes for the disk cache: every number as the machine holds it, so that a chart read
// back is the chart built, bit for bit (the key names the build and the device).
void put_bytes(std::string& s, const void* p, size_t n) { s.append(static_cast<const char*>(p), n); }
template <class T>
void put(std::string& s, T v) {
  put_bytes(s, &v, sizeof v);
}
void put_entries(std::string& s, const std::vector<ToneEntry>& es) {
  put<uint64_t>(s, es.size());
  for (const ToneEntry& e : es) {
    put(s, e.vmin), put(s, e.vmax), put(s, e.av), put(s, e.pressure), put<int64_t>(s, e.passes);
    put<uint64_t>(s, e.grade.size()), put_bytes(s, e.grade.data(), e.grade.size());
    put<uint64_t>(s, e.scaled_av.size()), put_bytes(s, e.scaled_av.data(), e.scaled_av.size() * sizeof(double));
  }
}
std::string chart_bytes(const ToneChart& c) {
  std::string s;
  put_entries(s, c.entries);
  put_entries(s, c.palette);
  put<int64_t>(s, c.swatch);
  put<uint64_t>(s, c.image.size()), put_bytes(s, c.image.data(), c.image.size() * sizeof(float));
  return s;
}
// Reads what chart_bytes wrote; false for anything else (every count checked against the bytes
// left before it is used).
class ChartReader {
 public:
  explicit ChartReader(const std::string& s) : s_(s) {}
  bool read(ToneChart& c) {
    int64_t swatch = 0;
    uint64_t n = 0;
    if (!entries(c.entries) || !entries(c.palette) || !get(swatch) || !get(n) || n > left() / sizeof(float)) return false;
    c.swatch = int(swatch);
    c.image.resize(n);
    bytes(c.image.data(), n * sizeof(float));
    return at_ == s_.size() && !c.entries.empty() && swatch > 0 && swatch <= 1 << 16;
  }

 private:
  size_t left() const { return s_.size() - at_; }
  void bytes(void* p, size_t n) {
    if (n) std::memcpy(p, s_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  bool get(T& v) {
    if (left() < sizeof v) return false;
    bytes(&v, sizeof v);
    return true;
  }
  bool entries(std::vector<ToneEntry>& es) {
    uint64_t n = 0;
    if (!get(n) || n > left() / 56) return false;  // an entry takes at least 56 bytes
    es.resize(n);
    for (ToneEntry& e : es) {
      int64_t passes = 0;
      uint64_t len = 0, scaled = 0;
      if (!get(e.vmin) || !get(e.vmax) || !get(e.av) || !get(e.pressure) || !get(passes) || !get(len) || len > left())
        return false;
      e.passes = int(passes);
      e.grade.resize(len);
      bytes(e.grade.data(), len);
      if (!get(scaled) || scaled > left() / sizeof(double)) return false;
      e.scaled_av.resize(scaled);
      bytes(e.scaled_av.data(), scaled * sizeof(double));
    }
    return true;
  }
  const std::string& s_;
  size_t at_ = 0;
};

}  // namespace

std::shared_ptr<const ToneChart> tone_chart(const std::shared_ptr<Device>& device, const ParamSet& paper,
                                            const ShadingSpec& shading, bool pressure_scales, ChartSource* source) {
  const std::string key = std::string(pressure_scales ? "tone chart, pressure scales|" : "tone chart|") +
                          chart_key(paper, shading);
  ChartSource unused;
  ChartSource& from = source ? *source : unused;
  from = ChartSource::Memory;
  if (auto hit = device->results().find<ToneChart>(key)) return hit;
  // then the disk cache, where the device's identity is part of the key (the memory cache is
  // the device's own)
  std::ostringstream disk_key;
  disk_key << "tone chart 1|" << device->kind << '|' << device->name << '|' << device->version << '|'
           << device->compute_units << '|' << key;
  if (const auto bytes = disk_cache_read(disk_key.str())) {
    auto chart = std::make_shared<ToneChart>();
    if (ChartReader(*bytes).read(*chart)) {
      device->results().insert<ToneChart>(key, chart);
      from = ChartSource::Disk;
      return chart;
    }
  }
  auto chart = build_chart(device, paper, shading, pressure_scales);
  from = ChartSource::Built;
  device->results().insert<ToneChart>(key, chart);
  disk_cache_write(disk_key.str(), chart_bytes(*chart));
  return chart;
}

}  // namespace plb
