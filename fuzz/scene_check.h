// The model-dependent stages of a render that cost little on a small paper, shared by the OBJ
// and scene fuzz targets: the camera, visibility on the host reference, regions, edges, shaded
// areas, and the outline and shading strokes of a step (expanded into dabs, not applied).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/errors.h"
#include "scene/analysis.h"
#include "scene/marks.h"
#include "scene/mesh.h"
#include "scene/render.h"

namespace plbfuzz {

[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz: invariant broken: %s\n", what);
  std::abort();
}

inline const std::shared_ptr<plb::Device>& reference_device() {
  static const std::shared_ptr<plb::Device> d = plb::Device::open("reference");
  return d;
}

// What load_obj promises of a mesh it returns.
inline void check_mesh(const plb::Mesh& m) {
  const size_t n = m.positions.size();
  if (m.triangles.empty()) broken("a loaded mesh without triangles");
  for (const plb::Vec3& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) broken("a non-finite position");
  for (const plb::Face& f : m.faces)
    for (int i : f.v)
      if (i < 0 || size_t(i) >= n) broken("a face index out of range");
  for (const plb::Triangle& t : m.triangles) {
    if (t.face < 0 || size_t(t.face) >= m.faces.size()) broken("a triangle of no face");
    for (int i : t.v)
      if (i < 0 || size_t(i) >= n) broken("a triangle index out of range");
  }
  for (const plb::Edge& e : m.edges) {
    if (!(e.a < e.b) || e.a < 0 || size_t(e.b) >= n) broken("an edge's vertices out of order or range");
    for (int f : e.faces)
      if (f < 0 || size_t(f) >= m.faces.size()) broken("an edge of no face");
  }
}

// The outline and shading strokes of one step over an analysis, expanded into a batch.
inline void step_strokes(const plb::SceneAnalysis& an, plb::StepSpec st, uint32_t seed) {
  using namespace plb;
  std::vector<std::shared_ptr<Pencil>> pencils;
  for (const auto& p : st.outline.pencils) pencils.push_back(make_pencil(p, ""));
  DabBatch batch;
  if (!pencils.empty()) outline_dabs(batch, an.segments, st.outline, pencils, st.pressure_scale, 127, seed);
  if (st.shading.method != ShadingMethod::None && !an.areas.empty()) {
    // one entry of a made-up chart: the method's marks over each area, one pass
    ToneEntry e;
    e.grade = st.shading.chart.grades.front();
    e.pressure = 0.5, e.passes = 1, e.av = 0.5, e.scaled_av = {0.9, 0.8, 0.7, 0.6};
    const auto pen = make_pencil(st.shading.pencil, e.grade);
    const double r = shading_tip_radius(pen->state(), 150, st.shading.method);
    for (const ShadedArea& a : an.areas) shade_area_dabs(batch, a, st.shading, e, *pen, st.pressure_scale, r, 150, seed);
  }
}

// Analyses the model as seen by `cam` on a paper of width x height cells, then expands the
// steps' strokes (with their method defaults applied). Errors the library reports (plb::Error)
// are answers, not findings.
inline void analyse_small(const plb::Mesh& mesh, const plb::CameraSpec& cam, const plb::LightSpec& light,
                          const plb::AnalysisOptions& ao, const std::vector<plb::StepSpec>& steps, int width,
                          int height, uint32_t seed) {
  using namespace plb;
  try {
    const View view = make_view(cam, mesh, width, height);
    const SceneAnalysis an = analyse_scene(*reference_device(), mesh, view, light, ao);
    for (const VisibleSegment& s : an.segments)
      if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y))
        broken("a visible segment with a non-finite end");
    for (const ShadedArea& a : an.areas) {
      if (a.x0 < 0 || a.y0 < 0 || a.x1 > width || a.y1 > height || a.x0 > a.x1 || a.y0 > a.y1)
        broken("a shaded area outside the paper");
      if (a.mask.size() != size_t(a.x1 - a.x0) * size_t(a.y1 - a.y0)) broken("a shaded area's mask size");
    }
    for (size_t i = 0; i < steps.size(); ++i) step_strokes(an, steps[i], seed + uint32_t(i));
  } catch (const plb::Error& e) {
    if (!*e.what()) broken("an error without a message");
  }
}

}  // namespace plbfuzz
