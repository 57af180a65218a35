// The C API from many threads at once (issue 23): eight threads drawing on separate papers of one
// device, then eight threads on eight devices, each thread's drawing the same bytes as the same
// drawing made alone, and the errors of each thread its own. .ci/tsan runs this program under
// ThreadSanitizer (the reference device; a data race fails the run).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "plumbago/plumbago.h"

namespace {

const char* device_config() {
  const char* e = std::getenv("PLB_TEST_DEVICE");
  return e && *e ? e : "reference";
}

// A drawing of one thread: a paper, a pencil, a stroke and a mark, its intensity read back (and
// one error made and read on purpose, which must be this thread's own).
std::vector<uint8_t> draw(PlbDevice dev, int k, std::string* problem) {
  std::vector<uint8_t> out(48 * 48, 0);
  PlbPaper paper = plbNewPaper(dev, 48, 48);
  PlbPencil pencil = plbNewPencil(dev);
  PlbBatch batch = plbNewBatch(dev);
  if (!paper || !pencil || !batch) {
    *problem += "; an object could not be made";
  } else {
    plbSetPencilString(pencil, "grade", k % 2 ? "2B" : "HB");
    plbCommitPaper(paper);
    plbCommitPencil(pencil);
    const std::string stroke = R"({"points": [[4, 8], [44, 40]], "character": {"pressure": 0.7}, "seed": )" + std::to_string(k) + "}";
    if (plbBatchAddStrokeJSON(batch, pencil, stroke.c_str()) != PLB_ERROR_NONE) *problem += "; the stroke was refused";
    for (int i = 0; i < 200; ++i) plbBatchAddDab(batch, pencil, 4.f + 0.2f * float(i), 30.f, 0.5f, 0.f, 0.f);
    if (plbApplyBatch(paper, batch) != PLB_ERROR_NONE) *problem += "; the batch was not applied";
    if (plbReadPaperIntensity8(paper, out.data(), out.size()) != PLB_ERROR_NONE) *problem += "; no read-back";
    // an error of this thread: read back here, never seen by another thread
    if (plbSetPencilFloat(pencil, "no-such-parameter", 1.f) != PLB_ERROR_UNKNOWN_PARAMETER) *problem += "; no error";
    const char* msg = nullptr;
    if (plbGetDeviceError(dev, &msg) != PLB_ERROR_UNKNOWN_PARAMETER || !std::strstr(msg, "no-such-parameter"))
      *problem += "; the thread's own error was not its own";
    if (plbGetDeviceError(dev, nullptr) != PLB_ERROR_NONE) *problem += "; an error left over";
  }
  plbReleaseBatch(batch);
  plbReleasePencil(pencil);
  plbReleasePaper(paper);
  return out;
}

}  // namespace

TEST_CASE("eight threads on one device and separate papers draw what each draws alone", "[threads]") {
  PlbDevice dev = plbNewDevice(device_config());
  REQUIRE(dev);
  std::vector<std::vector<uint8_t>> alone(8), together(8);
  std::vector<std::string> problems(8);
  for (int k = 0; k < 8; ++k) alone[size_t(k)] = draw(dev, k, &problems[size_t(k)]);
  std::vector<std::thread> pool;
  for (int k = 0; k < 8; ++k)
    pool.emplace_back([&, k] { together[size_t(k)] = draw(dev, k, &problems[size_t(k)]); });
  for (auto& t : pool) t.join();
  for (int k = 0; k < 8; ++k) {
    INFO("thread " << k << ": " << problems[size_t(k)]);
    CHECK(problems[size_t(k)].empty());
    CHECK(together[size_t(k)] == alone[size_t(k)]);
  }
  CHECK(alone[0] != alone[1]);  // the threads' drawings differ (grades and seeds), so the check can fail
  plbReleaseDevice(dev);
}

TEST_CASE("eight threads on eight devices, made and released on their threads", "[threads]") {
  std::vector<std::vector<uint8_t>> together(8);
  std::vector<std::string> problems(8);
  std::vector<std::thread> pool;
  for (int k = 0; k < 8; ++k)
    pool.emplace_back([&, k] {
      for (int round = 0; round < 3; ++round) {
        PlbDevice dev = plbNewDevice(device_config());
        if (!dev) {
          problems[size_t(k)] = "no device";
          return;
        }
        together[size_t(k)] = draw(dev, k, &problems[size_t(k)]);
        plbReleaseDevice(dev);
      }
    });
  for (auto& t : pool) t.join();
  PlbDevice dev = plbNewDevice(device_config());
  REQUIRE(dev);
  for (int k = 0; k < 8; ++k) {
    INFO("thread " << k << ": " << problems[size_t(k)]);
    CHECK(problems[size_t(k)].empty());
    std::string p;
    CHECK(together[size_t(k)] == draw(dev, k, &p));
  }
  plbReleaseDevice(dev);
}
