// Image files through OpenImageIO: intensity out (PNG 8-bit, TIFF 16-bit, EXR float), height
// images in (luminance of any image OpenImageIO reads).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace plb {

struct GreyImage {
  int width = 0, height = 0;
  std::vector<float> pixels;  // row-major, row 0 at the top, values as stored (0..1 for ints)
};

// Largest image read_luminance accepts (pixels), so a hostile header cannot exhaust memory.
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 28;
// Longest side accepted (pixels): a row is read at once, and readers decode blocks of rows.
constexpr int kMaxImageSide = 1 << 16;

// Reads an image and returns its luminance (Rec. 709 weights on RGB, the channel itself for
// grey), a strip of rows at a time. Throws PLB_ERROR_IO for missing, unreadable, empty,
// truncated, oversized or volume (3D) files, and for OpenEXR and PNG files whose header declares
// a part larger than the file.
GreyImage read_luminance(const std::string& path);
// The image's size from its header only (no pixels decoded); same errors as read_luminance.
void image_dimensions(const std::string& path, int& width, int& height);

// Writes values in [0,1] (width*height, one channel). The extension chooses the format:
// .png -> 8-bit, .tif/.tiff -> 16-bit, .exr -> float. Throws PLB_ERROR_IO / INVALID_ARGUMENT.
void write_grey(const std::string& path, int width, int height, const std::vector<float>& values);

}  // namespace plb
