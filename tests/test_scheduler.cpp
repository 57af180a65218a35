// The scheduler's promise, checked on random and adversarial batches: every dab that touches
// the paper runs exactly once; dabs whose grown boxes meet run in batch order; the lanes of one
// launch share no cell.
#include <catch2/catch.hpp>

#include "model/scheduler.h"
#include "support.h"

using namespace plbtest;

namespace {
bool meet(const plb::PreparedBatch& b, size_t i, size_t j) {
  return b.box(i, 0) < b.box(j, 2) && b.box(j, 0) < b.box(i, 2) && b.box(i, 1) < b.box(j, 3) &&
         b.box(j, 1) < b.box(i, 3);
}

void check_schedule(const plb::PreparedBatch& b, const plb::Schedule& s) {
  const size_t n = b.count;
  std::vector<int> launch_of(n, -1), lane_of(n, -1), pos(n, -1);
  for (size_t L = 0; L < s.launches.size(); ++L)
    for (int l = s.launches[L].first_lane; l < s.launches[L].first_lane + s.launches[L].lanes; ++l)
      for (int k = 0; k < s.count[size_t(l)]; ++k) {
        size_t d = size_t(s.order[size_t(s.start[size_t(l)] + k)]);
        REQUIRE(launch_of[d] == -1);  // exactly once
        launch_of[d] = int(L);
        lane_of[d] = l;
        pos[d] = k;
      }
  for (size_t d = 0; d < n; ++d) REQUIRE((launch_of[d] >= 0) == (b.area(d) > 0));
  for (size_t i = 0; i < n; ++i) {
    if (launch_of[i] < 0) continue;
    for (size_t j = i + 1; j < n; ++j) {
      if (launch_of[j] < 0 || !meet(b, i, j)) continue;
      INFO("dabs " << i << " and " << j);
      // i runs before j: in an earlier launch, or earlier in the same lane
      bool before = launch_of[i] < launch_of[j] ||
                    (launch_of[i] == launch_of[j] && lane_of[i] == lane_of[j] && pos[i] < pos[j]);
      REQUIRE(before);
    }
  }
}
}  // namespace

TEST_CASE("schedules keep order and independence on random batches", "[scheduler]") {
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    Rng rng(seed);
    int w = rng.integer(4, 200), h = rng.integer(4, 200);
    plb::DabBatch batch = random_batch(rng, w, h, rng.integer(1, 400));
    plb::PaperGeometry g{w, h, rng.uniform(60, 200), 0.98};
    auto pb = plb::prepare_batch(batch, g, 0.5, 0, batch.dabs.size());
    for (int seg : {1, 7, 32})
      for (int lanes : {1, 3, 64}) check_schedule(pb, plb::schedule_dabs(pb, seg, lanes));
  }
}

TEST_CASE("parallel strokes form a wavefront, a pile forms a chain", "[scheduler]") {
  auto pen = pencil_state("2B", "typical");
  plb::DabBatch strokes, pile;
  for (int s = 0; s < 20; ++s)
    for (int x = 8; x < 500; ++x) add_dab(strokes, pen, 0, float(x), 8.f + 3.f * float(s), 0.6f);
  for (int i = 0; i < 640; ++i) add_dab(pile, pen, 0, 50.f, 50.f, 0.6f);
  plb::PaperGeometry g{512, 128, 150, 0.98};
  auto ps = plb::prepare_batch(strokes, g, 0.3, 0, strokes.dabs.size());
  auto pp = plb::prepare_batch(pile, g, 0.3, 0, pile.dabs.size());
  auto s1 = plb::schedule_dabs(ps, 32, 8), s2 = plb::schedule_dabs(pp, 32, 8);
  check_schedule(ps, s1);
  check_schedule(pp, s2);
  // 20 strokes of 16 segments: a wavefront of about 2 levels a stroke, far fewer than the 320
  // segments one after another
  CHECK(s1.launches.size() < 80);
  CHECK(s1.max_lanes() >= 4);
  // 640 dabs on one spot: 20 segments, each waiting for the one before: a chain of one-lane
  // levels, joined into one lane of one launch that runs the 20 segments in order
  CHECK(s2.launches.size() == 1);
  CHECK(s2.max_lanes() == 1);
  REQUIRE(s2.count.size() == 1);
  CHECK(s2.count[0] == 640);
  int starts = 0;
  for (int32_t f : s2.segment_first) starts += f;
  CHECK(starts == 20);
}
