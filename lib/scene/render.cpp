#include "scene/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "core/budget.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "core/random.h"
#include "scene/line_choice.h"
#include "scene/scan.h"

namespace plb {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using Progress = std::function<void(const std::string& stage, double fraction)>;

// Where a batch is drawn: the step and repetition its strokes are tagged with, and who sees them.
struct BatchPlace {
  int step = 0, repeat = 0;
  const std::string& name;
  const RenderCallbacks& cb;
};

// Applies a batch to the paper and empties it, counting the grains and the strokes (handed to
// the strokes callback first).
void apply(Paper& paper, DabBatch& batch, RenderReport& rep, const BatchPlace& at) {
  for (StrokeRun& r : batch.strokes) {
    r.tag.step = at.step, r.tag.repeat = at.repeat;
    (r.tag.kind == PLB_STROKE_OUTLINE ? rep.outline_strokes : rep.shading_strokes) += 1;
  }
  if (at.cb.strokes && !at.cb.strokes(batch, at.name))
    fail(PLB_ERROR_CANCELLED, "rendering was cancelled by the strokes callback");
  paper.apply(batch);
  rep.grains += paper.last_apply().grains;
  batch.clear();
}

struct StepRun {
  const StepSpec& st;
  const std::vector<ShadedArea>& areas;  // the analysis's, less the cells the lines take
  const ToneChart* chart;
  std::vector<std::shared_ptr<Pencil>> outline_pencils;
  std::map<std::string, std::shared_ptr<Pencil>> shade_pencils;
  double dpi;
  double ambient;  // the light's: lighting at or below it takes the scene's darkest tone
  double dark;     // the darkest tone of every step's chart: one tonal range for all steps
};

// The mean tone of each area as the paper has it now, over its interior: the cells 6 cells or
// more inside it (the 3x3 points 6 cells apart around a cell all in the area), where the shading
// and not the outline along the border decides the tone. An area too thin for an interior of 64
// cells is measured over all its cells.
std::vector<double> area_tones(Paper& paper, const std::vector<ShadedArea>& areas) {
  std::vector<float> I(size_t(paper.width()) * size_t(paper.height()));
  paper.read(PLB_FIELD_INTENSITY, I.data());
  constexpr int r = 6;
  std::vector<double> tone(areas.size(), 1.0);
  for (size_t k = 0; k < areas.size(); ++k) {
    const ShadedArea& ar = areas[k];
    const int bw = ar.x1 - ar.x0, bh = ar.y1 - ar.y0;
    const auto in = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < bw && y < bh && ar.mask[size_t(y) * size_t(bw) + size_t(x)] != 0;
    };
    double all = 0, inner = 0;
    size_t n_all = 0, n_inner = 0;
    for (int y = 0; y < bh; ++y)
      for (int x = 0; x < bw; ++x) {
        if (!in(x, y)) continue;
        const double v = I[size_t(ar.y0 + y) * size_t(paper.width()) + size_t(ar.x0 + x)];
        all += v, ++n_all;
        bool interior = true;
        for (int dy = -r; dy <= r && interior; dy += r)
          for (int dx = -r; dx <= r && interior; dx += r) interior = in(x + dx, y + dy);
        if (interior) inner += v, ++n_inner;
      }
    if (n_inner >= 64) tone[k] = inner / double(n_inner);
    else if (n_all) tone[k] = all / double(n_all);
  }
  return tone;
}

// The chart entry that takes an area from the tone it has to its target. Lead laid over lead
// lets through about the product of what each layer lets through, so the layer wanted on white
// paper is white * target / now; an area already at or below its target takes nothing.
// A flat area takes the palette's nearest swatch; a smooth one the chart's entry, which was also
// measured at lighter pressures for the pressure its cells are pressed with (tone_pressure).
const ToneEntry* planned_entry(const ToneChart& chart, double target, double now, bool smooth) {
  const double white = chart.entries.back().av;
  if (now <= target + 0.005) return nullptr;
  const double want = white * target / std::max(now, 1e-6);
  return smooth ? &chart.entries[chart.lookup(want)] : &chart.nearest(want);
}

// One repetition's shading: every area with the chart entry that brings it to its target after
// what earlier steps laid down, in batches of at most 2^18 dabs.
void shade(Paper& paper, StepRun& run, uint32_t seed, RenderReport& rep, const BatchPlace& at,
           const std::function<void(double)>& done) {
  const ToneChart& chart = *run.chart;
  const std::vector<ShadedArea>& areas = run.areas;
  const std::vector<double> now = area_tones(paper, areas);
  DabBatch batch;
  for (size_t k = 0; k < areas.size(); ++k) {
    const ShadedArea& ar = areas[k];
    const double white = chart.entries.back().av;
    const auto tone = [&](double lighting) { return tonal_target(lighting, run.ambient, run.dark, white); };
    // a smooth area: the layer its darkest cell needs, pressed per cell as its lighting asks
    const ToneEntry* e = planned_entry(chart, tone(ar.darkest), now[k], !ar.lighting.empty());
    if (e && e->passes > 0) {
      auto& pen = run.shade_pencils[e->grade];
      if (!pen) pen = make_pencil(run.st.shading.pencil, e->grade);
      const double r = shading_tip_radius(pen->state(), run.dpi, run.st.shading.method);
      const std::vector<float> cell_pressure = tone_pressure(ar, *e, white, now[k], tone);
      rep.shading_dabs += shade_area_dabs(batch, ar, run.st.shading, *e, *pen, run.st.pressure_scale, r, run.dpi,
                                          hash4(seed, uint32_t(ar.region), ar.shadow ? 1u : 0u, 911), 0,
                                          cell_pressure.empty() ? nullptr : &cell_pressure);
    }
    if (!batch.dabs.empty() && (batch.dabs.size() >= (size_t(1) << 18) || k + 1 == areas.size())) {
      apply(paper, batch, rep, at);
      done(double(k + 1) / double(areas.size()));
    }
  }
}

// The tone value chart of every step that shades.
std::vector<std::shared_ptr<const ToneChart>> step_charts(const std::shared_ptr<Device>& device, const SceneSpec& scene,
                                                          const ParamSet& paper, bool smooth, const Progress& progress,
                                                          RenderReport& rep) {
  std::vector<std::shared_ptr<const ToneChart>> charts(scene.steps.size());
  for (size_t i = 0; i < scene.steps.size(); ++i)
    if (scene.steps[i].shading.method != ShadingMethod::None) {
      ChartSource from;
      charts[i] = tone_chart(device, paper, scene.steps[i].shading, smooth, &from);
      rep.charts_built += from == ChartSource::Built;
      rep.charts_from_disk += from == ChartSource::Disk;
      progress("tone value charts", 0.05 + 0.1 * double(i + 1) / double(scene.steps.size()));
    }
  return charts;
}

// The scene's one tonal range: from the darkest tone of every step's chart to the paper's white
// (shades false when no step shades).
struct TonalRange {
  double dark = 1, white = 1;
  bool shades = false;
};
TonalRange tonal_range(const std::vector<std::shared_ptr<const ToneChart>>& charts) {
  TonalRange r;
  for (const auto& c : charts)
    if (c) r.dark = std::min(r.dark, c->entries.front().av), r.white = c->entries.back().av, r.shades = true;
  return r;
}

// Each area's target on the scene's tonal range beside the tone the drawing reached.
std::vector<AreaTone> area_report(Paper& paper, const SceneSpec& scene, const SceneAnalysis& an,
                                  const std::vector<std::shared_ptr<const ToneChart>>& charts) {
  const TonalRange range = tonal_range(charts);
  if (!range.shades) return {};
  const std::vector<double> now = area_tones(paper, an.areas);
  std::vector<AreaTone> out;
  for (size_t k = 0; k < an.areas.size(); ++k) {
    const ShadedArea& ar = an.areas[k];
    out.push_back({ar.region, ar.shadow, ar.cells, tonal_target(ar.target, scene.light.ambient, range.dark, range.white), now[k]});
  }
  return out;
}

// The areas less the cells of the lines the steps lay (outline steps other than sketchy:
// a sketch's construction lines are shaded over).
std::vector<ShadedArea> areas_beside_lines(const SceneSpec& scene, const SceneAnalysis& an, int width, int height,
                                           double dpi) {
  std::vector<LineSpec> lines;
  for (const StepSpec& st : scene.steps) {
    const OutlineSpec& o = st.outline;
    if (o.method == OutlineMethod::None || o.method == OutlineMethod::Sketchy || o.pencils.empty()) continue;
    lines.push_back({o.edges, line_width_cells(make_pencil(o.pencils.front(), "")->state(), dpi),
                     o.method == OutlineMethod::Accented});
  }
  std::vector<ShadedArea> areas = an.areas;
  if (lines.empty()) return areas;
  const std::vector<uint8_t> band = line_band(an.segments, lines, width, height);
  for (ShadedArea& ar : areas) {
    const int bw = ar.x1 - ar.x0;
    for (int y = ar.y0; y < ar.y1; ++y)
      for (int x = ar.x0; x < ar.x1; ++x) {
        uint8_t& m = ar.mask[size_t(y - ar.y0) * size_t(bw) + size_t(x - ar.x0)];
        if (m && band[size_t(y) * size_t(width) + size_t(x)]) m = 0, --ar.cells;
      }
  }
  return areas;
}

void draw_steps(Paper& paper, const SceneSpec& scene, const SceneAnalysis& an,
                const std::vector<std::shared_ptr<const ToneChart>>& charts, const RenderCallbacks& cb,
                const Progress& progress, RenderReport& rep) {
  const double dpi = paper.committed().get_float("dpi");
  size_t units = 0;
  for (const auto& st : scene.steps) units += size_t(st.repeat);
  size_t unit = 0;
  const double dark = tonal_range(charts).dark;
  const std::vector<ShadedArea> areas = areas_beside_lines(scene, an, paper.width(), paper.height(), dpi);
  for (size_t si = 0; si < scene.steps.size(); ++si) {
    const StepSpec& st = scene.steps[si];
    StepRun run{st, areas, charts[si].get(), {}, {}, dpi, scene.light.ambient, dark};
    for (const auto& p : st.outline.pencils) run.outline_pencils.push_back(make_pencil(p, ""));
    for (int rpt = 0; rpt < st.repeat; ++rpt, ++unit) {
      const std::string stage = "step " + std::to_string(si + 1) + (st.name.empty() ? "" : " (" + st.name + ")");
      const double f0 = 0.15 + 0.85 * double(unit) / double(units), f1 = 0.15 + 0.85 * double(unit + 1) / double(units);
      progress(stage, f0);
      const uint32_t seed = hash4(scene.seed, uint32_t(si), uint32_t(rpt), 907);
      auto to = std::chrono::steady_clock::now();
      DabBatch batch;
      const BatchPlace at{int(si), rpt, st.name, cb};
      rep.outline_dabs += outline_dabs(batch, an.segments, st.outline, run.outline_pencils, st.pressure_scale, dpi, seed);
      apply(paper, batch, rep, at);
      rep.outline_seconds += seconds_since(to);
      if (run.chart) {
        auto ts = std::chrono::steady_clock::now();
        shade(paper, run, seed, rep, at, [&](double f) { progress(stage, f0 + (f1 - f0) * f); });
        rep.shading_seconds += seconds_since(ts);
      }
      if (cb.frame) cb.frame(int(si), rpt, st.name, paper);
      progress(stage, f1);
    }
  }
}

}  // namespace

void scene_paper_size(const SceneSpec& scene, const Mesh& mesh, int& width, int& height) {
  check_field(Field::PaperMm, scene.paper_mm);
  check_field(Field::PaperSize, scene.size);
  check_field(Field::PaperAspect, scene.aspect);
  // the simulation's cells: one per grain, dpi of them per inch
  const double dpi = scene.paper.get_float("dpi"), cells = std::round(scene.paper_mm * dpi / 25.4);
  if (!(cells >= kMinPaperSize && cells <= kMaxPaperSize))
    fail(PLB_ERROR_OUT_OF_RANGE, "a paper of " + number_text(scene.paper_mm) + " mm at " + number_text(dpi) + " dpi is " +
                                     number_text(cells) + " cells on its longest side; it must be in " +
                                     range_text(Field::PaperSize) + ": choose a smaller paper.size_mm or dpi");
  const int n = int(cells);
  const double aspect = scene.aspect > 0 ? scene.aspect : preferred_aspect(scene.camera, mesh);
  width = aspect >= 1 ? n : std::max(16, int(std::lround(n * aspect)));
  height = aspect >= 1 ? std::max(16, int(std::lround(n / aspect))) : n;
}

namespace {

// The report's sizes: the paper's in mm, its cells per mm, the output's pixels and pixels per mm
// (and a notice when the output is finer than the grain).
void report_sizes(RenderReport& rep, const SceneSpec& scene, double dpi) {
  const double cells_per_mm = dpi / 25.4;
  rep.cells_per_mm = cells_per_mm;
  rep.paper_width_mm = rep.width / cells_per_mm, rep.paper_height_mm = rep.height / cells_per_mm;
  output_size(scene.size, rep.width, rep.height, rep.output_width, rep.output_height);
  rep.output_pixels_per_mm = rep.output_width / rep.paper_width_mm;
  if (rep.output_width > rep.width)
    rep.notices.push_back("the output (" + std::to_string(rep.output_width) + "x" + std::to_string(rep.output_height) +
                          " px) is finer than the paper's grain (" + std::to_string(rep.width) + "x" +
                          std::to_string(rep.height) + " cells): its pixels are interpolated between the cells");
}

}  // namespace

std::unique_ptr<Paper> render_scene(const std::shared_ptr<Device>& device, const SceneSpec& scene0,
                                    const RenderCallbacks& cb, RenderReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneSpec scene = scene0;
  if (scene.steps.empty()) scene.steps = default_steps();
  for (auto& st : scene.steps) apply_method_defaults(st);
  validate_scene(scene);
  RenderReport rep;
  const Progress progress = [&](const std::string& stage, double f) {
    if (cb.progress && !cb.progress(stage, std::clamp(f, 0.0, 1.0)))
      fail(PLB_ERROR_CANCELLED, "rendering was cancelled during " + stage);
  };
  progress("model", 0);
  Mesh mesh;
  // the programs visibility needs build while the model is read and planned
  const int builds0 = device->program_builds();
  const double build_s0 = device->build_seconds();
  // a render that fails leaves no build running behind it (a caller may exit at once)
  struct WaitBuilds {
    const Device& device;
    ~WaitBuilds() { device.wait_builds(); }
  } wait_builds{*device};
  device->prebuild_visibility();
  try {
    mesh = load_obj(scene.model, scene.up);
  } catch (const Error& e) {
    if (scene.confined) fail(e.code(), "cannot read the model");  // a confined scene's errors name no file
    throw;
  }
  rep.notices = mesh.notices;
  rep.faces = mesh.faces.size(), rep.triangles = mesh.triangles.size(), rep.edges = mesh.edges.size();
  int W, H;
  scene_paper_size(scene, mesh, W, H);
  rep.width = W, rep.height = H;
  // the plan against the host budget, before anything large is made: the paper's fields, the
  // analysis's buffers and the output, per cell (measured 42-66 bytes a cell for the cube at
  // 600-1800 dpi; 64 planned)
  const uint64_t plan = uint64_t(W) * uint64_t(H) * 64, budget = max_render_bytes();
  if (plan > budget)
    over_budget("a render on a paper of " + std::to_string(W) + "x" + std::to_string(H) + " cells", plan >> 20,
                budget >> 20, "MiB", "PLUMBAGO_MAX_MEMORY_MB");
  report_sizes(rep, scene, scene.paper.get_float("dpi"));
  const View view = make_view(scene.camera, mesh, W, H);
  // the paper first: a paper too large for the device fails before any work
  auto paper = std::make_unique<Paper>(device, W, H);
  paper->pending = scene.paper;
  try {
    paper->commit();
  } catch (const Error& e) {
    if (scene.confined && e.code() == PLB_ERROR_IO) fail(e.code(), "cannot read the paper's height image");
    throw;
  }
  paper->prebuild();  // the drawing's programs, beside visibility and the charts
  progress("visibility", 0.01);
  AnalysisOptions ao;
  ao.crease_angle = scene.crease_angle, ao.coplanar_angle = scene.coplanar_angle, ao.shadows = scene.light.shadows;
  SceneAnalysis an = analyse_scene(*device, mesh, view, scene.light, ao);
  if (an.visible_faces == 0)
    fail(PLB_ERROR_INVALID_OPERATION, "no part of the model is in front of the camera and on the paper");
  rep.visibility_seconds = an.seconds;
  rep.visible_faces = an.visible_faces, rep.regions = size_t(an.regions), rep.visible_regions = an.visible_regions;
  rep.visible_edges = an.visible_edges, rep.segments = an.segments.size(), rep.areas = an.areas.size();
  an.segments = choose_scene_lines(an, mesh, scene, paper->committed());  // what the outline draws
  progress("tone value charts", 0.05);
  const auto tc = std::chrono::steady_clock::now();
  // the pressure scales of the charts only where a smooth area will use them
  bool smooth = false;
  for (const ShadedArea& ar : an.areas) smooth = smooth || !ar.lighting.empty();
  const auto charts = step_charts(device, scene, paper->committed(), smooth, progress, rep);
  rep.chart_seconds = seconds_since(tc);
  draw_steps(*paper, scene, an, charts, cb, progress, rep);
  rep.area_tones = area_report(*paper, scene, an, charts);
  rep.area_tone_count = rep.area_tones.size();
  rep.total_seconds = seconds_since(t0);
  rep.programs_built = size_t(device->program_builds() - builds0);
  rep.build_seconds = device->build_seconds() - build_s0;
  rep.device_bytes = paper->bytes();
  if (report) *report = rep;
  return paper;
}

}  // namespace plb
