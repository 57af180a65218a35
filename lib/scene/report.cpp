#include "scene/report.h"

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

namespace plb {

namespace {

// Converts one field between its C++ and C types; notices are joined lines in C, area tones an
// array the buffers hold (its count is the next field; import_report reads it).
template <class To, class From>
To convert(const From& v, ReportBuffers&) {
  return To(v);
}
template <>
const char* convert<const char*>(const std::vector<std::string>& lines, ReportBuffers& b) {
  b.notices.clear();
  for (const auto& n : lines) b.notices += n + "\n";
  return b.notices.c_str();
}
template <>
std::vector<std::string> convert<std::vector<std::string>>(const char* const& text, ReportBuffers&) {
  std::vector<std::string> lines;
  std::istringstream in(text ? text : "");
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
template <>
const PlbAreaTone* convert<const PlbAreaTone*>(const std::vector<AreaTone>& areas, ReportBuffers& b) {
  b.areas.clear();
  for (const AreaTone& a : areas) b.areas.push_back({a.region, a.shadow ? 1 : 0, uint64_t(a.cells), a.target, a.achieved});
  return b.areas.empty() ? nullptr : b.areas.data();
}
template <>
std::vector<AreaTone> convert<std::vector<AreaTone>>(const PlbAreaTone* const&, ReportBuffers&) {
  return {};  // the count is another field: import_report fills the areas
}

nlohmann::json& json_slot(nlohmann::json& root, const std::string& key) {
  const size_t slash = key.find('/');
  if (slash == std::string::npos) return root[key];
  return root[key.substr(0, slash)][key.substr(slash + 1)];
}

}  // namespace

void to_json(nlohmann::json& j, const AreaTone& a) {
  j = {{"region", a.region}, {"shadow", a.shadow}, {"cells", a.cells}, {"target", a.target}, {"achieved", a.achieved}};
}

std::string report_json(const RenderReport& r, int indent) {
  nlohmann::json j = nlohmann::json::object();
#define PLB_REPORT_JSON(c, cxx, cxx_type, c_type, json, meaning) json_slot(j, json) = r.cxx;
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_JSON)
#undef PLB_REPORT_JSON
  return j.dump(indent);
}

void export_report(const RenderReport& r, PlbRenderReport& out, ReportBuffers& buffers) {
  // a caller of an earlier version has a shorter struct: only its size is written
  const size_t size = out.size;
  PlbRenderReport full{};
#define PLB_REPORT_EXPORT(c, cxx, cxx_type, c_type, json, meaning) full.c = convert<c_type>(r.cxx, buffers);
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_EXPORT)
#undef PLB_REPORT_EXPORT
  full.areaToneCount = r.area_tones.size();
  full.size = size;
  std::memcpy(&out, &full, std::min(size, sizeof full));
}

RenderReport import_report(const PlbRenderReport& caller) {
  PlbRenderReport in{};  // the fields past a shorter struct's size read as 0
  std::memcpy(&in, &caller, std::min(caller.size, sizeof in));
  RenderReport r;
  ReportBuffers unused;
#define PLB_REPORT_IMPORT(c, cxx, cxx_type, c_type, json, meaning) r.cxx = convert<cxx_type>(in.c, unused);
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_IMPORT)
#undef PLB_REPORT_IMPORT
  if (!in.areaTones) r.area_tone_count = 0;
  for (size_t i = 0; i < r.area_tone_count; ++i) {
    const PlbAreaTone& a = in.areaTones[i];
    r.area_tones.push_back({a.region, a.shadow != 0, size_t(a.cells), a.target, a.achieved});
  }
  return r;
}

}  // namespace plb
