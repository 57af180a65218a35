// Blenders and the kneaded eraser (chapter 4): device against reference, conservation of lead,
// and the hard cases of the transfer equations.
//
// Tolerances (float device against double reference) are those of the pencil tests
// (tests/test_device_vs_reference.cpp): lead and buffers 1e-2 + 2e-4 |ref| away from threshold
// cells. A transfer is a product and a subtraction per component, so it adds one rounding
// (6e-8 relative) per dab to the pencil's error; the bound keeps its factor of ten.
#include <catch2/catch.hpp>

#include <cstdio>

#include "core/errors.h"
#include "support.h"

using namespace plbtest;

namespace {
plb::PencilState tool_state(const std::string& tool, double width_mm = 0, double t = -1,
                            double lift = 0.7, double deposit = 0.5, int64_t id = 0) {
  plb::ParamSet ps("pencil");
  ps.set_string("tool", tool);
  if (width_mm > 0) ps.set_float("width_mm", width_mm);
  if (t >= 0) ps.set_float("t", t);
  ps.set_float("plr_lift", lift);
  ps.set_float("plr_deposit", deposit);
  auto s = plb::make_pencil_state(ps);
  s.id = uint64_t(id);
  return s;
}

double total_lead(plb::Paper& p) {
  double sum = 0;
  for (PlbField f : {PLB_FIELD_GRAPHITE, PLB_FIELD_CLAY, PLB_FIELD_WAX})
    for (float v : field(p, f)) sum += double(v);
  return sum;
}
double buffer_lead(plb::Paper& p, uint64_t id) {
  int side = 0;
  double sum = 0;
  for (float v : p.tool_buffer(id, &side)) sum += double(v);
  return sum;
}
void require_non_negative(plb::Paper& p) {
  for (PlbField f : {PLB_FIELD_GRAPHITE, PLB_FIELD_CLAY, PLB_FIELD_WAX})
    for (float v : field(p, f)) {
      REQUIRE(std::isfinite(v));
      REQUIRE(v >= 0.f);
    }
}

// A tone to blend: 6B rubbed firmly over a square.
void tone(plb::DabBatch& b, int x0, int y0, int side, float pressure = 0.9f) {
  auto pen = pencil_state("6B", "broad", 1.0);
  for (int y = y0; y < y0 + side; y += 2)
    for (int x = x0; x < x0 + side; ++x) add_dab(b, pen, 900, float(x), float(y), pressure, 30, 0);
}

// A paper of side cells without damage, with a 6B tone over the square (x0, x0, side).
std::unique_ptr<plb::Paper> toned_paper(const std::shared_ptr<plb::Device>& dev, int cells, int x0, int side) {
  PaperSpec s;
  s.width = s.height = cells;
  s.weight = 0.0;
  auto paper = make_paper(dev, s);
  plb::DabBatch t;
  tone(t, x0, x0, side);
  paper->apply(t);
  return paper;
}

// Circles of a tool around (cx, cy), one dab per cell of arc.
void circles(plb::DabBatch& b, const plb::PencilState& tool, float cx, float cy, float r, int dabs,
             float pressure) {
  for (int i = 0; i < dabs; ++i) {
    float a = float(i) / (r > 0 ? r : 1.f);
    float rr = r * (0.6f + 0.4f * std::sin(float(i) * 0.013f));
    add_dab(b, tool, int(tool.id), cx + rr * std::cos(a), cy + rr * std::sin(a), pressure, 0,
            a * 57.29578f);
  }
}
}  // namespace

namespace {
// Blenders and erasers interleaved with pencils on 120 random batches, the device against the
// reference (tolerance: test_device_vs_reference's, 1e-2 lpu plus 2e-4 relative, float against double).
void tools_match_reference(const std::shared_ptr<plb::Device>& device) {
  static const char* kinds[] = {"tortillon", "stump", "eraser"};
  double max_rel = 0;
  for (uint64_t seed = 1; seed <= 120; ++seed) {
    Rng rng(seed * 7919);
    PaperSpec spec;
    spec.width = rng.integer(2, 48);
    spec.height = rng.integer(2, 48);
    spec.texture = "semi-rough";
    spec.seed = int(seed);
    spec.weight = rng.uniform() < 0.5 ? 0.0 : 0.5;
    spec.dpi = rng.uniform(40, 100);
    plb::DabBatch batch = random_batch(rng, spec.width, spec.height, rng.integer(20, 120));
    std::vector<plb::PencilState> tools;
    for (int k = 0; k < 3; ++k) {
      auto t = tool_state(kinds[rng.integer(0, 2)], rng.uniform(1, 8), rng.uniform() < 0.3 ? rng.uniform(0, 1) : -1,
                          rng.uniform(0, 1), rng.uniform(0, 1), int64_t(5000 + k));
      if (rng.uniform() < 0.25) {  // a kneaded eraser modelled into another shape
        plb::ParamSet ps("pencil");
        ps.set_string("tool", "eraser");
        ps.set_floats("tip_polygon", {-0.5f, -0.2f, 0.4f, -0.5f, 0.5f, 0.3f, -0.1f, 0.5f});
        ps.set_string("tip", "custom");
        t = plb::make_pencil_state(ps);
        t.id = uint64_t(5000 + k);
      }
      tools.push_back(t);
    }
    // interleave tool dabs with the pencil dabs: a batch can mix them
    const size_t n = batch.dabs.size();
    for (size_t i = 0; i < n; ++i) {
      const auto& t = tools[size_t(rng.integer(0, 2))];
      float u = float(rng.uniform());
      add_dab(batch, t, int(t.id), float(rng.uniform(-4, spec.width + 4)),
              float(rng.uniform(-4, spec.height + 4)), u < 0.1f ? 0.f : u < 0.2f ? 1.f : u,
              0, float(rng.uniform(-360, 360)));
    }
    std::swap(batch.dabs[0], batch.dabs[n]);  // a tool dab first, too

    auto dev = make_paper(device, spec);
    dev->apply(batch);
    auto refp = run_reference(spec, batch);
    plb::ReferencePaper& ref = *refp;
    auto check = [&](float d, double r, bool loose) {
      REQUIRE(std::isfinite(d));
      REQUIRE(d >= 0.f);
      double diff = std::fabs(double(d) - r);
      if (!loose) {
        REQUIRE(diff <= 1e-2 + 2e-4 * std::fabs(r));
        max_rel = std::max(max_rel, diff / std::max(1.0, std::fabs(r)));
      }
    };
    auto G = field(*dev, PLB_FIELD_GRAPHITE), C = field(*dev, PLB_FIELD_CLAY), W = field(*dev, PLB_FIELD_WAX);
    for (size_t c = 0; c < G.size(); ++c) {
      INFO("seed " << seed << " cell " << c);
      bool loose = ref.near_flat[c] || ref.near_saturation[c];
      check(G[c], ref.G[c], loose);
      check(C[c], ref.C[c], loose);
      check(W[c], ref.W[c], loose);
    }
    bool any_near = false;
    for (size_t c = 0; c < G.size(); ++c) any_near |= ref.near_flat[c] || ref.near_saturation[c];
    for (const auto& t : tools) {
      int side = 0, R = 0;
      auto buf = dev->tool_buffer(t.id, &side);
      const double* rb = ref.tools.buffer(t.id, &R);
      if (!rb) {
        CHECK(side == 0);
        continue;
      }
      REQUIRE(side == 2 * R + 1);
      // a buffer mixes lead from many cells, some of which may be threshold cells
      for (size_t i = 0; i < buf.size(); ++i) check(buf[i], rb[i], any_near);
    }
  }
  std::printf("tools: %s vs reference max lead rel %.3g\n", device->kind.c_str(), max_rel);
}
}  // namespace

TEST_CASE("blenders and erasers: device matches the reference on 120 random batches", "[tools][opencl]") {
  tools_match_reference(opencl_device());
}

TEST_CASE("blenders and erasers: the host loop matches the reference on 120 random batches", "[tools][host]") {
  tools_match_reference(plb::Device::open("host"));
}

TEST_CASE("100,000 blender dabs conserve paper plus buffer lead", "[tools][conservation][opencl]") {
  for (auto dev : {reference_device(), opencl_device()}) {
    INFO(dev->kind);
    auto paper = toned_paper(dev, 96, 20, 56);
    const double start = total_lead(*paper);
    REQUIRE(start > 0);
    auto tort = tool_state("tortillon", 3, -1, 0.7, 0.5, 7001);
    plb::DabBatch blend;
    circles(blend, tort, 48, 48, 24, 100000, 0.4f);
    paper->apply(blend);
    require_non_negative(*paper);
    const double end = total_lead(*paper) + buffer_lead(*paper, tort.id);
    const double rel = std::fabs(end - start) / start;
    std::printf("conservation after 100,000 tortillon dabs (%s): relative error %.3g\n",
                dev->kind.c_str(), rel);
    // Reference: double rounding, then the float read-back (6e-8 per value, random sign), 1e-7.
    // Device: each transfer rounds its two float sums once (6e-8 relative, random sign);
    // 100,000 dabs over ~100 cells give ~1e-5, bound 1e-4.
    CHECK(rel <= (dev->is_reference() ? 1e-7 : 1e-4));
    // the blender really moved lead: the tone's edge was smudged outwards
    auto G = field(*paper, PLB_FIELD_GRAPHITE);
    CHECK(G[size_t(48) * 96 + 78] > 0.f);
  }
}

TEST_CASE("the eraser only lifts: lifted plus paper equals the start", "[tools][conservation][opencl]") {
  for (auto dev : {reference_device(), opencl_device()}) {
    INFO(dev->kind);
    auto paper = toned_paper(dev, 64, 8, 48);
    const double start = total_lead(*paper);
    const auto before = field(*paper, PLB_FIELD_GRAPHITE);
    auto eraser = tool_state("eraser", 6, -1, 0.7, 0.5, 7002);
    plb::DabBatch e;
    for (int i = 0; i < 400; ++i) add_dab(e, eraser, 7002, 32.f + float(i % 9), 32.f, 0.9f, 0, float(i));
    paper->apply(e);
    require_non_negative(*paper);
    const double lifted = buffer_lead(*paper, eraser.id), now = total_lead(*paper);
    CHECK(lifted > 0.1 * start);
    // reference: exact up to the float read-back of ~4,000 cells (6e-8 each, random sign)
    CHECK(std::fabs(now + lifted - start) / start <= (dev->is_reference() ? 1e-7 : 1e-5));
    auto after = field(*paper, PLB_FIELD_GRAPHITE);
    for (size_t c = 0; c < after.size(); ++c) REQUIRE(after[c] <= before[c]);  // never deposits
  }
}

TEST_CASE("transfer hard cases: t and plr at 0 and 1, empty paper, zero-area tools", "[tools][hard][opencl]") {
  for (auto dev : {reference_device(), opencl_device()}) {
    INFO(dev->kind);
    PaperSpec s;
    s.width = s.height = 48;
    auto toned = [&]() {
      auto p = make_paper(dev, s);
      plb::DabBatch t;
      tone(t, 8, 8, 32);
      p->apply(t);
      return p;
    };
    auto rub = [&](plb::Paper& p, const plb::PencilState& tool) {
      plb::DabBatch b;
      for (int i = 0; i < 300; ++i)
        add_dab(b, tool, int(tool.id), 24.f + 10.f * std::cos(float(i) * 0.1f),
                24.f + 10.f * std::sin(float(i) * 0.1f), 1.f, 0, float(i));
      p.apply(b);
      require_non_negative(p);
    };
    {  // plr_lift = 0: nothing leaves the paper, the buffer stays empty
      auto p = toned();
      auto before = field(*p, PLB_FIELD_GRAPHITE);
      auto tool = tool_state("stump", 4, -1, 0.0, 0.5, 7101);
      rub(*p, tool);
      CHECK(field(*p, PLB_FIELD_GRAPHITE) == before);
      CHECK(buffer_lead(*p, tool.id) == 0);
    }
    {  // t = 0: nothing comes back, the blender acts as an eraser
      auto p = toned();
      const double start = total_lead(*p);
      auto tool = tool_state("stump", 4, 0.0, 0.7, 0.5, 7102);
      rub(*p, tool);
      CHECK(total_lead(*p) < start);
      CHECK(total_lead(*p) + buffer_lead(*p, tool.id) == Approx(start).epsilon(1e-5));
    }
    {  // t = 1 and plr 1: the most mobile blender still conserves and stays non-negative
      auto p = toned();
      const double start = total_lead(*p);
      auto tool = tool_state("tortillon", 4, 1.0, 1.0, 1.0, 7103);
      rub(*p, tool);
      CHECK(total_lead(*p) + buffer_lead(*p, tool.id) == Approx(start).epsilon(1e-5));
    }
    {  // a blender on empty paper changes nothing
      auto p = make_paper(dev, s);
      auto tool = tool_state("tortillon", 4, -1, 0.7, 0.5, 7104);
      rub(*p, tool);
      CHECK(total_lead(*p) == 0);
      CHECK(buffer_lead(*p, tool.id) == 0);
    }
    {  // tool polygons of zero area are refused when the tool is made (issue 12)
      plb::ParamSet ps("pencil");
      ps.set_string("tool", "eraser");
      ps.set_floats("tip_polygon", {-0.4f, 0.f, 0.f, 0.f, 0.4f, 0.f});
      ps.set_string("tip", "custom");
      CHECK_THROWS_AS(plb::make_pencil_state(ps), plb::Error);
    }
    {  // a tool of point size 0 touches nothing
      auto p = toned();
      auto before = field(*p, PLB_FIELD_GRAPHITE);
      plb::ParamSet ps("pencil");
      ps.set_string("tool", "eraser");
      ps.set_float("point_size", 0);
      auto tool = plb::make_pencil_state(ps);
      tool.id = 7105;
      rub(*p, tool);
      CHECK(field(*p, PLB_FIELD_GRAPHITE) == before);
    }
  }
}

TEST_CASE("a buffer decaying over 10^6 dabs stays finite, non-negative and never subnormal", "[tools][hard][opencl]") {
  for (auto dev : {reference_device(), opencl_device()}) {
    INFO(dev->kind);
    auto paper = toned_paper(dev, 64, 4, 12);
    // load a small stump on the tone, then rub it 10^6 times over a clean strip and lift what it
    // leaves with an eraser, so the buffer keeps giving lead away
    auto stump = tool_state("stump", 0.8, 0.9, 0.7, 1.0, 7201);
    auto eraser = tool_state("eraser", 0.8, -1, 1.0, 0.5, 7202);
    plb::DabBatch load;
    for (int i = 0; i < 200; ++i) add_dab(load, stump, 7201, 10.f, 10.f, 1.f);
    paper->apply(load);
    const double loaded = buffer_lead(*paper, stump.id);
    REQUIRE(loaded > 0);
    for (int round = 0; round < 10; ++round) {
      plb::DabBatch b;
      for (int i = 0; i < 100000; ++i) {
        float x = 30.f + float(i % 24);
        add_dab(b, (i % 2) ? eraser : stump, (i % 2) ? 7202 : 7201, x, 40.f, 1.f);
      }
      paper->apply(b);
    }
    require_non_negative(*paper);
    int side = 0;
    auto buf = paper->tool_buffer(stump.id, &side);
    for (float v : buf) {
      REQUIRE(std::isfinite(v));
      REQUIRE(v >= 0.f);
      REQUIRE((v == 0.f || v >= 1e-30f));  // flushed, never subnormal
    }
    CHECK(buffer_lead(*paper, stump.id) < 1e-3 * loaded);  // it really decayed
  }
}

TEST_CASE("a resized blender keeps what overlaps", "[tools]") {
  auto paper = toned_paper(reference_device(), 64, 8, 48);
  auto big = tool_state("stump", 6, -1, 0.7, 0.5, 7301);
  plb::DabBatch b;
  for (int i = 0; i < 50; ++i) add_dab(b, big, 7301, 32.f, 32.f, 1.f);
  paper->apply(b);
  int side_big = 0;
  auto before = paper->tool_buffer(big.id, &side_big);
  auto small = tool_state("stump", 3, -1, 0.7, 0.5, 7301);  // the same tool, recommitted smaller
  plb::DabBatch b2;
  add_dab(b2, small, 7301, 32.f, 32.f, 1e-6f);  // almost no pressure: (almost) only the resize
  paper->apply(b2);
  int side_small = 0;
  auto after = paper->tool_buffer(big.id, &side_small);
  REQUIRE(side_small < side_big);
  const int off = (side_big - side_small) / 2;
  for (int v = 0; v < side_small; ++v)
    for (int u = 0; u < side_small; ++u)
      for (int k = 0; k < 3; ++k)
        REQUIRE(after[(size_t(v) * side_small + u) * 3 + k] ==
                Approx(before[(size_t(v + off) * side_big + u + off) * 3 + k]).epsilon(1e-5).margin(1e-6));
}
