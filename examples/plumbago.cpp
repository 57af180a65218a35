// plumbago: the command-line program. Subcommands: render, chart, models, swatch, image, draw,
// testimage, devices, params, bench.
// Wrong arguments print the usage and exit with code 2.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "plumbago/plumbago.hpp"
#include "bench_cmd.h"
#include "image_cmd.h"
#include "render_cmd.h"
#include "swatch.h"

namespace {

struct Common {
  std::string device;
  unsigned seed = 1;
  std::string output;
};

void add_common(CLI::App* app, Common& c, const std::string& default_output) {
  c.output = default_output;
  app->add_option("--device", c.device,
                  "auto, reference, opencl, opencl:platform=N,device=M or part of a device name "
                  "(default: $PLUMBAGO_DEVICE, else auto)");
  app->add_option("--seed", c.seed, "seed of the paper and of every random choice")->capture_default_str();
  app->add_option("-o,--output", c.output, "output file")->capture_default_str();
}

// Writes text to the output file, or stdout when it is empty or "-".
void emit(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  std::ofstream f(path);
  if (!f || !(f << text)) throw std::runtime_error("cannot write '" + path + "'");
}

plumbago::Device open_device(const std::string& config) {
  plumbago::Device dev(config);
  std::string notice = dev.string("notice");
  if (!notice.empty()) std::fprintf(stderr, "plumbago: %s\n", notice.c_str());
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

int main(int argc, char** argv) {
  CLI::App app{"plumbago: graphite pencil drawing on OpenCL devices (Sousa 1999)"};
  app.require_subcommand(1);
  Common c;

  auto* render = app.add_subcommand("render", "draw a 3D model in pencil: a scene file (JSON) or an OBJ model");
  Common cr;
  add_common(render, cr, "drawing.png");
  plbcli::RenderOptions ro;
  render->add_option("input", ro.input, "scene file (.json, docs/scenes.md) or model (.obj)")->required();
  render->add_option("--frames", ro.frames, "folder that gets one image per drawing step");
  render->add_option("--size", ro.size, "longest side of the paper in cells (default: the scene's, else 1024)")->check(library_range("scene", "paper.size"));
  render->add_option("--dpi", ro.dpi, "paper resolution in cells per inch (default: the scene's, else 150)")->check(library_range("paper", "dpi"));
  render->add_option("--report", ro.report, "also write the render report (counts, times) as JSON");
  render->add_flag("-q,--quiet", ro.quiet, "no progress bar or summary");
  bool render_seed_set = false;
  render->callback([&]() { render_seed_set = render->count("--seed") > 0; });

  auto* chart = app.add_subcommand("chart", "print a scene step's tone value chart and draw it (fig. 6.8)");
  Common cc;
  add_common(chart, cc, "chart.png");
  std::string chart_scene;
  int chart_step = 0;
  chart->add_option("scene", chart_scene, "scene file (.json) or model (.obj, the default scene)")->required();
  chart->add_option("--step", chart_step, "the step (0-based) whose shading the chart serves")->capture_default_str()->check(CLI::Range(0, 1000));

  auto* models = app.add_subcommand("models", "write the demo models (cube, parallelepipeds, church, desk, chair) as OBJ");
  std::string models_dir = ".";
  models->add_option("-o,--output", models_dir, "folder")->capture_default_str();

  auto* swatch = app.add_subcommand("swatch", "render the swatch sheet of the thesis's experiments");
  add_common(swatch, c, "swatch.png");
  plbcli::SwatchOptions so;
  swatch->add_option("--dpi", so.dpi, "paper resolution (cells per inch)")->capture_default_str()->check(library_range("paper", "dpi"));
  swatch->add_option("--size", so.size, "side of one swatch in cells")->capture_default_str()->check(CLI::Range(8, 400));
  swatch->add_flag("-q,--quiet", so.quiet, "no progress messages");

  auto* devices = app.add_subcommand("devices", "list the devices --device can choose");
  Common cd;
  add_common(devices, cd, "-");

  auto* params = app.add_subcommand("params", "print every parameter with its range and default");
  Common cp;
  add_common(params, cp, "-");

  auto* bench_cmd = app.add_subcommand("bench", "what accuracy costs in time: workloads x modes, with the reference (docs/accuracy.md)");
  Common cb;
  add_common(bench_cmd, cb, "-");
  plbcli::BenchOptions bo;
  std::string bench_modes = "exact,batched:8,batched:32", bench_workloads;
  bench_cmd->add_option("--modes", bench_modes, "accuracy modes, comma-separated (exact is always run)")->capture_default_str();
  bench_cmd->add_option("--workloads", bench_workloads,
                        "comma-separated subset of hatching-200, hatching-10k, mass, church-2048, desk-2048, image-1mp");
  bench_cmd->add_flag("--quick", bo.quick, "small versions of every workload (a smoke run)");
  bench_cmd->add_flag("!--no-reference", bo.reference, "skip the host reference");
  bench_cmd->add_flag("!--no-scaling", bo.scaling, "skip the scaling runs");
  bench_cmd->add_option("--json", bo.json, "also write the results as JSON");
  bench_cmd->add_option("--plot", bo.plot, "draw error against time (PNG)");

  auto* image = app.add_subcommand("image", "render an image in pencil: tone, then smudging and lifting (4.4.2)");
  Common ci;
  add_common(image, ci, "pencil.png");
  plbcli::ImageOptions io;
  image->add_option("input", io.input, "reference image (any format OpenImageIO reads)");
  image->add_option("--grade", io.grade, "pencil grade of the first stage")->capture_default_str();
  image->add_option("--pressure", io.pressure, "extra pressure pa (p = (1 - i) pa)")->capture_default_str()->check(CLI::Range(0.f, 10.f));
  image->add_option("--dpi", io.dpi, "paper resolution")->capture_default_str()->check(library_range("paper", "dpi"));
  image->add_option("--tooth", io.tooth, "share of the paper's tooth in the heights, h = (1 - a) i + a tooth (0: h = i)")
      ->capture_default_str()
      ->check(CLI::Range(0.f, 1.f));
  image->add_option("--passes", io.passes, "passes of the one-cell pencil in the first stage")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  image->add_option("--texture", io.texture, "paper preset that gives the tooth")
      ->capture_default_str()
      ->check(CLI::IsMember({"smooth", "semi-rough", "rough"}));
  image->add_option("--blender", io.blender, "tortillon or stump")->capture_default_str()->check(CLI::IsMember({"tortillon", "stump"}));
  image->add_option("--blender-width", io.blend_width_mm, "blender width in mm")->capture_default_str()->check(CLI::Range(0.1f, 50.f));
  image->add_option("--eraser-width", io.erase_width_mm, "eraser width in mm")->capture_default_str()->check(CLI::Range(0.1f, 50.f));
  image->add_flag("!--no-smudge", io.smudge, "skip the second stage");
  image->add_flag("!--no-erase", io.erase, "smudge, but do not lift highlights");
  image->add_option("--first-stage", io.first_stage, "also write the first stage to this file");
  image->add_option("--paper-from", io.paper_from, "height image for the paper (frottage, fig. 3.28)");
  image->add_option("--strokes", io.strokes, "JSON file of scripted tool strokes (docs/strokes.md)");
  image->add_option("--max-megapixels", io.max_megapixels, "refuse larger images")->capture_default_str()->check(CLI::Range(0.001, 1024.0));
  image->add_flag("-q,--quiet", io.quiet, "no progress messages");

  auto* draw = app.add_subcommand("draw", "replay a stroke file (strokes and marks, docs/strokes.md)");
  Common cdr;
  add_common(draw, cdr, "drawing.png");
  std::string draw_file, draw_texture = "semi-rough";
  int draw_w = 512, draw_h = 512;
  float draw_dpi = 150;
  draw->add_option("file", draw_file, "the stroke file (JSON)")->required();
  draw->add_option("--width", draw_w, "paper width in cells (the file's \"paper\" overrides)")->capture_default_str()->check(CLI::Range(1, 1 << 20));
  draw->add_option("--height", draw_h, "paper height in cells")->capture_default_str()->check(CLI::Range(1, 1 << 20));
  draw->add_option("--dpi", draw_dpi, "paper resolution")->capture_default_str()->check(library_range("paper", "dpi"));
  draw->add_option("--texture", draw_texture, "paper texture")->capture_default_str()->check(CLI::IsMember({"flat", "smooth", "semi-rough", "rough"}));

  auto* testimage = app.add_subcommand("testimage", "write a test image: a hatched or shaded sphere, or a ramp");
  Common ct;
  add_common(testimage, ct, "sphere.png");
  std::string test_kind = "sphere";
  int test_size = 256;
  testimage->add_option("kind", test_kind, "sphere (lit and shaded), hatched-sphere (pen-and-ink style) or ramp")
      ->capture_default_str()
      ->check(CLI::IsMember({"sphere", "hatched-sphere", "ramp"}));
  testimage->add_option("--size", test_size, "side in pixels")->capture_default_str()->check(CLI::Range(2, 8192));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "plumbago: " << e.what() << "\n\n" << app.help();
    return 2;
  }

  try {
    if (*render) {
      plumbago::Device dev = open_device(cr.device);
      ro.output = cr.output;
      if (render_seed_set) ro.seed = cr.seed;
      plbcli::run_render(dev, ro);
    } else if (*chart) {
      plumbago::Device dev = open_device(cc.device);
      plbcli::run_chart(dev, chart_scene, chart_step, cc.output);
    } else if (*models) {
      plumbago::write_demo_models(models_dir);
      std::fprintf(stderr, "models: wrote the demo models into %s\n", models_dir.c_str());
    } else if (*swatch) {
      plumbago::Device dev = open_device(c.device);
      so.output = c.output;
      so.seed = c.seed;
      auto t0 = std::chrono::steady_clock::now();
      long dabs = plbcli::render_swatch_sheet(dev, so);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "swatch: wrote %s (%ld dabs, %.2f s on %s)\n", so.output.c_str(), dabs, s,
                   dev.string("name").c_str());
    } else if (*devices) {
      emit(cd.output, devices_text());
    } else if (*params) {
      emit(cp.output, plumbago::parameter_markdown());
    } else if (*image) {
      plumbago::Device dev = open_device(ci.device);
      io.output = ci.output;
      io.seed = ci.seed;
      plbcli::run_image(dev, io);
    } else if (*draw) {
      plumbago::Device dev = open_device(cdr.device);
      // the file's "paper" object, if any, sets the paper; options are the defaults
      std::ifstream f(draw_file);
      if (!f) throw std::runtime_error("cannot read stroke file '" + draw_file + "'");
      nlohmann::json doc;
      try {
        doc = nlohmann::json::parse(f);
      } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error("'" + draw_file + "' is not valid JSON: " + e.what());
      }
      if (doc.is_object() && doc.contains("paper")) {
        const auto& p = doc["paper"];
        try {
          draw_w = p.value("width", draw_w);
          draw_h = p.value("height", draw_h);
          draw_dpi = p.value("dpi", draw_dpi);
          draw_texture = p.value("texture", draw_texture);
        } catch (const nlohmann::json::exception& e) {
          throw std::runtime_error(draw_file + ": paper: " + e.what());
        }
      }
      plumbago::Paper paper(dev, draw_w, draw_h);
      paper.set("texture", draw_texture).set("dpi", draw_dpi).set("seed", int(cdr.seed & 0x7fffffff)).commit();
      auto t0 = std::chrono::steady_clock::now();
      long n = plbcli::apply_stroke_file(dev, paper, draw_file);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      paper.save(cdr.output);
      std::fprintf(stderr, "draw: wrote %s (%ld dabs, %.3f s)\n", cdr.output.c_str(), n, s);
    } else if (*testimage) {
      plbcli::write_test_image(test_kind, test_size, ct.output);
    } else if (*bench_cmd) {
      auto split = [](const std::string& text) {
        std::vector<std::string> out;
        std::stringstream ss(text);
        for (std::string item; std::getline(ss, item, ',');)
          if (!item.empty()) out.push_back(item);
        return out;
      };
      bo.device = cb.device;
      bo.seed = cb.seed;
      bo.modes = split(bench_modes);
      bo.workloads = split(bench_workloads);
      return plbcli::run_bench(bo);
    }
  } catch (const plumbago::ApiError& e) {
    std::fprintf(stderr, "plumbago: error %d: %s\n", int(e.code()), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plumbago: %s\n", e.what());
    return 1;
  }
  return 0;
}
