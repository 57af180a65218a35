#include "scene/methods.h"

#include "core/errors.h"

namespace plb {

namespace {

// Indexed by OutlineMethod. `none` keeps the pressure the old fallback gave it.
constexpr OutlineStyle kOutlineStyles[] = {
    {1, {"2B", ""}, {"typical", ""}, 0.7, 0, 1.0, 0.3, 0.2, 0, 0.5, 20},           // uniform
    {1, {"4B", ""}, {"broad", ""}, 0.95, 0, 0.85, 0.4, 0, 0.3, 0.55, 30},          // accented
    {2, {"HB", "4B"}, {"broad", "chisel"}, 0.55, 0.25, 0.6, 0.6, 0, 0.3, 0.65, 30},  // sketchy
    {0, {"", ""}, {"", ""}, 0.55, 0, 1.0, 0, 0, 0, 0.5, 30},                      // none
};

// Indexed by ShadingMethod: mass within +-45 degrees; hatching within +-5 degrees; cross-hatching
// in two directions at right angles; feathering within +-15 degrees. Mass is laid with the lead's
// full width; the line methods with a sharpened point (docs/model.md, "Strokes that show"). Mass
// is an even tone without direction: its legs are exactly parallel (no noise) and pressed evenly
// (no looseness); the line methods keep both, which is what makes their strokes show.
constexpr ShadingStyle kShadingStyles[] = {
    {"2B", "typical", 1.0, 2.5, 35, MarkSpec::Kind::Zigzag, {0, 40, -40, 20, -20, 10, -10, 30}, 1.0, 0.0, 0.85, 0.3, 0.0, 0.5},
    {"HB", "typical", 0.3, 5, 50, MarkSpec::Kind::Hatching, {0, 4, -4, 2, -2, 5, -5, 1}, 1.0, 0.06, 0.9, 0.3, 0.55, 0},
    {"HB", "typical", 0.3, 5, 50, MarkSpec::Kind::Hatching, {0, 90, 3, 87, -3, 93, 1, 91}, 1.0, 0.06, 0.9, 0.3, 0.55, 0},
    {"2B", "broad", 0.5, 4, 30, MarkSpec::Kind::Feathering, {0, 15, -15, 8, -8, 12, -12, 4}, 0.85, 0.06, 0.75, 0.5, 0.55, 0},
    {"HB", "typical", 1.0, 5, 30, MarkSpec::Kind::Hatching, {0, 15, -15, 8, -8, 12, -12, 4}, 1.0, 0.06, 0.9, 0.3, 0.55, 0},  // none
};

static_assert(std::size(kOutlineStyles) == MethodNames<OutlineMethod>::names.size());
static_assert(std::size(kShadingStyles) == MethodNames<ShadingMethod>::names.size());

}  // namespace

void bad_method_name(const char* what, const std::string& name, const std::string& list) {
  fail(PLB_ERROR_INVALID_ARGUMENT, std::string(what) + " '" + name + "' is not " + list);
}

const OutlineStyle& outline_style(OutlineMethod m) { return kOutlineStyles[size_t(m)]; }
const ShadingStyle& shading_style(ShadingMethod m) { return kShadingStyles[size_t(m)]; }

}  // namespace plb
