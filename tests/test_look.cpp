// The look (issue 10), measured on renders the test makes: no black specks on any bundled scene
// or swatch, hatching that shows its direction, mass shading that shows none, damage that fades
// the grain instead of darkening.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "image/line_metrics.h"
#include "image/metrics.h"
#include "model/paper_texture.h"
#include "scene/camera.h"
#include "scene/marks.h"
#include "scene/render.h"
#include "scene/scan.h"
#include "scene/scene_json.h"
#include "scene/tone_chart.h"
#include "model/paper_relief.h"
#include "support.h"

namespace {

const std::string kScenes = std::string(PLB_SOURCE_DIR) + "/examples/scenes/";

std::vector<float> intensity(plb::Paper& p) {
  std::vector<float> I(size_t(p.width()) * size_t(p.height()));
  p.read(PLB_FIELD_INTENSITY, I.data());
  return I;
}

double angle_diff(double a, double b) {
  const double d = std::fabs(std::fmod(a - b + 360.0, 180.0));
  return std::min(d, 180 - d);
}

// The first W x W window (on a 16-cell grid, from the top left) that lies inside the area, its
// mask sampled every 8 cells; false where there is none.
bool window_inside(const plb::ShadedArea& ar, int W, int& wx, int& wy) {
  const int bw = ar.x1 - ar.x0;
  for (int y = 0; y + W <= ar.y1 - ar.y0; y += 16)
    for (int x = 0; x + W <= bw; x += 16) {
      bool inside = true;
      for (int v = 0; v < W && inside; v += 8)
        for (int u = 0; u < W && inside; u += 8) inside = ar.mask[size_t(y + v) * size_t(bw) + size_t(x + u)] != 0;
      if (inside) {
        wx = ar.x0 + x, wy = ar.y0 + y;
        return true;
      }
    }
  return false;
}

// A scene rendered at 768 px, its intensity, and the analysis the render made (each area's
// shading direction and mask).
struct Rendered {
  std::unique_ptr<plb::Paper> paper;
  std::vector<float> I;
  plb::SceneAnalysis an;
  plb::GreyView img() const { return {paper->width(), paper->height(), I.data()}; }
};

// hold: the paper's hold where >= 0, else the scene's own.
Rendered render_768(const std::shared_ptr<plb::Device>& dev, const char* name, double hold = -1) {
  plb::SceneSpec scene = plb::load_scene_file(kScenes + name + ".json");
  if (hold >= 0) scene.paper.set_float("hold", hold);
  scene.paper_mm = plbtest::paper_mm_for(768, scene.paper.get_float("dpi"));
  Rendered r;
  r.paper = plb::render_scene(dev, scene, {}, nullptr);
  r.I = intensity(*r.paper);
  plb::Mesh mesh = plb::load_obj(scene.model);
  const plb::View view = plb::make_view(scene.camera, mesh, r.paper->width(), r.paper->height());
  plb::AnalysisOptions ao;
  ao.crease_angle = scene.crease_angle, ao.coplanar_angle = scene.coplanar_angle, ao.shadows = scene.light.shadows;
  r.an = plb::analyse_scene(*dev, mesh, view, scene.light, ao);
  return r;
}

}  // namespace

TEST_CASE("no black specks on any bundled scene at 768 px", "[look][opencl]") {
  auto dev = plbtest::opencl_device();
  for (const char* name : {"cube_mass", "cube_hatching", "cube_feathering", "parallelepipeds", "church", "desk", "chair", "sphere"}) {
    plb::SceneSpec scene = plb::load_scene_file(kScenes + name + ".json");
    scene.paper_mm = plbtest::paper_mm_for(768, scene.paper.get_float("dpi"));
    auto paper = plb::render_scene(dev, scene, {}, nullptr);
    const std::vector<float> I = intensity(*paper);
    const plb::SpeckCount s = plb::count_specks({paper->width(), paper->height(), I.data()});
    INFO(name << ": " << s.specks << " specks in " << s.drawn_pixels << " drawn pixels");
    CHECK(s.drawn_pixels > 50000);  // the scene is drawn
    CHECK(s.specks == 0);
  }
}

TEST_CASE("hatched faces show their strokes' directions", "[look][opencl]") {
  auto dev = plbtest::opencl_device();
  const Rendered r = render_768(dev, "cube_hatching");
  int faces = 0, crossed = 0;
  for (const plb::ShadedArea& ar : r.an.areas) {
    int x, y;
    if (!window_inside(ar, 128, x, y)) continue;
    const plb::Anisotropy a = plb::anisotropy(r.img(), x, y, 128);
    const double dir = std::atan2(ar.direction.y, ar.direction.x) * 180 / plb::kPi;
    INFO("area " << ar.region << ": anisotropy " << a.ratio << " at " << a.stroke_deg << ", next " << a.second_ratio
                 << " at " << a.second_deg << "; shading direction " << dir);
    // hatching along the shading direction; where the tone asks for the cross-hatching step
    // too, a second direction across it
    CHECK(a.ratio >= 3);
    CHECK(std::min(angle_diff(a.stroke_deg, dir), angle_diff(a.stroke_deg, dir + 90)) <= 15);
    if (a.second_ratio >= 2 && std::min(angle_diff(a.second_deg, dir), angle_diff(a.second_deg, dir + 90)) <= 15)
      ++crossed;
    ++faces;
  }
  CHECK(faces >= 2);
  CHECK(crossed >= 1);  // the darker faces are cross-hatched
}

TEST_CASE("mass shading has no direction", "[look][opencl]") {
  // Mass is an even tone: inside each face, no direction stands out of the power spectrum more
  // than the paper's own grain lets it (white noise gives about 1.2 in a 128-px window; hatching
  // 3 and more). The paper's heights are measured in the same window: since issue 22 gathered the
  // tooth into clusters, their chance peaks read 1.6-1.9 in these windows, and mass drawn on them
  // may show what they show (1.55-1.61 measured with hold 0), but nothing of its strokes beyond
  // that. With the paper's hold (cube_mass.json: 1.5) the tone follows the paper's relief, the
  // heights smoothed over two grains, whose chance peaks are larger (3.2-4.0 measured): the mass
  // then reads 1.67-2.37, between the heights' and the relief's, and may show the relief's.
  auto dev = plbtest::opencl_device();
  for (const double hold : {0.0, -1.0}) {
    const Rendered r = render_768(dev, "cube_mass", hold);
    const bool held = r.paper->committed().get_float("hold") > 0;
    const auto& heights = *plb::procedural_heights("semi-rough", r.paper->width(), r.paper->height(), 1);
    const std::vector<float> relief = plb::paper_relief(heights, r.paper->width(), r.paper->height());
    int faces = 0;
    for (const plb::ShadedArea& ar : r.an.areas) {
      int x, y;
      if (!window_inside(ar, 128, x, y)) continue;
      const plb::Anisotropy a = plb::anisotropy(r.img(), x, y, 128);
      const plb::Anisotropy p = plb::anisotropy({r.paper->width(), r.paper->height(), heights.data()}, x, y, 128);
      const plb::Anisotropy q = plb::anisotropy({r.paper->width(), r.paper->height(), relief.data()}, x, y, 128);
      INFO("hold " << held << ", area " << ar.region << ", window " << x << "," << y << ": anisotropy " << a.ratio << " at " << a.stroke_deg);
      std::printf("mass window %d,%d (hold %s): anisotropy %.2f at %.0f (next %.2f at %.0f); the paper's heights %.2f at %.0f, relief %.2f at %.0f\n",
                  x, y, held ? "on" : "off", a.ratio, a.stroke_deg, a.second_ratio, a.second_deg, p.ratio, p.stroke_deg, q.ratio, q.stroke_deg);
      CHECK(a.ratio <= std::max({1.6, p.ratio, held ? q.ratio : 0.0}));
      ++faces;
    }
    CHECK(faces >= 3);  // the cube's three visible faces
    CHECK(held == (hold < 0));  // the bundled scene draws with the hold
  }
}

TEST_CASE("after every step, each region's tone is near its target, darker targets darker", "[look][tone][opencl]") {
  auto dev = plbtest::opencl_device();
  for (const char* name : {"cube_mass", "parallelepipeds", "church"}) {
    plb::SceneSpec scene = plb::load_scene_file(kScenes + name + ".json");
    scene.paper_mm = plbtest::paper_mm_for(512, scene.paper.get_float("dpi"));
    plb::RenderReport rep;
    auto paper = plb::render_scene(dev, scene, {}, &rep);
    // the largest chart step of the scene's charts: targets further apart than it must keep
    // their order
    double gap = 0;
    for (plb::StepSpec st : scene.steps) {
      plb::apply_method_defaults(st);
      if (st.shading.method == plb::ShadingMethod::None) continue;
      const auto chart = plb::tone_chart(dev, paper->committed(), st.shading);
      for (size_t i = 0; i + 1 < chart->entries.size(); ++i) gap = std::max(gap, chart->entries[i + 1].av - chart->entries[i].av);
    }
    REQUIRE(rep.area_tone_count == rep.areas);
    // the report's achieved tone is the area's interior (6 cells inside its border), so the
    // outline along the border does not count; an independent mean over the same interior
    // checks that figure
    const std::vector<float> I = intensity(*paper);
    plb::Mesh mesh = plb::load_obj(scene.model);
    const plb::View view = plb::make_view(scene.camera, mesh, paper->width(), paper->height());
    plb::AnalysisOptions ao;
    ao.crease_angle = scene.crease_angle, ao.coplanar_angle = scene.coplanar_angle, ao.shadows = scene.light.shadows;
    const plb::SceneAnalysis an = plb::analyse_scene(*dev, mesh, view, scene.light, ao);
    REQUIRE(an.areas.size() == rep.area_tones.size());
    size_t checked = 0;
    for (size_t k = 0; k < an.areas.size(); ++k) {
      const plb::ShadedArea& ar = an.areas[k];
      const plb::AreaTone& t = rep.area_tones[k];
      CHECK(t.region == ar.region);
      CHECK(t.shadow == ar.shadow);
      if (ar.cells < 3000) continue;
      const int bw = ar.x1 - ar.x0, bh = ar.y1 - ar.y0, r = 6;
      double sum = 0;
      size_t n = 0;
      for (int y = r; y < bh - r; ++y)
        for (int x = r; x < bw - r; ++x) {
          bool inside = true;
          for (int dy = -r; dy <= r && inside; dy += r)
            for (int dx = -r; dx <= r && inside; dx += r) inside = ar.mask[size_t(y + dy) * size_t(bw) + size_t(x + dx)] != 0;
          if (inside) sum += I[size_t(ar.y0 + y) * size_t(paper->width()) + size_t(ar.x0 + x)], ++n;
        }
      REQUIRE(n >= 64);
      INFO(name << " area " << ar.region << (ar.shadow ? " (shadow)" : "") << ": target " << t.target << ", achieved "
                << t.achieved << ", chart step " << gap);
      CHECK(std::fabs(sum / double(n) - t.achieved) <= 1e-6);  // float sums in another order
      // the target: within 0.04 of the target after every step
      CHECK(std::fabs(t.achieved - t.target) <= 0.04);
      ++checked;
    }
    REQUIRE(checked >= 2);
    for (const auto& a : rep.area_tones)
      for (const auto& b : rep.area_tones)
        if (a.cells >= 3000 && b.cells >= 3000 && a.target < b.target - gap) CHECK(a.achieved < b.achieved);
  }
}

TEST_CASE("damage fades the grain; it never darkens a patch (fig. 3.27)", "[look][damage][opencl]") {
  auto dev = plbtest::opencl_device();
  const int n = 96;
  const plb::PencilState firm = plbtest::pencil_state("8H", "broad");
  std::vector<std::vector<float>> tone, height;
  for (double weight : {0.0, 0.5}) {
    plbtest::PaperSpec spec;
    spec.width = spec.height = n;
    spec.texture = "rough";
    spec.weight = weight;
    auto paper = plbtest::make_paper(dev, spec);
    // four firm passes of 8H back and forth, rows two cells apart, a dab every cell
    plb::DabBatch b;
    for (int pass = 0; pass < 4; ++pass)
      for (int y = 4; y < n - 4; y += 2)
        for (int x = 4; x < n - 4; ++x) plbtest::add_dab(b, firm, 0, float(pass % 2 ? n - 1 - x : x), float(y), 0.9f);
    paper->apply(b);
    tone.push_back(plb::gaussian_blur({n, n, intensity(*paper).data()}, 3));
    height.push_back(plbtest::field(*paper, PLB_FIELD_HEIGHT));
  }
  // the damaged paper is nowhere darker than the undamaged one after the same passes (blurred,
  // inside the drawn square), and its grain is flatter
  double worst = 0;
  for (int y = 12; y < n - 12; ++y)
    for (int x = 12; x < n - 12; ++x)
      worst = std::max(worst, double(tone[0][size_t(y) * n + x] - tone[1][size_t(y) * n + x]));
  INFO("the damaged swatch is darker by at most " << worst);
  CHECK(worst <= 0.02);
  const auto spread = [&](const std::vector<float>& h) {
    double m = 0, v = 0;
    for (float x : h) m += x;
    m /= double(h.size());
    for (float x : h) v += (x - m) * (x - m);
    return std::sqrt(v / double(h.size()));
  };
  CHECK(spread(height[1]) < 0.8 * spread(height[0]));
}

namespace {

// A scene drawn on its own paper (the default: A5 at 127 dpi, 1050 cells) and scanned to 768 px
// as the command line writes it, with the analysis the render made (in paper cells; `scale`
// takes a cell coordinate to the output's pixels) and its report.
struct Scanned {
  std::vector<float> out;
  int width = 0, height = 0;
  double scale = 1;
  plb::SceneAnalysis an;
  plb::RenderReport rep;
  plb::GreyView img() const { return {width, height, out.data()}; }
};

Scanned scan_768(const std::shared_ptr<plb::Device>& dev, plb::SceneSpec scene) {
  scene.size = 768;
  Scanned r;
  auto paper = plb::render_scene(dev, scene, {}, &r.rep);
  plb::output_size(768, paper->width(), paper->height(), r.width, r.height);
  r.out = plb::scan_intensity(intensity(*paper), paper->width(), paper->height(), r.width, r.height);
  r.scale = double(r.width) / double(paper->width());
  plb::Mesh mesh = plb::load_obj(scene.model);
  const plb::View view = plb::make_view(scene.camera, mesh, paper->width(), paper->height());
  plb::AnalysisOptions ao;
  ao.crease_angle = scene.crease_angle, ao.coplanar_angle = scene.coplanar_angle, ao.shadows = scene.light.shadows;
  r.an = plb::analyse_scene(*dev, mesh, view, scene.light, ao);
  return r;
}

// The default drawing of a model file (the steps a bare OBJ gets: a sketch, mass shading,
// accents).
Scanned model_768(const std::shared_ptr<plb::Device>& dev, const std::string& obj) {
  plb::SceneSpec scene;
  scene.model = obj;
  return scan_768(dev, scene);
}

// The visible edges of these kinds, chained, as polylines on the output.
std::vector<std::vector<plb::Vec2>> edge_lines(const Scanned& r, unsigned kinds) {
  std::vector<std::vector<plb::Vec2>> lines;
  for (const plb::OutlineChain& c : plb::outline_chains(r.an.segments, kinds)) {
    lines.emplace_back();
    for (const plb::Vec2& p : c.points) lines.back().push_back({p.x * r.scale, p.y * r.scale});
  }
  return lines;
}

}  // namespace

TEST_CASE("outlines are lines: a lead's width, darker than beside, unbroken, no knots", "[look][character][opencl]") {
  // Measured across the model's visible edges as the analysis finds them (not the strokes'
  // own paths), so a stroke that wanders off its edge or leaves a stretch undrawn counts.
  // Targets of issue 22 at 768 px on the default paper: width at half depth <= 4 px (a 0.3-0.7
  // mm lead is 1.1-2.6 px at 3.7 px/mm, the soft edge of its dabs and the scan add to it), at
  // least 0.12 darker than the tone beside (the darker side's), no gap over 2 px along a
  // silhouette (one 2-px sample where the line fades by half its depth at most), knots no more
  // than 0.05 darker than the line. A gap is a hole in the line against its own tone along 32
  // px (line_metrics.h): a line whose weight follows the light is lighter on the lit side by
  // design. With every line gone over twice (outline_passes) the cube and the slab measure depth
  // 0.22-0.26, gaps of 0 px, knots 0.031-0.034; the sphere, with the reflected light along its
  // shadow side's rim (light.reflected 0.4), depth 0.158, a 2-px gap, knots 0.038 (without it:
  // 0.03 and 14 px, the line dark on dark). All asserted on all three.
  auto dev = plbtest::opencl_device();
  const std::string slab = plbtest::write_text("look_slab.obj",
      "v -1 -0.05 -0.7\nv -1 -0.05 0.7\nv -1 0.05 -0.7\nv -1 0.05 0.7\nv 1 -0.05 -0.7\nv 1 -0.05 0.7\n"
      "v 1 0.05 -0.7\nv 1 0.05 0.7\nf 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n");
  for (const std::string& model : {kScenes + "cube.obj", slab, kScenes + "sphere.obj"}) {
    const Scanned r = model_768(dev, model);
    const plb::LineFigures all = plb::line_figures(r.img(), edge_lines(r, plb::kDefaultEdges));
    const plb::LineFigures sil = plb::line_figures(r.img(), edge_lines(r, plb::edge_bit(plb::EdgeKind::Silhouette)));
    INFO(model << ": " << all.samples << " samples, width " << all.width << " px, depth " << all.depth << ", line tone "
               << all.line_tone << ", knots " << all.knot << "; silhouette: longest gap " << sil.longest_gap << " px");
    std::printf("lines of %s: width %.2f px, depth %.3f, knots %.3f, longest silhouette gap %.0f px\n", model.c_str(),
                all.width, all.depth, all.knot, sil.longest_gap);
    CHECK(all.samples > 200);
    CHECK(all.width <= 4.0);
    CHECK(all.knot <= 0.05);
    CHECK(sil.samples > 100);
    CHECK(all.depth >= 0.12);
    CHECK(sil.longest_gap <= 2.0);
  }
}

// The texture figures of each flat face of a middle tone (target 0.4 to 0.9: lighter faces hold
// too little lead to measure) in a 128-px window of a scan, with the face's target and achieved tone.
struct FaceFigures {
  int region;
  double target, achieved;
  plb::TextureFigures f;
};
std::vector<FaceFigures> middle_tone_faces(const Scanned& r) {
  std::vector<FaceFigures> out;
  const int cells = int(std::ceil(128 / r.scale)) + 1;  // the window's cells on the paper
  for (const plb::ShadedArea& ar : r.an.areas) {
    int x, y;
    if (!ar.lighting.empty() || !window_inside(ar, cells, x, y)) continue;
    const plb::AreaTone* t = nullptr;
    for (const plb::AreaTone& a : r.rep.area_tones)
      if (a.region == ar.region && a.shadow == ar.shadow) t = &a;
    REQUIRE(t);
    if (t->target >= 0.9 || t->target < 0.4) continue;
    const int ox = int(std::ceil(x * r.scale)), oy = int(std::ceil(y * r.scale));
    out.push_back({ar.region, t->target, t->achieved, plb::texture_figures(r.img(), ox, oy, 128)});
  }
  return out;
}

TEST_CASE("the paper's hold keeps the tooth in a tone near its capacity", "[look][character][opencl]") {
  // docs/model.md, step 9: with the hold the hollows of the paper hold less lead, so cube_mass's
  // mass-shaded 2H faces, near the lead's capacity, keep the tooth. Measured on the two faces of
  // a middle tone: contrast 0.032 and 0.041 with hold 0 (the thesis's F_t), 0.058 and 0.047 with
  // the scene's hold 1.5. Asserted: on each face the hold raises the contrast by at least 0.005
  // (a tenth of the gain measured), and the tone stays within 0.03 of its target either way.
  auto dev = plbtest::opencl_device();
  plb::SceneSpec scene = plb::load_scene_file(kScenes + std::string("cube_mass.json"));
  REQUIRE(scene.paper.get_float("hold") == 1.5);
  const std::vector<FaceFigures> held = middle_tone_faces(scan_768(dev, scene));
  scene.paper.set_float("hold", 0);
  const std::vector<FaceFigures> flat = middle_tone_faces(scan_768(dev, scene));
  REQUIRE(held.size() == flat.size());
  CHECK(held.size() >= 2);
  for (size_t i = 0; i < held.size(); ++i) {
    REQUIRE(held[i].region == flat[i].region);
    std::printf("area %d: contrast %.4f with hold 0 (achieved %.3f), %.4f with hold 1.5 (achieved %.3f; target %.3f)\n",
                held[i].region, flat[i].f.contrast, flat[i].achieved, held[i].f.contrast, held[i].achieved, held[i].target);
    INFO("area " << held[i].region << ": contrast " << flat[i].f.contrast << " -> " << held[i].f.contrast);
    CHECK(held[i].f.contrast >= flat[i].f.contrast + 0.005);
    CHECK(std::fabs(flat[i].achieved - flat[i].target) <= 0.03);
    CHECK(std::fabs(held[i].achieved - held[i].target) <= 0.03);
  }
}

TEST_CASE("flat mass-shaded faces read as graphite on tooth", "[look][character][opencl]") {
  // Issue 22's texture figures (lib/image/metrics.h) in a 128-px window of the 768-px output
  // inside each flat face of a middle tone (target 0.4 to 0.9: lighter faces hold too little
  // lead to measure, and the darkest are still even), on the mass-shaded bundled scenes and the
  // default drawing of an OBJ, all on the default paper. A scanned graphite tone has contrast
  // 0.07, beta 1.3-1.5 and blur retention 0.37-0.50 (white noise: beta 0, retention 0.07); the
  // drawings before issue 22 had 0.021, 0.74 and 0.20 on cube_mass's front face. With the
  // paper's tooth in clusters, and cube_mass's paper holding (the case above), the faces measure
  // contrast 0.047-0.058, beta 1.08-1.42 and retention 0.34-0.43. Asserted: the targets,
  // contrast 0.045, beta in [1.0, 1.8] and retention 0.30, and each face's mean tone within 0.03
  // of its target (the render report's interior mean).
  auto dev = plbtest::opencl_device();
  int faces = 0;
  for (const std::string& name : {std::string("cube_mass"), std::string("parallelepipeds"), std::string("cube.obj")}) {
    plb::SceneSpec scene;
    if (name == "cube.obj") scene.model = kScenes + name;
    else scene = plb::load_scene_file(kScenes + name + ".json");
    for (const FaceFigures& ff : middle_tone_faces(scan_768(dev, scene))) {
      const plb::TextureFigures& f = ff.f;
      INFO(name << " area " << ff.region << ": target " << ff.target << ", achieved " << ff.achieved << "; contrast "
                << f.contrast << ", beta " << f.beta << ", blur retention " << f.blur_retention);
      std::printf("texture of %s area %d (target %.3f, achieved %.3f): contrast %.4f, beta %.2f, blur retention %.2f\n",
                  name.c_str(), ff.region, ff.target, ff.achieved, f.contrast, f.beta, f.blur_retention);
      CHECK(std::fabs(ff.achieved - ff.target) <= 0.03);
      CHECK(f.contrast >= 0.045);
      CHECK(f.beta >= 1.0);
      CHECK(f.beta <= 1.8);
      CHECK(f.blur_retention >= 0.30);
      ++faces;
    }
  }
  CHECK(faces >= 3);
}
