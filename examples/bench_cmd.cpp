#include "bench_cmd.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include <sys/resource.h>

#include "cli_paths.h"
#include "image_cmd.h"
#include "json_file.h"
#include "swatch.h"
#include "plumbago/plumbago.hpp"

namespace plbcli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Result {
  double seconds = 0, dabs = 0, grains = 0, bytes = 0;
  int width = 0, height = 0;
  std::vector<float> I;
};

// Adds a stroke or mark; a failure is reported as `what`.
void add_mark(plumbago::Batch& b, const plumbago::Pencil& pen, const char* json, const char* what) {
  try {
    b.add_stroke(pen, json);
  } catch (const plumbago::ApiError&) {
    throw std::runtime_error(what);
  }
}

// Adds a hatching mark of 100 strokes over the 100x100 region at (x0, y0), clipped to it.
void hatch_region(plumbago::Batch& b, const plumbago::Pencil& pen, int x0, int y0, int seed) {
  char json[420];
  std::snprintf(json, sizeof json,
                R"({"type": "hatching", "path": [[%d, %d], [%d, %d]], "extent": 90, "d": 0.01,
                    "theta": 30, "noise": 0.2, "seed": %d, "character": {"pressure": 0.6, "slant": 45},
                    "clip": [[%d, %d], [%d, %d], [%d, %d], [%d, %d]]})",
                x0 + 5, y0 + 50, x0 + 95, y0 + 50, seed, x0 + 10, y0 + 10, x0 + 90, y0 + 10, x0 + 90, y0 + 90,
                x0 + 10, y0 + 90);
  add_mark(b, pen, json, "bench: hatching mark");
}

// A fresh paper with the workload's parameters and the mode.
plumbago::Paper paper(const plumbago::Device& dev, int w, int h, const std::string& mode, unsigned seed) {
  plumbago::Paper p(dev, w, h);
  p.set("texture", std::string("semi-rough")).set("seed", int(seed & 0x7fffffff)).set("accuracy", mode).commit();
  return p;
}

Result finish(plumbago::Paper& p, double seconds, double dabs, double grains) {
  Result r;
  r.seconds = seconds;
  r.dabs = dabs;
  r.grains = grains;
  r.bytes = double(p.number("memory_mb")) * 1024 * 1024;
  r.I = p.read(plumbago::Field::Intensity);
  r.width = p.width();
  r.height = p.height();
  return r;
}

double stat(const plumbago::Paper& p, const char* name) { return double(p.number(name)); }

// The workloads. Each returns the drawing and what it cost; `quick` makes them small.
Result hatch200(const plumbago::Device& dev, const std::string& mode, bool quick, unsigned seed) {
  const int size = quick ? 256 : 512, strokes = quick ? 50 : 200;
  plumbago::Pencil pen(dev);
  pen.set("grade", std::string("2B")).set("tip", std::string("typical")).commit();
  plumbago::Batch b(dev);
  std::vector<float> rec;
  const float spacing = float(size - 16) / float(strokes);
  for (int s = 0; s < strokes; ++s) {
    const float y = 8.f + spacing * (float(s) + 0.5f);
    for (float x = 8.f; x < float(size - 8); x += 1.f) rec.insert(rec.end(), {x, y, 0.6f, 30.f, 0.f});
  }
  b.add_dabs(pen, rec.data(), rec.size() / 5);
  auto p = paper(dev, size, size, mode, seed);
  p.apply(b);  // the first run builds the program
  p.clear();
  p.apply(b);
  return finish(p, stat(p, "last_apply_seconds"), stat(p, "last_apply_dabs"), stat(p, "last_apply_grains"));
}

Result hatching10k(const plumbago::Device& dev, const std::string& mode, bool quick, unsigned seed) {
  const int n = quick ? 5 : 10;  // n x n marks of 100 strokes
  plumbago::Pencil pen(dev);
  pen.set("grade", std::string("2B")).commit();
  plumbago::Batch b(dev);
  for (int my = 0; my < n; ++my)
    for (int mx = 0; mx < n; ++mx) hatch_region(b, pen, mx * 100, my * 100, my * n + mx + 1);
  auto p = paper(dev, n * 100, n * 100, mode, seed);
  p.apply(b);
  return finish(p, stat(p, "last_apply_seconds"), stat(p, "last_apply_dabs"), stat(p, "last_apply_grains"));
}

Result mass(const plumbago::Device& dev, const std::string& mode, bool quick, unsigned seed) {
  const int size = quick ? 384 : 1024;
  plumbago::Pencil pen(dev);
  pen.set("grade", std::string("2B")).commit();
  plumbago::Batch b(dev);
  char json[400];
  // mass shading (6.3.4): one zigzag across the whole paper, strokes 2.5 cells apart, slant 35
  std::snprintf(json, sizeof json,
                R"({"type": "zigzag", "path": [[0, %d], [%d, %d]], "extent": %d, "d": %.6f, "l": 1,
                    "t1": 1, "t2": 0, "spacing": 2, "seed": 3, "character": {"pressure": 0.6, "slant": 35}})",
                size / 2, size, size / 2, size, 2.5 / size);
  add_mark(b, pen, json, "bench: mass mark");
  auto p = paper(dev, size, size, mode, seed);
  p.apply(b);
  return finish(p, stat(p, "last_apply_seconds"), stat(p, "last_apply_dabs"), stat(p, "last_apply_grains"));
}

// The scenes were checked before any work (check_scenes); reading them can still fail.
nlohmann::json read_scene(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name + ".json";
  try {
    return nlohmann::json::parse(plumbago::read_file(path, kMaxJsonFileBytes));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("bench: '" + path + "': " + e.what());
  }
}

// The paper (mm) that is `cells` cells at the scene's dpi (127 unless it says): the bench times
// papers of as many cells as the output has pixels.
double paper_mm_of(const nlohmann::json& scene, int cells) {
  const auto& p = scene["paper"];
  const double dpi = p.is_object() && p.contains("dpi") && p["dpi"].is_number() ? p["dpi"].get<double>() : 127.0;
  return cells * 25.4 / dpi;
}

Result scene(const plumbago::Device& dev, const std::string& mode, bool quick, const std::string& dir,
             const std::string& name) {
  nlohmann::json j = read_scene(dir, name);
  j["paper"]["size"] = quick ? 384 : 2048;
  j["paper"]["size_mm"] = paper_mm_of(j, quick ? 384 : 2048);
  j["paper"]["accuracy"] = mode;
  const std::string text = j.dump();
  plumbago::RenderReport rep;
  plumbago::Paper p = plumbago::render_scene_json(dev, text, dir, nullptr, &rep);
  Result r;
  r.seconds = rep.totalSeconds;
  r.dabs = double(rep.outlineDabs + rep.shadingDabs);
  r.grains = double(rep.grains);
  r.bytes = double(rep.deviceBytes);
  r.width = rep.width, r.height = rep.height;
  r.I = p.read(plumbago::Field::Intensity);
  return r;
}

Result image(const plumbago::Device& dev, const std::string& mode, bool quick, unsigned seed) {
  const int size = quick ? 256 : 1024;
  const std::string tmp = "plumbago-bench-sphere.png";
  write_test_image("sphere", size, tmp);
  const plumbago::GreyImage grey = plumbago::read_image(tmp);
  const int w = grey.width, h = grey.height;
  const std::vector<float>& img = grey.pixels;
  std::remove(tmp.c_str());
  plumbago::Pencil pen(dev), stump(dev), eraser(dev);
  pen.set("grade", std::string("2B")).commit();
  stump.set("tool", std::string("stump")).set("width_mm", 2.f).commit();
  eraser.set("tool", std::string("eraser")).set("width_mm", 3.f).commit();
  auto p = paper(dev, w, h, mode, seed);
  auto t0 = Clock::now();
  double dabs = 0, grains = 0;
  p.draw_image_tone(pen, img, 0.7f);
  dabs += stat(p, "last_apply_dabs"), grains += stat(p, "last_apply_grains");
  const PlbSmudgeOptions so = plumbago::default_smudge_options();
  p.smudge_image(stump, &eraser, img, &so);
  dabs += stat(p, "last_apply_dabs"), grains += stat(p, "last_apply_grains");
  return finish(p, since(t0), dabs, grains);
}

struct Row {
  std::string workload, mode, device;
  Result r;
  double err_mean = 0, err_max = 0, psnr = INFINITY;
  double blur_mean = 0, blur_max = 0;  // the same, after a blur of sigma 3 cells: what the eye sees
  double cpu = 0;                      // process CPU seconds over wall seconds during the run
};

void compare(Row& row, const std::vector<float>& exact) {
  double s = 0, s2 = 0, mx = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    const double d = std::fabs(double(row.r.I[i]) - double(exact[i]));
    s += d, s2 += d * d, mx = std::max(mx, d);
  }
  const double n = double(std::max<size_t>(exact.size(), 1));
  row.err_mean = s / n, row.err_max = mx;
  row.psnr = s2 > 0 ? 10 * std::log10(1.0 / (s2 / n)) : INFINITY;
  plumbago::GreyImage a, b;
  a.width = b.width = row.r.width, a.height = b.height = row.r.height;
  a.pixels = row.r.I, b.pixels = exact;
  const PlbImageMetrics m = plumbago::measure_image(a, &b);
  row.blur_mean = m.toneError, row.blur_max = m.toneErrorMax;
}

// CPU seconds of this process so far (user + system, every thread).
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

const std::vector<std::string> kWorkloads = {"hatching-200", "hatching-10k", "mass", "church-2048", "desk-2048", "image-1mp"};
const std::vector<std::string> kFigureScenes = {"church", "cube_mass", "cube_hatching", "cube_feathering",
                                                "parallelepipeds", "desk", "chair", "sphere"};

using DeviceList = std::vector<std::pair<std::string, plumbago::Device>>;

Result run_workload(const std::string& w, const plumbago::Device& d, const std::string& mode, bool quick, unsigned seed,
                    const std::string& scenes) {
  if (w == "hatching-200") return hatch200(d, mode, quick, seed);
  if (w == "hatching-10k") return hatching10k(d, mode, quick, seed);
  if (w == "mass") return mass(d, mode, quick, seed);
  if (w == "church-2048") return scene(d, mode, quick, scenes, "church");
  if (w == "desk-2048") return scene(d, mode, quick, scenes, "desk");
  return image(d, mode, quick, seed);
}

// The folder of the scenes the run needs, checked before any work: a missing one fails at once,
// not after the workloads before it.
std::string check_scenes(const BenchOptions& o, const std::vector<std::string>& workloads) {
  std::vector<std::string> needed;
  for (const auto& w : workloads)
    if (w == "church-2048" || w == "desk-2048") needed.push_back(w.substr(0, w.find('-')));
  if (o.figures) needed.insert(needed.end(), kFigureScenes.begin(), kFigureScenes.end());
  if (needed.empty()) return o.scenes;
  const std::string dir = o.scenes.empty() ? bundled_scenes_dir() : o.scenes;
  if (dir.empty())
    throw std::runtime_error("bench: the bundled scenes are not installed beside the program; give their folder with "
                             "--scenes DIR, or skip them (--no-figures, and workloads without church-2048, desk-2048)");
  for (const auto& n : needed) {
    try {
      plumbago::read_file(dir + "/" + n + ".json", kMaxJsonFileBytes);
    } catch (const plumbago::ApiError& e) {
      throw std::runtime_error("bench: no scene '" + dir + "/" + n + ".json'; give the folder of the scenes with --scenes DIR (" +
                               e.what() + ")");
    }
  }
  return dir;
}

// The reference and the loop run exact only; the loop only the drawing workloads (a render's
// other stages are not its to bound).
std::vector<std::string> device_modes(const std::string& device, const std::vector<std::string>& modes,
                                      const std::string& workload) {
  if (device == "loop") {
    const bool drawing = workload == "hatching-200" || workload == "hatching-10k" || workload == "mass";
    return drawing ? std::vector<std::string>{"exact"} : std::vector<std::string>{};
  }
  return device == "reference" ? std::vector<std::string>{"exact"} : modes;
}

// The summary lines of a workload: exact against the reference's speed and the loop's time.
void print_ratios(const std::vector<Row>& rows, const std::string& w) {
  double tref = 0, texact = 0, tloop = 0, gloop = 0;
  for (const auto& r : rows)
    if (r.workload == w) {
      if (r.device == "reference") tref = r.r.seconds;
      else if (r.device == "loop") tloop = r.r.seconds, gloop = r.r.grains / r.r.seconds;
      else if (r.mode == "exact") texact = r.r.seconds;
    }
  if (tref > 0 && texact > 0) std::printf("%-13s exact on the device: %.2fx the reference's speed\n", w.c_str(), tref / texact);
  if (tloop > 0 && texact > 0)
    std::printf("%-13s exact on the device: %.2fx the loop's time (the loop: %.3g grains/s on one thread)\n", w.c_str(),
                texact / tloop, gloop);
}

// The workloads x modes table; errors against the first (exact) run of each workload.
std::vector<Row> run_table(const BenchOptions& o, const std::vector<std::string>& workloads,
                           const std::vector<std::string>& modes, const DeviceList& devices, const std::string& name,
                           const std::string& scenes) {
  std::vector<Row> rows;
  std::printf("plumbago bench%s on %s; errors are intensity differences from exact on the same device\n",
              o.quick ? " --quick" : "", name.c_str());
  std::printf("%-13s %-11s %-10s %9s %6s %10s %11s %8s %9s %9s %7s %9s %9s\n", "workload", "mode", "device", "time s",
              "cpu/s", "dabs/s", "grains/s", "MiB", "err mean", "err max", "PSNR", "blur mean", "blur max");
  for (const auto& w : workloads) {
    std::vector<float> exact;
    for (const auto& d : devices)
      for (const auto& mode : device_modes(d.first, modes, w)) {
        Row row;
        row.workload = w, row.mode = mode;
        row.device = (d.first == "reference" || d.first == "loop") ? d.first : "device";
        const double c0 = cpu_seconds();
        const auto t0 = Clock::now();
        row.r = run_workload(w, d.second, mode, o.quick, o.seed, scenes);
        row.cpu = (cpu_seconds() - c0) / std::max(since(t0), 1e-9);
        if (exact.empty()) exact = row.r.I;
        compare(row, exact);
        std::printf("%-13s %-11s %-10s %9.3f %6.2f %10.4g %11.4g %8.1f %9.5f %9.5f %7s %9.5f %9.5f\n", w.c_str(),
                    mode.c_str(), row.device.c_str(), row.r.seconds, row.cpu, row.r.dabs / row.r.seconds,
                    row.r.grains / row.r.seconds, row.r.bytes / (1024.0 * 1024.0), row.err_mean, row.err_max,
                    std::isinf(row.psnr) ? "inf" : std::to_string(int(std::lround(row.psnr))).c_str(), row.blur_mean,
                    row.blur_max);
        std::fflush(stdout);
        rows.push_back(std::move(row));
      }
    print_ratios(rows, w);
  }
  return rows;
}

// How cost grows: with paper area (the same 1,000 strokes) and with dabs (the same paper).
nlohmann::json run_scaling(const BenchOptions& o, const plumbago::Device& dev, const std::string& name) {
  nlohmann::json scaling = nlohmann::json::array();
  std::printf("\nscaling (exact on %s): time of commit + apply + read-back\n", name.c_str());
  std::printf("%-28s %10s %12s %10s %12s\n", "case", "paper", "dabs", "time s", "us per dab");
  plumbago::Pencil pen(dev);
  pen.set("grade", std::string("2B")).commit();
  auto measure = [&](const std::string& label, int side, int strokes) {
    plumbago::Batch b(dev);
    const int per_row = std::max(1, side / 100);
    for (int m = 0; m < strokes / 100; ++m) hatch_region(b, pen, (m % per_row) * 100, ((m / per_row) % per_row) * 100, m + 1);
    auto t0 = Clock::now();
    auto p = paper(dev, side, side, "exact", o.seed);
    p.apply(b);
    auto I = p.read(plumbago::Field::Intensity);
    const double s = since(t0);
    std::printf("%-28s %5dx%-5d %12zu %10.3f %12.3f\n", label.c_str(), side, side, b.size(), s, 1e6 * s / double(b.size()));
    scaling.push_back({{"case", label}, {"paper", side}, {"strokes", strokes}, {"dabs", b.size()}, {"seconds", s}});
  };
  for (int side : o.quick ? std::vector<int>{512, 1024} : std::vector<int>{512, 1024, 2048, 4096})
    measure("1,000 strokes, paper grows", side, 1000);
  for (int strokes : o.quick ? std::vector<int>{1000, 10000} : std::vector<int>{1000, 10000, 100000})
    measure(std::to_string(strokes) + " strokes on 2048x2048", 2048, strokes);
  return scaling;
}

// The figures the engine is held to (docs/accuracy.md): a 4096² paper's commit, the swatch
// sheet, every bundled scene at 768 px and the church at 2048 px, whole, on the device.
nlohmann::json run_figures(const plumbago::Device& dev, const std::string& name, unsigned seed, const std::string& scenes) {
  nlohmann::json f;
  std::printf("\nfigures (exact on %s)\n", name.c_str());
  auto t0 = Clock::now();
  {
    plumbago::Paper p(dev, 4096, 4096);
    p.set("texture", std::string("semi-rough")).set("seed", int(seed & 0x7fffffff)).commit();
  }
  f["commit_4096_seconds"] = since(t0);
  std::printf("%-34s %8.3f s\n", "paper 4096x4096 commit (semi-rough)", f["commit_4096_seconds"].get<double>());
  SwatchOptions so;
  so.output = "plumbago-bench-swatch.png";
  so.quiet = true;
  so.seed = seed;
  t0 = Clock::now();
  render_swatch_sheet(dev, so);
  f["swatch_seconds"] = since(t0);
  std::remove(so.output.c_str());
  std::printf("%-34s %8.3f s\n", "swatch sheet (plumbago swatch)", f["swatch_seconds"].get<double>());
  for (const std::string& sc : kFigureScenes)
    for (int size : {768, 2048}) {
      if (size == 2048 && sc != "church") continue;
      nlohmann::json j = read_scene(scenes, sc);
      j["paper"]["size"] = size;
      j["paper"]["size_mm"] = paper_mm_of(j, size);
      plumbago::RenderReport rep;
      const double c0 = cpu_seconds();
      t0 = Clock::now();
      plumbago::render_scene_json(dev, j.dump(), scenes, nullptr, &rep);
      const double wall = since(t0), cpu = (cpu_seconds() - c0) / std::max(wall, 1e-9);
      const std::string key = sc + "_" + std::to_string(size);
      f["scenes"][key] = {{"seconds", rep.totalSeconds}, {"shading_seconds", rep.shadingSeconds}, {"cpu_per_wall", cpu}};
      std::printf("%-34s %8.3f s (shading %.3f s, cpu/wall %.2f)\n", (sc + " at " + std::to_string(size)).c_str(),
                  rep.totalSeconds, rep.shadingSeconds, cpu);
    }
  return f;
}

void write_json(const BenchOptions& o, const std::string& name, const std::vector<Row>& rows,
                const nlohmann::json& scaling, const nlohmann::json& figures) {
  nlohmann::json j = {{"device", name}, {"quick", o.quick}, {"rows", nlohmann::json::array()}, {"scaling", scaling},
                      {"figures", figures}};
  for (const auto& r : rows)
    j["rows"].push_back({{"workload", r.workload},
                         {"mode", r.mode},
                         {"device", r.device},
                         {"seconds", r.r.seconds},
                         {"dabs", r.r.dabs},
                         {"dabs_per_second", r.r.dabs / r.r.seconds},
                         {"grains", r.r.grains},
                         {"grains_per_second", r.r.grains / r.r.seconds},
                         {"memory_mb", r.r.bytes / (1024.0 * 1024.0)},
                         {"error_mean", r.err_mean},
                         {"error_max", r.err_max},
                         {"blurred_error_mean", r.blur_mean},
                         {"blurred_error_max", r.blur_max},
                         {"cpu_per_wall", r.cpu},
                         {"psnr", std::isinf(r.psnr) ? nlohmann::json(nullptr) : nlohmann::json(r.psnr)}});
  plumbago::write_file(o.json, j.dump(2) + "\n");
}

}  // namespace

const std::vector<std::string>& bench_workloads() { return kWorkloads; }

int run_bench(const BenchOptions& o) {
  std::vector<std::string> workloads = o.workloads.empty() ? kWorkloads : o.workloads;
  for (const auto& w : workloads)
    if (std::find(kWorkloads.begin(), kWorkloads.end(), w) == kWorkloads.end())
      throw std::runtime_error("bench: unknown workload '" + w + "' (hatching-200, hatching-10k, mass, church-2048, desk-2048, image-1mp)");
  const std::string scenes = check_scenes(o, workloads);
  prepare_output(o.json, "the results");
  std::vector<std::string> modes = o.modes;
  modes.erase(std::remove(modes.begin(), modes.end(), "exact"), modes.end());
  modes.insert(modes.begin(), "exact");  // every error is measured against exact
  plumbago::Device dev(o.device.empty() ? "opencl" : o.device);
  const std::string name = dev.string("name");
  for (const auto& mode : modes) {  // a wrong mode fails here, not after the workloads before it
    try {
      plumbago::Paper probe(dev, 16, 16);
      probe.set("accuracy", mode).commit();
    } catch (const plumbago::ApiError& e) {
      throw std::runtime_error("bench: --modes: '" + mode + "': " + e.what());
    }
  }
  DeviceList devices = {{name, dev}};
  if (o.reference) devices.push_back({"reference", plumbago::Device("reference")});
  if (o.loop) devices.push_back({"loop", plumbago::Device("host")});
  // Warm-up: every workload and mode once, small, so the timed runs find every kernel variant
  // built (PoCL compiles each set of effect defines and each local size once per process).
  for (const auto& w : workloads)
    for (const auto& d : devices)
      for (const auto& mode : device_modes(d.first, modes, w))
        if (d.first != "reference") run_workload(w, d.second, mode, true, o.seed, scenes);
  const std::vector<Row> rows = run_table(o, workloads, modes, devices, name, scenes);
  nlohmann::json scaling = nlohmann::json::array();
  if (o.scaling && !o.quick) scaling = run_scaling(o, dev, name);  // --quick: the figures, not the curves
  const nlohmann::json figures = o.figures ? run_figures(dev, name, o.seed, scenes) : nlohmann::json::object();
  if (!o.json.empty()) write_json(o, name, rows, scaling, figures);
  return 0;
}

}  // namespace plbcli
