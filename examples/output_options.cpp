#include "output_options.h"

#include "cli_paths.h"

#include <cstdio>

namespace plbcli {

namespace {

// "RRGGBB" or "#RRGGBB" as RGB in [0,1]; false when it is neither.
bool parse_colour(std::string text, float rgb[3]) {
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
            return parse_colour(c, rgb) ? std::string() : "expected RRGGBB, e.g. f4efe1";
          },
          "RRGGBB"))
      ->excludes(alpha);
  app->add_option("--fields", o.fields, "also write the paper's fields (heights, graphite, clay, wax, saturation, intensity) as channels of one .exr");
}

void add_svg_options(CLI::App* app, OutputOptions& o) {
  app->add_option("--svg", o.svg, "also write the strokes as SVG (one path per stroke, Inkscape layers; size in mm)");
  app->add_option("--svg-units", o.svg_units, "the SVG's coordinates: paper cells or mm")
      ->capture_default_str()
      ->check(CLI::IsMember({"cells", "mm"}));
}

void save_paper(const plumbago::Paper& paper, const std::string& path, const OutputOptions& o) {
  plumbago::SaveOptions so;
  so.bits = o.bits;
  so.alpha = o.alpha ? 1 : 0;
  if (!o.paper_color.empty()) {  // not with --alpha (the options exclude each other)
    so.tint = 1;
    parse_colour(o.paper_color, so.paper);
  }
  paper.save(path, so);
  if (!o.fields.empty()) {
    paper.save_fields(o.fields);
    std::fprintf(stderr, "plumbago: wrote the paper's fields to %s\n", o.fields.c_str());
  }
}

void save_strokes(const plumbago::StrokeSet& strokes, const plumbago::Paper& paper, const OutputOptions& o) {
  if (o.svg.empty()) return;
  strokes.write_svg(o.svg, paper.width(), paper.height(), paper.number("dpi"), o.svg_units == "mm");
  std::fprintf(stderr, "plumbago: wrote %zu strokes to %s\n", strokes.strokes.size(), o.svg.c_str());
}

void prepare_outputs(const OutputOptions& o) {
  prepare_output(o.fields, "the fields");
  prepare_output(o.svg, "the SVG");
}

}  // namespace plbcli
