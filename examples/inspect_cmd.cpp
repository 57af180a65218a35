#include "inspect_cmd.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "cli_paths.h"
#include "plumbago/plumbago.hpp"

namespace plbcli {

void parse_window(const std::string& w, int& x, int& y, int& size) {
  std::istringstream in(w);
  char c1 = 0, c2 = 0;
  if (!(in >> x >> c1 >> y >> c2 >> size) || c1 != ',' || c2 != ',' || !in.eof())
    throw std::invalid_argument("--window '" + w + "': expected x,y,size (size a power of two)");
  // the library's bounds (plbMeasureAnisotropy); whether the window lies inside the image is
  // known once the image is read
  if (x < 0 || y < 0 || size < 8 || size > 1024 || (size & (size - 1)) != 0)
    throw std::invalid_argument("--window '" + w + "': x and y must be 0 or more and size a power of two from 8 to 1024");
}

void run_inspect(const InspectOptions& o) {
  const plumbago::GreyImage img = plumbago::read_image(o.image);
  plumbago::GreyImage ref;
  if (!o.reference.empty()) ref = plumbago::read_image(o.reference);
  const PlbImageMetrics m = plumbago::measure_image(img, o.reference.empty() ? nullptr : &ref);
  std::printf("image            %s (%dx%d)\n", o.image.c_str(), img.width, img.height);
  std::printf("drawn area       %.4f megapixels\n", m.drawnMegapixels);
  std::printf("specks           %zu (%.1f per drawn megapixel)\n", m.specks, m.specksPerMegapixel);
  std::printf("blurred tone     5th percentile %.3f, 95th %.3f (sigma 3 px)\n", m.p5, m.p95);
  if (!o.reference.empty()) {
    std::printf("reference        %s: 5th percentile %.3f, 95th %.3f\n", o.reference.c_str(), m.referenceP5,
                m.referenceP95);
    std::printf("tone error       mean %.4f, max %.4f (blurred, sigma 3 px)\n", m.toneError, m.toneErrorMax);
  }
  for (const std::string& w : o.windows) {  // all checked before any measure is printed
    int x = 0, y = 0, size = 0;
    parse_window(w, x, y, size);
    if (x + size > img.width || y + size > img.height)
      throw UsageError("--window", "'" + w + "' does not lie inside the " + std::to_string(img.width) + "x" +
                                       std::to_string(img.height) + " image");
  }
  for (const std::string& w : o.windows) {
    int x = 0, y = 0, size = 0;
    parse_window(w, x, y, size);
    const plumbago::Anisotropy a = plumbago::measure_anisotropy(img, x, y, size);
    std::printf("window %-9s anisotropy %.2f, strokes at %.0f deg; next %.2f at %.0f deg\n", w.c_str(), a.ratio,
                a.stroke_degrees, a.second_ratio, a.second_degrees);
    if (size < 32) {  // the texture figures' bins reach 1/64 cycle per pixel (plbMeasureTexture)
      std::printf("window %-9s texture: needs a window of 32 px or more\n", w.c_str());
      continue;
    }
    const plumbago::TextureFigures t = plumbago::measure_texture(img, x, y, size);
    std::printf("window %-9s texture: contrast %.4f, beta %.2f, blur retention %.2f\n", w.c_str(), t.contrast, t.beta,
                t.blur_retention);
  }
}

}  // namespace plbcli
