// The OpenCL kernels against the double-precision host reference on seeded random batches.
//
// Tolerances (float device against double reference, same prepared dabs, same float heights):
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

void compare_case(uint64_t seed, Stats& st) {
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
  const int ndabs = rng.integer(1, 250);
  plb::DabBatch batch = random_batch(rng, spec.width, spec.height, ndabs);

  auto dev = make_paper(opencl_device(), spec);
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
}  // namespace

TEST_CASE("device matches the reference on 240 seeded random batches", "[device]") {
  Stats st;
  for (uint64_t seed = 1; seed <= 240; ++seed) compare_case(seed, st);
  std::printf("device vs reference: %zu cells, max |dh| %.3g, max lead rel %.3g, max |dI| %.3g, "
              "near saturation %zu, near flat %zu\n",
              st.cells, st.max_h, st.max_lead_rel, st.max_i, st.near_sat, st.near_height);
  CHECK(double(st.near_height) < 0.02 * double(st.cells));
}
