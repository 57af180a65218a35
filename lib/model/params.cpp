#include "model/params.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/names.h"
#include "core/number_text.h"
#include "model/grades.h"
#include "model/paper_texture.h"
#include "model/tip.h"

namespace plb {

namespace {
constexpr double kIntMax = 2147483647.0;
constexpr int kMaxSparse = 16;  // accuracy sparse:K takes K in 1..kMaxSparse
const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::Int: return "int";
    case ParamType::Float: return "float";
    case ParamType::String: return "string";
    case ParamType::Floats: return "floats";
  }
  return "?";
}

// A parameter's range and default as docs/parameters.md prints them, in its type: integers as
// integers, a string's values as a list (accuracy's as its pattern).
std::string range_text(const ParamSpec& p) {
  const std::string lo = number_text(p.min), hi = number_text(p.max);
  switch (p.type) {
    case ParamType::Int:
    case ParamType::Float: return lo + " .. " + hi + " | " + number_text(p.def);
    case ParamType::String: {
      std::string ch = p.choices ? p.choices
                     : std::string(p.name) == "accuracy"
                         ? "exact|sparse:K (K = 1.." + std::to_string(kMaxSparse) + ")"
                         : "any path";
      for (size_t i = 0; (i = ch.find('|', i)) != std::string::npos;) ch.replace(i, 1, ", ");
      return ch + " | " + (*p.def_string ? p.def_string : "\"\"");
    }
    case ParamType::Floats:
      return std::to_string(p.min_count) + " to " + std::to_string(p.max_count) + " values in " + lo +
             " .. " + hi + " | empty";
  }
  return "?";
}
}  // namespace

const std::vector<ParamSpec>& param_table() {
  // the choices of the named sets, from the tables that own them
  static const std::string grades = name_choices(grade_names()), tools = name_choices(tool_names()),
                           tips = name_choices(tip_names()), textures = name_choices(paper_texture_names());
  static const std::vector<ParamSpec> table = {
      // ---- pencil (3.2) ----
      {"pencil", "grade", ParamType::String, 0, 0, 0, "HB", grades.c_str(), 0, 0,
       "Degree of hardness P_d, 9H (hardest) to 8B (softest); sets G_p, C_p, W_p (table 3.2) "
       "and the lead thickness (2 mm at 9H to 4 mm at 8B)."},
      {"pencil", "tool", ParamType::String, 0, 0, 0, "pencil", tools.c_str(), 0,
       0, "What the tool is: a pencil (3.2), a tortillon or stump blender, or a kneaded eraser "
       "(4.2)."},
      {"pencil", "tip", ParamType::String, 0, 0, 0, "typical", tips.c_str(), 0, 0,
       "Canonical point (figs. 3.3, 4.2), or custom to use tip_polygon. Unset, a blender or "
       "eraser takes its own shape (tortillon, stump, kneaded)."},
      {"pencil", "tip_polygon", ParamType::Floats, -4, 0, 4, "", nullptr, 0, 128,
       "Custom tip polygon x0,y0,x1,y1,... (3 to 64 vertices) in lead diameters, star-shaped "
       "about the coefficient point; setting it selects tip=custom."},
      {"pencil", "point_size", ParamType::Float, 0, 1, 8, "", nullptr, 0, 0,
       "Scale s of the tip polygon (1 = the canonical size at the grade's lead thickness)."},
      {"pencil", "width_mm", ParamType::Float, 0, 0, 50, "", nullptr, 0, 0,
       "Width of a blender or eraser in mm (0 = its default: tortillon 4, stump 10, eraser 12); "
       "pencils take the lead thickness of their grade."},
      {"pencil", "plr_lift", ParamType::Float, 0, 0.7, 1, "", nullptr, 0, 0,
       "Blender and eraser: fraction of the paper's lead lifted into the tool, plr of eq. 4.2."},
      {"pencil", "plr_deposit", ParamType::Float, 0, 0.5, 1, "", nullptr, 0, 0,
       "Blender: fraction of the buffer's lead offered back to the paper, plr of eq. 4.5."},
      {"pencil", "t", ParamType::Float, 0, 0.2, 1, "", nullptr, 0, 0,
       "Blender: share of the offered lead that reaches the paper (eqs. 4.6, 4.7); unset, "
       "0.2 for a tortillon and 0.5 for a stump."},
      {"pencil", "c", ParamType::Float, 0, 1, 1, "", nullptr, 0, 0,
       "Main pressure distribution coefficient c (3.2.2)."},
      {"pencil", "c_location", ParamType::Floats, -4, 0, 4, "", nullptr, 0, 2,
       "Location (x, y) of c in tip units; empty = the polygon's centroid. Must lie inside "
       "the polygon."},
      {"pencil", "ci", ParamType::Float, 0, 0.6, 1, "", nullptr, 0, 0,
       "Pressure distribution coefficient c_i at every vertex (overridden by ci_vertices)."},
      {"pencil", "ci_vertices", ParamType::Floats, 0, 0, 1, "", nullptr, 0, 64,
       "Per-vertex coefficients c_i, one per tip vertex; empty = ci everywhere."},
      {"pencil", "ba_table", ParamType::Floats, 0, 0, 1, "", nullptr, 0, 19,
       "Bite adjustment ba(P_d) for the 19 grades 9H..8B (eq. 3.11); empty = "
       "0.15 + 0.85 i/18."},
      {"pencil", "da_table", ParamType::Floats, 0, 0, 1, "", nullptr, 0, 19,
       "Damage adjustment da(P_d) for the 19 grades 9H..8B (3.4.5); empty = 1 - 0.95 i/18."},
      // ---- paper (3.3) ----
      {"paper", "dpi", ParamType::Float, 10, 127, 4800, "", nullptr, 0, 0,
       "Resolution in cells per inch, one cell a grain of the paper (127: 5 cells per mm, a grain of "
       "0.2 mm); converts the lead thickness (mm) to cells."},
      {"paper", "weight", ParamType::Float, 0, 0.03, 1, "", nullptr, 0, 0,
       "Paper weight term w of the damage (3.4.5): 0 = very heavy paper, never damaged; 0.03 a heavy drawing "
       "paper, whose tooth survives layers of shading."},
      {"paper", "hold", ParamType::Float, 0, 0, 4, "", nullptr, 0, 0,
       "How far a cell's capacity follows the paper's relief (docs/model.md, step 9): a cell holds at "
       "most F_t min(1, 1 + hold r) of lead, r its relief (the heights smoothed over about two grains, "
       "relative to their mean), so the hollows keep lighter than the rises and a tone drawn near the "
       "capacity keeps the tooth (1.5 meets issue 22's contrast on a 2H face; it also lightens a lead's "
       "darkest tone); 0 = the thesis's F_t in every cell."},
      {"paper", "Fs", ParamType::Float, 0, 500, 100000, "", nullptr, 0, 0,
       "F_s, lead (lpu) that fills a flat grain's surface (3.4.3)."},
      {"paper", "Fv", ParamType::Float, 1000, 2000, 3000, "", nullptr, 0, 0,
       "F_v, lead (lpu) that fills a grain's volume (eq. 3.4)."},
      {"paper", "M", ParamType::Float, 0.9, 0.98, 1, "", nullptr, 0, 0,
       "Saturation base M of eq. 3.13 (the thesis uses 0.97 to 0.99)."},
      {"paper", "accuracy", ParamType::String, 0, 0, 0, "exact", nullptr, 0, 0,
       "exact: dabs in order (only dabs whose grown boxes do not meet run together); sparse:K "
       "(K = 1..16): every K-th dab of a pencil stroke, laying the bite, damage and saturation of the "
       "K it stands for (docs/accuracy.md)."},
      {"paper", "effects", ParamType::String, 0, 0, 0, "auto", "auto|all", 0, 0,
       "auto: devices hold only the buffers and compile only the effects this paper and each "
       "batch use (no heights buffer for flat paper that takes no damage, no saturation buffer "
       "when M = 1, no damage or blender code for batches without them); all: everything, always."},
      {"paper", "texture", ParamType::String, 0, 0, 0, "semi-rough", textures.c_str(), 0, 0,
       "Height field: flat, a procedural preset, or image (height = luminance of "
       "height_image, tiled)."},
      {"paper", "seed", ParamType::Int, 0, 1, kIntMax, "", nullptr, 0, 0,
       "Seed of the procedural paper."},
      {"paper", "height_image", ParamType::String, 0, 0, 0, "", nullptr, 0, 0,
       "Image file whose luminance gives the heights when texture = image."},
  };
  return table;
}

const ParamSpec* find_param(const std::string& object, const std::string& name) {
  for (const auto& p : param_table())
    if (object == p.object && name == p.name) return &p;
  return nullptr;
}

std::string params_markdown() {
  std::ostringstream o;
  o << "# Parameters\n\nGenerated by `plumbago params -o docs/parameters.md` from the table in "
       "`lib/model/params.cpp`, which also validates the setters; `test_docs` keeps the two equal. Set "
       "them with `plbSet<Object><Type>(handle, name, value)` and apply them with "
       "`plbCommit<Object>`.\n";
  std::string object;
  for (const auto& p : param_table()) {
    if (object != p.object) {
      object = p.object;
      o << "\n## " << object << "\n\n| name | type | range | default | meaning |\n"
        << "|---|---|---|---|---|\n";
    }
    o << "| `" << p.name << "` | " << type_name(p.type) << " | " << range_text(p) << " | " << p.doc
      << " |\n";
  }
  return o.str();
}

ParamSet::ParamSet(const char* object) : object_(object) {
  for (const auto& p : param_table()) {
    if (object_ != p.object) continue;
    Value v;
    v.number = p.def;
    v.text = p.def_string;
    values_[p.name] = v;
  }
}

const ParamSpec& ParamSet::spec(const std::string& name, ParamType want) const {
  const ParamSpec* p = find_param(object_, name);
  if (!p) fail(PLB_ERROR_UNKNOWN_PARAMETER, "the " + object_ + " has no parameter '" + name +
                                                "' (docs/parameters.md lists them)");
  bool ok = p->type == want || (want == ParamType::Float && p->type == ParamType::Int) ||
            (want == ParamType::Int && p->type == ParamType::Float);
  if (!ok)
    fail(PLB_ERROR_WRONG_TYPE, object_ + " parameter '" + name + "' is of type " +
                                   type_name(p->type) + ", not " + type_name(want));
  return *p;
}

static void check_number(const ParamSpec& p, double v, const std::string& object) {
  if (!std::isfinite(v) || v < p.min || v > p.max) {
    fail(PLB_ERROR_OUT_OF_RANGE, object + " parameter '" + p.name + "' = " + number_text(v) +
                                     " is out of range [" + number_text(p.min) + ", " +
                                     number_text(p.max) + "]");
  }
}

void ParamSet::set_int(const std::string& name, long long value) {
  const ParamSpec& p = spec(name, ParamType::Int);
  if (p.type == ParamType::Float) {
    set_float(name, double(value));
    return;
  }
  check_number(p, double(value), object_);
  values_[name].number = double(value);
  values_[name].set = true;
}

void ParamSet::set_float(const std::string& name, double value) {
  const ParamSpec& p = spec(name, ParamType::Float);
  check_number(p, value, object_);
  if (p.type == ParamType::Int && value != std::floor(value))
    fail(PLB_ERROR_WRONG_TYPE, object_ + " parameter '" + name + "' takes an integer");
  values_[name].number = value;
  values_[name].set = true;
}

void ParamSet::set_string(const std::string& name, const std::string& value) {
  const ParamSpec& p = spec(name, ParamType::String);
  if (p.choices) {
    std::string all = std::string("|") + p.choices + "|";
    if (value.empty() || value.find('|') != std::string::npos ||
        all.find("|" + value + "|") == std::string::npos)
      fail(PLB_ERROR_OUT_OF_RANGE, object_ + " parameter '" + name + "' = '" + value +
                                       "' is not one of " + p.choices);
  }
  if (name == "accuracy") accuracy_mode(value);  // refused at the setter, not only at commit
  values_[name].text = value;
  values_[name].set = true;
}

void ParamSet::set_floats(const std::string& name, const std::vector<float>& values) {
  const ParamSpec& p = spec(name, ParamType::Floats);
  if (int(values.size()) > p.max_count || (!values.empty() && int(values.size()) < p.min_count))
    fail(PLB_ERROR_INVALID_ARGUMENT, object_ + " parameter '" + name + "' takes at most " +
                                         std::to_string(p.max_count) + " values, got " +
                                         std::to_string(values.size()));
  for (float v : values) check_number(p, v, object_);
  values_[name].list = values;
  values_[name].set = true;
}

long long ParamSet::get_int(const std::string& name) const {
  spec(name, ParamType::Int);
  return (long long)values_.at(name).number;
}
double ParamSet::get_float(const std::string& name) const {
  spec(name, ParamType::Float);
  return values_.at(name).number;
}
double ParamSet::get_number(const std::string& name) const { return get_float(name); }
const std::string& ParamSet::get_string(const std::string& name) const {
  spec(name, ParamType::String);
  return values_.at(name).text;
}
const std::vector<float>& ParamSet::get_floats(const std::string& name) const {
  spec(name, ParamType::Floats);
  return values_.at(name).list;
}
bool ParamSet::is_set(const std::string& name) const {
  auto it = values_.find(name);
  return it != values_.end() && it->second.set;
}

AccuracyMode accuracy_mode(const std::string& mode) {
  const auto k_of = [&](size_t at, int hi) {
    const std::string k = mode.substr(at);
    if (!k.empty() && k.size() <= 2 && k.find_first_not_of("0123456789") == std::string::npos) {
      const int v = std::stoi(k);
      if (v >= 1 && v <= hi) return v;
    }
    return 0;
  };
  AccuracyMode m;
  if (mode == "exact") return m;
  if (mode.rfind("sparse:", 0) == 0 && (m.sparse = k_of(7, kMaxSparse)) > 0) return m;
  fail(PLB_ERROR_OUT_OF_RANGE, "accuracy '" + mode + "' is not exact or sparse:K with K in 1.." +
                                   std::to_string(kMaxSparse));
}

}  // namespace plb
