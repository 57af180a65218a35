// Stroke files (docs/strokes.md), as `plumbago draw` and `plumbago image --strokes` read them:
// an object with an "items" array and an optional "paper" object. Shared by the command line
// and the stroke-file fuzz target (fuzz/fuzz_strokes.cpp).
#pragma once
#include <string>

#include "plumbago/plumbago.hpp"

namespace plbcli {

// The paper a stroke file asks for; fields the file leaves out keep the values given.
struct StrokeFilePaper {
  int width = 512, height = 512;
  float dpi = 150;
  std::string texture = "semi-rough";
};

// Reads the file's "paper" object, if any, over `paper`. Throws std::runtime_error naming the
// file for unreadable or malformed JSON and wrongly typed fields.
void read_stroke_file_paper(const std::string& path, StrokeFilePaper& paper);

// Applies the strokes and marks of a JSON stroke file (docs/strokes.md) to the paper, item by
// item; errors name the file and the element. Returns the dabs applied. `strokes`, if not
// null, gets the items' strokes.
long apply_stroke_file(const plumbago::Device& dev, plumbago::Paper& paper, const std::string& path,
                       plumbago::StrokeSet* strokes = nullptr);

}  // namespace plbcli
