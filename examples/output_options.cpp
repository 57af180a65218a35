#include "output_options.h"

#include "cli_paths.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace plbcli {

namespace {

// "RRGGBB" or "#RRGGBB" as RGB in [0,1]; false when it is neither.
bool parse_color(std::string text, float rgb[3]) {
  if (!text.empty() && text[0] == '#') text = text.substr(1);
  if (text.size() != 6) return false;
  for (int k = 0; k < 3; ++k) {
    int v = 0;
    for (int j = 0; j < 2; ++j) {
      const char c = text[size_t(2 * k + j)];
      const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
      if (d < 0) return false;
      v = v * 16 + d;
    }
    rgb[k] = float(v) / 255.f;
  }
  return true;
}

}  // namespace

void add_image_options(CLI::App* app, OutputOptions& o) {
  app->add_option("--bits", o.bits, "bits per channel of the image: 8, 16 (.exr: half float) or 32 (float formats); default the format's")
      ->check(CLI::IsMember({8, 16, 32}));
  auto* alpha = app->add_flag("--alpha", o.alpha, "graphite as alpha over a transparent ground (alpha = 1 - intensity), for compositing");
  app->add_option("--paper-color", o.paper_color, "tint the paper RRGGBB, the graphite a cool dark grey (#33363b) as a scan shows it")
      ->check(CLI::Validator(
          [](std::string& c) {
            float rgb[3];
            return parse_color(c, rgb) ? std::string() : "expected RRGGBB, e.g. f4efe1";
          },
          "RRGGBB"))
      ->excludes(alpha);
  app->add_option("--fields", o.fields, "also write the paper's fields (heights, graphite, clay, wax, saturation, intensity) as channels of one .exr, at the paper's cells (not resampled to the output's pixels)");
}

void add_svg_options(CLI::App* app, OutputOptions& o) {
  app->add_option("--svg", o.svg, "also write the strokes as SVG (one path per stroke, Inkscape layers; size in mm)");
  app->add_option("--svg-units", o.svg_units, "the SVG's coordinates: paper cells or mm")
      ->capture_default_str()
      ->check(CLI::IsMember({"cells", "mm"}));
}

namespace {

plumbago::SaveOptions save_options(const OutputOptions& o) {
  plumbago::SaveOptions so;
  so.bits = o.bits;
  so.alpha = o.alpha ? 1 : 0;
  if (!o.paper_color.empty()) {  // not with --alpha (the options exclude each other)
    so.tint = 1;
    parse_color(o.paper_color, so.paper);
  }
  return so;
}

void save_fields(const plumbago::Paper& paper, const OutputOptions& o) {
  if (o.fields.empty()) return;
  paper.save_fields(o.fields);
  std::fprintf(stderr, "plumbago: wrote the paper's fields to %s\n", o.fields.c_str());
}

}  // namespace

void save_paper(const plumbago::Paper& paper, const std::string& path, const OutputOptions& o) {
  paper.save(path, save_options(o));
  save_fields(paper, o);
}

void save_scan(const plumbago::Paper& paper, const std::vector<float>& image, int width, int height,
               const std::string& path, const OutputOptions& o) {
  plumbago::write_image(path, width, height, image, save_options(o));
  save_fields(paper, o);
}

void save_strokes(const plumbago::StrokeSet& strokes, const plumbago::Paper& paper, const OutputOptions& o) {
  if (o.svg.empty()) return;
  strokes.write_svg(o.svg, paper.width(), paper.height(), paper.number("dpi"), o.svg_units == "mm");
  std::fprintf(stderr, "plumbago: wrote %zu strokes to %s\n", strokes.strokes.size(), o.svg.c_str());
}

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); !from.empty() && at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// Writes a 2x2 image with `so` to a scratch file of the output's extension; a refusal becomes a
// UsageError naming `option`, the message about `path` rather than the scratch file.
void probe_write(const std::string& path, const std::string& option, const plumbago::SaveOptions& so) {
  namespace fs = std::filesystem;
  static unsigned counter = 0;
  std::error_code ec;
  fs::path dir = fs::temp_directory_path(ec);
  if (ec) dir = ".";
  const fs::path probe =
      dir / ("plumbago-check-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + fs::path(path).extension().string());
  try {
    plumbago::write_image(probe.string(), 2, 2, {0.f, 0.5f, 0.5f, 1.f}, so);
  } catch (const plumbago::ApiError& e) {
    fs::remove(probe, ec);
    throw UsageError(option, replaced(e.what(), probe.string(), path));
  }
  fs::remove(probe, ec);
}

}  // namespace

void check_image_output(const std::string& path, const std::string& option, const OutputOptions* o) {
  if (path.empty()) return;
  plumbago::SaveOptions so;
  probe_write(path, option, so);  // the format
  if (!o) return;
  if (o->alpha) {
    so.alpha = 1;
    probe_write(path, "--alpha", so);
  }
  if (!o->paper_color.empty()) {  // not with --alpha (the options exclude each other)
    so.tint = 1;
    parse_color(o->paper_color, so.paper);
    probe_write(path, "--paper-color", so);
  }
  if (o->bits) {
    so.bits = o->bits;
    probe_write(path, "--bits", so);
  }
}

void check_outputs(const std::string& image, const OutputOptions& o) {
  check_image_output(image, "-o/--output", &o);
  std::string ext = std::filesystem::path(o.fields).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (!o.fields.empty() && ext != ".exr")
    throw UsageError("--fields", "cannot save '" + o.fields + "': the fields go to an OpenEXR file (.exr), the format with named channels");
}

void prepare_outputs(const OutputOptions& o) {
  prepare_output(o.fields, "the fields");
  prepare_output(o.svg, "the SVG");
}

}  // namespace plbcli
