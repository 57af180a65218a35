// Geometry shared by every layer: pi, points on the paper (cells) and vectors in model space.
#pragma once
#include <cmath>

namespace plb {

constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0, y = 0;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
// v as an int within [lo, hi]: saturated at the ends, NaN to lo. For cell indices of unbounded
// coordinates: a cast of a double outside int's range is undefined (on x86 it gives INT_MIN, and
// a loop from there walks 2^31 rows).
inline int clamp_to_int(double v, int lo, int hi) { return v >= double(hi) ? hi : v > double(lo) ? int(v) : lo; }

inline Vec3 normalized(Vec3 a) {
  const double l = length(a);
  return l > 0 ? a * (1 / l) : Vec3{};
}

}  // namespace plb
