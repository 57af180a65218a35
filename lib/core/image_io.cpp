#include "core/image_io.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/errors.h"

namespace plb {

namespace {
std::string lower_extension(const std::string& path) {
  auto dot = path.find_last_of('.');
  auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (auto& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}
}  // namespace

namespace {
// Some readers make room for a part of the file as large as the file says before they read it:
// OpenEXR 3.1 (Debian 12's) for a header attribute, which it then reads byte by byte past the
// end of the file, and libpng for a chunk. A 120-byte OpenEXR file that declares a 1.6 GB
// attribute took minutes, a 428-byte PNG with a 1.6 GB text chunk 3 s and 1.7 GB (both found by
// fuzz_image, even for the header alone). So OpenEXR and PNG files (known by their magic
// numbers, whatever their extensions) are walked first: each attribute or chunk must fit in the
// file. Only the headers are read; the readers check the rest.
void check_declared_sizes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char head[8];
  if (!f.read(reinterpret_cast<char*>(head), 8)) return;  // too short for either: left to the readers
  const bool exr = head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01;
  const bool png = std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0;
  if (!exr && !png) return;
  std::error_code ec;
  const uint64_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return;
  const auto corrupt = [&](const std::string& why) {
    fail(PLB_ERROR_IO, "cannot read image '" + path + "': not a valid " + (exr ? "OpenEXR" : "PNG") + " file (" +
                           why + ")");
  };
  const auto left = [&] { return bytes - std::min<uint64_t>(uint64_t(f.tellg()), bytes); };
  const auto too_large = [&](const std::string& what, int64_t size) {
    corrupt(what + " declares " + std::to_string(size) + " bytes; the file has " + std::to_string(left()) + " left");
  };
  unsigned char b[8];
  if (png) {
    // chunks: length (big-endian), type, data, CRC; up to IEND
    while (f.read(reinterpret_cast<char*>(b), 8)) {
      const uint32_t size = uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | uint32_t(b[3]);
      const std::string type(reinterpret_cast<const char*>(b + 4), 4);
      if (uint64_t(size) + 4 > left()) too_large("chunk '" + type + "'", int64_t(size));
      if (type == "IEND") return;
      f.seekg(std::streamoff(size) + 4, std::ios::cur);
    }
    return;  // ends without IEND: the reader says what is missing
  }
  // OpenEXR: the version's bit 12 marks a multi-part file, whose headers end with an empty one;
  // a header is attributes (name, type name, little-endian int32 size, value) up to an empty name
  const bool multipart = head[5] & 0x10;
  const auto name = [&](std::string& out) {  // null-terminated, at most 255 bytes
    out.clear();
    for (char c; f.get(c);) {
      if (c == '\0') return;
      if (out.size() == 255) corrupt("a name longer than 255 bytes");
      out += c;
    }
    corrupt("the header ends early");
  };
  for (;;) {
    bool attributes = false;
    for (std::string attr, type;;) {
      name(attr);
      if (attr.empty()) break;
      attributes = true;
      name(type);
      if (!f.read(reinterpret_cast<char*>(b), 4)) corrupt("the header ends early");
      const int32_t size = int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
      if (size < 0 || uint64_t(size) > left()) too_large("attribute '" + attr + "'", size);
      f.seekg(size, std::ios::cur);
    }
    if (!multipart || !attributes) return;
  }
}

// Opens an image and checks its header: not empty, not larger than kMaxImagePixels or
// kMaxImageSide, one slice.
std::unique_ptr<OIIO::ImageInput> open_checked(const std::string& path) {
  check_declared_sizes(path);
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    fail(PLB_ERROR_IO, "cannot read image '" + path + "': " + (why.empty() ? "unknown format" : why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    fail(PLB_ERROR_IO, "image '" + path + "' is empty");
  // a volume's slices would be read as more rows than the image has (the reader takes one)
  if (spec.depth > 1) fail(PLB_ERROR_IO, "image '" + path + "' is a volume (" + std::to_string(spec.depth) + " slices)");
  const uint64_t pixels = uint64_t(spec.width) * uint64_t(spec.height);
  // a side beyond kMaxImageSide: an EXR that claimed 6.9 million x 17 pixels took 3 s decoding
  // its 16-row blocks of 28 MB rows once per row (found by fuzz_image)
  if (pixels > kMaxImagePixels || spec.width > kMaxImageSide || spec.height > kMaxImageSide || spec.nchannels > 64)
    fail(PLB_ERROR_IO, "image '" + path + "' is too large (" + std::to_string(spec.width) + "x" +
                           std::to_string(spec.height) + "x" + std::to_string(spec.nchannels) + ")");
  return in;
}
}  // namespace

void image_dimensions(const std::string& path, int& width, int& height) {
  auto in = open_checked(path);
  width = in->spec().width;
  height = in->spec().height;
  in->close();
}

GreyImage read_luminance(const std::string& path) {
  auto in = open_checked(path);
  const OIIO::ImageSpec spec = in->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  const bool colour = nc - (spec.alpha_channel >= 0 ? 1 : 0) >= 3;
  // A strip of rows at a time (a row of tiles for tiled files, about 2^20 values else), the
  // luminance growing with the rows read: a 29-byte file that claims 11 million x 3 RGB pixels
  // allocated 0.5 GB for all of them before its first row failed (found by fuzz_image). The
  // strip is read in the file's own types and converted here: OpenImageIO's converting read
  // makes room for 256 rows whatever it is asked for (8 GB for a file 8 million pixels wide).
  const int rows = spec.tile_width > 0 ? std::max(1, spec.tile_height)
                                       : int(std::clamp<uint64_t>((uint64_t(1) << 20) / (uint64_t(w) * uint64_t(nc)),
                                                                  1, uint64_t(h)));
  const size_t pixel_bytes = spec.pixel_bytes(true);
  GreyImage img;
  img.width = w;
  img.height = h;
  try {
    std::vector<unsigned char> native(size_t(rows) * size_t(w) * pixel_bytes);
    std::vector<float> strip(size_t(rows) * size_t(w) * size_t(nc));
    for (int y = 0; y < h; y += rows) {
      const int n = std::min(rows, h - y), y0 = spec.y + y;
      bool ok = spec.tile_width > 0 ? in->read_tiles(0, 0, spec.x, spec.x + w, y0, y0 + n, spec.z, spec.z + 1, 0, nc,
                                                     OIIO::TypeDesc::UNKNOWN, native.data())
                                    : in->read_scanlines(0, 0, y0, y0 + n, spec.z, 0, nc, OIIO::TypeDesc::UNKNOWN,
                                                         native.data());
      // each channel in its own type (OpenEXR files may mix them) to float
      size_t offset = 0;
      for (int c = 0; ok && c < nc; ++c) {
        const OIIO::TypeDesc type = spec.channelformats.empty() ? spec.format : spec.channelformats[size_t(c)];
        ok = OIIO::convert_image(1, w, n, 1, native.data() + offset, type, OIIO::stride_t(pixel_bytes),
                                 OIIO::AutoStride, OIIO::AutoStride, strip.data() + c, OIIO::TypeDesc::FLOAT,
                                 OIIO::stride_t(nc * sizeof(float)), OIIO::AutoStride, OIIO::AutoStride);
        offset += type.size();
      }
      if (!ok) fail(PLB_ERROR_IO, "cannot read the pixels of '" + path + "': " + in->geterror());
      const size_t first = img.pixels.size();
      img.pixels.resize(first + size_t(n) * size_t(w));
      for (size_t i = 0; i < size_t(n) * size_t(w); ++i) {
        const float* p = &strip[i * size_t(nc)];
        const float v = colour ? 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] : p[0];
        img.pixels[first + i] = std::isfinite(v) ? v : 0.f;
      }
    }
  } catch (const std::bad_alloc&) {
    fail(PLB_ERROR_OUT_OF_MEMORY, "no memory to read image '" + path + "'");
  }
  in->close();
  return img;
}

void write_grey(const std::string& path, int width, int height, const std::vector<float>& values) {
  const std::string ext = lower_extension(path);
  OIIO::TypeDesc type;
  if (ext == ".png") type = OIIO::TypeDesc::UINT8;
  else if (ext == ".tif" || ext == ".tiff") type = OIIO::TypeDesc::UINT16;
  else if (ext == ".exr") type = OIIO::TypeDesc::FLOAT;
  else
    fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path +
                                         "': unknown extension (use .png, .tif, .tiff or .exr)");
  if (values.size() != size_t(width) * size_t(height))
    fail(PLB_ERROR_INVALID_ARGUMENT, "image size does not match its pixel count");
  namespace fs = std::filesystem;
  std::error_code ec;
  // a device or pipe cannot be checked after the write (a full device takes nothing and the
  // writer may not notice): images go to regular files only
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    fail(PLB_ERROR_IO, "cannot save '" + path + "': it is not a regular file");
  // Written beside the target, checked by reading it back, then renamed over it: a full disk
  // or a failed write is an error and never leaves a broken file where a good one stood.
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".plumbago-" +
                                               std::to_string(::getpid()) + "-" + std::to_string(counter++) + ext);
  const auto cleanup = [&] { fs::remove(tmp, ec); };
  auto out = OIIO::ImageOutput::create(tmp.string());
  if (!out) fail(PLB_ERROR_IO, "cannot save '" + path + "': " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 1, type);
  spec.channelnames = {"Y"};
  spec.attribute("Software", "Plumbago");
  if (!out->open(tmp.string(), spec)) {
    cleanup();
    fail(PLB_ERROR_IO, "cannot write '" + path + "': " + out->geterror());
  }
  if (!out->write_image(OIIO::TypeDesc::FLOAT, values.data()) || !out->close()) {
    const std::string err = out->geterror();
    cleanup();
    fail(PLB_ERROR_IO, "failed writing '" + path + "': " + err);
  }
  out.reset();
  // the check: the file decodes to an image of this size (a truncated or empty file does not)
  bool good = fs::file_size(tmp, ec) > 0 && !ec;
  if (good) {
    auto in = OIIO::ImageInput::open(tmp.string());
    std::vector<float> back(size_t(width) * size_t(height));
    good = in && in->spec().width == width && in->spec().height == height &&
           in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, back.data());
    if (in) in->close();
  }
  if (!good) {
    cleanup();
    fail(PLB_ERROR_IO, "failed writing '" + path + "': the file written does not read back (is the disk full?)");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    cleanup();
    fail(PLB_ERROR_IO, "failed writing '" + path + "': " + ec.message());
  }
}

}  // namespace plb
