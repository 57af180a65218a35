// What drew a stroke and what an outline follows, one table each: the names the stroke JSON
// reads, the SVG layers, the C API's name sets (Python's StrokeKind and EdgeKind) and the
// fuzz dictionaries take.
#pragma once
#include <string>
#include <vector>

#include "core/names.h"
#include "strokes/markmaking.h"

namespace plb {

struct StrokeKindSpec {
  int kind;           // PlbStrokeKind
  const char* name;   // plbGetName's (and Python's StrokeKind member)
  const char* type;   // a stroke file item's "type"; nullptr: only renders draw it
  const char* layer;  // its SVG layer within a step ("outline" is followed by the edge kind)
  int mark;           // its MarkSpec::Kind, or -1
};

// Indexed by PlbStrokeKind: a stroke (5.1), the mark kinds (PLB_MARK_KINDS), a render's outline.
const std::vector<StrokeKindSpec>& stroke_kinds();
// The kind of that PlbStrokeKind value, or nullptr.
const StrokeKindSpec* find_stroke_kind(int kind);
// The kind a stroke file item's "type" names, or nullptr.
const StrokeKindSpec* find_stroke_type(const std::string& type);
// The PlbStrokeKind of a mark's strokes.
int mark_stroke_kind(MarkSpec::Kind mark);
NameList stroke_kind_names();
// The values of a stroke file item's "type", in PlbStrokeKind order.
NameList stroke_type_names();

// The edges an outline stroke follows, indexed by PlbEdgeKind (PlbStroke.edge; 6.1).
NameList edge_kind_names();
// An edge kind's name; "edges" for a value outside the table.
const char* edge_kind_label(int edge);

}  // namespace plb
