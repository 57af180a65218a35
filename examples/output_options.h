// What the commands that draw a paper may write besides the image: the image's depth, graphite
// as alpha or on a tinted paper, the paper's fields (EXR) and the strokes (SVG).
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "plumbago/plumbago.hpp"

namespace plbcli {

struct OutputOptions {
  int bits = 0;             // 0: the format's depth
  bool alpha = false;       // graphite as alpha over a transparent ground
  std::string paper_color;  // RRGGBB: tint the paper (graphite a cool dark grey)
  std::string fields;       // .exr that gets every field of the paper as a named channel
  std::string svg;          // the strokes as SVG
  std::string svg_units = "cells";  // the SVG's viewBox: paper cells or mm
};

// --bits, --alpha, --paper-color, --fields.
void add_image_options(CLI::App* app, OutputOptions& o);
// --svg, --svg-units.
void add_svg_options(CLI::App* app, OutputOptions& o);
// Checks, before any work and before anything is written, that an image can be written to
// `path` as asked: its extension names a format OpenImageIO writes, and that format holds the
// alpha, the tint and the bits of `o` (nullptr: a plain image). The library's own writer
// decides: a 2x2 image with the same options goes to the system's temporary folder and is
// removed. Throws UsageError naming the option at fault (`option` for the format, --alpha,
// --paper-color or --bits). "" (no output) is left alone.
void check_image_output(const std::string& path, const std::string& option, const OutputOptions* o = nullptr);
// check_image_output for the image at `image` (-o) with the options, and --fields (an .exr).
void check_outputs(const std::string& image, const OutputOptions& o);
// Checks (and makes the folders of) the --fields and --svg outputs before any work starts.
void prepare_outputs(const OutputOptions& o);
// Writes the paper's image to `path` as the options ask, and its fields when asked.
void save_paper(const plumbago::Paper& paper, const std::string& path, const OutputOptions& o);
// As save_paper, the image being `image` (width x height, e.g. the paper scanned to a render's
// output size); the fields are still the paper's, at its cells.
void save_scan(const plumbago::Paper& paper, const std::vector<float>& image, int width, int height,
               const std::string& path, const OutputOptions& o);
// Writes the strokes as SVG when asked (--svg), on the paper they were drawn on.
void save_strokes(const plumbago::StrokeSet& strokes, const plumbago::Paper& paper, const OutputOptions& o);

}  // namespace plbcli
