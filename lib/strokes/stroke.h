// The pencil stroke primitive (5.1): a path approximated by a curve through the user's points,
// parametrised by arc length, with one dab every `spacing` cells, and a character function C(t)
// of seven parameters that shapes the dabs along it.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace plb {

// Limits of one stroke, checked before it is expanded (docs/strokes.md): points of its path,
// and dabs (its length over its spacing).
constexpr size_t kMaxStrokePoints = 100000;
constexpr size_t kMaxStrokeDabs = 10000000;

// One character parameter over t in [0,1] (5.1): a constant, a piecewise linear curve or a
// waviness function (table 6.1), plus seeded noise and turbulence.
struct Curve {
  enum class Kind { Constant, Linear, Wave } kind = Kind::Constant;
  double value = 0;                                // Constant; also the offset p of a wave
  std::vector<std::pair<double, double>> knots;    // Linear: (t, value), t increasing in [0,1]
  int wave = 4;                                    // Wave: w1..w4 of table 6.1
  double amplitude = 0.2, wavelength = 0.25;       // Wave: amplitude, wavelength in t
  double noise = 0, turbulence = 0;                // amplitudes of smooth noise and turbulence
  // Returns the value at t (arc-length fraction) for a stroke's randoms a, b, c; seed and salt
  // choose the noise.
  double eval(double t, double a, double b, double c, uint32_t seed, uint32_t salt) const;
  static Curve constant(double v) {
    Curve k;
    k.value = v;
    return k;
  }
};

// The seven character parameters of C(t) (5.1; ranges of tables 6.1, 6.2).
struct Character {
  Curve pressure = Curve::constant(0.7);      // C_p: pressure in [0,1]
  Curve point = Curve::constant(1.0);         // C_ps: the point's size (scale of the tip)
  Curve coefficients = Curve::constant(1.0);  // C_pdc: scale of c and the c_i
  Curve waviness = Curve::constant(0.0);      // C_w: path displacement amplitude in cells
  int waviness_function = 2;                  //      w1, w2 or w3 of table 6.1 for the shape
  double waviness_wavelength = 40;            //      cells per period of the waviness
  Curve finger = Curve::constant(0.5);        // C_fd: finger distance, read as looseness
  Curve slant = Curve::constant(20.0);        // C_alpha: slant in degrees
  Curve rotation = Curve::constant(90.0);     // C_beta: tip rotation from the path direction
  double taper = 0;                           // cells at each end over which the pressure
                                              // rises from 30% to full (0: none)
};

enum class PathKind { Bezier, BSpline, Polyline };

struct StrokeSpec {
  std::vector<Vec2> points;
  PathKind path = PathKind::Bezier;
  double spacing = 1.0;  // cells between dabs along the arc length
  Character character;
  uint32_t seed = 1;
};

// Returns the curve through (Bezier: piecewise cubic through every point, tangents of
// Catmull-Rom) or guided by (uniform cubic B-spline, clamped so it starts and ends at the end
// points) the points, as a dense polyline. Repeated points are dropped; NaN or infinite points
// are PLB_ERROR_OUT_OF_RANGE.
std::vector<Vec2> path_polyline(const std::vector<Vec2>& points, PathKind kind);

// Expands a stroke into dab records of 7 floats (x, y, pressure, slant, rotation, size,
// coefficients), handing them to `emit` in chunks of at most `chunk` dabs, so a long stroke
// never needs one large buffer. A zero-length path gives one dab; no points give none.
// Returns the number of dabs.
size_t expand_stroke(const StrokeSpec& s, const std::function<void(const float*, size_t)>& emit,
                     size_t chunk = 4096);

// The per-stroke randoms a, b, c of the waviness functions, in [0,1] (table 6.1).
void stroke_randoms(uint32_t seed, double& a, double& b, double& c);

// Returns a waviness function of table 6.1 (1..3: x component; w4 is p + A sin(2 pi t / w)).
double waviness(int which, double phase, double a, double b, double c);

}  // namespace plb
