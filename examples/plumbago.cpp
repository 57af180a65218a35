// plumbago: the command-line program. Subcommands: render, chart, models, swatch, image, draw,
// testimage, inspect, devices, params, bench.
// Exit codes: 0 done, 1 a failure (with a message), 2 wrong arguments (with the usage).
// Every option a subcommand lists does something there (tests/cli_options_test.cmake holds it).
// Every argument is checked before a device opens or anything is written: values at parsing
// (CLI11 checks, the library's own tables), then the outputs' formats and the inputs' files.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>

#include "plumbago/plumbago.hpp"
#include "bench_cmd.h"
#include "output_options.h"
#include "cli_paths.h"
#include "image_cmd.h"
#include "inspect_cmd.h"
#include "labels.h"
#include "render_cmd.h"
#include "stroke_file.h"
#include "swatch.h"

namespace {

struct Common {
  std::string device;
  unsigned seed = 1;
  std::string output;
  bool quiet = false;
};

// The options subcommands share; each takes those it uses.
enum : unsigned { kDevice = 1, kSeed = 2, kOutput = 4, kQuiet = 8, kAll = 15 };

void add_common(CLI::App* app, Common& c, const std::string& default_output, unsigned which = kAll) {
  c.output = default_output;
  if (which & kDevice)
    app->add_option("--device", c.device,
                    "auto, reference, host, opencl, opencl:platform=N,device=M or part of a device name "
                    "(default: $PLUMBAGO_DEVICE, else auto)");
  if (which & kSeed) app->add_option("--seed", c.seed, "seed of the paper and of every random choice")->capture_default_str();
  if (which & kOutput) app->add_option("-o,--output", c.output, "output file (folders are made as needed)")->capture_default_str();
  if (which & kQuiet) app->add_flag("-q,--quiet", c.quiet, "no progress, notices or summary on stderr (errors still)");
}

// Writes text to the output file, or stdout when it is empty or "-".
void emit(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  plumbago::write_file(path, text);
}

plumbago::Device open_device(const std::string& config, bool quiet) {
  plumbago::Device dev(config);
  std::string notice = dev.string("notice");
  if (!notice.empty() && !quiet) std::fprintf(stderr, "plumbago: %s\n", notice.c_str());
  return dev;
}

std::string devices_text() {
  std::string out;
  const auto list = plumbago::devices();
  for (const auto& d : list) out += d.config + "\t" + d.description + "\n";
  if (list.size() <= 1) out += "(no OpenCL device found: install an OpenCL driver such as pocl-opencl-icd)\n";
  return out;
}

}  // namespace

// A CLI11 range check that takes its bounds from the library's field tables.
static CLI::Range library_range(const std::string& object, const std::string& name) {
  const plumbago::FieldRange r = plumbago::field_range(object, name);
  return CLI::Range(r.min, r.max);
}

static std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A CLI11 check that asks the library whether a string parameter takes the value: it is set on
// a pencil or a 16x16 paper of the host reference device (no OpenCL, nothing drawn) and
// committed, so the library's own table decides at parsing, before any device opens. `also` is a
// value the command line gives a meaning of its own ("none"); `list`: comma-separated values.
static CLI::Validator library_value(const std::string& object, const std::string& name, const std::string& also = "",
                                    bool list = false) {
  return CLI::Validator(
      [=](std::string& value) {
        for (const std::string& v : list ? split_list(value) : std::vector<std::string>{value}) {
          if (!also.empty() && v == also) continue;
          try {
            static const plumbago::Device reference("reference");
            if (object == "pencil") plumbago::Pencil(reference).set(name.c_str(), v).commit();
            else plumbago::Paper(reference, 16, 16).set(name.c_str(), v).commit();
          } catch (const plumbago::ApiError& e) {
            return "'" + v + "': " + e.what();
          }
        }
        return std::string();
      },
      name);
}

namespace {

// A subcommand: its CLI11 app (set when chosen) and what running it does; the options it
// declared live in state that the run function shares.
struct Command {
  CLI::App* sub;
  std::function<int()> run;
};

// A subcommand's common options and its own, kept alive by its run function.
template <class Options>
struct OptionState {
  Common c;
  Options o;
};

template <class Options>
std::shared_ptr<OptionState<Options>> option_state(CLI::App* sub, const std::string& default_output) {
  auto st = std::make_shared<OptionState<Options>>();
  add_common(sub, st->c, default_output);
  return st;
}

Command render_command(CLI::App& app) {
  auto* render = app.add_subcommand("render", "draw a 3D model in pencil: a scene file (JSON) or an OBJ model");
  auto st = option_state<plbcli::RenderOptions>(render, "drawing.png");
  auto seed_set = std::make_shared<bool>(false);
  plbcli::RenderOptions& ro = st->o;
  render->add_option("input", ro.input, "scene file (.json, docs/scenes.md), model (.obj) or the name of a bundled scene (church, desk, ...)")->required();
  render->add_option("--frames", ro.frames, "folder that gets one image per drawing step (made as needed)");
  render->add_option("--size", ro.size, "longest side of the output image in pixels, the paper scanned to it (default: the scene's, else the paper's cells)")->check(library_range("scene", "paper.size"));
  render->add_option("--paper-mm", ro.paper_mm, "longest side of the paper in mm (default: the scene's, else 210, A5's)")->check(library_range("scene", "paper.size_mm"));
  render->add_option("--dpi", ro.dpi, "the paper's cells (grains) per inch: the simulation's scale (default: the scene's, else 127, 5 per mm)")->check(library_range("paper", "dpi"));
  render->add_option("--report", ro.report, "also write the render report (counts, times) as JSON");
  render->add_option("--up", ro.up, "the model's up axis, turned to +y: x, y, z or auto (default: the scene's, else y)")
      ->check(CLI::IsMember({"x", "y", "z", "auto"}));
  plbcli::add_image_options(render, ro.out);
  plbcli::add_svg_options(render, ro.out);
  render->callback([seed_set, render]() { *seed_set = render->count("--seed") > 0; });
  return {render, [st, seed_set]() {
            st->o.input = plbcli::resolve_scene(st->o.input, "input");
            plbcli::check_outputs(st->c.output, st->o.out);
            plbcli::prepare_output(st->c.output, "the drawing");
            plbcli::prepare_output(st->o.report, "the report");
            plbcli::prepare_outputs(st->o.out);
            if (!st->o.frames.empty()) plbcli::prepare_folder(st->o.frames, "the frames");
            st->o.quiet = st->c.quiet;
            plumbago::Device dev = open_device(st->c.device, st->c.quiet);
            st->o.output = st->c.output;
            if (*seed_set) st->o.seed = st->c.seed;
            plbcli::run_render(dev, st->o);
            return 0;
          }};
}

Command chart_command(CLI::App& app) {
  auto* chart = app.add_subcommand("chart", "print a scene step's tone value chart and draw it (fig. 6.8)");
  struct State {
    Common cc;
    std::string scene;
    int step = 0;  // 0: the first step that shades
  };
  auto st = std::make_shared<State>();
  add_common(chart, st->cc, "chart.png", kDevice | kOutput | kQuiet);  // the chart's paper has the scene's seed
  chart->add_option("scene", st->scene, "scene file (.json), model (.obj, the default scene) or a bundled scene's name")->required();
  chart->add_option("--step", st->step, "the step whose shading the chart serves, from 1 as the frames are named (default: the first step that shades)")
      ->check(CLI::Range(1, 1000));
  return {chart, [st]() {
            st->scene = plbcli::resolve_scene(st->scene, "scene");
            plbcli::check_image_output(st->cc.output, "-o/--output");
            plbcli::prepare_output(st->cc.output, "the chart");
            plumbago::Device dev = open_device(st->cc.device, st->cc.quiet);
            plbcli::run_chart(dev, st->scene, st->step, st->cc.output, st->cc.quiet);
            return 0;
          }};
}

Command models_command(CLI::App& app) {
  auto* models = app.add_subcommand("models", "write the demo models (cube, parallelepipeds, church, desk, chair, sphere) as OBJ");
  auto c = std::make_shared<Common>();
  add_common(models, *c, ".", kQuiet);
  models->add_option("-o,--output", c->output, "folder (made as needed)")->capture_default_str();
  return {models, [c]() {
            plbcli::prepare_folder(c->output, "the models");
            plumbago::write_demo_models(c->output);
            if (!c->quiet) std::fprintf(stderr, "models: wrote the demo models into %s\n", c->output.c_str());
            return 0;
          }};
}

Command swatch_command(CLI::App& app) {
  auto* swatch = app.add_subcommand("swatch", "render the swatch sheet of the thesis's experiments");
  auto st = option_state<plbcli::SwatchOptions>(swatch, "swatch.png");
  plbcli::SwatchOptions& so = st->o;
  swatch->add_option("--dpi", so.dpi, "paper resolution (cells per inch)")->capture_default_str()->check(library_range("paper", "dpi"));
  swatch->add_option("--size", so.size, "side of one swatch in cells")->capture_default_str()->check(CLI::Range(8, 400));
  swatch->add_flag("!--no-labels", so.labels, "the patches alone, without text (for plumbago inspect)");
  return {swatch, [st]() {
            plbcli::check_image_output(st->c.output, "-o/--output");
            if (st->o.labels) plbcli::label_font();  // a missing font fails before the device opens
            plbcli::prepare_output(st->c.output, "the sheet");
            plumbago::Device dev = open_device(st->c.device, st->c.quiet);
            plbcli::SwatchOptions& so = st->o;
            so.output = st->c.output;
            so.seed = st->c.seed;
            so.quiet = st->c.quiet;
            auto t0 = std::chrono::steady_clock::now();
            long dabs = plbcli::render_swatch_sheet(dev, so);
            double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (!so.quiet)
              std::fprintf(stderr, "swatch: wrote %s (%ld dabs, %.2f s on %s)\n", so.output.c_str(), dabs, s,
                         dev.string("name").c_str());
            return 0;
          }};
}

// cache: the cache on disk of tone value charts (plbGetCacheInfo), and --clear to empty it.
Command cache_command(CLI::App& app) {
  auto* cache = app.add_subcommand("cache", "show the cache on disk of tone value charts (folder, entries, size); --clear empties it");
  auto c = std::make_shared<Common>();
  auto clear = std::make_shared<bool>(false);
  add_common(cache, *c, "-", kOutput);
  cache->add_flag("--clear", *clear, "remove every entry (the next render of each scene simulates its charts again)");
  return {cache, [c, clear]() {
            plbcli::prepare_output(c->output, "the text");
            std::string text;
            if (*clear) text += "removed " + std::to_string(plumbago::clear_cache()) + " entries\n";
            const plumbago::CacheInfo info = plumbago::cache_info();
            if (info.folder.empty()) {
              text += "the cache on disk is off (PLUMBAGO_CACHE_DIR=off, or no home folder)\n";
            } else {
              char line[160];
              std::snprintf(line, sizeof line, "%llu entries, %.2f MiB of at most %.0f MiB (PLUMBAGO_CACHE_MB)\n",
                            static_cast<unsigned long long>(info.files), double(info.bytes) / 1048576.0,
                            double(info.limit_bytes) / 1048576.0);
              text += "folder: " + info.folder + " (PLUMBAGO_CACHE_DIR)\n" + line;
            }
            emit(c->output, text);
            return 0;
          }};
}

// devices and params: text to the output (stdout by default).
Command text_command(CLI::App& app, const char* name, const char* help, std::string (*text)()) {
  auto* sub = app.add_subcommand(name, help);
  auto c = std::make_shared<Common>();
  add_common(sub, *c, "-", kOutput);
  return {sub, [c, text]() {
            plbcli::prepare_output(c->output, "the text");
            emit(c->output, text());
            return 0;
          }};
}

std::string parameters_text() { return plumbago::parameter_markdown(); }

Command bench_command(CLI::App& app) {
  auto* bench_cmd = app.add_subcommand("bench", "what accuracy costs in time: workloads x modes, with the reference (docs/accuracy.md)");
  struct State {
    Common cb;
    plbcli::BenchOptions bo;
    std::string modes = "exact,sparse:2,sparse:4,sparse:16", workloads;
  };
  auto st = std::make_shared<State>();
  add_common(bench_cmd, st->cb, "-", kDevice | kSeed);  // the table goes to stdout, --json to a file
  bench_cmd->get_option("--device")->description("the device under test, as for the other commands (default: opencl)");
  plbcli::BenchOptions& bo = st->bo;
  bench_cmd->add_option("--modes", st->modes, "accuracy modes, comma-separated (exact is always run)")
      ->capture_default_str()
      ->check(library_value("paper", "accuracy", "", true));
  bench_cmd->add_option("--workloads", st->workloads,
                        "comma-separated subset of hatching-200, hatching-10k, mass, church-2048, desk-2048, image-1mp")
      ->check(CLI::Validator(
          [](std::string& value) {
            const std::vector<std::string>& known = plbcli::bench_workloads();
            for (const std::string& w : split_list(value))
              if (std::find(known.begin(), known.end(), w) == known.end()) return "unknown workload '" + w + "'";
            return std::string();
          },
          "LIST"));
  bench_cmd->add_flag("--quick", bo.quick, "small versions of every workload (a smoke run)");
  bench_cmd->add_flag("!--no-reference", bo.reference, "skip the host reference");
  bench_cmd->add_flag("!--no-loop", bo.loop, "skip the host loop, the kernel's bound (drawing workloads)");
  bench_cmd->add_flag("!--no-scaling", bo.scaling, "skip the scaling runs");
  bench_cmd->add_flag("!--no-figures", bo.figures, "skip the figures (4096² commit, swatch sheet, scenes at 768, church at 2048)");
  bench_cmd->add_option("--json", bo.json, "also write the results as JSON");
  bench_cmd->add_option("--scenes", bo.scenes, "folder of the scene files (church.json, desk.json, ...; default: the bundled scenes)")
      ->check(CLI::ExistingDirectory);
  return {bench_cmd, [st]() {
            plbcli::BenchOptions& bo = st->bo;
            bo.device = st->cb.device;
            bo.seed = st->cb.seed;
            bo.modes = split_list(st->modes);
            bo.workloads = split_list(st->workloads);
            return plbcli::run_bench(bo);
          }};
}

Command image_command(CLI::App& app) {
  auto* image = app.add_subcommand("image", "render an image in pencil: edge lines and hatching (default), or the thesis's one-cell tone, smudging and lifting (4.4.2)");
  auto st = option_state<plbcli::ImageOptions>(image, "pencil.png");
  plbcli::ImageOptions& io = st->o;
  image->add_option("input", io.input, "reference image (any format OpenImageIO reads)")->check(CLI::ExistingFile);
  image->add_option("--method", io.method,
                    "drawn (default): the main edges as lines and the tone as hatching along the isophotes, as an artist "
                    "copies a photograph; cells: the thesis's one-cell pencil per cell, then smudging and lifting (3.5.3, 4.4.2)")
      ->capture_default_str()
      ->check(CLI::IsMember({"drawn", "cells"}));
  image->add_option("--grade", io.grade, "pencil grade of the first stage")->capture_default_str()->check(library_value("pencil", "grade"));
  image->add_option("--dark-grade", io.dark_grade, "softer grade layered into the darks the grade cannot reach (none: never)")
      ->capture_default_str()
      ->check(library_value("pencil", "grade", "none"));
  image->add_flag("!--no-calibrate", io.calibrate, "press for the image's tones as they are, not for tones calibrated on swatches (--method cells)");
  image->add_option("--pressure", io.pressure, "extra pressure pa: each pass presses p = (tone now - i) pa (--method cells)")->capture_default_str()->check(CLI::Range(0.f, 10.f));
  image->add_option("--dpi", io.dpi, "paper resolution")->capture_default_str()->check(library_range("paper", "dpi"));
  image->add_option("--tooth", io.tooth, "share of the paper's tooth in the heights, h = (1 - a) i + a tooth (0: h = i) (--method cells)")
      ->capture_default_str()
      ->check(CLI::Range(0.f, 1.f));
  image->add_option("--passes", io.passes, "passes of the one-cell pencil in the first stage (--method cells)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  image->add_option("--texture", io.texture, "paper preset that gives the tooth")
      ->capture_default_str()
      ->check(CLI::IsMember(plumbago::names(plumbago::NameSet::PaperPreset)));
  image->add_option("--blender", io.blender, "tortillon or stump (--method cells)")->capture_default_str()->check(CLI::IsMember(plumbago::names(plumbago::NameSet::Blender)));
  image->add_option("--blender-width", io.blend_width_mm, "blender width in mm (--method cells)")->capture_default_str()->check(CLI::Range(0.1f, 50.f));
  image->add_option("--eraser-width", io.erase_width_mm, "eraser width in mm (--method cells)")->capture_default_str()->check(CLI::Range(0.1f, 50.f));
  image->add_flag("!--no-smudge", io.smudge, "skip the second stage (--method cells)");
  image->add_flag("!--no-erase", io.erase, "smudge, but do not lift highlights (--method cells)");
  image->add_option("--first-stage", io.first_stage, "also write the first stage to this file");
  image->add_option("--paper-from", io.paper_from, "height image for the paper (frottage, fig. 3.28)")->check(CLI::ExistingFile);
  image->add_option("--strokes", io.strokes, "JSON file of scripted tool strokes (docs/strokes.md)")->check(CLI::ExistingFile);
  image->add_option("--max-megapixels", io.max_megapixels, "refuse larger images")->capture_default_str()->check(CLI::Range(0.001, 1024.0));
  // a drawing needs a reference image or a height image to rub: a usage error without either
  image->callback([st]() {
    if (st->o.input.empty() && st->o.paper_from.empty())
      throw CLI::ValidationError("input", "give a reference image, or --paper-from HEIGHTS for a rubbing");
  });
  plbcli::add_image_options(image, io.out);
  return {image, [st]() {
            plbcli::check_outputs(st->c.output, st->o.out);
            plbcli::check_image_output(st->o.first_stage, "--first-stage");
            plbcli::check_image_inputs(st->o);
            plbcli::prepare_output(st->c.output, "the drawing");
            plbcli::prepare_output(st->o.first_stage, "the first stage");
            plbcli::prepare_outputs(st->o.out);
            st->o.quiet = st->c.quiet;
            plumbago::Device dev = open_device(st->c.device, st->c.quiet);
            st->o.output = st->c.output;
            st->o.seed = st->c.seed;
            plbcli::run_image(dev, st->o);
            return 0;
          }};
}

// The textures draw can lay: every one but image, whose heights need a file draw has no option for.
std::vector<std::string> drawable_textures() {
  std::vector<std::string> t = plumbago::names(plumbago::NameSet::PaperTexture);
  t.erase(std::remove(t.begin(), t.end(), std::string("image")), t.end());
  return t;
}

struct DrawState {
  Common cdr;
  std::string file;
  plbcli::StrokeFilePaper paper;  // the options' values; the stroke file's "paper" overrides
  plbcli::OutputOptions out;
};

Command draw_command(CLI::App& app) {
  auto* draw = app.add_subcommand("draw", "replay a stroke file (strokes and marks, docs/strokes.md)");
  auto st = std::make_shared<DrawState>();
  add_common(draw, st->cdr, "drawing.png");
  draw->add_option("file", st->file, "the stroke file (JSON)")->required()->check(CLI::ExistingFile);
  draw->add_option("--width", st->paper.width, "paper width in cells (the file's \"paper\" overrides)")->capture_default_str()->check(CLI::Range(1, 1 << 20));
  draw->add_option("--height", st->paper.height, "paper height in cells")->capture_default_str()->check(CLI::Range(1, 1 << 20));
  draw->add_option("--dpi", st->paper.dpi, "paper resolution")->capture_default_str()->check(library_range("paper", "dpi"));
  draw->add_option("--texture", st->paper.texture, "paper texture")->capture_default_str()->check(CLI::IsMember(drawable_textures()));
  plbcli::add_image_options(draw, st->out);
  plbcli::add_svg_options(draw, st->out);
  return {draw, [st]() {
            plbcli::check_outputs(st->cdr.output, st->out);
            plbcli::read_stroke_file_paper(st->file, st->paper);
            plbcli::prepare_output(st->cdr.output, "the drawing");
            plbcli::prepare_outputs(st->out);
            plumbago::Device dev = open_device(st->cdr.device, st->cdr.quiet);
            const plbcli::StrokeFilePaper& sp = st->paper;
            plumbago::Paper paper(dev, sp.width, sp.height);
            paper.set("texture", sp.texture).set("dpi", sp.dpi).set("seed", int(st->cdr.seed & 0x7fffffff)).commit();
            auto t0 = std::chrono::steady_clock::now();
            plumbago::StrokeSet strokes;
            long n = plbcli::apply_stroke_file(dev, paper, st->file, &strokes);
            double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            plbcli::save_paper(paper, st->cdr.output, st->out);
            plbcli::save_strokes(strokes, paper, st->out);
            if (!st->cdr.quiet) std::fprintf(stderr, "draw: wrote %s (%ld dabs, %.3f s)\n", st->cdr.output.c_str(), n, s);
            return 0;
          }};
}

Command inspect_command(CLI::App& app) {
  auto* inspect = app.add_subcommand("inspect", "measure a drawing: specks, tone against a reference, stroke direction, texture");
  auto st = std::make_shared<plbcli::InspectOptions>();
  inspect->add_option("image", st->image, "the drawing (any format OpenImageIO reads)")->required()->check(CLI::ExistingFile);
  inspect->add_option("--reference", st->reference, "the image it renders: blurred tone error and percentiles")->check(CLI::ExistingFile);
  inspect->add_option("--window", st->windows, "x,y,size: the strokes' direction and the tone's texture in a window (size a power of two)")
      ->check(CLI::Validator(
          [](std::string& w) {
            int x, y, size;
            try {
              plbcli::parse_window(w, x, y, size);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::string();
          },
          "x,y,size"));
  return {inspect, [st]() {
            plbcli::run_inspect(*st);
            return 0;
          }};
}

Command testimage_command(CLI::App& app) {
  auto* testimage = app.add_subcommand("testimage", "write a test image: a hatched or shaded sphere, or a ramp");
  struct State {
    Common ct;
    std::string kind = "sphere";
    int size = 256;
  };
  auto st = std::make_shared<State>();
  add_common(testimage, st->ct, "sphere.png", kOutput);  // computed, the same every time: no device, no seed
  testimage->add_option("kind", st->kind, "sphere (lit and shaded), hatched-sphere (pen-and-ink style), ramp, or the image tests' still-life and dark-still-life (3:2, --size wide)")
      ->capture_default_str()
      ->check(CLI::IsMember({"sphere", "hatched-sphere", "ramp", "still-life", "dark-still-life"}));
  testimage->add_option("--size", st->size, "side in pixels")->capture_default_str()->check(CLI::Range(2, 8192));
  return {testimage, [st]() {
            plbcli::check_image_output(st->ct.output, "-o/--output");
            plbcli::prepare_output(st->ct.output, "the test image");
            plbcli::write_test_image(st->kind, st->size, st->ct.output);
            return 0;
          }};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"plumbago: graphite pencil drawing on OpenCL devices (Sousa 1999)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "plumbago " + plumbago::version_string());
  app.footer("Exit codes: 0 done, 1 failure (a message says why), 2 wrong arguments (with the usage).");
  // in this order in the help
  const std::vector<Command> commands = {
      render_command(app),
      chart_command(app),
      models_command(app),
      swatch_command(app),
      text_command(app, "devices", "list the devices --device can choose", devices_text),
      cache_command(app),
      text_command(app, "params", "print every parameter with its range and default", parameters_text),
      bench_command(app),
      image_command(app),
      draw_command(app),
      testimage_command(app),
      inspect_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // the usage of the subcommand the error is in, when one was reached
    const CLI::App* where = &app;
    for (const CLI::App* sub : app.get_subcommands()) where = sub;
    std::cerr << "plumbago: " << e.what() << "\n\n" << (where == &app ? app.help() : where->help(app.get_name()));
    return 2;
  }

  for (const Command& cmd : commands) {
    if (!*cmd.sub) continue;
    try {
      return cmd.run();
    } catch (const plbcli::UsageError& e) {
      std::cerr << "plumbago: " << e.what() << "\n\n" << cmd.sub->help(app.get_name());
      return 2;
    } catch (const plumbago::ApiError& e) {
      std::fprintf(stderr, "plumbago: error %d: %s\n", int(e.code()), e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "plumbago: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
