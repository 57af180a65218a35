#include "scene/report.h"

#include <nlohmann/json.hpp>
#include <sstream>

namespace plb {

namespace {

// Converts one field between its C++ and C types; notices are joined lines in C.
template <class To, class From>
To convert(const From& v, std::string&) {
  return To(v);
}
template <>
const char* convert<const char*>(const std::vector<std::string>& lines, std::string& text) {
  text.clear();
  for (const auto& n : lines) text += n + "\n";
  return text.c_str();
}
template <>
std::vector<std::string> convert<std::vector<std::string>>(const char* const& text, std::string&) {
  std::vector<std::string> lines;
  std::istringstream in(text ? text : "");
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

nlohmann::json& json_slot(nlohmann::json& root, const std::string& key) {
  const size_t slash = key.find('/');
  if (slash == std::string::npos) return root[key];
  return root[key.substr(0, slash)][key.substr(slash + 1)];
}

}  // namespace

std::string report_json(const RenderReport& r, int indent) {
  nlohmann::json j = nlohmann::json::object();
#define PLB_REPORT_JSON(c, cxx, cxx_type, c_type, json, meaning) json_slot(j, json) = r.cxx;
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_JSON)
#undef PLB_REPORT_JSON
  return j.dump(indent);
}

void export_report(const RenderReport& r, PlbRenderReport& out, std::string& notices) {
  const size_t size = out.size;
  out = PlbRenderReport{};
  out.size = size;
#define PLB_REPORT_EXPORT(c, cxx, cxx_type, c_type, json, meaning) out.c = convert<c_type>(r.cxx, notices);
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_EXPORT)
#undef PLB_REPORT_EXPORT
}

RenderReport import_report(const PlbRenderReport& in) {
  RenderReport r;
  std::string unused;
#define PLB_REPORT_IMPORT(c, cxx, cxx_type, c_type, json, meaning) r.cxx = convert<cxx_type>(in.c, unused);
  PLB_RENDER_REPORT_FIELDS(PLB_REPORT_IMPORT)
#undef PLB_REPORT_IMPORT
  return r;
}

}  // namespace plb
