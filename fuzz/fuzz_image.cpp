// Fuzz target: the image reader (lib/core/image_io.cpp: image_dimensions and read_luminance,
// behind plbReadImageLuminance and the paper's height_image) on the input as a file. The first
// byte chooses the file's extension, which decides the OpenImageIO reader tried first.
#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/image_io.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const ext[] = {".png", ".tif", ".exr", ".jpg", ".bmp", ".ppm", ".pgm", ".hdr",
                                    ".tga", ".psd", ".gif", ".ico", ".sgi", ".rla", ".dds", ".webp",
                                    ".pic", ".iff", ".dpx", ".cin", ".fits", ".zfile", ".jp2", ""};
  if (size == 0) return 0;
  const size_t n = sizeof ext / sizeof *ext;
  const std::string path = plbfuzz::write_file(std::string("image") + ext[data[0] % n], data + 1, size - 1);
  int w = 0, h = 0;
  bool header = false;
  try {
    plb::image_dimensions(path, w, h);
    header = true;
    if (w < 1 || h < 1 || uint64_t(w) * uint64_t(h) > plb::kMaxImagePixels || w > plb::kMaxImageSide ||
        h > plb::kMaxImageSide) {
      std::fprintf(stderr, "fuzz_image: image_dimensions accepted %dx%d\n", w, h);
      std::abort();
    }
  } catch (const plb::Error&) {
  }
  try {
    const plb::GreyImage img = plb::read_luminance(path);
    if (!header || img.width != w || img.height != h ||
        img.pixels.size() != size_t(img.width) * size_t(img.height)) {
      std::fprintf(stderr, "fuzz_image: read_luminance gave %dx%d (%zu values), the header %dx%d\n", img.width,
                   img.height, img.pixels.size(), w, h);
      std::abort();
    }
    for (float v : img.pixels)
      if (!std::isfinite(v)) std::abort();  // read_luminance promises finite values
  } catch (const plb::Error&) {
  }
  return 0;
}
