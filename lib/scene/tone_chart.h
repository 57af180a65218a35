// Tone value charts (6.3.1): swatches simulated on the scene's paper with a step's pencils.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "device/device.h"
#include "model/params.h"
#include "scene/spec.h"

namespace plb {

struct ToneEntry {
  double vmin = 0.9, vmax = 1, av = 0.95;  // 5th and 95th percentile and mean intensity
  std::string grade;                       // empty: the white of the paper
  double pressure = 0;
  int passes = 0;
  // The mean intensity of the entry laid with its pressure scaled by 0.2, 0.4, 0.6 and 0.8 (the
  // pressure a smooth region's lighter cells take); empty for the white of the paper.
  std::vector<double> scaled_av;
};

struct ToneChart {
  std::vector<ToneEntry> entries;  // darkest first; the last is the white of the paper
  int swatch = 0;                  // swatch side (cells)
  std::vector<float> image;        // the swatches side by side (fig. 6.8), swatch x (n * swatch)
  // Every swatch measured while the chart was built (each series' passes, and for a chart of
  // grades the hardest grade at lighter pressures too), lightest last, the white of the paper
  // included: the planning of a drawing picks from these, which are finer than the chart's
  // entries (the chart shows `size` of them, as fig. 6.8 does).
  std::vector<ToneEntry> palette;
  // Returns the entry whose av is nearest to the target (targets beyond the ends clamp).
  size_t lookup(double target) const;
  // The palette's swatch whose av is nearest to the target.
  const ToneEntry& nearest(double target) const;
  // tonal_target with this chart's darkest entry and white.
  double tone_for(double lighting, double ambient) const;
};

// The tone a lighting value asks for: lighting from `ambient` (shade) to 1 (fully lit) maps
// linearly onto [dark, white], so shadows take the darkest values and lit faces stay light, as
// illustrators keep them.
double tonal_target(double lighting, double ambient, double dark, double white);

// Where a chart came from: simulated now, the device's memory cache, or the disk cache
// (core/disk_cache.h: kept between processes, keyed by the build, the device and the key).
enum class ChartSource { Built, Memory, Disk };

// Builds (or returns from the device's bounded result cache, or from the disk cache) the chart
// of a shading method on this paper (its parameters) with these pencils, by simulating swatches.
// The shading's method defaults must be applied (apply_method_defaults).
// With `pressure_scales`, each entry is also measured at lighter pressures (scaled_av), which
// only the smooth areas of a scene use: a scene without them does not pay for those swatches.
std::shared_ptr<const ToneChart> tone_chart(const std::shared_ptr<Device>& device, const ParamSet& paper,
                                            const ShadingSpec& shading, bool pressure_scales = false,
                                            ChartSource* source = nullptr);

}  // namespace plb
