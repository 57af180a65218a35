// Image files through OpenImageIO: intensity out in any format it writes (grey, graphite as
// alpha, or a tinted paper; 8 or 16 bits or float), named float channels to OpenEXR, height
// images in (luminance of any image OpenImageIO reads).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "plumbago/plumbago.h"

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

// The graphite's colour in colour images, #33363b: a dark grey with a cool cast, as soft
// graphite looks in a scan, rather than the black of ink (docs/look.md).
constexpr float kGraphiteColor[3] = {0x33 / 255.f, 0x36 / 255.f, 0x3b / 255.f};

// PlbSaveOptions' defaults: the format's depth, grey, white paper, graphite kGraphiteColor.
PlbSaveOptions default_save_options();

// Writes intensities in [0,1] (width*height, one channel) to a file of any format OpenImageIO
// writes, chosen by the extension: grey, or as the options ask, graphite over a transparent
// ground (alpha = 1 - I) or over a tinted paper, in the depth asked (0: .tif 16 bits, .exr
// float, others 8). Written beside the target, read back and renamed over it. Throws
// PLB_ERROR_INVALID_ARGUMENT for unknown extensions and what the format cannot store,
// PLB_ERROR_OUT_OF_RANGE for bad options, PLB_ERROR_IO for failed writes.
void write_intensity(const std::string& path, int width, int height, const std::vector<float>& values,
                     const PlbSaveOptions& options);
// write_intensity with the defaults: .png 8-bit, .tif/.tiff 16-bit, .exr float, ...
void write_grey(const std::string& path, int width, int height, const std::vector<float>& values);
// Writes one float channel per name (planes[k] holds width*height values of names[k]) to an
// OpenEXR file (.exr only: PLB_ERROR_INVALID_ARGUMENT otherwise), checked as write_intensity.
void write_exr_channels(const std::string& path, int width, int height, const std::vector<std::string>& names,
                        const std::vector<std::vector<float>>& planes);

}  // namespace plb
