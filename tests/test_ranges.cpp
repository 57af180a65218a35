// Every documented range is safe at its ends (issue 23): tests generated from the field tables,
// not written case by case. Each scene field (lib/scene/fields.h) and each numeric pencil and
// paper parameter (lib/model/params.cpp) is set to its minimum, its maximum and a value near
// each, alone and then with the others at their ends; each run must give a clear error or a
// drawing whose values are in range, within a time and memory budget.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/parallel.h"
#include "model/params.h"
#include "scene/demo_models.h"
#include "scene/fields.h"
#include "scene/render.h"
#include "scene/scene_json.h"
#include "strokes/markmaking.h"
#include "support.h"

using namespace plbtest;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The budget each run is held to: the library's own memory budget set to 256 MiB (renders that
// plan more are refused before they allocate, so no run nears 1 GiB), and a wall time checked
// per run. The target is 10 s on an idle machine (the slowest run is printed, about 5 s); the
// check allows 60 s, for a loaded machine and the sanitizers' builds, to catch hangs.
// Under AddressSanitizer (.ci/sanitizers) the host reference runs about 25 times slower: there
// the scenes are drawn on an 8 mm paper instead of 24 mm (9 times fewer cells; the same fields,
// the same ends) and the wall check allows 120 s. Before, the sanitizers' run took 783 s and its
// slowest scene (repeat = 100) 150 s.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSecondsAllowed = 120, kPaperMm = 8;
#else
constexpr double kSecondsAllowed = 60, kPaperMm = 24;
#endif
struct MemoryBudget {
  MemoryBudget() { ::setenv("PLUMBAGO_MAX_MEMORY_MB", "256", 1); }
  ~MemoryBudget() { ::unsetenv("PLUMBAGO_MAX_MEMORY_MB"); }
};

// The values tried for a range: both ends and a value near each (the next integer inside for
// integer fields, 1% of the span or 1, the smaller, inside else); 0 too where 0 means automatic.
std::vector<double> ends_of(double lo, double hi, bool integer, bool zero_is_auto) {
  const double step = integer ? 1 : std::min(1.0, (hi - lo) * 0.01);
  std::vector<double> v = {lo, hi, std::min(hi, lo + step), std::max(lo, hi - step)};
  if (zero_is_auto) v.push_back(0);
  return v;
}

// Sets a field of the scene JSON at its place ("camera.azimuth", "paper.size", a step's
// "repeat", "outline.pressure", "shading.chart.size").
void set_field(json& scene, const plb::FieldSpec& f, double v) {
  const json value = f.integer ? json(static_cast<long long>(v)) : json(v);
  const std::string group = f.group, name = f.name;
  const auto at_path = [&](json& obj, const std::string& path) {
    json* o = &obj;
    size_t start = 0;
    for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1) o = &(*o)[path.substr(start, dot - start)];
    (*o)[path.substr(start)] = value;
  };
  if (group == "top level") at_path(scene, name);
  else if (group == "camera" || group == "light") at_path(scene[group], name);
  else
    for (json& st : scene["steps"]) {
      if (group == "steps") at_path(st, name);
      else if (st.contains(group)) at_path(st[group], name);
    }
}

// A small scene that uses every group of fields: an outline step and a mass-shaded step on a
// 24 mm paper (about 120 cells at the default dpi); an explicit orthographic camera where the
// field is the orthographic height.
json base_scene(const std::string& model, plb::Field field) {
  json s = {{"model", model},
            {"paper", {{"size_mm", kPaperMm}}},
            {"steps", json::array({json{{"outline", {{"method", "uniform"}}}},
                                   json{{"shading", {{"method", "mass"}, {"chart", {{"size", 5}, {"max_passes", 3}}}}}}})}};
  if (field == plb::Field::CameraHeight)
    s["camera"] = {{"projection", "orthographic"}, {"eye", {3, 2, 4}}, {"target", {0, 0, 0}}};
  return s;
}

struct Outcome {
  bool ok = false;
  std::string message;
  double seconds = 0;
};

// Renders the scene on the reference device: a clear error (a plb::Error with a message) or a
// paper whose intensity is finite and in [0, 1].
Outcome render(const json& scene) {
  Outcome o;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const plb::SceneSpec spec = plb::parse_scene(scene.dump(), ".");
    auto paper = plb::render_scene(reference_device(), spec, {}, nullptr);
    std::vector<float> I(size_t(paper->width()) * size_t(paper->height()));
    paper->read(PLB_FIELD_INTENSITY, I.data());
    o.ok = true;
    for (float v : I)
      if (!(v >= 0.f && v <= 1.f)) {
        o.ok = false;
        o.message = "an intensity outside [0, 1] or NaN";
        break;
      }
    if (!o.ok) FAIL(o.message);
  } catch (const plb::Error& e) {
    o.message = e.what();
    CHECK(!o.message.empty());
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

}  // namespace

TEST_CASE("every scene field at its ends, alone and with the others at theirs", "[ranges]") {
  MemoryBudget budget;
  const fs::path dir = fs::temp_directory_path() / ("plumbago-ranges-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string model = (dir / "cube.obj").string();
  plb::write_demo_model(model, "cube");
  int runs = 0, refused = 0;
  double slowest = 0;
  std::string slowest_case;
  const auto run = [&](const json& scene, const std::string& what) {
    INFO(what);
    const Outcome o = render(scene);
    ++runs;
    if (!o.ok) ++refused;
    if (std::getenv("PLB_SHOW_RUNS")) std::fprintf(stderr, "%7.2f s %s%s\n", o.seconds, what.c_str(), o.ok ? "" : (" -- " + o.message.substr(0, 100)).c_str());
    if (o.seconds > slowest) slowest = o.seconds, slowest_case = what + (o.ok ? "" : " (refused: " + o.message + ")");
    CHECK(o.seconds < kSecondsAllowed);
  };
  for (const plb::FieldSpec& f : plb::kFields)
    for (double v : ends_of(f.lo, f.hi, f.integer, f.zero_is_auto)) {
      json s = base_scene(model, f.id);
      set_field(s, f, v);
      run(s, plb::field_path(f) + " = " + std::to_string(v));
    }
  // every field at its low end, then every one at its high end, then seeded mixtures of ends
  Rng rng(23);
  for (int combo = 0; combo < 12; ++combo) {
    json s = base_scene(model, plb::Field::CameraAzimuth);
    std::string what = "combination " + std::to_string(combo) + ":";
    for (const plb::FieldSpec& f : plb::kFields) {
      if (f.id == plb::Field::CameraHeight) continue;  // applies to explicit cameras only
      const auto v = ends_of(f.lo, f.hi, f.integer, f.zero_is_auto);
      const double x = combo == 0 ? v[0] : combo == 1 ? v[1] : v[size_t(rng.integer(0, int(v.size()) - 1))];
      set_field(s, f, x);
      what += " " + plb::field_path(f) + "=" + std::to_string(x);
    }
    run(s, what);
  }
  fs::remove_all(dir);
  WARN(runs << " scene runs, " << refused << " refused with a clear error; slowest " << slowest << " s: " << slowest_case);
}

TEST_CASE("every numeric pencil and paper parameter at its ends, with a stroke drawn", "[ranges]") {
  MemoryBudget budget;
  int runs = 0, refused = 0;
  double slowest = 0;
  std::string slowest_case;
  const auto numeric = [](const plb::ParamSpec& p) {
    return p.type == plb::ParamType::Int || p.type == plb::ParamType::Float || p.type == plb::ParamType::Floats;
  };
  // one setting: (object, name, value); all: one list of settings applied together
  struct Setting {
    const plb::ParamSpec* p;
    double v;
  };
  // each tool (pencil, blenders, eraser): a blender's buffer follows its width and the dpi
  const plb::ParamSpec* tool = plb::find_param("pencil", "tool");
  REQUIRE(tool);
  std::vector<std::string> tools;
  for (std::string c = tool->choices; !c.empty();) {
    const size_t bar = c.find('|');
    tools.push_back(c.substr(0, bar));
    c = bar == std::string::npos ? "" : c.substr(bar + 1);
  }
  REQUIRE(tools.size() >= 3);
  std::vector<std::string> refusals;
  const auto draw = [&](const std::vector<Setting>& settings, const std::string& what0) {
    for (const std::string& kind : tools) {
    const std::string what = what0 + " (" + kind + ")";
    INFO(what);
    const auto t0 = std::chrono::steady_clock::now();
    bool ok = true;
    std::string message;
    try {
      auto dev = reference_device();
      plb::Paper paper(dev, 48, 48);
      auto pencil = std::make_shared<plb::Pencil>();
      pencil->pending.set_string("tool", kind);
      for (const Setting& s : settings) {
        plb::ParamSet& set = std::string(s.p->object) == "paper" ? paper.pending : pencil->pending;
        if (s.p->type == plb::ParamType::Int) set.set_int(s.p->name, static_cast<long long>(s.v));
        else if (s.p->type == plb::ParamType::Float) set.set_float(s.p->name, s.v);
        else set.set_floats(s.p->name, std::vector<float>(size_t(std::max(s.p->min_count, s.p->max_count)), float(s.v)));
      }
      paper.commit();
      pencil->commit();
      plb::DabBatch b;
      for (int i = 0; i < 40; ++i) {
        const float rec[5] = {4.f + float(i), 24.f + 0.3f * float(i), float(i) / 39.f, 30.f, 10.f * float(i)};
        b.add(pencil->state(), pencil->version(), rec, 1, 5);
      }
      paper.apply(b);
      std::vector<float> I(48 * 48);
      paper.read(PLB_FIELD_INTENSITY, I.data());
      for (float v : I)
        if (!(v >= 0.f && v <= 1.f)) FAIL("an intensity outside [0, 1] or NaN");
    } catch (const plb::Error& e) {
      ok = false;
      message = e.what();
      CHECK(!message.empty());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++runs;
    if (!ok) ++refused, refusals.push_back(what + ": " + message);
    if (seconds > slowest) slowest = seconds, slowest_case = what + (ok ? "" : " (refused: " + message + ")");
    CHECK(seconds < kSecondsAllowed);
    }
  };
  std::vector<const plb::ParamSpec*> params;
  for (const plb::ParamSpec& p : plb::param_table())
    if (numeric(p)) params.push_back(&p);
  REQUIRE(params.size() >= 18);  // the table's numeric parameters (a guard against an empty walk)
  for (const plb::ParamSpec* p : params)
    for (double v : ends_of(p->min, p->max, p->type == plb::ParamType::Int, false))
      draw({{p, v}}, std::string(p->object) + "." + p->name + " = " + std::to_string(v));
  Rng rng(29);
  for (int combo = 0; combo < 12; ++combo) {
    std::vector<Setting> all;
    std::string what = "combination " + std::to_string(combo) + ":";
    for (const plb::ParamSpec* p : params) {
      // lists (tip polygons, tables) only alone: one value in every element is a degenerate
      // polygon, refused, which would hide what the other ends do
      if (p->type == plb::ParamType::Floats) continue;
      const auto v = ends_of(p->min, p->max, p->type == plb::ParamType::Int, false);
      const double x = combo == 0 ? v[0] : combo == 1 ? v[1] : v[size_t(rng.integer(0, 3))];
      all.push_back({p, x});
      what += std::string(" ") + p->name + "=" + std::to_string(x);
    }
    draw(all, what);
  }
  if (std::getenv("PLB_SHOW_REFUSALS"))
    for (const auto& r : refusals) WARN(r);
  WARN(runs << " parameter runs, " << refused << " refused with a clear error; slowest " << slowest << " s: " << slowest_case);
}

TEST_CASE("budgets for totals: a mark's dabs, a batch, a render's paper, a tool's buffer", "[ranges][budget]") {
  std::string message;
  {
    // one hatching item of 10^4 strokes, each about 10^5 cells long: 10^9 dabs (before: 7.3 GB
    // and bad_alloc on a worker thread, which ended the process)
    ::setenv("PLUMBAGO_MAX_DABS", "1000000", 1);
    plb::MarkSpec m;
    m.kind = plb::MarkSpec::Kind::Hatching;
    m.path = {{0, 0}, {10000, 0}};
    m.extent = 100000;
    m.d = 1e-4;
    size_t emitted = 0;
    CHECK(error_of([&] { plb::expand_mark(m, [&](const float*, size_t k) { emitted += k; }, 4096, {}); }, &message) ==
          PLB_ERROR_OUT_OF_MEMORY);
    CHECK(message.find("PLUMBAGO_MAX_DABS") != std::string::npos);
    CHECK(emitted <= 1000000);
    // a batch past the budget, in one call or over several
    plb::Pencil pencil;
    pencil.commit();
    plb::DabBatch b;
    std::vector<float> rec(5 * 600000, 0.f);
    for (size_t i = 0; i < 600000; ++i) rec[5 * i] = rec[5 * i + 1] = 8, rec[5 * i + 2] = 0.5f;
    CHECK(error_of([&] { b.add(pencil.state(), pencil.version(), rec.data(), 600000, 5); }) == PLB_ERROR_NONE);
    CHECK(error_of([&] { b.add(pencil.state(), pencil.version(), rec.data(), 600000, 5); }, &message) ==
          PLB_ERROR_OUT_OF_MEMORY);
    CHECK(b.dabs.size() == 600000);  // nothing of the refused call was added
    ::unsetenv("PLUMBAGO_MAX_DABS");
  }
  {
    // a render whose paper plans past the memory budget is refused before the paper is made
    ::setenv("PLUMBAGO_MAX_MEMORY_MB", "64", 1);
    const fs::path dir = fs::temp_directory_path() / ("plumbago-budget-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    plb::write_demo_model((dir / "cube.obj").string(), "cube");
    const json scene = {{"model", (dir / "cube.obj").string()}, {"paper", {{"size_mm", 300}}}};
    const auto t0 = std::chrono::steady_clock::now();
    CHECK(error_of([&] { plb::render_scene(reference_device(), plb::parse_scene(scene.dump(), "."), {}, nullptr); },
                   &message) == PLB_ERROR_OUT_OF_MEMORY);
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5);
    CHECK(message.find("PLUMBAGO_MAX_MEMORY_MB") != std::string::npos);
    // a stump 50 mm wide at 2400 dpi: a buffer of 4,725 cells a side, 535 MB, on a 32-cell paper
    plb::Paper paper(reference_device(), 32, 32);
    paper.pending.set_float("dpi", 2400);
    paper.commit();
    plb::Pencil stump;
    stump.pending.set_string("tool", "stump");
    stump.pending.set_float("width_mm", 50);
    stump.commit();
    plb::DabBatch b;
    const float rec[5] = {16, 16, 0.5f, 0, 0};
    b.add(stump.state(), stump.version(), rec, 1, 5);
    CHECK(error_of([&] { paper.apply(b); }, &message) == PLB_ERROR_OUT_OF_MEMORY);
    CHECK(message.find("buffer") != std::string::npos);
    ::unsetenv("PLUMBAGO_MAX_MEMORY_MB");
    fs::remove_all(dir);
  }
  {
    // an error on any worker thread reaches the caller after every thread has joined
    std::atomic<int> ran{0};
    CHECK(error_of([&] {
            plb::run_workers(4, [&](const std::function<bool()>&) {
              if (ran.fetch_add(1) == 2) plb::fail(PLB_ERROR_OUT_OF_RANGE, "the third worker failed");
            });
          }, &message) == PLB_ERROR_OUT_OF_RANGE);
    CHECK(message == "the third worker failed");
    CHECK(ran == 4);
  }
}
