// Fuzz target: scenes whose numbers are drawn from the field tables (issue 23), not mutated
// bytes: a byte-level fuzzer rarely writes 4294967295 or 89.9 where a field wants them. The input
// is read two bytes at a time: the first picks a field (the scene's fields of
// lib/scene/fields.h, then the paper's and the shading pencil's numeric parameters), the second
// a value: its low end, its high end, a value near each, 0, the middle, a value from the next
// four bytes spread over the range, or one just outside it. The scene (a demo model, an outline
// and a shading step) goes through fuzz/scene_run.h's checks; a value outside its range that
// the scene accepts breaks the invariant.
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "model/params.h"
#include "scene/fields.h"
#include "scene_run.h"

namespace {

struct Target {
  const plb::FieldSpec* field = nullptr;  // a scene field, or
  const plb::ParamSpec* param = nullptr;  // a paper or pencil parameter
  double lo() const { return field ? field->lo : param->min; }
  double hi() const { return field ? field->hi : param->max; }
  bool integer() const { return field ? field->integer : param->type == plb::ParamType::Int; }
  bool zero_ok() const { return field && field->zero_is_auto; }
};

const std::vector<Target>& targets() {
  static const std::vector<Target> t = [] {
    std::vector<Target> out;
    for (const plb::FieldSpec& f : plb::kFields) out.push_back({&f, nullptr});
    for (const plb::ParamSpec& p : plb::param_table())
      if (p.type == plb::ParamType::Int || p.type == plb::ParamType::Float) out.push_back({nullptr, &p});
    return out;
  }();
  return t;
}

void set_at(nlohmann::json& obj, const std::string& path, const nlohmann::json& value) {
  nlohmann::json* o = &obj;
  size_t start = 0;
  for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1) o = &(*o)[path.substr(start, dot - start)];
  (*o)[path.substr(start)] = value;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  plbfuzz::init_scene_models();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using nlohmann::json;
  json scene = {{"model", plbfuzz::scratch_dir() + "/cube.obj"},
                {"steps", json::array({json{{"outline", {{"method", "uniform"}}}},
                                       json{{"shading", {{"method", "mass"}, {"pencil", json::object()}}}}})}};
  std::map<size_t, std::string> outside;  // per target: its last value, if outside its range
  for (size_t i = 0; i + 1 < size && i < 64; i += 2) {
    const size_t which = data[i] % targets().size();
    const Target& t = targets()[which];
    const double lo = t.lo(), hi = t.hi(), step = t.integer() ? 1 : std::min(1.0, (hi - lo) * 0.01);
    double v = lo;
    bool out = false;
    switch (data[i + 1] % 9) {
      case 0: v = lo; break;
      case 1: v = hi; break;
      case 2: v = std::min(hi, lo + step); break;
      case 3: v = std::max(lo, hi - step); break;
      case 4: v = t.zero_ok() || (lo <= 0 && hi >= 0) ? 0 : lo; break;
      case 5: v = lo + (hi - lo) / 2; break;
      case 6: {  // spread over the range by the next four bytes
        uint32_t u = 0;
        if (i + 6 <= size) std::memcpy(&u, data + i + 2, 4), i += 4;
        v = lo + (hi - lo) * (double(u) / 4294967295.0);
        break;
      }
      case 7: v = lo - std::max(step, std::abs(lo) * 1e-6); break;  // a step a double can tell from lo
      default: v = hi + std::max(step, std::abs(hi) * 1e-6); break;
    }
    if (t.integer()) v = std::round(v);
    out = (v < lo || v > hi) && !(t.zero_ok() && v == 0);
    const json value = t.integer() ? json(static_cast<long long>(v)) : json(v);
    if (t.field) {
      const std::string group = t.field->group, name = t.field->name;
      if (group == "top level") set_at(scene, name, value);
      else if (group == "camera" || group == "light") set_at(scene[group], name, value);
      else
        for (json& st : scene["steps"])
          if (group == "steps") set_at(st, name, value);
          else if (st.contains(group)) set_at(st[group], name, value);
    } else if (std::string(t.param->object) == "paper") {
      scene["paper"][t.param->name] = value;
    } else {
      scene["steps"][1]["shading"]["pencil"][t.param->name] = value;
    }
    // a later setting of the same target replaces the earlier
    outside[which] = out ? (t.field ? plb::field_path(*t.field) : std::string(t.param->object) + "." + t.param->name) +
                               " = " + value.dump()
                         : "";
  }
  std::string any_outside;
  for (const auto& o : outside)
    if (!o.second.empty()) any_outside = o.second;
  const bool accepted = plbfuzz::check_scene_text(scene.dump());
  // the scene's fields are checked as it is read, the paper's and pencils' parameters when they
  // are set (scene_run.h commits them); either way, an outside value must not pass
  if (accepted && !any_outside.empty()) std::fprintf(stderr, "fuzz: accepted %s\n", any_outside.c_str());
  if (accepted && !any_outside.empty()) plbfuzz::broken("a value outside its documented range was accepted");
  return 0;
}
