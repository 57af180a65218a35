// Image-based rendering drawn as a pencil artist copies a photograph (issue 22): the main edges
// as tapered lines with a sharpened point, then the tone in layers of hatching whose strokes
// follow the image's isophotes (a fixed direction per layer where the image is flat), each
// layer over the cells darker than its threshold, every dab pressed for the tone still missing.
#pragma once
#include <cstdint>
#include <vector>

#include "device/paper.h"
#include "image/image_edges.h"
#include "image/tone_calibration.h"

namespace plb {

struct DrawnImageOptions {
  double line_mm = 0.5;           // the edge lines' sharpened point
  double line_pressure = 0.8;     // pressure of the strongest edges (weaker ones less)
  double hatch_mm = 0.45;         // the hatching's point
  double hatch_spacing_mm = 0.8;  // between the strokes of one layer
  double stroke_mm = 9;           // length of one hatching stroke
  double gain = 3.5;              // pressure per unit of tone still missing
  int max_layers = 24;            // hatching layers at most (the later ones only correct)
  EdgeOptions edges;
  uint32_t seed = 1;
};

// What the drawing needs of the image: its direction field, per layer rotated.
struct HatchField {
  int w = 0, h = 0;
  std::vector<float> c2, s2, weight;  // isophote as double angle (cos, sin of 2 theta), and its strength
  // The stroke direction at (x, y) for a layer turned `turn` from the isophotes whose fixed
  // direction, where the image is flat, is `fixed` (radians).
  Vec2 direction(double x, double y, double turn, double fixed) const;
};
HatchField hatch_field(const std::vector<float>& img, int w, int h);

// The strokes of one layer as paths: streamlines of the layer's field seeded on a lattice
// aligned with its fixed direction (spacing cells apart, `length` cells long).
std::vector<std::vector<Vec2>> hatch_paths(const HatchField& f, double turn, double fixed, double spacing,
                                           double length, uint32_t seed);

// The drawing on a committed paper: `pencil` throughout, `dark` (may be null) in the layers of
// the darks. img holds the paper's cells in [0, 1].
ImageToneReport draw_image_drawn(Paper& p, const PencilState& pencil, uint64_t version, const PencilState* dark,
                                 uint64_t dark_version, const std::vector<float>& img, const DrawnImageOptions& opt = {});

}  // namespace plb
