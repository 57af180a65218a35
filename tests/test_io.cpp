// Image files: the output formats with their bit depths, alpha, tint and the fields' EXR, and
// height images that are missing, empty, truncated or not images at all.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/image_io.h"
#include "device/paper_io.h"
#include "support.h"

using namespace plbtest;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / "plumbago-test-io";
  fs::create_directories(d);
  return d / name;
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
  CHECK(error_of([&] { plb::write_grey("out.jpeg2", 2, 2, v); }) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(error_of([&] { plb::write_grey("/proc/plumbago/none.png", 2, 2, v); }) == PLB_ERROR_IO);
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
  CHECK(error_of([&] { commit_with(scratch("missing.png").string()); }) == PLB_ERROR_IO);
  auto empty = scratch("empty.png");
  std::ofstream(empty).close();
  CHECK(error_of([&] { commit_with(empty.string()); }) == PLB_ERROR_IO);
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
  CHECK(error_of([&] { commit_with(cut.string()); }) == PLB_ERROR_IO);
  auto text = scratch("notes.png");
  std::ofstream(text) << "this is not a picture";
  CHECK(error_of([&] { commit_with(text.string()); }) == PLB_ERROR_IO);
  // a good image smaller than the paper is tiled; heights equal the stored 8-bit luminance
  auto tiny = scratch("tiny.png");
  plb::write_grey(tiny.string(), 3, 2, {0.f, 0.5f, 1.f, 0.25f, 0.75f, 1.f});
  auto h = commit_with(tiny.string());
  CHECK(h[0] == 0.f);
  CHECK(h[3] == 0.f);                                     // x = 3 wraps to x = 0
  CHECK(h[16 + 1] == Approx(191.0 / 255).margin(1e-6));  // (1, 1): 0.75 stored as 191
  CHECK(h[2 * 16 + 2] == 1.f);                           // y = 2 wraps to y = 0
}

namespace {
// The image's pixels as floats, with alpha as stored (unassociated formats are not premultiplied
// on the way in), and its spec.
std::vector<float> read_back(const std::string& path, OIIO::ImageSpec& spec) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  REQUIRE(in);
  spec = in->spec();
  std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  REQUIRE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  return px;
}
std::vector<float> ramp_values(int w, int h) {
  std::vector<float> v(size_t(w) * size_t(h));
  for (size_t i = 0; i < v.size(); ++i) v[i] = float(i % size_t(w)) / float(w - 1);
  return v;
}
}  // namespace

TEST_CASE("bits: 8 or 16 where the format has them, half and float in EXR, refused elsewhere", "[io]") {
  const auto ramp = ramp_values(256, 4);
  struct Case {
    const char* name;
    int bits;
    OIIO::TypeDesc type;
    double tol;  // the format's quantisation: half a step
  } cases[] = {{"b8.png", 8, OIIO::TypeDesc::UINT8, 0.5 / 255 + 1e-6},
               {"b16.png", 16, OIIO::TypeDesc::UINT16, 0.5 / 65535 + 1e-7},
               {"b8.tif", 8, OIIO::TypeDesc::UINT8, 0.5 / 255 + 1e-6},
               {"b16.tif", 16, OIIO::TypeDesc::UINT16, 0.5 / 65535 + 1e-7},
               {"b32.tif", 32, OIIO::TypeDesc::FLOAT, 1e-7},
               {"b16.exr", 16, OIIO::TypeDesc::HALF, 1.0 / 2048},  // half: 11 significant bits
               {"b32.exr", 32, OIIO::TypeDesc::FLOAT, 1e-7},
               {"b8.jpg", 8, OIIO::TypeDesc::UINT8, 2.0 / 255}};  // lossy, but a smooth ramp stays near
  for (const auto& c : cases) {
    INFO(c.name);
    PlbSaveOptions o = plb::default_save_options();
    o.bits = c.bits;
    plb::write_intensity(scratch(c.name).string(), 256, 4, ramp, o);
    OIIO::ImageSpec spec;
    const auto back = read_back(scratch(c.name).string(), spec);
    CHECK(spec.format == c.type);
    REQUIRE(spec.nchannels == 1);
    double worst = 0;
    for (size_t i = 0; i < ramp.size(); ++i) worst = std::max(worst, double(std::fabs(back[i] - ramp[i])));
    CHECK(worst <= c.tol);
  }
  for (const char* name : {"x16.jpg", "x16.webp", "x32.png", "x8.exr"}) {
    INFO(name);
    PlbSaveOptions o = plb::default_save_options();
    o.bits = name[1] == '1' ? 16 : name[1] == '3' ? 32 : 8;
    CHECK(error_of([&] { plb::write_intensity(scratch(name).string(), 256, 4, ramp, o); }) == PLB_ERROR_INVALID_ARGUMENT);
    CHECK(!fs::exists(scratch(name)));
  }
  // WebP has no grey images: the grey is stored as RGB
  plb::write_grey(scratch("grey.webp").string(), 256, 4, ramp);
  OIIO::ImageSpec spec;
  const auto back = read_back(scratch("grey.webp").string(), spec);
  REQUIRE(spec.nchannels == 3);
  CHECK(back[3 * 128] == Approx(back[3 * 128 + 2]).margin(1.0 / 255));
}

TEST_CASE("alpha: graphite over a transparent ground, alpha = 1 - I", "[io]") {
  const auto I = ramp_values(256, 4);
  const float* g = plb::kGraphiteColor;
  struct Case {
    const char* name;
    int bits;
    double step;  // one quantisation step: alpha and colour must be within half of it
  } cases[] = {{"a8.png", 8, 1.0 / 255}, {"a16.png", 16, 1.0 / 65535}, {"a16.tif", 16, 1.0 / 65535},
               {"a32.exr", 32, 1e-6}, {"a8.webp", 8, 1.0 / 255}};
  for (const auto& c : cases) {
    INFO(c.name);
    PlbSaveOptions o = plb::default_save_options();
    o.bits = c.bits;
    o.alpha = 1;
    plb::write_intensity(scratch(c.name).string(), 256, 4, I, o);
    OIIO::ImageSpec spec;
    const auto px = read_back(scratch(c.name).string(), spec);
    REQUIRE(spec.nchannels == 4);
    CHECK(spec.alpha_channel == 3);
    const bool exr = std::string(c.name).find(".exr") != std::string::npos;
    const bool lossy = std::string(c.name).find(".webp") != std::string::npos;  // colour lossy, alpha exact
    double worst_alpha = 0, worst_color = 0;
    for (size_t i = 0; i < I.size(); ++i) {
      const double a = 1 - I[i];
      worst_alpha = std::max(worst_alpha, std::fabs(double(px[4 * i + 3]) - a));
      for (int k = 0; k < 3; ++k) {
        // OpenEXR holds the colour premultiplied; the others hold the graphite's colour as it is
        // (where alpha is 0 too: a compositor may scale it, but nothing was multiplied in)
        const double want = exr ? g[k] * a : g[k];
        worst_color = std::max(worst_color, std::fabs(double(px[4 * i + size_t(k)]) - want));
      }
    }
    CHECK(worst_alpha <= 0.5 * c.step + 1e-7);
    if (!lossy) CHECK(worst_color <= 0.5 * c.step + 1e-7);
  }
}

TEST_CASE("tint: the paper in its colour, the graphite a cool dark grey", "[io]") {
  const auto I = ramp_values(256, 4);
  PlbSaveOptions o = plb::default_save_options();
  o.tint = 1;
  const float paper[3] = {0xf4 / 255.f, 0xef / 255.f, 0xe1 / 255.f};  // a cream paper
  for (int k = 0; k < 3; ++k) o.paper[k] = paper[k];
  for (int bits : {8, 16}) {
    INFO(bits);
    o.bits = bits;
    const std::string path = scratch("tint" + std::to_string(bits) + ".png").string();
    plb::write_intensity(path, 256, 4, I, o);
    OIIO::ImageSpec spec;
    const auto px = read_back(path, spec);
    REQUIRE(spec.nchannels == 3);
    const double half_step = 0.5 / (bits == 8 ? 255 : 65535) + 1e-7;
    double worst = 0;
    for (size_t i = 0; i < I.size(); ++i)
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, double(std::fabs(px[3 * i + size_t(k)] - (plb::kGraphiteColor[k] + (paper[k] - plb::kGraphiteColor[k]) * I[i]))));
    CHECK(worst <= half_step);
    // white paper (I = 1) is the paper's colour; no lead is darker than the graphite's
    CHECK(px[3 * 255] == Approx(paper[0]).margin(half_step));
    CHECK(px[0] == Approx(plb::kGraphiteColor[0]).margin(half_step));
    CHECK(px[2] > px[0]);  // cool: more blue than red
  }
}

TEST_CASE("fields: every field of the paper as a named float channel of one EXR", "[io]") {
  auto dev = reference_device();
  PaperSpec ps;
  ps.width = 24, ps.height = 16;
  auto paper = make_paper(dev, ps);
  plb::DabBatch b;
  const plb::PencilState pen = pencil_state("4B", "typical", 2.0);
  for (int i = 0; i < 12; ++i) add_dab(b, pen, 1, 4.f + 1.5f * float(i), 8.f, 0.8f);
  paper->apply(b);
  const std::string path = scratch("fields.exr").string();
  plb::save_fields(*paper, path.c_str());
  OIIO::ImageSpec spec;
  const auto px = read_back(path, spec);
  CHECK(spec.format == OIIO::TypeDesc::FLOAT);
  REQUIRE(spec.nchannels == 6);
  const std::pair<const char*, PlbField> names[] = {{"intensity", PLB_FIELD_INTENSITY}, {"height", PLB_FIELD_HEIGHT},
                                                    {"graphite", PLB_FIELD_GRAPHITE},   {"clay", PLB_FIELD_CLAY},
                                                    {"wax", PLB_FIELD_WAX},             {"saturation", PLB_FIELD_SATURATION}};
  for (const auto& [name, f] : names) {
    INFO(name);
    const auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), name);
    REQUIRE(it != spec.channelnames.end());
    const size_t ch = size_t(it - spec.channelnames.begin());
    const auto want = field(*paper, f);
    bool equal = true;
    for (size_t i = 0; i < want.size(); ++i) equal = equal && px[i * 6 + ch] == want[i];  // float stored as float
    CHECK(equal);
  }
  // the dabs laid graphite: the channel is not all zero
  const auto G = field(*paper, PLB_FIELD_GRAPHITE);
  CHECK(*std::max_element(G.begin(), G.end()) > 0.f);
  CHECK(error_of([&] { plb::save_fields(*paper, scratch("fields.tif").string().c_str()); }) == PLB_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("OpenEXR attributes and PNG chunks larger than their file are refused at once (fuzzing)", "[io][hostile]") {
  // what fuzz_image found (fuzz/crashes/image/): 8 bytes of magic and version, then a string
  // attribute that declares 1.6 GB. OpenEXR 3.1 filled it byte by byte past the end of the file
  // for minutes; the header walk refuses it before OpenEXR sees it.
  const auto bytes = [](const auto& literal) { return std::string(literal, sizeof literal - 1); };
  std::string exr = bytes("\x76\x2f\x31\x01\x02\x00\x00\x00");
  exr += bytes("Software\0string\0\x08\0\0\0Plumbago");
  exr += bytes("capDate\0string\0umba");  // size "umba": 1,633,840,501 bytes
  exr += std::string(40, '\0');
  const auto path = scratch("huge_attribute.exr");
  std::ofstream(path, std::ios::binary) << exr;
  const auto t0 = std::chrono::steady_clock::now();
  std::string message;
  CHECK(error_of([&] { plb::read_luminance(path.string()); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("attribute 'capDate' declares 1633840501 bytes") != std::string::npos);
  // before: minutes; the walk reads 120 bytes (2 s is far above any machine's time for that)
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 2.0);
  // the same file named .png is still found out (OpenImageIO tries every reader)
  const auto renamed = scratch("huge_attribute.png");
  std::ofstream(renamed, std::ios::binary) << exr;
  CHECK(error_of([&] { plb::read_luminance(renamed.string()); }) == PLB_ERROR_IO);
  // a PNG whose text chunk declares 1.6 GB: libpng allocated it, 1.7 GB and 3 s a read
  const auto png = scratch("huge_chunk.png");
  plb::write_grey(png.string(), 4, 3, std::vector<float>(12, 0.5f));
  std::string data;
  {
    std::ifstream in(png, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  REQUIRE(data.compare(12, 4, "IHDR") == 0);
  // after the signature (8) and IHDR (4 + 4 + 13 + 4): a tEXt chunk of length 0x64000000
  data = data.substr(0, 33) + bytes("\x64\0\0\0tEXtSoftware\0Plumbago") + data.substr(33);
  std::ofstream(png, std::ios::binary | std::ios::trunc) << data;
  const auto t1 = std::chrono::steady_clock::now();
  int w = 0, h = 0;
  CHECK(error_of([&] { plb::image_dimensions(png.string(), w, h); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("chunk 'tEXt' declares 1677721600 bytes") != std::string::npos);
  CHECK(error_of([&] { plb::read_luminance(png.string()); }) == PLB_ERROR_IO);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() < 2.0);
  // a PNG cut before its IEND chunk is refused by the walk (OpenImageIO's reader leaked its
  // message on the short read: fuzz_image under LeakSanitizer); the whole file still reads
  const auto whole = scratch("whole.png");
  plb::write_grey(whole.string(), 6, 5, std::vector<float>(30, 0.5f));
  std::string full;
  {
    std::ifstream in(whole, std::ios::binary);
    full.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  CHECK(plb::read_luminance(whole.string()).pixels.size() == 30u);
  const auto cut = scratch("cut.png");
  for (size_t keep : {full.size() - 12, full.size() - 1, size_t(40)}) {  // IEND gone, its CRC short, inside IDAT
    INFO(keep);
    std::ofstream(cut, std::ios::binary | std::ios::trunc) << full.substr(0, keep);
    try {
      plb::read_luminance(cut.string());
      FAIL("read a truncated PNG");
    } catch (const plb::Error& e) {
      CHECK(e.code() == PLB_ERROR_IO);
      const std::string m = e.what();
      CHECK((m.find("truncated") != std::string::npos || m.find("declares") != std::string::npos));
    }
  }
  // real OpenEXR files, single-part as written here, pass the walk and read back
  const auto good = scratch("good.exr");
  plb::write_grey(good.string(), 5, 3, std::vector<float>(15, 0.25f));
  const plb::GreyImage img = plb::read_luminance(good.string());
  CHECK(img.width == 5);
  CHECK(img.pixels[7] == 0.25f);
}

TEST_CASE("an OpenEXR header is read as OpenEXR reads it: channel lists, data windows (issue 23)", "[io][hostile]") {
  // fuzz_image's seed fuzz/corpus/image/3428796...: a channel list of 19 bytes whose empty name
  // lies past its size, so that OpenEXR went on reading the next attributes as its own and found
  // a 65537 x 65791 data window the walk never saw; it allocated 1 GB line buffers at open (16 s
  // under AddressSanitizer)
  std::string seed;
  {
    std::ifstream in(std::string(PLB_SOURCE_DIR) + "/fuzz/corpus/image/342879625affe381a3094d6ce7ca42b7aa556b01",
                     std::ios::binary);
    seed.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  REQUIRE(seed.size() == 201);
  const auto path = scratch("runaway_chlist.exr");
  std::ofstream(path, std::ios::binary) << seed.substr(1);  // its first byte chose the extension
  std::string message;
  int w = 0, h = 0;
  CHECK(error_of([&] { plb::image_dimensions(path.string(), w, h); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("the channel list 'channels' runs past its size") != std::string::npos);
  // a real file whose data window is patched to 70000 x 3: refused by the walk, before OpenEXR
  // sizes a buffer by it (and a window of the same count of pixels inside the limits still reads)
  const auto good = scratch("window.exr");
  plb::write_grey(good.string(), 5, 3, std::vector<float>(15, 0.25f));
  std::string data;
  {
    std::ifstream in(good, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const size_t at = data.find(std::string("dataWindow\0box2i\0", 17));
  REQUIRE(at != std::string::npos);
  const size_t xmax = at + 17 + 4 + 8;  // after the name, the type, the size and xMin, yMin
  REQUIRE(data[xmax] == 4);             // xMax of a 5-pixel row
  const auto wide = scratch("wide_window.exr");
  data[xmax] = char(0x6f), data[xmax + 1] = char(0x11), data[xmax + 2] = char(0x01);  // 69999
  std::ofstream(wide, std::ios::binary) << data;
  CHECK(error_of([&] { plb::image_dimensions(wide.string(), w, h); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("a data window of 70000x3 pixels") != std::string::npos);
  CHECK(plb::read_luminance(good.string()).width == 5);
}

TEST_CASE("images are read a strip at a time: tiled files, hostile sizes, volumes (fuzzing)", "[io][hostile]") {
  // a tiled TIFF (16 x 16 tiles) of 40 x 21 pixels reads back as written
  const auto tiled = scratch("tiled.tif");
  {
    auto out = OIIO::ImageOutput::create(tiled.string());
    REQUIRE(out);
    OIIO::ImageSpec spec(40, 21, 1, OIIO::TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = 16;
    REQUIRE(out->open(tiled.string(), spec));
    std::vector<float> v(40 * 21);
    for (size_t i = 0; i < v.size(); ++i) v[i] = float(i % 97) / 96.f;
    REQUIRE(out->write_image(OIIO::TypeDesc::FLOAT, v.data()));
    REQUIRE(out->close());
  }
  const plb::GreyImage t = plb::read_luminance(tiled.string());
  REQUIRE(t.pixels.size() == 40u * 21u);
  for (size_t i = 0; i < t.pixels.size(); ++i) REQUIRE(t.pixels[i] == float(i % 97) / 96.f);  // floats stored exactly
  // a 21-byte PPM that claims 16384 x 16384 RGB pixels (2^28, the limit): before, 3 GB of floats
  // were allocated before its first row failed; now one strip of about 2^20 values
  const auto ppm = scratch("claims_2_28.ppm");
  std::ofstream(ppm, std::ios::binary) << "P6\n16384 16384\n255\nabc";
  struct rusage before {}, after {};
  getrusage(RUSAGE_SELF, &before);
  CHECK(error_of([&] { plb::read_luminance(ppm.string()); }) == PLB_ERROR_IO);
  getrusage(RUSAGE_SELF, &after);
  CHECK(after.ru_maxrss - before.ru_maxrss < 256 * 1024);  // KiB: far below the 3 GB of before
  // sides: 65536 pixels are read, 65537 refused (an OpenEXR file claiming 6.9 million x 17
  // pixels decoded each 16-row block once per row: 3 s)
  for (int side : {65536, 65537}) {
    const auto pgm = scratch("wide.pgm");
    std::ofstream(pgm, std::ios::binary) << "P5\n" << side << " 1\n255\n" << std::string(size_t(side), '\x40');
    if (side == 65536) {
      CHECK(plb::read_luminance(pgm.string()).pixels.size() == 65536u);
    } else {
      std::string message;
      CHECK(error_of([&] { plb::read_luminance(pgm.string()); }, &message) == PLB_ERROR_IO);
      CHECK(message.find("too large (65537x1x1)") != std::string::npos);
    }
  }
  // a DDS volume texture of 4 x 4 x 2: OpenImageIO reads both slices into the buffer of one
  // (16 floats past its end, unseen by AddressSanitizer inside the uninstrumented reader);
  // volumes are refused
  const auto dds = scratch("volume.dds");
  {
    const auto u32 = [](uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
    std::string d = "DDS " + u32(124) + u32(0x801007) + u32(4) + u32(4) + u32(4) + u32(2) + u32(0) + std::string(44, '\0');
    d += u32(32) + u32(0x20000) + u32(0) + u32(8) + u32(0xff) + u32(0) + u32(0) + u32(0);  // 8-bit luminance
    d += u32(0x1008) + u32(0x200000) + u32(0) + u32(0) + u32(0) + std::string(32, '\x80');  // caps2: volume
    std::ofstream(dds, std::ios::binary) << d;
  }
  int w = 0, h = 0;
  std::string message;
  CHECK(error_of([&] { plb::image_dimensions(dds.string(), w, h); }, &message) == PLB_ERROR_IO);
  CHECK(message.find("is a volume (2 slices)") != std::string::npos);
  CHECK(error_of([&] { plb::read_luminance(dds.string()); }) == PLB_ERROR_IO);
}
