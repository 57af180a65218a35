#include "core/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/errors.h"
#include "core/safe_file.h"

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
// file, and a PNG must reach its IEND chunk. Only the headers are read; the readers check the
// rest.
// One attribute of an OpenEXR header read by its type:
// - chlist: entries (a name, 16 bytes) up to an empty name that must end the value. OpenEXR reads
//   the entries up to an empty name wherever it lies, so a list that runs past its declared
//   size makes OpenEXR read the following attributes differently from the walk (a dataWindow
//   the walk never saw);
// - box2i dataWindow: at most kMaxImageSide a side and kMaxImagePixels in all;
// - tiledesc: tiles of at most kMaxImageSide a side and kMaxImagePixels.
template <class Corrupt>
void check_exr_attribute(const std::string& attr, const std::string& type, const std::string& v, const Corrupt& corrupt) {
  const auto i32 = [&](size_t at) {
    return int32_t(uint32_t(uint8_t(v[at])) | uint32_t(uint8_t(v[at + 1])) << 8 | uint32_t(uint8_t(v[at + 2])) << 16 |
                   uint32_t(uint8_t(v[at + 3])) << 24);
  };
  const auto sides = [&](int64_t w, int64_t h, const std::string& what) {
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide || uint64_t(w) * uint64_t(h) > kMaxImagePixels)
      corrupt(what + " of " + std::to_string(w) + "x" + std::to_string(h) + " pixels: more than the reader takes");
  };
  if (type == "chlist") {
    size_t at = 0;
    for (;;) {
      const size_t end = v.find('\0', at);
      if (end == std::string::npos) corrupt("the channel list '" + attr + "' runs past its size");
      if (end == at) {
        if (end + 1 != v.size()) corrupt("the channel list '" + attr + "' ends before its size");
        return;
      }
      at = end + 1 + 16;
      if (at > v.size()) corrupt("the channel list '" + attr + "' runs past its size");
    }
  }
  if (type == "box2i" && attr == "dataWindow") {
    if (v.size() != 16) corrupt("a data window of " + std::to_string(v.size()) + " bytes");
    sides(int64_t(i32(8)) - i32(0) + 1, int64_t(i32(12)) - i32(4) + 1, "a data window");
  }
  if (type == "tiledesc") {
    if (v.size() != 9) corrupt("a tile description of " + std::to_string(v.size()) + " bytes");
    sides(int64_t(uint32_t(i32(0))), int64_t(uint32_t(i32(4))), "tiles");
  }
}

void check_declared_sizes(const std::string& path, const InputFile& file) {
  std::ifstream f(file.name(), std::ios::binary);
  unsigned char head[8];
  if (!f.read(reinterpret_cast<char*>(head), 8)) return;  // too short for either: left to the readers
  const bool exr = head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01;
  const bool png = std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0;
  if (!exr && !png) return;
  const uint64_t bytes = file.size();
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
    // a PNG that ends before its IEND chunk is truncated: refused here, because libpng reports
    // the short read by longjmp out of OpenImageIO's read callback, which loses the message it
    // has just built (a leak in OpenImageIO 2.4 under fuzz_image)
    corrupt("it ends before its IEND chunk: truncated");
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
      if (type == "chlist" || type == "box2i" || type == "tiledesc") {
        // read as OpenEXR reads them: it sizes its line and tile buffers by these before
        // OpenImageIO returns the header, so a 200-byte file whose channel list ran past its size
        // had OpenEXR allocate 1 GB buffers at open (16 s under AddressSanitizer; fuzz_image)
        if (size > 65536) corrupt("attribute '" + attr + "' of " + std::to_string(size) + " bytes");
        std::string v(size_t(size), '\0');
        if (!f.read(v.data(), size)) corrupt("the header ends early");
        check_exr_attribute(attr, type, v, corrupt);
      } else {
        f.seekg(size, std::ios::cur);
      }
    }
    if (!multipart || !attributes) return;
  }
}

// An image file opened for reading: the file (a regular file of at most kMaxImageBytes, held
// open so that the reader reads the file checked) and OpenImageIO's reader on it, its header
// checked: not empty, not larger than kMaxImagePixels or kMaxImageSide, one slice.
struct OpenImage {
  InputFile file;
  std::unique_ptr<OIIO::ImageInput> in;
  explicit OpenImage(const std::string& path) : file(path, "image", kMaxImageBytes) {}
};

std::unique_ptr<OpenImage> open_checked(const std::string& path) {
  auto image = std::make_unique<OpenImage>(path);
  check_declared_sizes(path, image->file);
  // by the descriptor's name (/proc/self/fd/N): no extension, so OpenImageIO is told the format
  // the path's extension names and tries the others by their contents when it is not that
  std::unique_ptr<OIIO::ImageInput> in;
  const std::string ext = lower_extension(path);
  if (image->file.name() != path && ext.size() > 1) {
    in = OIIO::ImageInput::create(ext.substr(1));
    if (in && !in->valid_file(image->file.name())) in.reset();
    if (in) {
      OIIO::ImageSpec spec;
      if (!in->open(image->file.name(), spec)) in.reset();
    }
    OIIO::geterror();  // a format that did not fit: the next try says what is wrong
  }
  if (!in) in = OIIO::ImageInput::open(image->file.name());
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
  image->in = std::move(in);
  return image;
}
}  // namespace

void image_dimensions(const std::string& path, int& width, int& height) {
  const auto image = open_checked(path);
  OIIO::ImageInput* in = image->in.get();
  width = in->spec().width;
  height = in->spec().height;
  in->close();
}

GreyImage read_luminance(const std::string& path) {
  const auto image = open_checked(path);
  OIIO::ImageInput* in = image->in.get();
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

namespace {

// What a verified write must find when it reads the file back.
struct Expect {
  OIIO::TypeDesc type = OIIO::TypeDesc::UNKNOWN;  // the depth the caller asked for (UNKNOWN: any)
  int bits = 0;                                   // as the caller said it, for the message
  bool grey_as_rgb = false;  // one channel of grey may be stored as RGB where the format has no grey
};

// Writes interleaved float pixels with `spec` through write_file (a temporary beside the
// target), reads the file back (size, channels and, when asked, depth), then renames it over the
// target: a full disk, a failed write or a format that cannot store what was asked never leaves
// a broken file where a good one stood.
void write_verified(const std::string& path, OIIO::ImageSpec spec, const std::vector<float>& pixels, const Expect& want) {
  const std::string ext = lower_extension(path);
  if (ext.empty() || ext == ".")
    fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "': it has no extension to choose the format by (.png, .tif, .exr, .jpg, ...)");
  std::string format;
  {
    // the format, by the extension alone (nothing is opened yet)
    auto probe = OIIO::ImageOutput::create(path);
    if (!probe) {
      OIIO::geterror();  // consumed: the message below says it
      fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "': unknown extension " + ext +
                                           " (OpenImageIO writes none by that name; use .png, .tif, .exr, .jpg, .webp, ...)" +
                                           (ext == ".svg" ? "; the strokes go to SVG with plbWriteStrokesSVG (--svg)" : ""));
    }
    format = probe->format_name();
    if (format == "null" || format == "term")
      fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "': the " + format + " format writes no file");
    if (spec.alpha_channel >= 0 && !probe->supports("alpha"))
      fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "' with alpha: the " + format + " format has no alpha channel");
    if (spec.nchannels > 4 && !probe->supports("nchannels"))
      fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "': the " + format + " format cannot hold " +
                                           std::to_string(spec.nchannels) + " channels");
  }
  spec.attribute("Software", "Plumbago");
  const auto write = [&](const std::string& tmp, int) {
    const std::vector<float>* data = &pixels;
    std::vector<float> rgb;
    auto out = OIIO::ImageOutput::create(tmp);
    bool opened = out && out->open(tmp, spec);
    std::string err = opened || !out ? OIIO::geterror() : out->geterror();
    if (!opened && spec.nchannels == 1 && want.grey_as_rgb) {
      // a format without grey images (WebP) takes the grey as RGB
      spec.nchannels = 3;
      spec.channelnames = {"R", "G", "B"};
      rgb.resize(pixels.size() * 3);
      for (size_t i = 0; i < pixels.size(); ++i) rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = pixels[i];
      data = &rgb;
      out = OIIO::ImageOutput::create(tmp);
      opened = out && out->open(tmp, spec);
      if (!opened && out) err = out->geterror();
    }
    if (!opened) fail(PLB_ERROR_IO, "cannot write '" + path + "': " + err);
    if (!out->write_image(OIIO::TypeDesc::FLOAT, data->data()) || !out->close())
      fail(PLB_ERROR_IO, "failed writing '" + path + "': " + out->geterror());
  };
  // the check: the file decodes to an image of this size and these channels (a truncated or
  // empty file does not), in the depth asked for
  const auto check = [&](const std::string& tmp) {
    std::error_code ec;
    bool good = std::filesystem::file_size(tmp, ec) > 0 && !ec;
    OIIO::TypeDesc stored = OIIO::TypeDesc::UNKNOWN;
    // a file cut short (a full disk) is refused by its declared sizes before it is decoded: a
    // PNG without its IEND chunk made libpng longjmp out of OpenImageIO's read callback, which
    // leaks the message it built (OpenImageIO 2.4, found by LeakSanitizer in test_files)
    if (good) {
      try {
        InputFile file(tmp, "image", kMaxImageBytes);
        check_declared_sizes(tmp, file);
      } catch (const Error&) {
        good = false;
      }
    }
    if (good) {
      auto in = OIIO::ImageInput::open(tmp);
      std::vector<float> back(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
      good = in && in->spec().width == spec.width && in->spec().height == spec.height &&
             in->spec().nchannels == spec.nchannels &&
             in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, back.data());
      if (in) stored = in->spec().format, in->close();
      if (!in) OIIO::geterror();
    }
    if (!good) fail(PLB_ERROR_IO, "failed writing '" + path + "': the file written does not read back (is the disk full?)");
    if (want.type != OIIO::TypeDesc::UNKNOWN && stored != want.type)
      fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "' in " + std::to_string(want.bits) + " bits: the " +
                                           format + " format stores it as " + stored.c_str());
  };
  write_file(path, "save", ext, write, check);
}

bool valid_color(const float* c) {
  for (int k = 0; k < 3; ++k)
    if (!(c[k] >= 0.f && c[k] <= 1.f)) return false;  // NaN fails too
  return true;
}

}  // namespace

PlbSaveOptions default_save_options() {
  PlbSaveOptions o{};
  o.size = sizeof(PlbSaveOptions);
  for (int k = 0; k < 3; ++k) o.paper[k] = 1.f, o.graphite[k] = kGraphiteColor[k];
  return o;
}

void write_intensity(const std::string& path, int width, int height, const std::vector<float>& values,
                     const PlbSaveOptions& o) {
  if (values.size() != size_t(width) * size_t(height))
    fail(PLB_ERROR_INVALID_ARGUMENT, "image size does not match its pixel count");
  if (o.bits != 0 && o.bits != 8 && o.bits != 16 && o.bits != 32)
    fail(PLB_ERROR_OUT_OF_RANGE, "bits must be 0 (the format's depth), 8, 16 or 32, not " + std::to_string(o.bits));
  if (o.alpha && o.tint) fail(PLB_ERROR_INVALID_ARGUMENT, "alpha and tint exclude each other: alpha has no paper to tint");
  if ((o.alpha || o.tint) && (!valid_color(o.graphite) || !valid_color(o.paper)))
    fail(PLB_ERROR_OUT_OF_RANGE, "the paper and graphite colours must be RGB values in [0, 1]");
  const std::string ext = lower_extension(path);
  const bool exr = ext == ".exr";
  const bool tiff = ext == ".tif" || ext == ".tiff";
  Expect want;
  want.bits = o.bits;
  if (o.bits == 8) want.type = OIIO::TypeDesc::UINT8;
  else if (o.bits == 16) want.type = exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT16;
  else if (o.bits == 32) want.type = OIIO::TypeDesc::FLOAT;
  const OIIO::TypeDesc type = want.type != OIIO::TypeDesc::UNKNOWN ? want.type
                              : exr                                ? OIIO::TypeDesc::FLOAT
                              : tiff                               ? OIIO::TypeDesc::UINT16
                                                                   : OIIO::TypeDesc::UINT8;
  const size_t n = values.size();
  if (!o.alpha && !o.tint) {
    OIIO::ImageSpec spec(width, height, 1, type);
    spec.channelnames = {"Y"};
    want.grey_as_rgb = true;
    return write_verified(path, spec, values, want);
  }
  const int nc = o.alpha ? 4 : 3;
  std::vector<float> px(n * size_t(nc));
  for (size_t i = 0; i < n; ++i) {
    const float I = std::clamp(values[i], 0.f, 1.f);
    float* p = &px[i * size_t(nc)];
    if (o.alpha) {
      // OpenEXR's colour is premultiplied by its alpha; the other formats store it unassociated
      const float a = 1.f - I;
      for (int k = 0; k < 3; ++k) p[k] = exr ? o.graphite[k] * a : o.graphite[k];
      p[3] = a;
    } else {
      for (int k = 0; k < 3; ++k) p[k] = o.graphite[k] + (o.paper[k] - o.graphite[k]) * I;
    }
  }
  OIIO::ImageSpec spec(width, height, nc, type);
  spec.channelnames = o.alpha ? std::vector<std::string>{"R", "G", "B", "A"} : std::vector<std::string>{"R", "G", "B"};
  if (o.alpha) {
    spec.alpha_channel = 3;
    if (!exr) spec.attribute("oiio:UnassociatedAlpha", 1);  // the values are as they are to be stored
  }
  write_verified(path, spec, px, want);
}

void write_grey(const std::string& path, int width, int height, const std::vector<float>& values) {
  write_intensity(path, width, height, values, default_save_options());
}

void write_exr_channels(const std::string& path, int width, int height, const std::vector<std::string>& names,
                        const std::vector<std::vector<float>>& planes) {
  if (lower_extension(path) != ".exr")
    fail(PLB_ERROR_INVALID_ARGUMENT, "cannot save '" + path + "': fields go to an OpenEXR file (.exr), the format with named channels");
  const size_t n = size_t(width) * size_t(height), nc = names.size();
  if (nc == 0 || planes.size() != nc) fail(PLB_ERROR_INVALID_ARGUMENT, "one plane per channel name");
  std::vector<float> px(n * nc);
  for (size_t k = 0; k < nc; ++k) {
    if (planes[k].size() != n) fail(PLB_ERROR_INVALID_ARGUMENT, "image size does not match its pixel count");
    for (size_t i = 0; i < n; ++i) px[i * nc + k] = planes[k][i];
  }
  OIIO::ImageSpec spec(width, height, int(nc), OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  Expect want;
  want.type = OIIO::TypeDesc::FLOAT, want.bits = 32;
  write_verified(path, spec, px, want);
}

}  // namespace plb
