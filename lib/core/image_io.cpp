#include "core/image_io.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <filesystem>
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
// Opens an image and checks its header: not empty, not larger than kMaxImagePixels.
std::unique_ptr<OIIO::ImageInput> open_checked(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    fail(PLB_ERROR_IO, "cannot read image '" + path + "': " + (why.empty() ? "unknown format" : why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    fail(PLB_ERROR_IO, "image '" + path + "' is empty");
  const uint64_t pixels = uint64_t(spec.width) * uint64_t(spec.height);
  if (pixels > kMaxImagePixels || spec.nchannels > 64)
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
  const OIIO::ImageSpec& spec = in->spec();
  const uint64_t pixels = uint64_t(spec.width) * uint64_t(spec.height);
  const int nc = spec.nchannels;
  std::vector<float> data;
  try {
    data.resize(pixels * uint64_t(nc));
  } catch (const std::bad_alloc&) {
    fail(PLB_ERROR_OUT_OF_MEMORY, "no memory to read image '" + path + "'");
  }
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, data.data())) {
    std::string why = in->geterror();
    fail(PLB_ERROR_IO, "cannot read the pixels of '" + path + "': " + why);
  }
  in->close();
  GreyImage img;
  img.width = spec.width;
  img.height = spec.height;
  img.pixels.resize(pixels);
  const int alpha = spec.alpha_channel;
  for (uint64_t i = 0; i < pixels; ++i) {
    const float* p = &data[i * uint64_t(nc)];
    float v;
    int colour = nc - ((alpha >= 0) ? 1 : 0);
    if (colour >= 3) v = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    else v = p[0];
    img.pixels[i] = std::isfinite(v) ? v : 0.f;
  }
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
