// The OpenCL kernels, and the host loop (the "host" device: the same float arithmetic on the
// host, lib/device/host/host_loop.cpp), against the double-precision host reference on seeded
// random batches and long strokes.
//
// Tolerances (float device against double reference, same prepared dabs, same float heights),
// the same for both devices: float is float wherever it is computed, and neither follows the
// reference's order of operations (the kernel contracts to FMA where the device has it, the loop
// where its AVX2 body does):
//  - heights: |d| <= 2e-5. Damage is h - E in float, one rounding (<= 6e-8) per damaging dab,
//    a few hundred dabs per cell at most.
//  - G, C, W, S: |d| <= 1e-2 + 2e-4 |ref|. Each deposit carries float rounding of T_v, D_k and the
//    bite (~1e-6 relative) plus the height differences above (F_v * 2e-5 = 0.04 lpu on T_v at
//    worst, bitten by ba <= 1 and split by D_k); summed over the dabs this stays near 1e-5
//    relative, and the bound leaves a factor of ten.
//  - intensity: |d| <= 1e-4 (I = 1 - G/F_t with F_t >= 1000).
//  - Cells where the reference took a saturation decision (T >= L) within rounding distance may
//    branch the other way in float. Each such decision can move S, and so the later deposits, by
//    one factor M^p (at most 3% for M >= 0.97); with n close decisions at a cell (the reference
//    counts them), G, C, W and S are held to 1e-2 + (2e-4 + 0.03 n)|ref|. Cells next to a flat-grain
//    or zero-sum decision (a span or sum in (0, 6e-6]) only need finite, non-negative values,
//    and must be rare (< 2% of cells over the suite). They arise where damage with da*w near 1
//    lowers a grain's corners to D_l in one dab, leaving spans of a few float roundings.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "support.h"

using namespace plbtest;

namespace {
struct Stats {
  double max_h = 0, max_lead_rel = 0, max_i = 0;
  size_t cells = 0, near_height = 0, near_sat = 0;
};

using DevicePtr = std::shared_ptr<plb::Device>;

void compare(const DevicePtr& device, const PaperSpec& spec, const plb::DabBatch& batch, uint64_t seed, Stats& st) {
  auto dev = make_paper(device, spec);
  dev->apply(batch);

  auto refp = run_reference(spec, batch);
  const plb::ReferencePaper& ref = *refp;

  auto h = field(*dev, PLB_FIELD_HEIGHT);
  auto G = field(*dev, PLB_FIELD_GRAPHITE);
  auto C = field(*dev, PLB_FIELD_CLAY);
  auto W = field(*dev, PLB_FIELD_WAX);
  auto S = field(*dev, PLB_FIELD_SATURATION);
  auto I = field(*dev, PLB_FIELD_INTENSITY);
  const double Ft = spec.Fs + spec.Fv;
  for (size_t c = 0; c < h.size(); ++c) {
    INFO("seed " << seed << " cell " << c << " of " << spec.width << "x" << spec.height);
    const uint8_t near = (ref.near_flat[c] ? 2 : 0) | (ref.near_saturation[c] ? 1 : 0);
    const double sat_tol = 2e-4 + 0.03 * ref.near_saturation[c];
    st.cells++;
    REQUIRE(std::isfinite(h[c]));
    REQUIRE(std::fabs(h[c] - ref.h[c]) <= 2e-5);
    st.max_h = std::max(st.max_h, std::fabs(h[c] - ref.h[c]));
    const float dv[4] = {G[c], C[c], W[c], S[c]};
    const double rv[4] = {ref.G[c], ref.C[c], ref.W[c], ref.S[c]};
    for (int f = 0; f < 4; ++f) {
      REQUIRE(std::isfinite(dv[f]));
      REQUIRE(dv[f] >= 0);
      double d = std::fabs(dv[f] - rv[f]);
      if (near & 2) continue;  // next to a flat-grain decision: finite and non-negative only
      if (near & 1) {
        REQUIRE(d <= 1e-2 + sat_tol * std::fabs(rv[f]));
        continue;
      }
      REQUIRE(d <= 1e-2 + 2e-4 * std::fabs(rv[f]));
      st.max_lead_rel = std::max(st.max_lead_rel, d / std::max(1.0, std::fabs(rv[f])));
    }
    if (near & 1) st.near_sat++;
    if (near & 2) {
      st.near_height++;
      continue;
    }
    if (near & 1) continue;
    double ir = std::min(std::max(1.0 - ref.G[c] / Ft, 0.0), 1.0);
    REQUIRE(std::fabs(I[c] - ir) <= 1e-4);
    st.max_i = std::max(st.max_i, std::fabs(I[c] - ir));
  }
}

void compare_case(const DevicePtr& device, uint64_t seed, Stats& st) {
  Rng rng(seed);
  PaperSpec spec;
  spec.width = rng.integer(1, 40);
  spec.height = rng.integer(1, 40);
  static const char* textures[] = {"smooth", "semi-rough", "rough", "flat"};
  spec.texture = textures[rng.integer(0, 3)];
  spec.seed = int(seed);
  spec.weight = rng.uniform() < 0.3 ? 0.0 : rng.uniform(0, 1);
  spec.M = rng.uniform(0.97, 0.99);
  spec.dpi = rng.uniform(60, 140);
  // every other case with the hold (docs/model.md, step 9): capacities that follow the relief,
  // which the device reads from its relief buffer (no draw from rng: the batches stay as they were)
  spec.hold = (seed % 2 == 0) ? 1.5 : 0.0;
  const int ndabs = rng.integer(1, 250);
  compare(device, spec, random_batch(rng, spec.width, spec.height, ndabs), seed, st);
}

// One long stroke: a zigzag of legs `gap` cells apart across the paper, one dab a cell, so
// every dab overlaps the one before and the legs overlap each other (the mass workload's
// chain of dependent dabs), with a blender drawn over part of it when `blend`.
plb::DabBatch long_stroke(int size, double gap, const char* grade, bool blend) {
  plb::DabBatch b;
  plb::ParamSet ps("pencil");
  ps.set_string("grade", grade);
  const plb::PencilState pen = plb::make_pencil_state(ps);
  std::vector<float> rec;
  int leg = 0;
  for (double y = 6; y < size - 6; y += gap, ++leg)
    for (int k = 0; k < size - 12; ++k) {
      const double x = leg % 2 ? size - 6 - k : 6 + k;
      rec.insert(rec.end(), {float(x), float(y + 0.3 * k / size), 0.4f + 0.5f * float(k % 37) / 37.f, 35.f, float(leg * 7 % 90)});
    }
  b.add(pen, 1, rec.data(), rec.size() / 5, 5);
  if (blend) {
    plb::ParamSet ts("pencil");
    ts.set_string("tool", "stump");
    const plb::PencilState stump = plb::make_pencil_state(ts);
    std::vector<float> t;
    for (int k = 0; k < size - 20; ++k) t.insert(t.end(), {float(10 + k), float(size / 2 + 5 * std::sin(k * 0.1)), 0.7f, 20.f, 0.f});
    b.add(stump, 2, t.data(), t.size() / 5, 5);
  }
  return b;
}

void random_suite(const DevicePtr& device) {
  Stats st;
  for (uint64_t seed = 1; seed <= 240; ++seed) compare_case(device, seed, st);
  std::printf("%s vs reference: %zu cells, max |dh| %.3g, max lead rel %.3g, max |dI| %.3g, "
              "near saturation %zu, near flat %zu\n",
              device->kind.c_str(), st.cells, st.max_h, st.max_lead_rel, st.max_i, st.near_sat, st.near_height);
  CHECK(double(st.near_height) < 0.02 * double(st.cells));
}

void long_strokes(const DevicePtr& device) {
  Stats st;
  uint64_t seed = 1000;
  for (double weight : {0.0, 0.5})
    for (bool blend : {false, true}) {
      PaperSpec spec;
      spec.width = spec.height = 96;
      spec.texture = "semi-rough";
      spec.seed = int(++seed);
      spec.weight = weight;
      spec.M = 0.98;
      spec.dpi = 100;
      spec.hold = blend ? 1.5 : 0.0;  // the long strokes near their capacity, with and without the hold
      INFO("weight " << weight << (blend ? ", with a blender and the hold" : ""));
      compare(device, spec, long_stroke(96, 2.5, "2B", blend), seed, st);
    }
  CHECK(st.cells == 4u * 96u * 96u);
  CHECK(double(st.near_height) < 0.02 * double(st.cells));
}
}  // namespace

TEST_CASE("device matches the reference on 240 seeded random batches", "[device][opencl]") {
  random_suite(opencl_device());
}

TEST_CASE("device matches the reference on long single strokes, damaged and undamaged, with a blender", "[device][opencl]") {
  long_strokes(opencl_device());
}

TEST_CASE("the host loop matches the reference on 240 seeded random batches", "[device][host]") {
  random_suite(plb::Device::open("host"));
}

TEST_CASE("the host loop matches the reference on long single strokes, damaged and undamaged, with a blender", "[device][host]") {
  long_strokes(plb::Device::open("host"));
}

TEST_CASE("a hold turned on at a later commit follows the relief of the heights as made", "[device][opencl]") {
  // The device makes its relief buffer only where the hold asks for it: a paper committed with
  // hold 0 and then with hold 1.5 (no new heights, so no reset) must get the relief at that commit,
  // and draw as a paper made with the hold does (the reference's tolerance of compare: 1e-2 lpu
  // plus 2e-4 relative, float against double).
  PaperSpec spec;
  spec.width = spec.height = 48;
  spec.weight = 0;  // undamaged: the heights as made are the heights on the device
  const plb::DabBatch batch = long_stroke(48, 2.5, "2B", false);
  auto dev = make_paper(opencl_device(), spec);
  CHECK(dev->effects().find("hold") == std::string::npos);
  dev->pending.set_float("hold", 1.5);
  dev->commit();
  CHECK(dev->effects().find("hold") != std::string::npos);
  dev->apply(batch);
  spec.hold = 1.5;
  auto ref = run_reference(spec, batch);
  auto G = field(*dev, PLB_FIELD_GRAPHITE);
  double worst = 0;
  size_t differ = 0;
  for (size_t c = 0; c < G.size(); ++c) {
    if (ref->near_flat[c] || ref->near_saturation[c]) continue;
    const double d = std::fabs(G[c] - ref->G[c]);
    worst = std::max(worst, d);
    differ += d > 1e-2 + 2e-4 * std::fabs(ref->G[c]);
  }
  INFO("largest |dG| " << worst);
  CHECK(differ == 0);
  // and the hold changes the drawing: the same strokes with hold 0 differ
  spec.hold = 0;
  auto flat_hold = run_reference(spec, batch);
  double moved = 0;
  for (size_t c = 0; c < G.size(); ++c) moved = std::max(moved, std::fabs(flat_hold->G[c] - ref->G[c]));
  CHECK(moved > 1.0);
}

TEST_CASE("the host loop and the kernel compute the same floats", "[device][host][opencl]") {
  // Both evaluate cl/model.cl in float with the same operations in the same order; they differ
  // only where one compiler contracts a multiply and an add into an FMA and the other does not
  // (PoCL, GCC's AVX2 body and its scalar tail each choose for themselves): measured, 3% of the
  // values differ, by at most 8e-7 relative. The bound, 1e-5, is ten roundings of a float.
  size_t cells = 0, differ = 0;
  double worst = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    Rng rng(seed);
    PaperSpec spec;
    spec.width = rng.integer(8, 40);
    spec.height = rng.integer(8, 40);
    spec.seed = int(seed);
    spec.weight = rng.uniform(0, 1);
    spec.hold = (seed % 2 == 0) ? 1.5 : 0.0;
    const plb::DabBatch batch = random_batch(rng, spec.width, spec.height, rng.integer(1, 250));
    auto a = make_paper(opencl_device(), spec), b = make_paper(plb::Device::open("host"), spec);
    a->apply(batch);
    b->apply(batch);
    for (PlbField f : {PLB_FIELD_HEIGHT, PLB_FIELD_GRAPHITE, PLB_FIELD_SATURATION}) {
      const auto x = field(*a, f), y = field(*b, f);
      for (size_t c = 0; c < x.size(); ++c) {
        cells++;
        differ += x[c] != y[c];
        worst = std::max(worst, double(std::fabs(x[c] - y[c])) / std::max(1.0, double(std::fabs(x[c]))));
      }
    }
  }
  std::printf("host loop vs kernel: %zu values, %zu differ, largest relative difference %.3g\n", cells, differ, worst);
  CHECK(worst <= 1e-5);
}
