// C API misuse and error discipline, through the shared library's public header only.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <thread>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "plumbago/plumbago.h"
#include "plumbago/plumbago.hpp"
#include "../examples/still_life.h"

namespace {
// Returns and clears the pending error, checking it is `want`.
PlbError take(PlbDevice dev) { return plbGetDeviceError(dev, nullptr); }

struct Fixture {
  PlbDevice dev = plbNewDevice(std::getenv("PLB_TEST_DEVICE") ? std::getenv("PLB_TEST_DEVICE") : "opencl");
  ~Fixture() { plbReleaseDevice(dev); }
};

PlbPaper committed_paper(PlbDevice dev, int w = 16, int h = 16) {
  PlbPaper p = plbNewPaper(dev, w, h);
  REQUIRE(p);
  REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
  return p;
}
}  // namespace

TEST_CASE("version query", "[capi]") {
  CHECK(plbGetVersion() == PLB_VERSION);
  CHECK(std::string(plbGetVersionString()) == PLB_VERSION_STRING);
}

TEST_CASE("NULL handles give PLB_ERROR_INVALID_HANDLE", "[capi]") {
  take(nullptr);
  CHECK(plbNewPencil(nullptr) == nullptr);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbNewPaper(nullptr, 4, 4) == nullptr);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbSetPencilFloat(nullptr, "c", 1.f) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbCommitPaper(nullptr) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbApplyBatch(nullptr, nullptr) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbGetBatchSize(nullptr) == 0);
  CHECK(std::isnan(plbGetPaperFloat(nullptr, "dpi")));
  plbReleasePaper(nullptr);  // no crash
  plbRetainDevice(nullptr);
  const char* msg = nullptr;
  CHECK(plbGetDeviceError(nullptr, &msg) == PLB_ERROR_INVALID_HANDLE);
  CHECK(std::string(msg).find("NULL") != std::string::npos);
  CHECK(take(nullptr) == PLB_ERROR_NONE);  // queried errors are cleared
}

TEST_CASE("wrong-type and released handles are caught", "[capi]") {
  Fixture f;
  REQUIRE(f.dev);
  PlbPaper paper = committed_paper(f.dev);
  PlbPencil pencil = plbNewPencil(f.dev);
  // a paper passed as a pencil
  CHECK(plbSetPencilFloat(reinterpret_cast<PlbPencil>(paper), "c", 0.5f) == PLB_ERROR_INVALID_HANDLE);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  // a pointer that was never a handle
  int junk = 0;
  CHECK(plbCommitPaper(reinterpret_cast<PlbPaper>(&junk)) == PLB_ERROR_INVALID_HANDLE);
  take(nullptr);
  plbReleasePencil(pencil);
  CHECK(plbCommitPencil(pencil) == PLB_ERROR_INVALID_HANDLE);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  plbReleasePencil(pencil);  // a second release is an error, not a double free
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  plbReleasePaper(paper);
}

TEST_CASE("release order never matters", "[capi]") {
  PlbDevice dev = plbNewDevice("reference");
  PlbPaper paper = committed_paper(dev, 8, 8);
  PlbPencil pencil = plbNewPencil(dev);
  PlbBatch batch = plbNewBatch(dev);
  plbReleaseDevice(dev);  // objects keep their device alive
  CHECK(plbBatchAddDab(batch, pencil, 4, 4, 1.f, 0, 0) == PLB_ERROR_NONE);
  CHECK(plbApplyBatch(paper, batch) == PLB_ERROR_NONE);
  std::vector<float> I(64);
  CHECK(plbReadPaperField(paper, PLB_FIELD_INTENSITY, I.data(), I.size()) == PLB_ERROR_NONE);
  CHECK(I[4 * 8 + 4] < 1.f);
  plbReleasePaper(paper);
  plbReleasePencil(pencil);
  plbReleaseBatch(batch);
}

TEST_CASE("a released handle stays invalid when its memory is reused (issue 12)", "[capi]") {
  Fixture f;
  // before: a new pencil often took the released one's address, and the stale handle then
  // silently changed the new pencil (1000 of 1000 cycles in Release)
  int caught = 0;
  for (int i = 0; i < 200; ++i) {
    PlbPencil old = plbNewPencil(f.dev);
    plbReleasePencil(old);
    PlbPencil fresh = plbNewPencil(f.dev);
    if (plbSetPencilFloat(old, "c", 0.25f) == PLB_ERROR_INVALID_HANDLE) ++caught;
    take(nullptr);
    CHECK(plbGetPencilFloat(fresh, "c") != 0.25f);  // the new pencil is untouched
    plbReleasePencil(fresh);
  }
  CHECK(caught == 200);
}

TEST_CASE("a thread's unread error stays with its device, never a new device at the same address (issue 23)", "[capi]") {
  // before: the slots were keyed by the device's address, so a device made where a released one
  // had been was handed the other thread's unread error for it
  int inherited = 0;
  for (int i = 0; i < 50; ++i) {
    PlbDevice old = plbNewDevice("reference");
    PlbPencil pencil = plbNewPencil(old);
    std::promise<void> recorded, renewed;
    std::future<void> renewed_f = renewed.get_future();
    PlbError seen = PLB_ERROR_NONE;
    PlbDevice fresh = nullptr;
    std::thread worker([&] {
      plbSetPencilFloat(pencil, "no-such-parameter", 1.f);  // an error for `old`, left unread here
      recorded.set_value();
      renewed_f.wait();
      seen = plbGetDeviceError(fresh, nullptr);
    });
    recorded.get_future().wait();
    plbReleasePencil(pencil);
    plbReleaseDevice(old);
    fresh = plbNewDevice("reference");
    renewed.set_value();
    worker.join();
    if (seen != PLB_ERROR_NONE) ++inherited;
    plbReleaseDevice(fresh);
  }
  CHECK(inherited == 0);
}

TEST_CASE("a device released twice while a pencil keeps it alive: the second is an error (issue 12)", "[capi]") {
  PlbDevice dev = plbNewDevice("reference");
  PlbPencil pencil = plbNewPencil(dev);
  plbReleaseDevice(dev);
  take(nullptr);
  plbReleaseDevice(dev);  // before: accepted, and the pencil's release then wrote freed memory
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbCommitPencil(pencil) == PLB_ERROR_NONE);  // the pencil still has its device
  plbReleasePencil(pencil);
  CHECK(take(nullptr) == PLB_ERROR_NONE);
}

TEST_CASE("an error callback may call the API, also for a wrong-type handle (issue 12)", "[capi]") {
  Fixture f;
  PlbPaper paper = committed_paper(f.dev);
  struct Seen {
    int calls = 0;
  } seen;
  // before: the wrong-type error ran the callback under the registry lock, so a callback that
  // calls the API deadlocked
  plbSetDeviceErrorFunction(  // NULL: the device-less errors, such as bad handles
      nullptr,
      [](void* user, PlbError, const char*) {
        auto* s = static_cast<Seen*>(user);
        if (s->calls++ == 0) plbReleasePencil(nullptr);  // back into the API
      },
      &seen);
  CHECK(plbSetPencilFloat(reinterpret_cast<PlbPencil>(paper), "c", 0.5f) == PLB_ERROR_INVALID_HANDLE);
  plbSetDeviceErrorFunction(nullptr, nullptr, nullptr);
  CHECK(seen.calls == 2);  // the wrong type, then the NULL release from inside the callback
  take(nullptr);
  plbReleasePaper(paper);
}

TEST_CASE("default options into NULL are an error (issue 12)", "[capi]") {
  take(nullptr);
  plbDefaultRenderOptions(nullptr);  // before: no error recorded
  CHECK(take(nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  plbDefaultSmudgeOptions(nullptr);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("image drawing refuses a pencil of another device (issue 12)", "[capi]") {
  PlbDevice a = plbNewDevice("reference"), b = plbNewDevice("reference");
  PlbPaper paper = committed_paper(a, 8, 8);
  PlbPencil other = plbNewPencil(b);
  REQUIRE(plbCommitPencil(other) == PLB_ERROR_NONE);
  const std::vector<float> img(64, 0.5f);
  // before: accepted (plbBatchAddDab refused it)
  CHECK(plbDrawImageTone(paper, other, img.data(), img.size(), 1.f) == PLB_ERROR_INVALID_OPERATION);
  CHECK(plbRubPaper(paper, other, 0.5f) == PLB_ERROR_INVALID_OPERATION);
  PlbPencil own = plbNewPencil(a);
  REQUIRE(plbCommitPencil(own) == PLB_ERROR_NONE);
  CHECK(plbDrawImageTone(paper, own, img.data(), img.size(), 1.f) == PLB_ERROR_NONE);
  take(a);
  plbReleasePencil(own);
  plbReleasePencil(other);
  plbReleasePaper(paper);
  plbReleaseDevice(b);
  plbReleaseDevice(a);
}

namespace {
uint32_t crc32_of(const unsigned char* p, size_t n) {
  uint32_t c = 0xffffffffu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}
}  // namespace

TEST_CASE("an image's size is read from its header, without decoding it (issue 12)", "[capi][image]") {
  // a 69-byte PNG whose header claims 16384 x 16384 grey pixels and holds none: before, asking
  // its size decoded it (1.2 GB) before the CLI's --max-megapixels could refuse it
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  const unsigned char ihdr[] = {'I', 'H', 'D', 'R', 0, 0, 0x40, 0, 0, 0, 0x40, 0, 8, 0, 0, 0, 0};
  png.insert(png.end(), {0, 0, 0, 13});
  png.insert(png.end(), ihdr, ihdr + sizeof ihdr);
  const uint32_t crc = crc32_of(ihdr, sizeof ihdr);
  png.insert(png.end(), {uint8_t(crc >> 24), uint8_t(crc >> 16), uint8_t(crc >> 8), uint8_t(crc)});
  for (const char* name : {"IDAT", "IEND"}) {  // an empty data chunk, then the end
    const unsigned char* tag = reinterpret_cast<const unsigned char*>(name);
    png.insert(png.end(), {0, 0, 0, 0});
    png.insert(png.end(), tag, tag + 4);
    const uint32_t c = crc32_of(tag, 4);
    png.insert(png.end(), {uint8_t(c >> 24), uint8_t(c >> 16), uint8_t(c >> 8), uint8_t(c)});
  }
  std::FILE* f = std::fopen("claims_huge.png", "wb");
  REQUIRE(f);
  std::fwrite(png.data(), 1, png.size(), f);
  std::fclose(f);
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  int w = 0, h = 0;
  CHECK(plbReadImageLuminance("claims_huge.png", &w, &h, nullptr, 0) == PLB_ERROR_NONE);
  getrusage(RUSAGE_SELF, &after);
  CHECK((w == 16384 && h == 16384));
  CHECK(after.ru_maxrss - before.ru_maxrss < 100 * 1024);  // KiB: nothing near the 1 GiB decode
  std::vector<float> px(4);
  CHECK(plbReadImageLuminance("claims_huge.png", &w, &h, px.data(), px.size()) != PLB_ERROR_NONE);  // no pixels
  take(nullptr);
}

TEST_CASE("parameters: unknown names, wrong types, out-of-range values", "[capi]") {
  Fixture f;
  PlbPencil p = plbNewPencil(f.dev);
  PlbPaper paper = plbNewPaper(f.dev, 8, 8);
  CHECK(plbSetPencilFloat(p, "no_such_thing", 1.f) == PLB_ERROR_UNKNOWN_PARAMETER);
  CHECK(take(f.dev) == PLB_ERROR_UNKNOWN_PARAMETER);
  CHECK(plbSetPencilFloat(p, "grade", 1.f) == PLB_ERROR_WRONG_TYPE);
  CHECK(plbSetPencilString(p, "point_size", "big") == PLB_ERROR_WRONG_TYPE);
  CHECK(plbSetPencilFloat(p, "point_size", -1.f) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPencilFloat(p, "c", NAN) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPencilFloat(p, "c", INFINITY) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPencilString(p, "grade", "10B") == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPencilString(p, "tip", "round") == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPencilString(p, "grade", nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSetPencilFloat(p, nullptr, 1.f) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSetPaperFloat(paper, "Fv", 500.f) == PLB_ERROR_OUT_OF_RANGE);  // [1000, 3000]
  CHECK(plbSetPaperFloat(paper, "weight", 1.5f) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPaperString(paper, "texture", "glossy") == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPaperFloat(paper, "seed", 1.5f) == PLB_ERROR_WRONG_TYPE);
  // the first error is the one kept until queried
  take(f.dev);
  plbSetPencilFloat(p, "nope", 1.f);
  plbSetPencilFloat(p, "c", -3.f);
  CHECK(take(f.dev) == PLB_ERROR_UNKNOWN_PARAMETER);
  CHECK(take(f.dev) == PLB_ERROR_NONE);
  // a rejected setter leaves the committed value alone; a valid one applies at commit
  CHECK(plbSetPencilFloat(p, "point_size", 2.f) == PLB_ERROR_NONE);
  CHECK(plbGetPencilFloat(p, "point_size") == 1.f);
  CHECK(plbCommitPencil(p) == PLB_ERROR_NONE);
  CHECK(plbGetPencilFloat(p, "point_size") == 2.f);
  // commit-time checks: per-vertex coefficients must match the vertex count
  const float civ[3] = {0.1f, 0.2f, 0.3f};
  CHECK(plbSetPencilFloats(p, "ci_vertices", civ, 3) == PLB_ERROR_NONE);
  CHECK(plbCommitPencil(p) == PLB_ERROR_INVALID_OPERATION);
  const float tri[6] = {-0.3f, -0.3f, 0.3f, -0.3f, 0.f, 0.3f};
  CHECK(plbSetPencilFloats(p, "tip_polygon", tri, 6) == PLB_ERROR_NONE);
  CHECK(plbCommitPencil(p) == PLB_ERROR_NONE);
  const float outside[2] = {2.f, 2.f};
  CHECK(plbSetPencilFloats(p, "c_location", outside, 2) == PLB_ERROR_NONE);
  CHECK(plbCommitPencil(p) == PLB_ERROR_OUT_OF_RANGE);
  take(f.dev);
  plbReleasePencil(p);
  plbReleasePaper(paper);
}

TEST_CASE("papers: bad sizes, too large for the device, not committed", "[capi][opencl]") {
  Fixture f;
  CHECK(plbNewPaper(f.dev, 0, 10) == nullptr);
  CHECK(take(f.dev) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbNewPaper(f.dev, 10, -1) == nullptr);
  CHECK(take(f.dev) == PLB_ERROR_OUT_OF_RANGE);
  for (const char* config : {"opencl", "reference"}) {
    PlbDevice dev = plbNewDevice(config);
    PlbPaper huge = plbNewPaper(dev, 1 << 20, 1 << 20);  // 2^40 cells
    REQUIRE(huge);
    const char* msg = nullptr;
    CHECK(plbCommitPaper(huge) == PLB_ERROR_OUT_OF_MEMORY);
    CHECK(plbGetDeviceError(dev, &msg) == PLB_ERROR_OUT_OF_MEMORY);
    CHECK(std::string(msg).find("MiB") != std::string::npos);
    plbReleasePaper(huge);
    plbReleaseDevice(dev);
  }
  PlbPaper p = plbNewPaper(f.dev, 8, 8);
  PlbBatch b = plbNewBatch(f.dev);
  std::vector<float> out(64);
  CHECK(plbApplyBatch(p, b) == PLB_ERROR_INVALID_OPERATION);
  CHECK(plbReadPaperField(p, PLB_FIELD_GRAPHITE, out.data(), 64) == PLB_ERROR_INVALID_OPERATION);
  CHECK(plbCommitPaper(p) == PLB_ERROR_NONE);
  CHECK(plbReadPaperField(p, PLB_FIELD_GRAPHITE, out.data(), 63) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbReadPaperField(p, PLB_FIELD_GRAPHITE, nullptr, 64) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbReadPaperField(p, PlbField(42), out.data(), 64) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbSetPaperString(p, "texture", "image") == PLB_ERROR_NONE);
  CHECK(plbCommitPaper(p) == PLB_ERROR_INVALID_OPERATION);  // image without height_image
  CHECK(plbSetPaperString(p, "height_image", "/no/such/file.png") == PLB_ERROR_NONE);
  CHECK(plbCommitPaper(p) == PLB_ERROR_IO);
  take(f.dev);
  plbReleaseBatch(b);
  plbReleasePaper(p);
}

TEST_CASE("bad dabs are rejected whole and leave the paper unchanged", "[capi]") {
  Fixture f;
  PlbPaper paper = committed_paper(f.dev);
  PlbPencil pen = plbNewPencil(f.dev);
  PlbBatch b = plbNewBatch(f.dev);
  const float recs[10] = {8, 8, 0.5f, 0, 0, 8, NAN, 0.5f, 0, 0};
  CHECK(plbBatchAddDabs(b, pen, recs, 2, 5) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbGetBatchSize(b) == 0);
  CHECK(plbBatchAddDab(b, pen, 8, 8, INFINITY, 0, 0) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbBatchAddDabs(b, pen, recs, 1, 4) == PLB_ERROR_INVALID_ARGUMENT);  // stride < 5
  CHECK(plbBatchAddDabs(b, pen, nullptr, 3, 5) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbApplyBatch(paper, b) == PLB_ERROR_NONE);
  std::vector<float> G(256);
  plbReadPaperField(paper, PLB_FIELD_GRAPHITE, G.data(), G.size());
  for (float g : G) CHECK(g == 0.f);
  take(f.dev);
  // objects of different devices do not mix
  PlbDevice other = plbNewDevice("reference");
  PlbBatch ob = plbNewBatch(other);
  CHECK(plbBatchAddDab(ob, pen, 1, 1, 0.5f, 0, 0) == PLB_ERROR_INVALID_OPERATION);
  plbReleaseBatch(ob);
  plbReleaseDevice(other);
  plbReleaseBatch(b);
  plbReleasePencil(pen);
  plbReleasePaper(paper);
}

TEST_CASE("device configs", "[capi][opencl]") {
  take(nullptr);
  CHECK(plbNewDevice("opencl:platform=99,device=0") == nullptr);
  CHECK(take(nullptr) == PLB_ERROR_NO_DEVICE);
  CHECK(plbNewDevice("opencl:gpu") == nullptr);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbNewDevice("no device is called this") == nullptr);
  CHECK(take(nullptr) == PLB_ERROR_NO_DEVICE);
  PlbDevice r = plbNewDevice("reference");
  CHECK(std::string(plbGetDeviceString(r, "kind")) == "reference");
  CHECK(plbGetDeviceString(r, "colour") == nullptr);
  CHECK(take(r) == PLB_ERROR_UNKNOWN_PARAMETER);
  plbReleaseDevice(r);
  PlbDevice c = plbNewDevice("opencl:platform=0,device=0");
  REQUIRE(c);
  CHECK(std::string(plbGetDeviceString(c, "kind")) == "opencl");
  CHECK(plbGetDeviceInt(c, "compute_units") >= 1);
  plbReleaseDevice(c);
  CHECK(plbGetDeviceCount() >= 2);  // the reference and PoCL's CPU device
  CHECK(std::string(plbGetDeviceConfig(0)) == "reference");
  CHECK(plbGetDeviceConfig(-1) == nullptr);
  take(nullptr);
}

TEST_CASE("the error callback sees every error", "[capi]") {
  Fixture f;
  struct Seen {
    int calls = 0;
    PlbError last = PLB_ERROR_NONE;
  } seen;
  plbSetDeviceErrorFunction(
      f.dev,
      [](void* user, PlbError code, const char* message) {
        auto* s = static_cast<Seen*>(user);
        s->calls++;
        s->last = code;
        CHECK(message != nullptr);
      },
      &seen);
  PlbPencil p = plbNewPencil(f.dev);
  plbSetPencilFloat(p, "c", 7.f);
  plbSetPencilFloat(p, "zzz", 1.f);
  CHECK(seen.calls == 2);
  CHECK(seen.last == PLB_ERROR_UNKNOWN_PARAMETER);
  plbSetDeviceErrorFunction(f.dev, nullptr, nullptr);
  take(f.dev);
  plbReleasePencil(p);
}

TEST_CASE("saving: formats, unknown extensions, unwritable paths", "[capi]") {
  Fixture f;
  PlbPaper p = committed_paper(f.dev);
  CHECK(plbSavePaperImage(p, "sheet.bmpx") == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSavePaperImage(p, "no_extension") == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSavePaperImage(p, "/no/such/dir/out.png") == PLB_ERROR_IO);
  CHECK(plbSavePaperImage(p, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  const float px[4] = {0.f, 0.25f, 0.5f, 1.f};
  CHECK(plbWriteGreyImage("grey.tif", 2, 2, px) == PLB_ERROR_NONE);
  CHECK(plbWriteGreyImage("grey.xyz", 2, 2, px) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteGreyImage("/no/such/dir/grey.png", 2, 2, px) == PLB_ERROR_IO);
  CHECK(plbWriteGreyImage("grey.png", 0, 2, px) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteGreyImage("grey.png", 2, 2, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  int w = 0, h = 0;
  CHECK(plbReadImageLuminance("grey.tif", &w, &h, nullptr, 0) == PLB_ERROR_NONE);
  CHECK(w == 2);
  take(nullptr);
  take(f.dev);
  plbReleasePaper(p);
}

TEST_CASE("saving to what cannot take the file is an error, and leaves nothing behind (issue 12)", "[capi]") {
  namespace fs = std::filesystem;
  const float px[4] = {0.f, 0.25f, 0.5f, 1.f};
  const fs::path dir = fs::absolute("save_checks");
  fs::remove_all(dir);
  fs::create_directories(dir);
  // before: a .png written to a full device returned success and left an empty file
  fs::create_symlink("/dev/full", dir / "full.png");
  CHECK(plbWriteGreyImage((dir / "full.png").string().c_str(), 2, 2, px) == PLB_ERROR_IO);
  const char* msg = nullptr;
  CHECK(plbGetDeviceError(nullptr, &msg) == PLB_ERROR_IO);
  CHECK(std::string(msg).find("not a regular file") != std::string::npos);
  // a good write replaces the file whole and leaves no temporary beside it
  CHECK(plbWriteGreyImage((dir / "good.png").string().c_str(), 2, 2, px) == PLB_ERROR_NONE);
  CHECK(plbWriteGreyImage((dir / "good.png").string().c_str(), 2, 2, px) == PLB_ERROR_NONE);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename() != "full.png";
  CHECK(files == 1);
  int w = 0, h = 0;
  CHECK(plbReadImageLuminance((dir / "good.png").string().c_str(), &w, &h, nullptr, 0) == PLB_ERROR_NONE);
  CHECK((w == 2 && h == 2));
  fs::remove_all(dir);
}

TEST_CASE("the C++ wrapper throws the C error code", "[capi]") {
  plumbago::Device dev("reference");
  plumbago::Pencil pen(dev);
  try {
    pen.set("grade", "12B");
    FAIL("no throw");
  } catch (const plumbago::ApiError& e) {
    CHECK(e.code() == plumbago::ErrorCode::OutOfRange);
  }
  plumbago::Paper paper(dev, 16, 16);
  paper.set("texture", "smooth").commit();
  plumbago::Batch b(dev);
  b.add_dab(pen.set("grade", "4B").commit(), 8, 8, 0.9f);
  plumbago::Paper copy = paper;  // copies retain the same paper
  copy.apply(b);
  auto I = paper.read(plumbago::Field::Intensity);
  CHECK(I[8 * 16 + 8] < 0.99f);
  plumbago::Pencil stump(dev);
  stump.set("tool", "stump").set("width_mm", 2.f).commit();
  plumbago::Batch sb(dev);
  for (int i = 0; i < 20; ++i) sb.add_dab(stump, 6.f + float(i) * 0.2f, 8, 0.8f);
  paper.apply(sb);
  int side = 0;
  auto buf = paper.tool_buffer(stump, plumbago::Field::Graphite, &side);
  CHECK(side > 0);
  double carried = 0;
  for (float v : buf) carried += v;
  CHECK(carried > 0);
}

TEST_CASE("8- and 16-bit read-back are the rounded float intensity", "[capi]") {
  Fixture f;
  PlbPaper p = committed_paper(f.dev);
  PlbPencil pen = plbNewPencil(f.dev);
  plbSetPencilString(pen, "grade", "8B");
  plbSetPencilString(pen, "tip", "broad");
  REQUIRE(plbCommitPencil(pen) == PLB_ERROR_NONE);
  PlbBatch b = plbNewBatch(f.dev);
  for (int i = 0; i < 5; ++i) plbBatchAddDab(b, pen, 8, 8, 1.f, 0, float(i * 30));
  REQUIRE(plbApplyBatch(p, b) == PLB_ERROR_NONE);
  std::vector<float> I(256);
  std::vector<uint8_t> I8(256);
  std::vector<uint16_t> I16(256);
  REQUIRE(plbReadPaperField(p, PLB_FIELD_INTENSITY, I.data(), 256) == PLB_ERROR_NONE);
  REQUIRE(plbReadPaperIntensity8(p, I8.data(), 256) == PLB_ERROR_NONE);
  REQUIRE(plbReadPaperIntensity16(p, I16.data(), 256) == PLB_ERROR_NONE);
  bool dark = false;
  for (size_t i = 0; i < 256; ++i) {
    CHECK(I8[i] == uint8_t(std::lround(I[i] * 255.f)));
    CHECK(I16[i] == uint16_t(std::lround(I[i] * 65535.f)));
    dark |= I8[i] < 230;
  }
  CHECK(dark);
  CHECK(plbReadPaperIntensity8(p, I8.data(), 255) == PLB_ERROR_INVALID_ARGUMENT);
  take(f.dev);
  plbReleaseBatch(b);
  plbReleasePencil(pen);
  plbReleasePaper(p);
}

namespace {
// The first stage on a paper whose heights are (1 - a) i + a tooth, as `plumbago image` does.
std::vector<float> tone_of(PlbDevice dev, const std::vector<float>& img, int w, int h, float a, int passes,
                           float pa = 0.7f) {
  PlbPaper p = plbNewPaper(dev, w, h);
  plbSetPaperString(p, "texture", a > 0 ? "semi-rough" : "flat");
  REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
  std::vector<float> hgt(img.size());
  REQUIRE(plbReadPaperField(p, PLB_FIELD_HEIGHT, hgt.data(), hgt.size()) == PLB_ERROR_NONE);
  for (size_t i = 0; i < hgt.size(); ++i) hgt[i] = (1 - a) * img[i] + a * hgt[i];
  REQUIRE(plbSetPaperHeights(p, hgt.data(), hgt.size()) == PLB_ERROR_NONE);
  PlbPencil pen = plbNewPencil(dev);
  plbSetPencilString(pen, "grade", "2B");
  plbCommitPencil(pen);
  for (int k = 0; k < passes; ++k)
    REQUIRE(plbDrawImageTone(p, pen, img.data(), img.size(), pa) == PLB_ERROR_NONE);
  std::vector<float> I(img.size());
  plbReadPaperField(p, PLB_FIELD_INTENSITY, I.data(), I.size());
  plbReleasePencil(pen);
  plbReleasePaper(p);
  return I;
}
}  // namespace

TEST_CASE("image pipeline: a constant grey gives a uniform tone", "[image]") {
  Fixture f;
  const int w = 64, h = 64;
  std::vector<float> grey(size_t(w) * h, 0.4f);
  // h = i exactly (the thesis's reading): flat paper, every interior cell takes the same lead
  auto I0 = tone_of(f.dev, grey, w, h, 0.f, 1);
  for (int y = 2; y < h - 2; ++y)
    for (int x = 2; x < w - 2; ++x) REQUIRE(I0[size_t(y) * w + x] == Approx(I0[size_t(2) * w + 2]).margin(1e-6));
  CHECK(I0[size_t(32) * w + 32] < 1.f);
  // with the paper's tooth: uniform in the mean; 16x16 block means agree within 0.045 (the
  // tooth's own variation averages down over 256 cells, but since issue 22 it comes in clusters
  // of 4-16 cells, of which a block holds only a few: the blocks spread 0.03, 0.02 before)
  auto I = tone_of(f.dev, grey, w, h, 0.7f, 3);
  std::vector<double> blocks;
  for (int by = 0; by < 4; ++by)
    for (int bx = 0; bx < 4; ++bx) {
      double m = 0;
      for (int y = by * 16; y < by * 16 + 16; ++y)
        for (int x = bx * 16; x < bx * 16 + 16; ++x) m += I[size_t(y) * w + x];
      blocks.push_back(m / 256);
    }
  const double lo = *std::min_element(blocks.begin(), blocks.end());
  const double hi = *std::max_element(blocks.begin(), blocks.end());
  CHECK(hi - lo < 0.045);
  CHECK(lo < 0.97);  // and it is a visible tone
}

TEST_CASE("image pipeline: a black-to-white ramp gives a monotone tone", "[image]") {
  Fixture f;
  const int w = 128, h = 32;
  std::vector<float> ramp(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ramp[size_t(y) * w + x] = float(x) / float(w - 1);
  // the defaults of `plumbago image`: tooth 0.7, extra pressure 0.7 (docs/model.md explains why
  // full pressure flattens the darkest tones)
  auto I = tone_of(f.dev, ramp, w, h, 0.7f, 3);
  // mean intensity of 16-column bins rises from the black end to the white end
  std::vector<double> bins;
  for (int b = 0; b < 8; ++b) {
    double m = 0;
    for (int y = 0; y < h; ++y)
      for (int x = b * 16; x < b * 16 + 16; ++x) m += I[size_t(y) * w + x];
    bins.push_back(m / (16.0 * h));
  }
  // rising, within 0.01: the darkest bins are flat (the lead near its capacity), where the
  // tooth's clusters (issue 22) leave 512-cell means a few thousandths apart (0.004 measured)
  for (size_t b = 1; b < bins.size(); ++b) CHECK(bins[b] >= bins[b - 1] - 0.01);
  CHECK(bins.back() - bins.front() > 0.1);  // a real ramp, not a flat tone
}

TEST_CASE("image pipeline: 1x1, truncated and empty images are clear errors", "[image]") {
  Fixture f;
  PlbPaper one = plbNewPaper(f.dev, 1, 1);
  plbCommitPaper(one);
  PlbPencil pen = plbNewPencil(f.dev);
  const float px = 0.5f;
  CHECK(plbDrawImageTone(one, pen, &px, 1, 1.f) == PLB_ERROR_INVALID_ARGUMENT);
  const char* msg = nullptr;
  CHECK(plbGetDeviceError(f.dev, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(msg).find("2x2") != std::string::npos);
  const float bad = 1.5f;
  PlbPaper two = plbNewPaper(f.dev, 2, 2);
  plbCommitPaper(two);
  const float img[4] = {0.1f, 0.2f, bad, 0.4f};
  CHECK(plbDrawImageTone(two, pen, img, 4, 1.f) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbDrawImageTone(two, pen, img, 3, 1.f) == PLB_ERROR_INVALID_ARGUMENT);
  PlbPencil stump = plbNewPencil(f.dev);
  plbSetPencilString(stump, "tool", "stump");
  plbCommitPencil(stump);
  CHECK(plbDrawImageTone(two, stump, img, 4, 1.f) == PLB_ERROR_INVALID_ARGUMENT);  // not a pencil
  const float ok[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  CHECK(plbSmudgeImage(two, pen, nullptr, ok, 4, nullptr) == PLB_ERROR_INVALID_ARGUMENT);  // not a blender
  CHECK(plbSmudgeImage(two, stump, stump, ok, 4, nullptr) == PLB_ERROR_INVALID_ARGUMENT);  // not an eraser
  PlbSmudgeOptions so;
  plbDefaultSmudgeOptions(&so);
  so.spacing = 0;
  CHECK(plbSmudgeImage(two, stump, nullptr, ok, 4, &so) == PLB_ERROR_OUT_OF_RANGE);
  // found by fuzz_capi: a length of 1e20 overflowed the streamlines' int step count
  // (undefined); an infinite length or spacing passed the old "at least 1" check
  plbDefaultSmudgeOptions(&so);
  for (float length : {1e20f, INFINITY, 1000.5f}) {
    so.length = length;
    CHECK(plbSmudgeImage(two, stump, nullptr, ok, 4, &so) == PLB_ERROR_OUT_OF_RANGE);
  }
  so.length = 1000;  // the largest length is still drawn
  CHECK(plbSmudgeImage(two, stump, nullptr, ok, 4, &so) == PLB_ERROR_NONE);
  so.spacing = INFINITY;
  CHECK(plbSmudgeImage(two, stump, nullptr, ok, 4, &so) == PLB_ERROR_OUT_OF_RANGE);
  so.size = 4;
  CHECK(plbSmudgeImage(two, stump, nullptr, ok, 4, &so) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSmudgeImage(two, stump, nullptr, ok, 4, nullptr) == PLB_ERROR_NONE);
  take(f.dev);
  // files: missing, zero bytes, truncated
  const std::string dir = "plb_capi_images";
  std::system(("mkdir -p " + dir).c_str());
  { std::FILE* z = std::fopen((dir + "/zero.png").c_str(), "wb"); std::fclose(z); }
  PlbPaper src = committed_paper(f.dev, 40, 30);
  REQUIRE(plbSavePaperImage(src, (dir + "/good.png").c_str()) == PLB_ERROR_NONE);
  std::FILE* g = std::fopen((dir + "/good.png").c_str(), "rb");
  std::vector<char> bytes(1 << 16);
  size_t n = std::fread(bytes.data(), 1, bytes.size(), g);
  std::fclose(g);
  std::FILE* t = std::fopen((dir + "/cut.png").c_str(), "wb");
  std::fwrite(bytes.data(), 1, n / 2, t);
  std::fclose(t);
  int w = 0, h = 0;
  for (const char* name : {"/missing.png", "/zero.png", "/cut.png"}) {
    INFO(name);
    std::vector<float> buf(1200);
    PlbError e = plbReadImageLuminance((dir + name).c_str(), &w, &h, buf.data(), buf.size());
    CHECK(e == PLB_ERROR_IO);
    CHECK(plbGetDeviceError(nullptr, nullptr) == PLB_ERROR_IO);
  }
  CHECK(plbReadImageLuminance((dir + "/good.png").c_str(), &w, &h, nullptr, 0) == PLB_ERROR_NONE);
  CHECK(w == 40);
  CHECK(h == 30);
  plbReleasePaper(src);
  plbReleasePaper(one);
  plbReleasePaper(two);
  plbReleasePencil(pen);
  plbReleasePencil(stump);
}

namespace {
int g_calls = 0;
double g_last = -1;
int count_progress(void* user, const char* stage, double f) {
  ++g_calls;
  if (!stage || f < g_last) return 0;  // stages named, fractions never going back
  g_last = f;
  return user ? (f < *static_cast<double*>(user)) : 1;
}
}  // namespace

TEST_CASE("3D scenes through the C API: render, report, progress, cancel, errors", "[capi][render]") {
  Fixture fx;
  REQUIRE(plbWriteDemoModels(".") == PLB_ERROR_NONE);
  PlbRenderOptions opt;
  plbDefaultRenderOptions(&opt);
  CHECK(opt.size == sizeof(PlbRenderOptions));
  CHECK(opt.seed < 0);
  opt.paperMm = 19.2;  // 96 cells at the default 127 dpi
  opt.progress = count_progress;
  PlbRenderReport rep{};
  rep.size = sizeof rep;
  PlbPaper paper = nullptr;
  g_calls = 0;
  g_last = -1;
  REQUIRE(plbRenderScene(fx.dev, "cube.obj", &opt, &paper, &rep) == PLB_ERROR_NONE);
  REQUIRE(paper);
  CHECK(g_calls > 3);
  CHECK(g_last == 1.0);
  CHECK(std::max(rep.width, rep.height) == 96);  // the longest side
  CHECK(rep.faces == 6);
  CHECK(rep.visibleFaces == 3);
  CHECK(rep.visibleEdges == 9);
  CHECK(rep.outlineDabs > 0);
  CHECK(rep.shadingDabs > 0);
  CHECK(rep.totalSeconds >= rep.visibilitySeconds);
  CHECK(plbGetPaperFloat(paper, "width") == float(rep.width));
  std::vector<uint8_t> px(size_t(rep.width) * size_t(rep.height));
  CHECK(plbReadPaperIntensity8(paper, px.data(), px.size()) == PLB_ERROR_NONE);
  CHECK(*std::min_element(px.begin(), px.end()) < 200);  // something was drawn
  plbReleasePaper(paper);

  // cancelling from the callback
  double stop_at = 0.3;
  opt.progressUserPtr = &stop_at;
  g_last = -1;
  paper = reinterpret_cast<PlbPaper>(0x1);
  CHECK(plbRenderScene(fx.dev, "cube.obj", &opt, &paper, nullptr) == PLB_ERROR_CANCELLED);
  CHECK(paper == nullptr);
  const char* msg = nullptr;
  CHECK(plbGetDeviceError(fx.dev, &msg) == PLB_ERROR_CANCELLED);
  CHECK(std::string(msg).find("cancel") != std::string::npos);

  // bad input
  CHECK(plbRenderScene(nullptr, "cube.obj", nullptr, &paper, nullptr) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbRenderScene(fx.dev, nullptr, nullptr, &paper, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbRenderScene(fx.dev, "cube.obj", nullptr, nullptr, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbRenderScene(fx.dev, "missing.obj", nullptr, &paper, nullptr) == PLB_ERROR_IO);
  CHECK(plbRenderScene(fx.dev, "missing.json", nullptr, &paper, nullptr) == PLB_ERROR_IO);
  PlbRenderOptions small;
  plbDefaultRenderOptions(&small);
  small.size = 4;
  CHECK(plbRenderScene(fx.dev, "cube.obj", &small, &paper, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  plbDefaultRenderOptions(&small);
  small.paperSize = 3;
  CHECK(plbRenderScene(fx.dev, "cube.obj", &small, &paper, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  PlbRenderReport bad{};
  CHECK(plbRenderScene(fx.dev, "cube.obj", nullptr, &paper, &bad) == PLB_ERROR_INVALID_ARGUMENT);
  take(fx.dev);  // the first error of a thread is kept until it is read
  CHECK(plbRenderSceneJSON(fx.dev, "{\"model\": \"cube.obj\", \"camera\": {\"fov\": 500}}", ".", nullptr, &paper,
                           nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbGetDeviceError(fx.dev, &msg) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(std::string(msg).find("camera.fov") != std::string::npos);
  CHECK(plbRenderSceneJSON(fx.dev, nullptr, ".", nullptr, &paper, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  // from JSON text, with a step of one outline only
  opt.progress = nullptr;
  REQUIRE(plbRenderSceneJSON(fx.dev, R"({"model": "cube.obj", "steps": [{"outline": "uniform"}]})", ".", &opt, &paper,
                             &rep) == PLB_ERROR_NONE);
  CHECK(rep.shadingDabs == 0);
  CHECK(rep.outlineDabs > 0);
  plbReleasePaper(paper);
  // the tone chart
  const char* table = nullptr;
  CHECK(plbMakeToneChart(fx.dev, "cube.obj", 1, "chart.png", &table) == PLB_ERROR_NONE);
  REQUIRE(table);
  CHECK(std::string(table).find("paper") != std::string::npos);
  CHECK(plbMakeToneChart(fx.dev, "cube.obj", 0, nullptr, &table) == PLB_ERROR_INVALID_OPERATION);
  CHECK(plbMakeToneChart(fx.dev, "cube.obj", 9, nullptr, &table) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbWriteDemoModels(nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteDemoModels("no/such/folder") == PLB_ERROR_IO);
  take(nullptr);
  take(fx.dev);

  // the model's up axis, a field added after 0.1.0: a caller built with the 0.1.0 header passes
  // the smaller size, and the field is not read
  PlbRenderOptions turned;
  plbDefaultRenderOptions(&turned);
  CHECK(turned.up == nullptr);
  turned.dpi = 10;  // the A5 paper in 83 cells, as 0.1.0's size (no paperMm) reads it too
  const auto intensity = [&](const PlbRenderOptions& o) {
    PlbPaper p = nullptr;
    PlbRenderReport r{};
    r.size = sizeof r;
    REQUIRE(plbRenderScene(fx.dev, "chair.obj", &o, &p, &r) == PLB_ERROR_NONE);
    std::vector<uint8_t> v(size_t(r.width) * size_t(r.height));
    CHECK(plbReadPaperIntensity8(p, v.data(), v.size()) == PLB_ERROR_NONE);
    plbReleasePaper(p);
    return v;
  };
  const std::vector<uint8_t> upright = intensity(turned);
  turned.up = "x";
  const std::vector<uint8_t> on_its_side = intensity(turned);
  CHECK(on_its_side != upright);
  turned.size = offsetof(PlbRenderOptions, up);
  CHECK(intensity(turned) == upright);
  turned.size = sizeof turned;
  turned.up = "sideways";
  CHECK(plbRenderScene(fx.dev, "chair.obj", &turned, &paper, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetDeviceError(fx.dev, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(msg).find("PlbRenderOptions.up: up axis 'sideways' is not x, y, z or auto") != std::string::npos);
  turned.size = offsetof(PlbRenderOptions, up) - 1;
  CHECK(plbRenderScene(fx.dev, "chair.obj", &turned, &paper, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("a render's paper has a physical size; its output is the paper scanned", "[capi][render][scan]") {
  Fixture fx;
  REQUIRE(plbWriteDemoModels(".") == PLB_ERROR_NONE);
  // the cube on a paper of 40 mm: 200 cells at the default 127 dpi (5 per mm), whatever the output
  PlbRenderOptions opt;
  plbDefaultRenderOptions(&opt);
  opt.paperMm = 40;
  const auto render = [&](int pixels, PlbRenderReport& rep) {
    opt.paperSize = pixels;
    rep = PlbRenderReport{};
    rep.size = sizeof rep;
    PlbPaper paper = nullptr;
    REQUIRE(plbRenderScene(fx.dev, "cube.obj", &opt, &paper, &rep) == PLB_ERROR_NONE);
    std::vector<float> cells(size_t(rep.width) * size_t(rep.height));
    REQUIRE(plbReadPaperField(paper, PLB_FIELD_INTENSITY, cells.data(), cells.size()) == PLB_ERROR_NONE);
    plbReleasePaper(paper);
    std::vector<float> out(size_t(rep.outputWidth) * size_t(rep.outputHeight));
    REQUIRE(plbScanIntensity(cells.data(), rep.width, rep.height, out.data(), rep.outputWidth, rep.outputHeight) ==
            PLB_ERROR_NONE);
    return out;
  };
  PlbRenderReport r768, r3072;
  const std::vector<float> at768 = render(768, r768), at3072 = render(3072, r3072);
  CHECK(std::max(r768.width, r768.height) == 200);
  CHECK(r3072.width == r768.width);  // the simulation does not depend on the output
  CHECK(std::max(r768.outputWidth, r768.outputHeight) == 768);
  CHECK(std::max(r3072.outputWidth, r3072.outputHeight) == 3072);
  CHECK(r768.cellsPerMm == Approx(127 / 25.4));
  CHECK(std::max(r768.paperWidthMm, r768.paperHeightMm) == Approx(40));
  CHECK(r768.outputPixelsPerMm == Approx(768 / 40.0).epsilon(0.01));
  CHECK(std::string(r3072.notices).find("finer than the paper's grain") != std::string::npos);  // the last render's
  // the 3072 px scan reduced to 768 (area mean) reads as the 768 px scan: blurred (sigma 3) tones
  // within 0.02 (issue 22); both interpolate the same 200 cells, so only resampling differs
  std::vector<float> reduced(at768.size());
  REQUIRE(plbScanIntensity(at3072.data(), r3072.outputWidth, r3072.outputHeight, reduced.data(), r768.outputWidth,
                           r768.outputHeight) == PLB_ERROR_NONE);
  PlbImageMetrics m{};
  m.size = sizeof m;
  REQUIRE(plbMeasureImage(reduced.data(), r768.outputWidth, r768.outputHeight, at768.data(), &m) == PLB_ERROR_NONE);
  CHECK(m.toneError <= 0.02);
  CHECK(m.p5 < 0.9);  // something dark was drawn
  // below the paper's cells: each pixel the mean of what it covers, the mean tone kept
  PlbRenderReport r96;
  const std::vector<float> at96 = render(96, r96);
  CHECK(std::max(r96.outputWidth, r96.outputHeight) == 96);
  CHECK((r96.notices == nullptr || std::string(r96.notices).find("finer") == std::string::npos));
  double mean96 = 0, mean768 = 0;
  for (float v : at96) mean96 += v;
  for (float v : at768) mean768 += v;
  CHECK(mean96 / double(at96.size()) == Approx(mean768 / double(at768.size())).margin(0.01));
  // a paper outside [5, 2000] mm, or one of more than 16384 cells, is refused with the reason
  opt.paperSize = 0;
  opt.paperMm = 4;
  PlbPaper paper = nullptr;
  const char* msg = nullptr;
  CHECK(plbRenderScene(fx.dev, "cube.obj", &opt, &paper, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbGetDeviceError(fx.dev, &msg) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(std::string(msg).find("paperMm") != std::string::npos);
  opt.paperMm = 2000;
  opt.dpi = 400;
  CHECK(plbRenderScene(fx.dev, "cube.obj", &opt, &paper, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbGetDeviceError(fx.dev, &msg) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(std::string(msg).find("31496 cells") != std::string::npos);
  CHECK(plbRenderSceneJSON(fx.dev, R"({"model": "cube.obj", "paper": {"size_mm": 3000}})", ".", nullptr, &paper,
                           nullptr) == PLB_ERROR_OUT_OF_RANGE);
  take(fx.dev);
}

TEST_CASE("plbScanIntensity: exact area means, linear growth, bad input", "[capi][scan]") {
  // 3 cells to 2 pixels: each pixel covers 1.5 cells
  const float row[3] = {0.f, 1.f, 0.5f};
  float two[2] = {};
  REQUIRE(plbScanIntensity(row, 3, 1, two, 2, 1) == PLB_ERROR_NONE);
  CHECK(two[0] == Approx((0 + 0.5 * 1) / 1.5));
  CHECK(two[1] == Approx((0.5 * 1 + 0.5) / 1.5));
  // 4x4 to 2x2: block means
  std::vector<float> grid(16);
  for (size_t i = 0; i < grid.size(); ++i) grid[i] = float(i) / 15.f;
  float quad[4] = {};
  REQUIRE(plbScanIntensity(grid.data(), 4, 4, quad, 2, 2) == PLB_ERROR_NONE);
  CHECK(quad[0] == Approx((0 + 1 + 4 + 5) / 60.0));
  CHECK(quad[3] == Approx((10 + 11 + 14 + 15) / 60.0));
  // 2 cells to 4 pixels: linear between the cell centres, clamped outside them
  const float pair[2] = {0.f, 1.f};
  float four[4] = {};
  REQUIRE(plbScanIntensity(pair, 2, 1, four, 4, 1) == PLB_ERROR_NONE);
  CHECK(four[0] == Approx(0));
  CHECK(four[1] == Approx(0.25));
  CHECK(four[2] == Approx(0.75));
  CHECK(four[3] == Approx(1));
  CHECK(plbScanIntensity(nullptr, 2, 1, four, 4, 1) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbScanIntensity(pair, 2, 1, nullptr, 4, 1) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbScanIntensity(pair, 0, 1, four, 4, 1) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbScanIntensity(pair, 2, 1, four, 4, -1) == PLB_ERROR_OUT_OF_RANGE);
  take(nullptr);
}

TEST_CASE("paper strings: parameters, effects, bad names", "[capi][effects][opencl]") {
  Fixture fx;
  CHECK(plbGetPaperString(nullptr, "effects") == nullptr);
  CHECK(take(nullptr) == PLB_ERROR_INVALID_HANDLE);
  PlbPaper p = plbNewPaper(fx.dev, 32, 32);
  REQUIRE(p);
  CHECK(plbGetPaperString(p, "effects") == nullptr);  // not committed yet
  CHECK(take(fx.dev) == PLB_ERROR_INVALID_OPERATION);
  REQUIRE(plbSetPaperString(p, "texture", "flat") == PLB_ERROR_NONE);
  REQUIRE(plbSetPaperFloat(p, "weight", 0.f) == PLB_ERROR_NONE);
  REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
  const char* e = plbGetPaperString(p, "effects");
  REQUIRE(e);
  CHECK(std::string(e).find("no damage") != std::string::npos);
  CHECK(std::string(plbGetPaperString(p, "accuracy")) == "exact");
  CHECK(plbGetPaperString(p, "no_such_thing") == nullptr);
  CHECK(take(fx.dev) == PLB_ERROR_UNKNOWN_PARAMETER);
  CHECK(plbGetPaperString(p, nullptr) == nullptr);
  CHECK(take(fx.dev) == PLB_ERROR_INVALID_ARGUMENT);
  // refused at the setter (issue 12: it was accepted and refused only at commit)
  CHECK(plbSetPaperString(p, "accuracy", "sparse:0") == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbCommitPaper(p) == PLB_ERROR_NONE);
  CHECK(plbSetPaperString(p, "effects", "some") == PLB_ERROR_OUT_OF_RANGE);
  plbReleasePaper(p);
}

TEST_CASE("plbGetFieldRange gives the ranges of the parameter and scene tables", "[capi]") {
  double lo = 0, hi = 0;
  REQUIRE(plbGetFieldRange("scene", "paper.size", &lo, &hi) == PLB_ERROR_NONE);
  CHECK(lo == 16);
  CHECK(hi == 16384);
  REQUIRE(plbGetFieldRange("scene", "outline.pressure", &lo, &hi) == PLB_ERROR_NONE);
  CHECK(lo == 0);
  CHECK(hi == 1);
  REQUIRE(plbGetFieldRange("paper", "dpi", &lo, &hi) == PLB_ERROR_NONE);
  CHECK(lo == 10);
  CHECK(hi == 4800);
  CHECK(plbGetFieldRange("scene", "no.such", &lo, &hi) == PLB_ERROR_UNKNOWN_PARAMETER);
  CHECK(plbGetFieldRange("paper", "texture", &lo, &hi) == PLB_ERROR_WRONG_TYPE);
  CHECK(plbGetFieldRange("pencil", "nope", &lo, &hi) == PLB_ERROR_UNKNOWN_PARAMETER);
  CHECK(plbGetFieldRange(nullptr, "dpi", &lo, &hi) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetFieldRange("paper", "dpi", nullptr, &hi) == PLB_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("plbMeasureImage, plbMeasureAnisotropy and plbMeasureTexture measure what the test drew", "[capi][metrics]") {
  const int w = 128, h = 64;
  std::vector<float> img(size_t(w) * h, 0.8f), ref(size_t(w) * h, 0.7f);
  for (int k = 0; k < 4; ++k)
    for (int y = 20; y < 23; ++y)
      for (int x = 10 + 25 * k; x < 13 + 25 * k; ++x) img[size_t(y) * w + x] = 0.0f;  // 4 specks
  PlbImageMetrics m{};
  m.size = sizeof m;
  REQUIRE(plbMeasureImage(img.data(), w, h, ref.data(), &m) == PLB_ERROR_NONE);
  CHECK(m.specks == 4);
  CHECK(m.drawnMegapixels == Approx(w * h * 1e-6));
  CHECK(m.toneError == Approx(0.1).margin(0.01));  // the specks darken the blurred image a little
  CHECK(m.referenceP95 == Approx(0.7).margin(1e-5));
  PlbImageMetrics none{};
  none.size = sizeof none;
  REQUIRE(plbMeasureImage(img.data(), w, h, nullptr, &none) == PLB_ERROR_NONE);
  CHECK(none.toneError == 0);
  CHECK(none.p95 == Approx(m.p95));
  PlbImageMetrics small{};
  CHECK(plbMeasureImage(img.data(), w, h, nullptr, &small) == PLB_ERROR_INVALID_ARGUMENT);  // size unset
  CHECK(plbMeasureImage(img.data(), 0, h, nullptr, &m) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbMeasureImage(nullptr, w, h, nullptr, &m) == PLB_ERROR_INVALID_ARGUMENT);
  // vertical stripes: strokes at 90 degrees
  std::vector<float> stripes(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) stripes[size_t(y) * w + x] = (x / 3) % 2 ? 0.9f : 0.4f;
  double ratio = 0, deg = 0, r2 = 0, d2 = 0;
  REQUIRE(plbMeasureAnisotropy(stripes.data(), w, h, 0, 0, 64, &ratio, &deg, &r2, &d2) == PLB_ERROR_NONE);
  CHECK(ratio > 8);
  CHECK(std::fabs(deg - 90) <= 5);
  CHECK(plbMeasureAnisotropy(stripes.data(), w, h, 100, 0, 64, &ratio, &deg, &r2, &d2) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbMeasureAnisotropy(stripes.data(), w, h, 0, 0, 48, &ratio, &deg, &r2, &d2) == PLB_ERROR_OUT_OF_RANGE);
  // the same stripes, a square wave of 0.4 and 0.9: deviation 0.25 (the plane taken out of a
  // part period moves it by under 0.01). A blur of sigma 4 px leaves exp(-2 pi^2 16 / 36) of a
  // period of 6 px; what is left is a ramp, the clamped edges tilting the plane fitted to the
  // whole blurred window (0.054 in the reference script): under 0.1
  double contrast = 0, beta = 0, retention = 0;
  REQUIRE(plbMeasureTexture(stripes.data(), w, h, 64, 0, 64, &contrast, &beta, &retention) == PLB_ERROR_NONE);
  CHECK(contrast == Approx(0.25).margin(0.01));
  CHECK(retention < 0.1);
  CHECK(std::isfinite(beta));
  CHECK(plbMeasureTexture(stripes.data(), w, h, 0, 0, 16, &contrast, &beta, &retention) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbMeasureTexture(stripes.data(), w, h, 0, 32, 64, &contrast, &beta, &retention) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbMeasureTexture(stripes.data(), w, h, 0, 0, 64, &contrast, nullptr, &retention) ==
        PLB_ERROR_INVALID_ARGUMENT);
  stripes[5] = std::nanf("");
  CHECK(plbMeasureTexture(stripes.data(), w, h, 0, 0, 64, &contrast, &beta, &retention) == PLB_ERROR_INVALID_ARGUMENT);
}

namespace {
PlbPencil tool_pencil(PlbDevice dev, const char* kind, float width_mm) {
  PlbPencil t = plbNewPencil(dev);
  plbSetPencilString(t, "tool", kind);
  plbSetPencilFloat(t, "width_mm", width_mm);
  REQUIRE(plbCommitPencil(t) == PLB_ERROR_NONE);
  return t;
}

// The pipeline as `plumbago image` runs it (6B, an 8B layered into the darks it cannot reach,
// calibrated on swatches; stump and eraser), on the still life at w x h; returns the drawing and
// the graphite with and without the eraser.
struct PipelineRun {
  std::vector<float> I, with, without;
  PlbImageToneOptions tone{};
};
PipelineRun run_pipeline(PlbDevice dev, const std::vector<float>& img, int w, int h) {
  PipelineRun r;
  r.I.resize(img.size());
  r.with.resize(img.size());
  r.without.resize(img.size());
  PlbPencil pen = plbNewPencil(dev), dark = plbNewPencil(dev);
  plbSetPencilString(pen, "grade", "6B");
  REQUIRE(plbCommitPencil(pen) == PLB_ERROR_NONE);
  plbSetPencilString(dark, "grade", "8B");
  REQUIRE(plbCommitPencil(dark) == PLB_ERROR_NONE);
  PlbPencil stump = tool_pencil(dev, "stump", 1.f), eraser = tool_pencil(dev, "eraser", 3.f);
  for (int erase = 0; erase < 2; ++erase) {
    PlbPaper p = plbNewPaper(dev, w, h);
    plbSetPaperString(p, "texture", "semi-rough");
    plbSetPaperFloat(p, "weight", 0.f);
    REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
    std::vector<float> hgt(img.size());
    REQUIRE(plbReadPaperField(p, PLB_FIELD_HEIGHT, hgt.data(), hgt.size()) == PLB_ERROR_NONE);
    for (size_t i = 0; i < hgt.size(); ++i) hgt[i] = 0.3f * img[i] + 0.7f * hgt[i];
    REQUIRE(plbSetPaperHeights(p, hgt.data(), hgt.size()) == PLB_ERROR_NONE);
    plbDefaultImageToneOptions(&r.tone);
    REQUIRE(plbDrawImage(p, pen, dark, img.data(), img.size(), &r.tone) == PLB_ERROR_NONE);
    PlbSmudgeOptions so;
    plbDefaultSmudgeOptions(&so);
    REQUIRE(plbSmudgeImage(p, stump, erase ? eraser : nullptr, img.data(), img.size(), &so) == PLB_ERROR_NONE);
    plbReadPaperField(p, PLB_FIELD_GRAPHITE, (erase ? r.with : r.without).data(), img.size());
    if (erase) plbReadPaperField(p, PLB_FIELD_INTENSITY, r.I.data(), r.I.size());
    plbReleasePaper(p);
  }
  for (PlbPencil t : {pen, dark, stump, eraser}) plbReleasePencil(t);
  return r;
}

// The issue's targets (issue 10, item 7): blurred tone error at most 0.06, the 5th and 95th
// percentiles of the blurred drawing within 0.1 of the input's, and the eraser lifting only
// cells whose input is at least 0.8.
void check_photograph(const PipelineRun& r, const std::vector<float>& img, int w, int h) {
  PlbImageMetrics m{};
  m.size = sizeof m;
  REQUIRE(plbMeasureImage(r.I.data(), w, h, img.data(), &m) == PLB_ERROR_NONE);
  INFO("tone error " << m.toneError << ", p5 " << m.p5 << " (" << m.referenceP5 << "), p95 " << m.p95 << " ("
                     << m.referenceP95 << "); the 6B reaches " << r.tone.darkestPencil << ", with the 8B "
                     << r.tone.darkest);
  CHECK(m.toneError <= 0.06);
  CHECK(std::fabs(m.p5 - m.referenceP5) <= 0.1);
  CHECK(std::fabs(m.p95 - m.referenceP95) <= 0.1);
  // the eraser's own lift: the same drawing smudged with and without it (blender dabs come
  // first); 1e-3 lpu-relative is far below a visible change and above rounding
  size_t lifted = 0, lead_in_window = 0;
  for (size_t c = 0; c < img.size(); ++c) {
    if (r.with[c] < r.without[c] - 1e-3f) {
      ++lifted;
      REQUIRE(img[c] >= 0.8f);
    }
    if (img[c] >= 0.97f && r.without[c] > 1e-3f) ++lead_in_window;
  }
  // the window is lifted wherever lead came into it (calibrated, a 0.99 window takes almost none)
  if (lead_in_window > 50) CHECK(lifted > 0);
}
}  // namespace

TEST_CASE("image pipeline: a photograph's tones come through; the eraser lifts only highlights", "[image]") {
  Fixture f;
  const int w = 192, h = 128;
  const std::vector<float> img = plbcli::still_life(w, h);
  const PipelineRun r = run_pipeline(f.dev, img, w, h);
  check_photograph(r, img, w, h);
}

TEST_CASE("image pipeline: a dark photograph's dark end reaches dark (a softer lead layered)", "[image]") {
  Fixture f;
  const int w = 192, h = 128;
  const std::vector<float> img = plbcli::still_life(w, h, true);
  const PipelineRun r = run_pipeline(f.dev, img, w, h);
  // the input is darker than the 6B alone reaches (0.26 on this paper), so the 8B is layered
  // and reaches darker than the 6B by at least 0.03 (measured 0.06: 0.265 against 0.201)
  CHECK(r.tone.darkLayer == 1);
  CHECK(r.tone.darkest < r.tone.darkestPencil - 0.03f);
  check_photograph(r, img, w, h);
}

TEST_CASE("image pipeline: the calibrated first stage refuses bad options and tools", "[image]") {
  Fixture f;
  const int w = 16, h = 16;
  std::vector<float> img(size_t(w) * h, 0.5f);
  PlbPaper p = plbNewPaper(f.dev, w, h);
  REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
  PlbPencil pen = plbNewPencil(f.dev);
  REQUIRE(plbCommitPencil(pen) == PLB_ERROR_NONE);
  PlbPencil stump = tool_pencil(f.dev, "stump", 1.f);
  PlbImageToneOptions o;
  plbDefaultImageToneOptions(&o);
  o.passes = 0;
  CHECK(plbDrawImage(p, pen, nullptr, img.data(), img.size(), &o) == PLB_ERROR_OUT_OF_RANGE);
  plbDefaultImageToneOptions(&o);
  o.tooth = 2.f;
  CHECK(plbDrawImage(p, pen, nullptr, img.data(), img.size(), &o) == PLB_ERROR_OUT_OF_RANGE);
  plbDefaultImageToneOptions(&o);
  o.size = 4;
  CHECK(plbDrawImage(p, pen, nullptr, img.data(), img.size(), &o) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbDrawImage(p, pen, stump, img.data(), img.size(), nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbDrawImage(p, pen, nullptr, img.data(), img.size() - 1, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  img[3] = 1.5f;
  CHECK(plbDrawImage(p, pen, nullptr, img.data(), img.size(), nullptr) == PLB_ERROR_OUT_OF_RANGE);
  plbReleasePencil(stump);
  plbReleasePencil(pen);
  plbReleasePaper(p);
}

namespace {
// The process's peak resident memory in KiB since the last reset (Linux: VmHWM, reset by
// writing 5 to /proc/self/clear_refs), so each refused input is measured on its own.
long peak_kib() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  REQUIRE(f);
  char line[256];
  long v = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %ld", &v) == 1) break;
  std::fclose(f);
  return v;
}
void reset_peak() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  REQUIRE(f);
  std::fputs("5", f);
  std::fclose(f);
}
// Runs call, which must fail with code, and returns how far the peak rose above the memory held
// before it (KiB).
template <class F>
long refused_growth(PlbDevice dev, F call, PlbError code) {
  reset_peak();
  const long before = peak_kib();
  const PlbError got = call();
  const char* msg = nullptr;
  plbGetDeviceError(dev, &msg);
  INFO((msg ? msg : ""));
  CHECK(got == code);
  return peak_kib() - before;
}
}  // namespace

// Issue 12: every documented limit (docs/strokes.md and docs/scenes.md, "Limits") is refused
// before the work it would cost allocates anything large. Each bound is far below 2x the
// working set of an input at the limit (a stroke of 10^7 dabs holds about 10^7 x 72 bytes of
// prepared dabs; a model at the 1 GiB limit reads 1 GiB), so growth near it means the input was
// expanded before it was refused.
TEST_CASE("inputs beyond the limits are refused before memory grows", "[capi][hostile][limits]") {
  PlbDevice dev = plbNewDevice("reference");
  REQUIRE(dev);
  PlbPencil pen = plbNewPencil(dev);
  REQUIRE(plbCommitPencil(pen) == PLB_ERROR_NONE);
  PlbBatch batch = plbNewBatch(dev);
  const long limit_kib = 64 * 1024;  // 64 MiB
  // a stroke of 4 x 10^8 dabs (before: 4.3 GB and 78 s, then "out of memory")
  CHECK(refused_growth(dev, [&] {
          return plbBatchAddStrokeJSON(batch, pen, R"({"points": [[-1e7, 0], [1e7, 0]], "spacing": 0.05})");
        }, PLB_ERROR_OUT_OF_RANGE) < limit_kib);
  CHECK(plbGetBatchSize(batch) == 0);
  // a path of 100,001 points (the JSON text itself is about 1.4 MB)
  std::string path = R"({"points": [)";
  for (int i = 0; i <= 100000; ++i) path += (i ? ",[" : "[") + std::to_string(i % 300) + "," + std::to_string(i / 300) + "]";
  path += "]}";
  CHECK(refused_growth(dev, [&] { return plbBatchAddStrokeJSON(batch, pen, path.c_str()); }, PLB_ERROR_OUT_OF_RANGE) < limit_kib);
  // a model that is not a regular file (before: /dev/zero read an endless line, 2-4 GB)
  PlbPaper out = nullptr;
  CHECK(refused_growth(dev, [&] { return plbRenderSceneJSON(dev, R"({"model": "/dev/zero"})", ".", nullptr, &out, nullptr); },
                       PLB_ERROR_IO) < limit_kib);
  // a model file over 1 GiB (sparse: its size is all there is to it)
  const std::string big = "limits_big.obj";
  {
    std::FILE* f = std::fopen(big.c_str(), "wb");
    REQUIRE(f);
    std::fclose(f);
    std::filesystem::resize_file(big, (uintmax_t(1) << 30) + 1);
  }
  const std::string scene = R"({"model": ")" + big + R"("})";
  CHECK(refused_growth(dev, [&] { return plbRenderSceneJSON(dev, scene.c_str(), ".", nullptr, &out, nullptr); },
                       PLB_ERROR_OUT_OF_RANGE) < limit_kib);
  std::filesystem::remove(big);
  // 1,000 steps (before: minutes of work)
  std::string steps = R"({"model": ")" + std::string(PLB_SOURCE_DIR) + R"(/examples/scenes/cube.obj", "steps": [)";
  for (int i = 0; i < 1000; ++i) steps += std::string(i ? "," : "") + R"({"outline": {}, "repeat": 100})";
  steps += "]}";
  CHECK(refused_growth(dev, [&] { return plbRenderSceneJSON(dev, steps.c_str(), ".", nullptr, &out, nullptr); },
                       PLB_ERROR_OUT_OF_RANGE) < limit_kib);
  CHECK(out == nullptr);
  plbReleaseBatch(batch);
  plbReleasePencil(pen);
  plbReleaseDevice(dev);
}

TEST_CASE("plbReadFile and plbWriteFile refuse bad input with a clear error (issue 23)", "[capi][files]") {
  const auto sink = [](void* user, const void*, size_t size) { *static_cast<size_t*>(user) = size; };
  size_t got = 0;
  const char* msg = nullptr;
  take(nullptr);  // an error an earlier case left unread on this thread would be read first
  CHECK(plbReadFile(nullptr, 10, sink, &got) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetDeviceError(nullptr, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(msg).find("NULL") != std::string::npos);
  CHECK(plbReadFile("x", 10, nullptr, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbReadFile("", 10, sink, &got) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbReadFile("/no/such/file", 10, sink, &got) == PLB_ERROR_IO);
  CHECK(plbReadFile("/tmp", 10, sink, &got) == PLB_ERROR_IO);
  CHECK(plbWriteFile(nullptr, "x", 1) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteFile("files-test.txt", nullptr, 5) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteFile("", "x", 1) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteFile("/tmp/", "x", 1) != PLB_ERROR_NONE);  // a folder
  CHECK(plbWriteFile("/no/such/folder/x.txt", "x", 1) == PLB_ERROR_IO);
  take(nullptr);
  // a round trip, and the cap
  REQUIRE(plbWriteFile("files-test.txt", "hello", 5) == PLB_ERROR_NONE);
  CHECK(plbReadFile("files-test.txt", 5, sink, &got) == PLB_ERROR_NONE);
  CHECK(got == 5);
  CHECK(plbReadFile("files-test.txt", 4, sink, &got) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbWriteFile("files-test.txt", nullptr, 0) == PLB_ERROR_NONE);  // an empty file
  CHECK(plbReadFile("files-test.txt", 0, sink, &got) == PLB_ERROR_NONE);
  CHECK(got == 0);
  take(nullptr);
}

TEST_CASE("a budget set to something that is not a positive integer is a clear error (issue 23)", "[capi][budget]") {
  Fixture f;
  PlbPencil pen = plbNewPencil(f.dev);
  PlbBatch b = plbNewBatch(f.dev);
  REQUIRE(plbCommitPencil(pen) == PLB_ERROR_NONE);
  take(f.dev);
  for (const char* bad : {"abc", "-5", "0", "12x"}) {
    INFO(bad);
    setenv("PLUMBAGO_MAX_DABS", bad, 1);
    CHECK(plbBatchAddDab(b, pen, 4, 4, 0.5f, 0, 0) == PLB_ERROR_INVALID_ARGUMENT);
    const char* msg = nullptr;
    CHECK(plbGetDeviceError(f.dev, &msg) == PLB_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(msg).find("PLUMBAGO_MAX_DABS") != std::string::npos);
  }
  setenv("PLUMBAGO_MAX_DABS", "3", 1);
  for (int i = 0; i < 3; ++i) CHECK(plbBatchAddDab(b, pen, 4, 4, 0.5f, 0, 0) == PLB_ERROR_NONE);
  CHECK(plbBatchAddDab(b, pen, 4, 4, 0.5f, 0, 0) == PLB_ERROR_OUT_OF_MEMORY);
  CHECK(plbGetBatchSize(b) == 3);
  unsetenv("PLUMBAGO_MAX_DABS");
  take(f.dev);
  plbReleaseBatch(b);
  plbReleasePencil(pen);
}
