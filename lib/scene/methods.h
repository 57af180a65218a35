// The methods a drawing step names (6.2, 6.3), parsed once from their names, and what each
// implies: table 6.1 for outlines, table 6.2 for shading.
#pragma once
#include <array>
#include <cstddef>
#include <string>

#include "core/names.h"
#include "strokes/markmaking.h"

namespace plb {

// Enumerators are in the order of their name tables (which is the order error messages list).
enum class OutlineMethod : int { Uniform, Accented, Sketchy, None };
enum class Accent : int { Lightness, Sine };  // accented: p = 1 - e(t), or the wave w4
enum class ShadingMethod : int { Mass, Hatching, Crosshatching, Feathering, None };
enum class ChartApproach : int { Single, Grades };  // one pencil, p = 1 - av; or several grades

// One name table per method kind: what it is called in messages and each value's name, the one
// list the scene JSON, the C API's name sets, docs/scenes.md's test and the fuzz dictionary follow.
template <class E> struct MethodNames;
template <> struct MethodNames<OutlineMethod> {
  static constexpr const char* what = "outline method";
  static constexpr std::array<const char*, 4> names{"uniform", "accented", "sketchy", "none"};
};
template <> struct MethodNames<Accent> {
  static constexpr const char* what = "outline accent";
  static constexpr std::array<const char*, 2> names{"lightness", "sine"};
};
template <> struct MethodNames<ShadingMethod> {
  static constexpr const char* what = "shading method";
  static constexpr std::array<const char*, 5> names{"mass", "hatching", "crosshatching", "feathering", "none"};
};
template <> struct MethodNames<ChartApproach> {
  static constexpr const char* what = "chart approach";
  static constexpr std::array<const char*, 2> names{"single", "grades"};
};

template <class E>
const char* method_name(E e) {
  return MethodNames<E>::names[size_t(e)];
}
// Every name of the kind, in enumerator order (the C API's name sets).
template <class E>
NameList method_names() {
  return NameList(MethodNames<E>::names.begin(), MethodNames<E>::names.end());
}
[[noreturn]] void bad_method_name(const char* what, const std::string& name, const std::string& list);

// Returns the value named `name`; PLB_ERROR_INVALID_ARGUMENT ("outline method 'x' is not
// uniform, accented, sketchy or none") for an unknown name.
template <class E>
E parse_method(const std::string& name) {
  const NameList names = method_names<E>();
  const int i = name_index(names, name);
  if (i >= 0) return E(i);
  bad_method_name(MethodNames<E>::what, name, name_list(names));
}

// Table 6.1: an outline method's default pencils and pressure, and its strokes' character.
struct OutlineStyle {
  int pencils;                 // default pencils (sketchy cycles through them)
  const char* grade[2];
  const char* tip[2];
  double pressure;             // default pressure
  double pressure_noise;
  double coefficients, waviness, waviness_noise, waviness_turbulence, finger, slant;
};
const OutlineStyle& outline_style(OutlineMethod m);

// Table 6.2: a shading method's default pencil and spacing, and its marks.
struct ShadingStyle {
  const char* grade;
  const char* tip;
  double point;                // default point_size: line methods use a sharpened point
  double spacing;              // cells between strokes
  double slant;                // degrees
  MarkSpec::Kind mark;
  std::array<double, 8> turns;  // the layers' directions, turned from the shading direction
  double l, noise, coefficients, waviness;
  double finger;               // C_fd: looseness, which makes the pressure uneven along a stroke
  double patchiness;           // how much the hand's pressure wanders over a patch (mass: the
                               // strokes merge, and their density varies at their own scale)
};
const ShadingStyle& shading_style(ShadingMethod m);

}  // namespace plb
