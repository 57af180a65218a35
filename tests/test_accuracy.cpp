// Accuracy modes (docs/accuracy.md): every mode is deterministic, sparse:1 is exact to the bit,
// and sparse:K thins strokes with an error that grows with K.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/errors.h"
#include "device/paper.h"
#include "image/metrics.h"
#include "scene/demo_models.h"
#include "strokes/markmaking.h"
#include "scene/render.h"
#include "strokes/stroke_json.h"
#include "support.h"

using namespace plbtest;

namespace {

// An overlapping workload: hatching strokes one cell apart along each stroke, crossing twice.
plb::DabBatch hatching(int size) {
  plb::DabBatch b;
  const plb::PencilState pen = pencil_state("2B", "typical", 1.0, 1.0, 0.6);
  for (int layer = 0; layer < 2; ++layer) {
    plb::MarkSpec m;
    m.kind = plb::MarkSpec::Kind::Hatching;
    m.path = {{8, size / 2.0}, {size - 8.0, size / 2.0}};
    if (layer) m.path = {{size / 2.0, 8}, {size / 2.0, size - 8.0}};
    m.extent = size - 16;
    m.d = 0.06;
    m.seed = uint32_t(layer + 1);
    m.character.pressure = plb::Curve::constant(0.8);
    plb::DrawItem it;
    it.is_mark = true;
    it.mark = m;
    plb::add_draw_item(b, it, pen, 1);
  }
  return b;
}

std::vector<float> run(const std::string& accuracy, const plb::DabBatch& b, int size, PlbField f = PLB_FIELD_INTENSITY) {
  auto p = make_paper(opencl_device(), {size, size, "semi-rough", 1, 100, 0.3, 500, 2000, 0.98});
  p->pending.set_string("accuracy", accuracy);
  p->commit();
  p->apply(b);
  return field(*p, f);
}

double mean_abs(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += std::fabs(double(a[i]) - double(b[i]));
  return s / double(a.size());
}

}  // namespace

TEST_CASE("sparse:1 equals exact, bit for bit, in every field", "[accuracy][opencl]") {
  const plb::DabBatch b = hatching(96);
  for (PlbField f : {PLB_FIELD_INTENSITY, PLB_FIELD_HEIGHT, PLB_FIELD_GRAPHITE, PLB_FIELD_CLAY, PLB_FIELD_SATURATION}) {
    const auto e = run("exact", b, 96, f), k1 = run("sparse:1", b, 96, f);
    CHECK(std::memcmp(e.data(), k1.data(), e.size() * 4) == 0);
  }
}

TEST_CASE("every mode is deterministic", "[accuracy][opencl]") {
  const plb::DabBatch b = hatching(96);
  for (const char* mode : {"exact", "sparse:2", "sparse:8", "sparse:16"}) {
    INFO(mode);
    const auto x = run(mode, b, 96), y = run(mode, b, 96);
    CHECK(std::memcmp(x.data(), y.data(), x.size() * 4) == 0);
  }
}

TEST_CASE("accuracy modes are validated", "[accuracy][opencl]") {
  auto p = make_paper(opencl_device(), {16, 16, "flat", 1, 100, 0.3, 500, 2000, 0.98});
  for (const char* bad : {"batched:8", "fast", "sparse", "sparse:0", "sparse:17", "sparse:2x", "sparse:-1", "exact "}) {
    try {
      p->pending.set_string("accuracy", bad);  // refused by the setter, before any commit
      FAIL("accepted " << bad);
    } catch (const plb::Error& e) {
      CHECK(e.code() == PLB_ERROR_OUT_OF_RANGE);
    }
  }
  p->pending.set_string("accuracy", "sparse:16");
  CHECK_NOTHROW(p->commit());
}

TEST_CASE("sparse:K keeps every K-th dab of a stroke; each stands for those it replaces", "[accuracy][sparse]") {
  plb::DabBatch b;
  const plb::PencilState pen = pencil_state("2B", "typical", 1.0, 1.0, 0.6);
  plb::PencilState stump = pen;
  stump.tool = plb::ToolKind::Stump;
  const float one[5] = {0, 0, 0.5f, 0, 0};
  for (int i = 0; i < 10; ++i) {  // a stroke of 10 dabs one cell apart
    float r[5] = {10.f + float(i), 10.f, 0.5f, 0, 0};
    b.add(pen, 1, r, 1, 5);
  }
  for (int i = 0; i < 3; ++i) {  // a jump: a new stroke of 3
    float r[5] = {60.f + float(i), 40.f, 0.5f, 0, 0};
    b.add(pen, 1, r, 1, 5);
  }
  for (int i = 0; i < 3; ++i) b.add(stump, 2, one, 1, 5);  // a blender: all kept
  std::vector<int> n;
  const plb::DabBatch t = plb::thin_strokes(b, 4, n);
  // 10 -> dabs 0, 4, 8 (standing for 4, 4, 2); 3 -> 1 (3); the stump's 3 stay
  REQUIRE(t.dabs.size() == 7);
  CHECK(n == std::vector<int>{4, 4, 2, 3, 1, 1, 1});
  CHECK(t.dabs[1].x == 14.f);
  CHECK(t.dabs[3].x == 60.f);
  size_t total = 0;
  for (int k : n) total += size_t(k);
  CHECK(total == b.dabs.size());
}

TEST_CASE("sparse:K trades error for time: the tone holds at K = 2, the device agrees with the reference",
          "[accuracy][sparse][opencl]") {
  const plb::DabBatch b = hatching(96);
  const auto exact = run("exact", b, 96);
  double last = 0;
  for (int K : {2, 4, 8}) {
    const auto r = run("sparse:" + std::to_string(K), b, 96);
    const std::vector<float> be = plb::gaussian_blur({96, 96, exact.data()}, 3.0), br = plb::gaussian_blur({96, 96, r.data()}, 3.0);
    const double err = mean_abs(br, be);
    INFO("K = " << K << " blurred mean |dI| = " << err);
    CHECK(err > 0);              // a real approximation
    CHECK(err >= last * 0.999);  // that gets worse as K grows
    // docs/accuracy.md: sparse:2 keeps the blurred tone within 0.02 of exact on overlapping
    // hatching (0.007 on the bench's hatching-10k); sparse:8 stays a drawing of the same strokes
    if (K == 2) CHECK(err <= 0.02);
    CHECK(err < 0.15);
    for (float v : r) REQUIRE((v >= 0 && v <= 1));
    last = err;
  }
  // both back ends thin the batch the same way, so they agree as in exact mode
  auto ref = make_paper(reference_device(), {96, 96, "semi-rough", 1, 100, 0.3, 500, 2000, 0.98});
  ref->pending.set_string("accuracy", "sparse:4");
  ref->commit();
  ref->apply(b);
  const auto rr = field(*ref, PLB_FIELD_INTENSITY), dr = run("sparse:4", b, 96);
  double worst = 0;
  for (size_t i = 0; i < rr.size(); ++i) worst = std::max(worst, std::fabs(double(rr[i]) - double(dr[i])));
  // float device against the double reference: test_device_vs_reference allows 1e-4 on intensity;
  // this short batch stays within 1e-5
  CHECK(worst <= 1e-5);
}

// ---- effects: only what the paper and the batch need --------------------------------------

namespace {
struct Run {
  std::vector<std::vector<float>> fields;
  size_t bytes = 0;
  std::string effects;
};

Run draw(const PaperSpec& spec, const std::string& effects, const plb::DabBatch& b) {
  auto p = make_paper(opencl_device(), spec);
  p->pending.set_string("effects", effects);
  p->commit();
  p->apply(b);
  Run r;
  for (PlbField f : {PLB_FIELD_HEIGHT, PLB_FIELD_GRAPHITE, PLB_FIELD_CLAY, PLB_FIELD_WAX, PLB_FIELD_SATURATION,
                     PLB_FIELD_INTENSITY})
    r.fields.push_back(field(*p, f));
  r.bytes = p->bytes();
  r.effects = p->effects();
  return r;
}

void same_bits(const Run& a, const Run& b) {
  for (size_t f = 0; f < a.fields.size(); ++f) {
    INFO("field " << f);
    CHECK(std::memcmp(a.fields[f].data(), b.fields[f].data(), a.fields[f].size() * 4) == 0);
  }
}

// Draws with every effect forced and with the effects the paper needs, checks equal bits and
// returns how many bytes the paper saved and what it simulates.
std::pair<size_t, Run> effects_saved(const PaperSpec& spec, const plb::DabBatch& b) {
  const Run on = draw(spec, "all", b), off = draw(spec, "auto", b);
  same_bits(on, off);
  return {on.bytes - std::min(on.bytes, off.bytes), off};
}
}  // namespace

TEST_CASE("effects switched off give the same bits where they are zero, in less memory", "[effects][opencl]") {
  const plb::DabBatch b = hatching(96);
  SECTION("no damage: weight 0 compiles the damage out") {
    const PaperSpec spec{96, 96, "rough", 3, 100, 0.0, 500, 2000, 0.98};
    const auto [saved, off] = effects_saved(spec, b);
    CHECK(off.effects.find("no damage") != std::string::npos);
  }
  SECTION("no blenders: the tool code is compiled out, and no tool buffer is held") {
    const PaperSpec spec{96, 96, "semi-rough", 3, 100, 0.3, 500, 2000, 0.98};
    const auto [saved, off] = effects_saved(spec, b);
    CHECK(off.effects.find("no blender or eraser buffers") != std::string::npos);
  }
  SECTION("flat paper without damage holds no heights") {
    const PaperSpec spec{96, 96, "flat", 3, 100, 0.0, 500, 2000, 0.98};
    const auto [saved, off] = effects_saved(spec, b);
    CHECK(saved >= 96 * 96 * 4);
    CHECK(off.effects.find("no heights buffer") != std::string::npos);
  }
  SECTION("M = 1: no saturation buffer") {
    const PaperSpec spec{96, 96, "semi-rough", 3, 100, 0.3, 500, 2000, 1.0};
    const auto [saved, off] = effects_saved(spec, b);
    CHECK(saved >= 96 * 96 * 4);
    for (float s : off.fields[4]) REQUIRE(s == 1.0f);
  }
  SECTION("flat, undamaged, unsaturated paper: both buffers go") {
    const PaperSpec spec{96, 96, "flat", 3, 100, 0.0, 500, 2000, 1.0};
    const auto [saved, off] = effects_saved(spec, b);
    CHECK(saved >= 2 * 96 * 96 * 4);
  }
}

TEST_CASE("a buffer that appears later stands for the constant it replaced", "[effects][opencl]") {
  // flat paper without damage, then the weight is raised: the heights buffer appears, flat
  auto p = make_paper(opencl_device(), {64, 64, "flat", 1, 100, 0.0, 500, 2000, 1.0});
  const size_t small = p->bytes();
  p->pending.set_float("weight", 0.5);
  p->pending.set_float("M", 0.98);
  p->commit();
  CHECK(p->bytes() >= small + 2 * 64 * 64 * 4);
  for (float h : field(*p, PLB_FIELD_HEIGHT)) REQUIRE(h == plb::flat_paper_height());
  for (float s : field(*p, PLB_FIELD_SATURATION)) REQUIRE(s == 1.0f);
  const plb::DabBatch b = hatching(64);
  p->apply(b);
  // the same as a paper made with those parameters from the start, with every effect
  auto q = make_paper(opencl_device(), {64, 64, "flat", 1, 100, 0.5, 500, 2000, 0.98});
  q->pending.set_string("effects", "all");
  q->commit();
  q->apply(b);
  for (PlbField f : {PLB_FIELD_HEIGHT, PLB_FIELD_GRAPHITE, PLB_FIELD_SATURATION}) {
    const auto x = field(*p, f), y = field(*q, f);
    CHECK(std::memcmp(x.data(), y.data(), x.size() * 4) == 0);
  }
}

TEST_CASE("effects on whole scenes: no damage, no blenders, flat paper", "[effects][scene][opencl]") {
  plb::write_demo_model("accuracy_cube.obj", "cube");
  auto render = [](const std::string& texture, double weight, const std::string& effects, size_t* bytes) {
    plb::SceneSpec s = quick_scene("accuracy_cube.obj", 128, "hatching", 4, 2);
    s.paper.set_string("texture", texture);
    s.paper.set_float("weight", weight);
    s.paper.set_float("dpi", 100);
    s.paper.set_string("effects", effects);
    plb::RenderReport rep;
    auto paper = plb::render_scene(opencl_device(), s, {}, &rep);
    *bytes = rep.device_bytes;
    return field(*paper, PLB_FIELD_INTENSITY);
  };
  size_t on = 0, off = 0;
  // no blenders in any scene step, no damage on weight 0: the kernels without them agree
  auto a = render("semi-rough", 0.0, "all", &on), b = render("semi-rough", 0.0, "auto", &off);
  CHECK(std::memcmp(a.data(), b.data(), a.size() * 4) == 0);
  // flat paper that takes no damage: no heights buffer, same bytes
  a = render("flat", 0.0, "all", &on);
  b = render("flat", 0.0, "auto", &off);
  CHECK(std::memcmp(a.data(), b.data(), a.size() * 4) == 0);
  CHECK(off < on);
}
