// Fuzz target: the stroke files of `plumbago draw` (examples/stroke_file.cpp: the "paper" object
// and the items, each through plbBatchAddStrokeJSON's parser, lib/strokes/stroke_json.cpp), applied
// to a paper on the host reference as the command line applies them. The file's paper is taken
// as asked for, its sides clamped to 64 cells (a large paper is valid and only slower).
#include <algorithm>
#include <stdexcept>

#include "fuzz_util.h"
#include "stroke_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const plumbago::Device dev("reference");
  const std::string path = plbfuzz::write_file("strokes.json", data, size);
  // what the command line catches and reports (a message and exit status 1) is an answer
  try {
    plbcli::StrokeFilePaper sp;
    sp.width = sp.height = 64;
    plbcli::read_stroke_file_paper(path, sp);
    const auto clamp = [](int side) { return side >= 1 && side <= (1 << 20) ? std::min(side, 64) : side; };
    plumbago::Paper paper(dev, clamp(sp.width), clamp(sp.height));
    paper.set("texture", sp.texture).set("dpi", sp.dpi).set("seed", 1).commit();
    plbcli::apply_stroke_file(dev, paper, path);
  } catch (const std::exception& e) {
    if (!*e.what()) std::abort();  // an error without a message
  }
  return 0;
}
