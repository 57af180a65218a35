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
constexpr int kSmallest = 8;            // pixels: the smallest size of a label on one line
constexpr int kTiny = 6;                // pixels: the smallest size of a word that has no room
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

namespace {
// The words of text on as few lines as fit max_width at `size` (a word wider than that keeps a
// line of its own).
std::vector<std::string> wrapped(const std::string& text, int max_width, int size, const std::string& font) {
  std::vector<std::string> lines;
  std::string line;
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = std::min(text.find(' ', at), text.size());
    const std::string word = text.substr(at, end - at);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(longer, size, font) > max_width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    at = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}
}  // namespace

void draw_label(std::vector<float>& img, int width, int height, int x, int y, const std::string& text, int max_width,
                int size) {
  const std::string font = label_font();
  if (max_width <= 0) max_width = width - x - 1;
  while (size > kSmallest && text_width(text, size, font) > max_width) --size;
  std::vector<std::string> lines{text};
  if (text_width(text, size, font) > max_width) {
    // still too wide: on more lines, one below the other, and a word wider than the room on its
    // own (a small sheet's narrow columns) smaller still, rather than over its neighbour
    const auto widest = [&] {
      int w = 0;
      for (const std::string& l : lines) w = std::max(w, text_width(l, size, font));
      return w;
    };
    lines = wrapped(text, max_width, size, font);
    while (size > kTiny && widest() > max_width) lines = wrapped(text, max_width, --size, font);
  }
  OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT), img.data());  // draws in place
  const float black[1] = {0.f};
  const int cap = int(std::lround(kCapHeight * size));
  for (size_t i = 0; i < lines.size(); ++i) {
    const int baseline = y + cap + int(i) * (cap + 3);
    if (!OIIO::ImageBufAlgo::render_text(buf, x, baseline, lines[i], size, font, black))
      throw std::runtime_error("cannot draw the label '" + text + "': " + buf.geterror());
  }
}

}  // namespace plbcli
