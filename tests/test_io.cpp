// Image files: the three output formats with their bit depths, and height images that are missing, empty, truncated or not images at all.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/image_io.h"
#include "support.h"

using namespace plbtest;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / "plumbago-test-io";
  fs::create_directories(d);
  return d / name;
}
PlbError code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const plb::Error& e) {
    return e.code();
  }
  return PLB_ERROR_NONE;
}
}  // namespace

TEST_CASE("PNG is 8-bit, TIFF 16-bit, EXR float, and they hold the intensity", "[io]") {
  std::vector<float> ramp(64 * 8);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = float(i % 64) / 63.f;
  struct Case {
    const char* name;
    OIIO::TypeDesc type;
    double tol;  // quantisation of the format
  } cases[] = {{"ramp.png", OIIO::TypeDesc::UINT8, 0.5 / 255 + 1e-6},
               {"ramp.tif", OIIO::TypeDesc::UINT16, 0.5 / 65535 + 1e-7},
               {"ramp.exr", OIIO::TypeDesc::FLOAT, 1e-7}};
  for (auto& c : cases) {
    INFO(c.name);
    auto path = scratch(c.name).string();
    plb::write_grey(path, 64, 8, ramp);
    auto in = OIIO::ImageInput::open(path);
    REQUIRE(in);
    CHECK(in->spec().format == c.type);
    CHECK(in->spec().nchannels == 1);
    std::vector<float> back(ramp.size());
    REQUIRE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, back.data()));
    for (size_t i = 0; i < ramp.size(); ++i) REQUIRE(std::fabs(back[i] - ramp[i]) <= c.tol);
  }
}

TEST_CASE("bad output paths", "[io]") {
  std::vector<float> v(4, 0.5f);
  CHECK(code_of([&] { plb::write_grey("out.jpeg2", 2, 2, v); }) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(code_of([&] { plb::write_grey("/proc/plumbago/none.png", 2, 2, v); }) == PLB_ERROR_IO);
}

TEST_CASE("height images: missing, zero bytes, truncated, not an image, tiled", "[io]") {
  auto dev = reference_device();
  auto commit_with = [&](const std::string& path) {
    plb::Paper p(dev, 16, 16);
    p.pending.set_string("texture", "image");
    p.pending.set_string("height_image", path);
    p.commit();
    return field(p, PLB_FIELD_HEIGHT);
  };
  CHECK(code_of([&] { commit_with(scratch("missing.png").string()); }) == PLB_ERROR_IO);
  auto empty = scratch("empty.png");
  std::ofstream(empty).close();
  CHECK(code_of([&] { commit_with(empty.string()); }) == PLB_ERROR_IO);
  // a real PNG cut in half
  auto good = scratch("good.png");
  std::vector<float> img(40 * 30);
  for (size_t i = 0; i < img.size(); ++i) img[i] = float((i * 37) % 101) / 100.f;
  plb::write_grey(good.string(), 40, 30, img);
  auto bytes = fs::file_size(good);
  std::vector<char> data(bytes);
  std::ifstream(good, std::ios::binary).read(data.data(), std::streamsize(bytes));
  auto cut = scratch("truncated.png");
  std::ofstream(cut, std::ios::binary).write(data.data(), std::streamsize(bytes / 2));
  CHECK(code_of([&] { commit_with(cut.string()); }) == PLB_ERROR_IO);
  auto text = scratch("notes.png");
  std::ofstream(text) << "this is not a picture";
  CHECK(code_of([&] { commit_with(text.string()); }) == PLB_ERROR_IO);
  // a good image smaller than the paper is tiled; heights equal the stored 8-bit luminance
  auto tiny = scratch("tiny.png");
  plb::write_grey(tiny.string(), 3, 2, {0.f, 0.5f, 1.f, 0.25f, 0.75f, 1.f});
  auto h = commit_with(tiny.string());
  CHECK(h[0] == 0.f);
  CHECK(h[3] == 0.f);                                     // x = 3 wraps to x = 0
  CHECK(h[16 + 1] == Approx(191.0 / 255).margin(1e-6));  // (1, 1): 0.75 stored as 191
  CHECK(h[2 * 16 + 2] == 1.f);                           // y = 2 wraps to y = 0
}
