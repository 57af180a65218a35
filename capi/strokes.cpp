// Strokes as SVG (docs/strokes.md, "Strokes as data"); the dabs and strokes of a batch are read
// in batch.cpp.
#include "strokes/svg.h"
#include "entry.h"

using namespace plb;
using namespace plb::capi;

extern "C" {

PLB_API void plbDefaultSvgOptions(PlbSvgOptions* o) {
  if (!o) return record_error(nullptr, PLB_ERROR_INVALID_ARGUMENT, "plbDefaultSvgOptions: options is NULL");
  *o = PlbSvgOptions{};
  o->size = sizeof(PlbSvgOptions);
}

PLB_API PlbError plbWriteStrokesSVG(const char* path, int width, int height, float dpi, const PlbStroke* strokes,
                                    size_t strokeCount, const PlbDab* dabs, size_t dabCount,
                                    const PlbSvgOptions* options) {
  return code("plbWriteStrokesSVG", [&] {
    if (!path || !*path) fail(PLB_ERROR_INVALID_ARGUMENT, "the path is NULL or empty");
    PlbSvgOptions o{};
    plbDefaultSvgOptions(&o);
    if (options) {
      if (options->size < sizeof(PlbSvgOptions))
        fail(PLB_ERROR_INVALID_ARGUMENT, "PlbSvgOptions.size is too small: start from plbDefaultSvgOptions");
      o = *options;
    }
    write_strokes_svg(path, SvgPaper{width, height, double(dpi)}, strokes, strokeCount, dabs, dabCount, o);
  });
}

}  // extern "C"
