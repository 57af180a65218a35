// Hard cases of the chapter-3 model, on the reference and on the OpenCL device alike:
// flat and zero heights, pressure 0, thousands of dabs on one spot, degenerate tips and
// papers, dabs off the paper, NaN input; plus determinism and the model's basic directions.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

#include "core/errors.h"
#include "core/image_io.h"
#include "support.h"

using namespace plbtest;

namespace {
std::vector<std::shared_ptr<plb::Device>> devices() { return {reference_device(), opencl_device()}; }

void require_sane(plb::Paper& p) {
  auto h = field(p, PLB_FIELD_HEIGHT), G = field(p, PLB_FIELD_GRAPHITE),
       S = field(p, PLB_FIELD_SATURATION), I = field(p, PLB_FIELD_INTENSITY);
  for (size_t c = 0; c < h.size(); ++c) {
    REQUIRE(std::isfinite(h[c]));
    REQUIRE(h[c] >= 0.f);
    REQUIRE(h[c] <= 1.f);
    REQUIRE(std::isfinite(G[c]));
    REQUIRE(G[c] >= 0.f);
    REQUIRE(S[c] > 0.f);
    REQUIRE(S[c] <= 1.f);
    REQUIRE(I[c] >= 0.f);
    REQUIRE(I[c] <= 1.f);
  }
}

std::vector<std::vector<float>> all_fields(plb::Paper& p) {
  std::vector<std::vector<float>> out;
  for (PlbField f : {PLB_FIELD_HEIGHT, PLB_FIELD_GRAPHITE, PLB_FIELD_CLAY, PLB_FIELD_WAX,
                     PLB_FIELD_SATURATION, PLB_FIELD_INTENSITY})
    out.push_back(field(p, f));
  return out;
}
}  // namespace

TEST_CASE("flat paper takes a surface layer F_s P_a per grain, spread evenly (D_k = 1/4)", "[hard][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    PaperSpec s;
    s.texture = "flat";
    s.weight = 1.0;  // damage on: flat grains have D_l = h_min, nothing above it, no damage
    auto pen = pencil_state("6B", "broad", 1.0);
    const auto centre_lead = [&](float pressure, std::vector<float>* heights) {
      auto paper = make_paper(dev, s);
      plb::DabBatch b;
      add_dab(b, pen, 0, 16, 16, pressure);
      paper->apply(b);
      if (heights) *heights = field(*paper, PLB_FIELD_HEIGHT);
      return double(field(*paper, PLB_FIELD_GRAPHITE)[16 * 32 + 16]);
    };
    std::vector<float> h;
    const double firm = centre_lead(0.8f, &h), light = centre_lead(0.4f, nullptr);
    // The centre cell's four grains each give (1/4) F_s P_a ba G_p (S = 1, an empty cell): the
    // layer is linear in the pressure (P_a is) and at most the full layer at the dab's pressure.
    CHECK(firm / light == Approx(2.0).epsilon(1e-5));  // float rounding of four terms
    const double full = 500.0 * 0.8 * pen.bite * pen.graphite;
    CHECK(firm <= full * (1 + 1e-6));
    CHECK(firm >= 0.5 * full);
    for (float v : h) REQUIRE(v == 0.5f);  // flat heights are never damaged
  }
}

TEST_CASE("all-zero heights distribute lead evenly and stay finite", "[hard][opencl]") {
  const std::string path = (std::filesystem::temp_directory_path() / "plb_zero_heights.png").string();
  plb::write_grey(path, 8, 8, std::vector<float>(64, 0.f));
  for (auto& dev : devices()) {
    INFO(dev->kind);
    plb::Paper p(dev, 24, 24);
    p.pending.set_string("texture", "image");
    p.pending.set_string("height_image", path);
    p.pending.set_float("dpi", 100);
    p.pending.set_float("weight", 1.0);
    p.commit();
    auto pen = pencil_state("HB", "typical", 1.0);
    plb::DabBatch b;
    for (int i = 0; i < 50; ++i) add_dab(b, pen, 0, 12, 12, 1.0f);
    p.apply(b);
    require_sane(p);
    auto G = field(p, PLB_FIELD_GRAPHITE);
    // the first dab deposits F_s * ba * G_p at the centre; later ones saturate, so more than one
    // deposit but less than 50 full ones
    const double one = 500.0 * pen.bite * pen.graphite;
    CHECK(G[12 * 24 + 12] > one);
    CHECK(G[12 * 24 + 12] < 50 * one);
  }
  std::filesystem::remove(path);
}

TEST_CASE("pressure 0 changes nothing", "[hard][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    PaperSpec s;
    s.texture = "rough";
    s.weight = 1.0;
    auto paper = make_paper(dev, s);
    auto before = all_fields(*paper);
    plb::DabBatch b;
    auto pen = pencil_state("9H", "chisel", 1.5);
    for (int i = 0; i < 100; ++i) add_dab(b, pen, 0, float(i % 32), float(i / 3), 0.f, 45, float(i));
    paper->apply(b);
    CHECK(all_fields(*paper) == before);
  }
}

TEST_CASE("10,000 dabs on one spot stay finite, in range, and only darken", "[hard][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    PaperSpec s;
    s.width = s.height = 24;
    s.texture = "rough";
    s.weight = 1.0;
    s.M = 0.97;
    auto paper = make_paper(dev, s);
    auto soft = pencil_state("8B", "broad", 1.0), hard = pencil_state("9H", "typical", 1.0);
    auto I_prev = field(*paper, PLB_FIELD_INTENSITY);
    for (int round = 0; round < 10; ++round) {
      plb::DabBatch b;
      for (int i = 0; i < 1000; ++i)
        add_dab(b, (i % 2) ? soft : hard, i % 2, 12.f + 0.3f * float(i % 5), 12.f, 1.0f,
                float(i % 76), float(i * 7));
      paper->apply(b);
      require_sane(*paper);
      auto I = field(*paper, PLB_FIELD_INTENSITY);
      for (size_t c = 0; c < I.size(); ++c) REQUIRE(I[c] <= I_prev[c]);
      I_prev = I;
    }
    auto S = field(*paper, PLB_FIELD_SATURATION);
    CHECK(*std::min_element(S.begin(), S.end()) < 0.5f);  // saturation really engaged
  }
}

TEST_CASE("degenerate tips deposit nothing and break nothing", "[hard][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    auto paper = make_paper(dev, PaperSpec{});
    auto before = all_fields(*paper);
    std::vector<std::vector<float>> polys = {
        {0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f},            // one point three times
        {-0.4f, 0.f, 0.f, 0.f, 0.4f, 0.f},              // collinear
        {-0.4f, -0.4f, 0.f, 0.f, 0.4f, 0.4f, 0.2f, 0.2f},  // collinear, four vertices
    };
    plb::DabBatch b;
    int key = 0;
    for (auto& poly : polys) {
      // a custom tip without area is refused when the pencil is made (issue 12: it drew nothing)
      plb::ParamSet ps("pencil");
      ps.set_floats("tip_polygon", poly);
      ps.set_string("tip", "custom");
      CHECK(error_of([&] { plb::make_pencil_state(ps); }) == PLB_ERROR_INVALID_ARGUMENT);
    }
    auto zero = pencil_state("HB", "broad", 0.0);  // point size 0
    for (int i = 0; i < 20; ++i) add_dab(b, zero, key, 16.f, 16.f, 1.f);
    paper->apply(b);
    CHECK(all_fields(*paper) == before);
  }
}

TEST_CASE("1x1 and 2x2 papers", "[hard][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    auto pen = pencil_state("4B", "broad", 2.0);
    PaperSpec s;
    s.width = s.height = 1;
    auto one = make_paper(dev, s);
    auto before = all_fields(*one);
    plb::DabBatch b;
    for (int i = 0; i < 10; ++i) add_dab(b, pen, 0, 0.5f, 0.5f, 1.f);
    one->apply(b);
    CHECK(all_fields(*one) == before);  // a 1x1 paper has no grain (grains need 2x2 heights)
    s.width = s.height = 2;
    s.weight = 1.0;
    auto two = make_paper(dev, s);
    plb::DabBatch b2;
    for (int i = 0; i < 10; ++i) add_dab(b2, pen, 0, 1.f, 1.f, 1.f);
    two->apply(b2);
    require_sane(*two);
    auto G = field(*two, PLB_FIELD_GRAPHITE);
    for (float g : G) CHECK(g > 0.f);  // the single grain feeds all four cells
  }
}

TEST_CASE("dabs entirely off the paper change nothing", "[hard][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    auto paper = make_paper(dev, PaperSpec{});
    auto before = all_fields(*paper);
    auto pen = pencil_state("8B", "broad", 1.0);
    plb::DabBatch b;
    const float far[][2] = {{-40, 16}, {80, 16}, {16, -40}, {16, 90}, {-1e30f, 3}, {1e30f, 1e30f}};
    for (auto& f : far) add_dab(b, pen, 0, f[0], f[1], 1.f);
    paper->apply(b);
    CHECK(all_fields(*paper) == before);
  }
}

TEST_CASE("NaN or infinite pressure or position is an error and adds nothing", "[hard]") {
  auto pen = pencil_state("HB", "typical");
  plb::DabBatch b;
  add_dab(b, pen, 0, 5, 5, 0.5f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float bad[][5] = {{nan, 1, 0.5f, 0, 0}, {1, inf, 0.5f, 0, 0}, {1, 1, nan, 0, 0},
                          {1, 1, inf, 0, 0},    {1, 1, 1.5f, 0, 0},  {1, 1, -0.1f, 0, 0},
                          {1, 1, 0.5f, 80, 0},  {1, 1, 0.5f, 0, nan}};
  for (auto& r : bad) {
    const float recs[10] = {1, 1, 0.5f, 0, 0, r[0], r[1], r[2], r[3], r[4]};  // a good one first
    CHECK(error_of([&] { b.add(pen, 1, recs, 2, 5); }) == PLB_ERROR_OUT_OF_RANGE);
    CHECK(b.dabs.size() == 1);
  }
}

TEST_CASE("the same batch twice gives identical bytes", "[determinism][opencl]") {
  for (auto& dev : devices()) {
    INFO(dev->kind);
    Rng rng(77);
    plb::DabBatch b = random_batch(rng, 48, 40, 2000);
    PaperSpec s;
    s.width = 48;
    s.height = 40;
    s.weight = 0.7;
    auto p1 = make_paper(dev, s), p2 = make_paper(dev, s);
    p1->apply(b);
    p2->apply(b);
    auto f1 = all_fields(*p1), f2 = all_fields(*p2);
    for (size_t f = 0; f < f1.size(); ++f)
      REQUIRE(std::memcmp(f1[f].data(), f2[f].data(), f1[f].size() * sizeof(float)) == 0);
  }
}

TEST_CASE("the model darkens with pressure and softness, and damage flattens", "[model][opencl]") {
  auto dev = opencl_device();
  auto tone = [&](const std::string& grade, float pressure, double weight) {
    PaperSpec s;
    s.width = s.height = 48;
    s.weight = weight;
    auto p = make_paper(dev, s);
    auto pen = pencil_state(grade, "broad", 1.0);
    plb::DabBatch b;
    for (int y = 10; y < 38; y += 4)
      for (int x = 10; x < 38; ++x) add_dab(b, pen, 0, float(x), float(y), pressure);
    p->apply(b);
    auto I = field(*p, PLB_FIELD_INTENSITY);
    auto h = field(*p, PLB_FIELD_HEIGHT);
    double mi = 0, var = 0, mh = 0;
    int n = 0;
    for (int y = 16; y < 32; ++y)
      for (int x = 16; x < 32; ++x, ++n) {
        mi += I[size_t(y) * 48 + x];
        mh += h[size_t(y) * 48 + x];
      }
    mh /= n;
    for (int y = 16; y < 32; ++y)
      for (int x = 16; x < 32; ++x) var += std::pow(h[size_t(y) * 48 + x] - mh, 2);
    return std::make_pair(mi / n, var / n);
  };
  CHECK(tone("HB", 0.8f, 0).first < tone("HB", 0.3f, 0).first);   // more pressure, darker
  CHECK(tone("6B", 0.5f, 0).first < tone("6H", 0.5f, 0).first);   // softer, darker
  CHECK(tone("6H", 0.9f, 1.0).second < tone("6H", 0.9f, 0).second);  // damage evens the tooth
}
