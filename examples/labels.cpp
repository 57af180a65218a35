#include "labels.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace plbcli {

namespace {
constexpr const char* kDejaVuFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr int kSmallest = 7;            // pixels: the smallest size a label is drawn at
constexpr double kCapHeight = 0.729;    // DejaVu Sans: the capitals' height in em

// The width in pixels of text at `size`, or -1 when the font does not render.
int text_width(const std::string& text, int size, const std::string& font) {
  const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, size, font);
  return r.defined() ? r.width() : -1;
}
}  // namespace

std::string label_font() {
  static const std::string font = [] {
    std::error_code ec;
    for (const std::string& f : {std::string(kDejaVuFile), std::string("DejaVuSans")})
      if ((f[0] != '/' || std::filesystem::is_regular_file(f, ec)) && text_width("9H", 10, f) > 0) return f;
    return std::string();
  }();
  if (font.empty())
    throw std::runtime_error(std::string("the labels need the DejaVu Sans font, neither in ") + kDejaVuFile +
                             " nor found by OpenImageIO (install fonts-dejavu-core, point $OPENIMAGEIO_FONTS at "
                             "a folder with DejaVuSans.ttf, or give --no-labels)");
  return font;
}

void draw_label(std::vector<float>& img, int width, int height, int x, int y, const std::string& text, int max_width,
                int size) {
  const std::string font = label_font();
  if (max_width <= 0) max_width = width - x - 1;
  while (size > kSmallest && text_width(text, size, font) > max_width) --size;
  OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT), img.data());  // draws in place
  const float black[1] = {0.f};
  const int baseline = y + int(std::lround(kCapHeight * size));
  if (!OIIO::ImageBufAlgo::render_text(buf, x, baseline, text, size, font, black))
    throw std::runtime_error("cannot draw the label '" + text + "': " + buf.geterror());
}

}  // namespace plbcli
