// Accuracy modes (docs/accuracy.md): every mode is deterministic, batched:1 is exact to the bit,
// and batched:K is a real approximation whose error does not shrink as K grows.
#include <catch2/catch.hpp>

#include <cstring>

#include "errors.h"
#include "markmaking.h"
#include "stroke_json.h"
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

TEST_CASE("batched:1 equals exact, bit for bit, in every field", "[accuracy]") {
  const plb::DabBatch b = hatching(96);
  for (PlbField f : {PLB_FIELD_INTENSITY, PLB_FIELD_HEIGHT, PLB_FIELD_GRAPHITE, PLB_FIELD_CLAY, PLB_FIELD_SATURATION}) {
    const auto e = run("exact", b, 96, f), k1 = run("batched:1", b, 96, f);
    CHECK(std::memcmp(e.data(), k1.data(), e.size() * 4) == 0);
  }
}

TEST_CASE("every mode is deterministic", "[accuracy]") {
  const plb::DabBatch b = hatching(96);
  for (const char* mode : {"exact", "batched:4", "batched:16", "batched:64"}) {
    INFO(mode);
    const auto x = run(mode, b, 96), y = run(mode, b, 96);
    CHECK(std::memcmp(x.data(), y.data(), x.size() * 4) == 0);
  }
}

TEST_CASE("batched:K is an approximation whose error does not shrink as K grows", "[accuracy]") {
  const plb::DabBatch b = hatching(96);
  const auto exact = run("exact", b, 96);
  double last = 0;
  for (int K : {2, 8, 32, 64}) {
    const auto r = run("batched:" + std::to_string(K), b, 96);
    const double err = mean_abs(r, exact);
    INFO("K = " << K << " mean |dI| = " << err);
    CHECK(err > 0);              // it is a real approximation
    CHECK(err >= last * 0.999);  // and does not get better with larger groups
    CHECK(err < 0.2);            // but stays a drawing of the same strokes
    for (float v : r) REQUIRE((v >= 0 && v <= 1));
    last = err;
  }
}

TEST_CASE("on paper that takes no damage, batched:K gathers to exactly the exact result", "[accuracy]") {
  // The grains of a group read the heights from before the group; without damage they never
  // change, and the ordered gather adds every cell's deposits in batch order: the same floats.
  const plb::DabBatch b = hatching(96);
  auto go = [&](const std::string& mode) {
    auto p = make_paper(opencl_device(), {96, 96, "rough", 2, 100, 0.0, 500, 2000, 0.98});
    p->pending.set_string("accuracy", mode);
    p->commit();
    p->apply(b);
    return field(*p, PLB_FIELD_GRAPHITE);
  };
  const auto exact = go("exact");
  for (const char* mode : {"batched:3", "batched:32", "batched:64"}) {
    INFO(mode);
    const auto r = go(mode);
    CHECK(std::memcmp(r.data(), exact.data(), r.size() * 4) == 0);
  }
}

TEST_CASE("accuracy modes are validated", "[accuracy]") {
  auto p = make_paper(opencl_device(), {16, 16, "flat", 1, 100, 0.3, 500, 2000, 0.98});
  for (const char* bad : {"batched", "batched:0", "batched:65", "batched:x", "fast", "batched:-1"}) {
    p->pending.set_string("accuracy", bad);
    try {
      p->commit();
      FAIL("accepted " << bad);
    } catch (const plb::Error& e) {
      CHECK(e.code() == PLB_ERROR_OUT_OF_RANGE);
    }
  }
  p->pending.set_string("accuracy", "batched:8");
  CHECK_NOTHROW(p->commit());
}
