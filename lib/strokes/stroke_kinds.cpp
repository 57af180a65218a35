#include "strokes/stroke_kinds.h"

#include <algorithm>

namespace plb {

const std::vector<StrokeKindSpec>& stroke_kinds() {
  static const std::vector<StrokeKindSpec> table = [] {
    std::vector<StrokeKindSpec> t = {{PLB_STROKE_LINE, "line", "stroke", "strokes", -1},
                                     {PLB_STROKE_OUTLINE, "outline", nullptr, "outline", -1}};
#define PLB_MARK_ROW(e, name, stroke_kind) t.push_back({stroke_kind, name, name, name, int(MarkSpec::Kind::e)});
    PLB_MARK_KINDS(PLB_MARK_ROW)
#undef PLB_MARK_ROW
    std::sort(t.begin(), t.end(), [](const StrokeKindSpec& a, const StrokeKindSpec& b) { return a.kind < b.kind; });
    return t;
  }();
  return table;
}

const StrokeKindSpec* find_stroke_kind(int kind) {
  const auto& t = stroke_kinds();
  return kind >= 0 && size_t(kind) < t.size() && t[size_t(kind)].kind == kind ? &t[size_t(kind)] : nullptr;
}

const StrokeKindSpec* find_stroke_type(const std::string& type) {
  for (const StrokeKindSpec& k : stroke_kinds())
    if (k.type && type == k.type) return &k;
  return nullptr;
}

int mark_stroke_kind(MarkSpec::Kind mark) {
  for (const StrokeKindSpec& k : stroke_kinds())
    if (k.mark == int(mark)) return k.kind;
  return PLB_STROKE_LINE;  // unreachable: every MarkSpec::Kind is a row
}

NameList stroke_kind_names() { return row_names(stroke_kinds()); }
NameList stroke_type_names() {
  NameList n;
  for (const StrokeKindSpec& k : stroke_kinds())
    if (k.type) n.push_back(k.type);
  return n;
}

NameList edge_kind_names() { return {"boundary", "crease", "silhouette", "polygon", "shadow", "material"}; }

const char* edge_kind_label(int edge) {
  static const NameList names = edge_kind_names();
  return edge >= 0 && size_t(edge) < names.size() ? names[size_t(edge)] : "edges";
}

}  // namespace plb
