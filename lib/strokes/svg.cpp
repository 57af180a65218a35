#include "strokes/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "core/errors.h"
#include "core/image_io.h"
#include "core/safe_file.h"
#include "model/grades.h"
#include "model/tip.h"
#include "strokes/polyline.h"
#include "strokes/stroke_kinds.h"

namespace plb {

namespace {

// A number for an attribute, fixed with `decimals`, trailing zeros dropped; locale-free.
std::string num(double v, int decimals) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, r.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // control characters other than tab and newlines are not allowed in XML 1.0
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

std::string hex_color(const float* rgb) {
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for (int k = 0; k < 3; ++k) {
    const int v = int(std::lround(std::clamp(rgb[k], 0.f, 1.f) * 255));
    s += digits[v >> 4], s += digits[v & 15];
  }
  return s;
}

// The layer a stroke goes in within its step: its kind, or its tool for blenders and erasers.
std::string kind_label(const PlbStroke& s, const PlbDab& first) {
  const auto& tools = tool_specs();
  if (first.tool >= 0 && size_t(first.tool) < tools.size() && tools[size_t(first.tool)].layer)
    return tools[size_t(first.tool)].layer;
  const StrokeKindSpec* k = find_stroke_kind(s.kind);
  if (!k) k = find_stroke_kind(PLB_STROKE_LINE);
  if (k->kind == PLB_STROKE_OUTLINE) return std::string(k->layer) + ": " + edge_kind_label(s.edge);
  if (k->mark >= 0) return std::string(s.region >= 0 ? "shading: " : "marks: ") + k->layer;
  return k->layer;
}

// An id from a label: letters and digits kept, the rest as '-'.
std::string id_of(const std::string& label) {
  std::string id;
  for (char c : label) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (keep) id += c;
    else if (!id.empty() && id.back() != '-') id += '-';
  }
  while (!id.empty() && id.back() == '-') id.pop_back();
  return id;
}

using Point = Vec2;

// The parts of a polyline on the rectangle [0, w] x [0, h] (Liang-Barsky on each segment); a
// single point is kept when it lies on it.
std::vector<std::vector<Point>> clipped(const std::vector<Point>& p, double w, double h) {
  std::vector<std::vector<Point>> parts;
  const auto on = [&](Point q) { return q.x >= 0 && q.y >= 0 && q.x <= w && q.y <= h; };
  if (p.size() == 1) {
    if (on(p[0])) parts.push_back(p);
    return parts;
  }
  std::vector<Point> cur;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const Point a = p[i], b = p[i + 1];
    double t0 = 0, t1 = 1;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double pq[4][2] = {{-dx, a.x}, {dx, w - a.x}, {-dy, a.y}, {dy, h - a.y}};
    bool inside = true;
    for (const auto& [pk, qk] : pq) {
      if (pk == 0) {
        if (qk < 0) inside = false;
      } else {
        const double t = qk / pk;
        if (pk < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
      }
    }
    if (!inside || t0 > t1) {
      if (!cur.empty()) parts.push_back(cur), cur.clear();
      continue;
    }
    const Point s{a.x + t0 * dx, a.y + t0 * dy}, e{a.x + t1 * dx, a.y + t1 * dy};
    if (cur.empty() || t0 > 0) {
      if (!cur.empty()) parts.push_back(cur), cur.clear();
      cur.push_back(s);
    }
    cur.push_back(e);
    if (t1 < 1) parts.push_back(cur), cur.clear();
  }
  if (!cur.empty()) parts.push_back(cur);
  return parts;
}

// How dark a grade's lead lays down: its graphite share over the softest grade's (table 3.2).
double grade_darkness(const char (&name)[4]) {
  const int g = grade_index(std::string(name, ::strnlen(name, sizeof name)));  // the caller's may lack its NUL
  return g < 0 ? 1.0 : grade(g).graphite / grade(kGradeCount - 1).graphite;
}

}  // namespace

std::string strokes_svg(const SvgPaper& paper, const PlbStroke* strokes, size_t stroke_count, const PlbDab* dabs,
                        size_t dab_count, const PlbSvgOptions& o) {
  if (paper.width < 1 || paper.height < 1) fail(PLB_ERROR_INVALID_ARGUMENT, "the paper needs at least 1x1 cells");
  if (!(paper.dpi > 0) || !std::isfinite(paper.dpi)) fail(PLB_ERROR_OUT_OF_RANGE, "dpi must be positive");
  if ((stroke_count && !strokes) || (dab_count && !dabs))
    fail(PLB_ERROR_INVALID_ARGUMENT, "strokes and dabs must not be NULL when counted");
  if (o.stepNameCount && !o.stepNames) fail(PLB_ERROR_INVALID_ARGUMENT, "stepNames is NULL with stepNameCount > 0");
  const bool mm = o.millimetres != 0;
  const double mm_per_cell = 25.4 / paper.dpi;
  const double unit = mm ? mm_per_cell : 1.0;  // user units per cell
  const double per_mm = mm ? 1.0 : 1.0 / mm_per_cell;  // user units per mm
  const int decimals = mm ? 3 : 2;
  const double W = paper.width * unit, H = paper.height * unit;

  // layers in the order their first stroke was drawn: steps, and kinds within them
  struct Layer {
    std::string label, id;
    std::vector<std::pair<std::string, std::vector<std::string>>> kinds;  // label, paths
  };
  std::vector<Layer> layers;
  std::map<int, size_t> layer_of_step;
  for (size_t k = 0; k < stroke_count; ++k) {
    const PlbStroke& s = strokes[k];
    if (s.dabCount == 0 || s.firstDab > dab_count || s.dabCount > dab_count - s.firstDab)
      fail(PLB_ERROR_INVALID_ARGUMENT, "stroke " + std::to_string(k) + " has no dabs or dabs past the " +
                                           std::to_string(dab_count) + " given");
    const PlbDab* d = dabs + s.firstDab;
    std::vector<Point> pts;
    double pressure = 0, width = 0;
    for (size_t i = 0; i < s.dabCount; ++i) {
      if (!std::isfinite(d[i].x) || !std::isfinite(d[i].y) || !std::isfinite(d[i].pressure) || !std::isfinite(d[i].width))
        fail(PLB_ERROR_OUT_OF_RANGE, "stroke " + std::to_string(k) + " has a NaN or infinite dab");
      pts.push_back({d[i].x * unit, d[i].y * unit});
      pressure += std::clamp(double(d[i].pressure), 0.0, 1.0), width += std::max(0.0, double(d[i].width));
    }
    pressure /= double(s.dabCount), width /= double(s.dabCount);
    // the mark's width: the footprint, a little narrower at light pressure where only the
    // tooth's peaks take lead, plus the cell its rim touches (half a cell each side); its
    // opacity: pressure times the lead's darkness, times kLayer, the share of the graphite's full
    // colour one stroke lays: overlapping strokes compound, and at 0.25 the church's SVG
    // rasterised has about its render's mean tone (docs/strokes.md). Erasers lift: white.
    constexpr double kLayer = 0.25;
    const double stroke_width = width * per_mm * (0.8 + 0.2 * pressure) + unit;
    const bool pencil = d[0].tool == PLB_PENCIL;
    const double darkness = pencil ? grade_darkness(d[0].grade) : d[0].tool == PLB_ERASER ? 1.0 : 0.3;
    const double opacity = std::clamp(kLayer * pressure * darkness, 0.02, 1.0);
    std::string path = "<path d=\"";
    const double tol = 0.1 * unit;  // a tenth of a cell
    for (const auto& part : clipped(simplify_polyline(pts, tol), W, H)) {
      path += "M" + num(part[0].x, decimals) + " " + num(part[0].y, decimals);
      if (part.size() == 1) path += "h0";  // a dot: the round cap draws it
      for (size_t i = 1; i < part.size(); ++i) path += (i == 1 ? "L" : " ") + num(part[i].x, decimals) + " " + num(part[i].y, decimals);
    }
    path += "\" stroke-width=\"" + num(stroke_width, decimals) + "\" stroke-opacity=\"" + num(opacity, 3) + "\"";
    if (d[0].tool == PLB_ERASER) path += " stroke=\"#ffffff\"";
    path += "/>";
    // its layer
    const int step = s.step >= 0 ? s.step : -1;
    auto it = layer_of_step.find(step);
    if (it == layer_of_step.end()) {
      Layer l;
      if (step >= 0) {
        l.label = "step " + std::to_string(step + 1);
        if (size_t(step) < o.stepNameCount && o.stepNames[step] && *o.stepNames[step])
          l.label += std::string(" (") + o.stepNames[step] + ")";
        l.id = "step" + std::to_string(step + 1);
      }
      it = layer_of_step.emplace(step, layers.size()).first;
      layers.push_back(l);
    }
    Layer& l = layers[it->second];
    const std::string kind = kind_label(s, d[0]);
    auto kt = std::find_if(l.kinds.begin(), l.kinds.end(), [&](const auto& e) { return e.first == kind; });
    if (kt == l.kinds.end()) kt = l.kinds.insert(l.kinds.end(), {kind, {}});
    kt->second.push_back(std::move(path));
  }

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" ";
  out += "version=\"1.1\" width=\"" + num(paper.width * mm_per_cell, 3) + "mm\" height=\"" +
         num(paper.height * mm_per_cell, 3) + "mm\" viewBox=\"0 0 " + num(W, decimals) + " " + num(H, decimals) + "\">\n";
  out += "  <title>Plumbago strokes</title>\n";
  out += "  <desc>" + std::to_string(stroke_count) + " strokes on paper of " + std::to_string(paper.width) + " x " +
         std::to_string(paper.height) + " cells at " + num(paper.dpi, 2) + " dpi; coordinates in " +
         (mm ? "mm" : "cells") + "</desc>\n";
  const std::string style = " fill=\"none\" stroke=\"" + hex_color(kGraphiteColor) +
                            "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  for (const Layer& l : layers) {
    const bool top = !l.label.empty();  // strokes of no step go in kind layers at the top
    if (top)
      out += "  <g inkscape:groupmode=\"layer\" id=\"" + l.id + "\" inkscape:label=\"" + escaped(l.label) + "\">\n";
    const std::string indent = top ? "    " : "  ";
    for (const auto& [kind, paths] : l.kinds) {
      out += indent + "<g inkscape:groupmode=\"layer\" id=\"" + id_of((top ? l.id + "-" : std::string()) + kind) +
             "\" inkscape:label=\"" + escaped(kind) + "\"" + style + ">\n";
      for (const std::string& p : paths) out += indent + "  " + p + "\n";
      out += indent + "</g>\n";
    }
    if (top) out += "  </g>\n";
  }
  out += "</svg>\n";
  return out;
}

void write_strokes_svg(const std::string& path, const SvgPaper& paper, const PlbStroke* strokes, size_t stroke_count,
                       const PlbDab* dabs, size_t dab_count, const PlbSvgOptions& options) {
  write_file(path, strokes_svg(paper, strokes, stroke_count, dabs, dab_count, options));
}

}  // namespace plb
