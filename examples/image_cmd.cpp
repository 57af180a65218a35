#include "image_cmd.h"
#include "json_file.h"
#include "stroke_file.h"
#include "swatch.h"
#include "still_life.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace plbcli {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// An input image's header: refused when larger than max_mp megapixels or below 2x2.
void check_size(const std::string& path, double max_mp) {
  const plumbago::GreyImage size = plumbago::image_size(path);
  if (double(size.width) * double(size.height) > max_mp * 1e6)
    throw std::runtime_error("'" + path + "' is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                             ", more than --max-megapixels " + std::to_string(max_mp));
  if (size.width < 2 || size.height < 2)
    throw std::runtime_error("'" + path + "' is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                             ": pencil rendering needs at least 2x2 pixels");
}

// The image's luminance in [0,1] (its size checked by check_size).
plumbago::GreyImage read_grey(const std::string& path) {
  plumbago::GreyImage g = plumbago::read_image(path);
  for (float& v : g.pixels) v = std::fmin(std::fmax(v, 0.f), 1.f);
  return g;
}

plumbago::Pencil tool(const plumbago::Device& dev, const std::string& kind, float width_mm) {
  plumbago::Pencil t(dev);
  t.set("tool", kind);
  if (width_mm > 0) t.set("width_mm", width_mm);
  t.set("c", 1.f).set("ci", 1.f).commit();  // 4.4.2: c and c_i are 1
  return t;
}
}  // namespace

void check_image_inputs(const ImageOptions& opt) {
  if (opt.input.empty() && opt.paper_from.empty())
    throw std::runtime_error("give a reference image, or --paper-from for a rubbing");
  if (!opt.strokes.empty()) read_json_file(opt.strokes, "stroke file");  // a broken file fails before the drawing
  if (!opt.input.empty()) check_size(opt.input, opt.max_megapixels);
  if (!opt.paper_from.empty()) check_size(opt.paper_from, opt.max_megapixels);
}

void run_image(const plumbago::Device& dev, const ImageOptions& opt) {
  plumbago::GreyImage ref, heights;
  if (!opt.input.empty()) ref = read_grey(opt.input);
  if (!opt.paper_from.empty()) heights = read_grey(opt.paper_from);
  const int w = ref.width ? ref.width : heights.width, h = ref.width ? ref.height : heights.height;
  plumbago::Paper paper(dev, w, h);
  paper.set("dpi", opt.dpi).set("seed", int(opt.seed & 0x7fffffff)).set("weight", 0.f);
  if (!opt.paper_from.empty()) paper.set("texture", "image").set("height_image", opt.paper_from);
  else paper.set("texture", opt.tooth > 0 ? opt.texture : std::string("flat"));
  paper.commit();
  plumbago::Pencil pencil(dev);
  pencil.set("grade", opt.grade).commit();
  auto say = [&](const char* what, double s) {
    if (!opt.quiet) std::fprintf(stderr, "image: %s %.3f s (%dx%d, %s)\n", what, s, w, h, dev.string("name").c_str());
  };
  const bool drawn = opt.method == "drawn";
  if (ref.width) {
    if (opt.paper_from.empty() && !drawn) {
      // 3.5.3: h = i, mixed with the paper's own tooth (docs/model.md, "Image-based rendering")
      std::vector<float> hgt = paper.read(plumbago::Field::Height);
      for (size_t i = 0; i < hgt.size(); ++i) hgt[i] = (1 - opt.tooth) * ref.pixels[i] + opt.tooth * hgt[i];
      paper.set_heights(hgt);
    }
    auto t0 = Clock::now();
    // calibrated on swatches of this paper; a softer grade layered where the pencil cannot reach
    plumbago::Pencil dark(dev);
    const bool layered = opt.dark_grade != "none";
    if (layered) dark.set("grade", opt.dark_grade).commit();
    PlbImageToneOptions to = plumbago::default_image_tone_options();
    to.extraPressure = opt.pressure;
    to.passes = opt.passes;
    to.tooth = opt.paper_from.empty() ? opt.tooth : 1.f;
    to.calibrate = opt.calibrate ? 1 : 0;
    to.drawn = drawn ? 1 : 0;
    paper.draw_image(pencil, layered ? &dark : nullptr, ref.pixels, &to);
    say(drawn ? "drawn (edge lines, hatching layers)" : "first stage (tone, one-cell pencil)", since(t0));
    if (!opt.quiet && drawn)
      std::fprintf(stderr, "image: darkest reached %.3f%s\n", to.darkest, to.darkLayer ? " (strokes of the dark grade in the darks)" : "");
    else if (!opt.quiet)
      std::fprintf(stderr, "image: the %s alone reaches %.3f on this paper%s%s (darkest %.3f)\n", opt.grade.c_str(),
                   to.darkestPencil, to.darkLayer ? ", layered with " : "",
                   to.darkLayer ? opt.dark_grade.c_str() : "", to.darkest);
    if (!opt.first_stage.empty()) paper.save(opt.first_stage);
    if (opt.smudge && !drawn) {  // the drawn method's strokes stay as the hand laid them
      auto blender = tool(dev, opt.blender, opt.blend_width_mm);
      auto eraser = tool(dev, "eraser", opt.erase_width_mm);
      PlbSmudgeOptions so = plumbago::default_smudge_options();
      so.seed = opt.seed;
      auto t1 = Clock::now();
      paper.smudge_image(blender, opt.erase ? &eraser : nullptr, ref.pixels, &so);
      say("second stage (smudge and lift)", since(t1));
    }
  } else {
    auto t0 = Clock::now();
    paper.rub(pencil, std::fmin(opt.pressure, 1.f) * 0.6f);
    say("rubbing (frottage)", since(t0));
  }
  if (!opt.strokes.empty()) {
    auto t2 = Clock::now();
    long n = apply_stroke_file(dev, paper, opt.strokes);
    if (!opt.quiet) std::fprintf(stderr, "image: %ld scripted dabs %.3f s\n", n, since(t2));
  }
  save_paper(paper, opt.output, opt.out);
  if (!opt.quiet) std::fprintf(stderr, "image: wrote %s\n", opt.output.c_str());
}

void write_test_image(const std::string& kind, int size, const std::string& path) {
  if (kind == "still-life" || kind == "dark-still-life") {  // the image tests' still life, 3:2
    const int w = size, h = std::max(2, size * 2 / 3);
    plumbago::write_image(path, w, h, still_life(w, h, kind == "dark-still-life"));
    return;
  }
  std::vector<float> img(size_t(size) * size_t(size));
  const double c = size / 2.0, r = size * 0.32;
  const double lx = -0.45, ly = -0.55, lz = 0.70;  // light from the upper left, towards the viewer
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double v;
      if (kind == "ramp") {  // black to white, left to right
        v = double(x) / (size - 1);
      } else {
        double dx = (x + 0.5 - c) / r, dy = (y + 0.5 - c) / r, d2 = dx * dx + dy * dy;
        if (d2 <= 1) {
          double nz = std::sqrt(1 - d2), lambert = std::fmax(0.0, dx * lx + dy * ly + nz * lz);
          double hx = lx, hy = ly, hz = lz + 1, hn = std::sqrt(hx * hx + hy * hy + hz * hz);
          double spec = std::pow(std::fmax(0.0, (dx * hx + dy * hy + nz * hz) / hn), 40);
          v = std::fmin(1.0, 0.12 + 0.78 * lambert + 0.35 * spec);
        } else {
          // the ground, with the sphere's shadow cast down and to the right
          double sx = (x + 0.5 - c - 0.55 * r) / (1.1 * r), sy = (y + 0.5 - c - 0.95 * r) / (0.45 * r);
          double s = sx * sx + sy * sy;
          v = s < 1 ? 0.45 + 0.35 * s : 0.93 - 0.1 * double(y) / size;
        }
      }
      if (kind == "hatched-sphere") {
        // pen-and-ink style, like the thesis's references (fig. 4.15): hatching lines whose
        // width follows the darkness, cross-hatched in the shadows
        const double period = std::max(3.0, size / 48.0);
        auto ink = [&](double q, double dark) {
          double f = q / period - std::floor(q / period);
          return f < dark;
        };
        const double dark = 1 - v;
        bool on = dark > 0.2 && (ink(x + y, 0.9 * (dark - 0.2) / 0.8) ||
                                 (dark > 0.55 && ink(x - y + 4 * size, 0.9 * (dark - 0.55) / 0.45)));
        v = on ? 0.08 : 0.96;
      }
      img[size_t(y) * size + x] = float(v);
    }
  plumbago::write_image(path, size, size, img);
}

}  // namespace plbcli
