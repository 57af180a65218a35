// Strokes as data and images for compositing (issue 14) through the shared library's public
// header only: a batch's dabs and strokes, a render's strokes handed out as it draws, the SVG
// writer's checks, reports and options of 0.1.0's size, and the save options' checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "plumbago/plumbago.h"

namespace fs = std::filesystem;

namespace {
PlbError take(PlbDevice dev) { return plbGetDeviceError(dev, nullptr); }

struct Fixture {
  PlbDevice dev = plbNewDevice(std::getenv("PLB_TEST_DEVICE") ? std::getenv("PLB_TEST_DEVICE") : "opencl");
  ~Fixture() { plbReleaseDevice(dev); }
};

PlbPencil pencil_of(PlbDevice dev, const char* grade) {
  PlbPencil p = plbNewPencil(dev);
  REQUIRE(plbSetPencilString(p, "grade", grade) == PLB_ERROR_NONE);
  REQUIRE(plbCommitPencil(p) == PLB_ERROR_NONE);
  return p;
}

std::vector<PlbDab> dabs_of(PlbBatch b) {
  std::vector<PlbDab> d(plbGetBatchSize(b));
  REQUIRE(plbGetBatchDabs(b, 0, d.data(), d.size()) == PLB_ERROR_NONE);
  return d;
}
std::vector<PlbStroke> strokes_of(PlbBatch b) {
  std::vector<PlbStroke> s(plbGetBatchStrokeCount(b));
  REQUIRE(plbGetBatchStrokes(b, 0, s.data(), s.size()) == PLB_ERROR_NONE);
  return s;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("a batch's dabs and strokes as data", "[strokes]") {
  Fixture f;
  PlbPencil pen = pencil_of(f.dev, "2B");
  PlbBatch b = plbNewBatch(f.dev);
  // a dab added alone: data, but no stroke
  REQUIRE(plbBatchAddDab(b, pen, 10.5f, 20.5f, 0.6f, 30.f, 45.f) == PLB_ERROR_NONE);
  CHECK(plbGetBatchStrokeCount(b) == 0);
  PlbDab d = dabs_of(b)[0];
  CHECK(d.x == 10.5f);
  CHECK(d.y == 20.5f);
  CHECK(d.pressure == 0.6f);
  CHECK(d.slant == 30.f);
  CHECK(d.rotation == 45.f);
  CHECK(d.size == 1.f);
  CHECK(d.tool == PLB_PENCIL);
  CHECK(std::string(d.grade) == "2B");
  // the typical point is a circle of radius 0.22 lead diameters; a 2B's lead is 2 + 2 * 12/18 mm
  // thick (docs/model.md); the slant stretches it by 1/cos(30 degrees)
  const double point = plbGetPencilFloat(pen, "point_size");
  CHECK(d.width == Approx(2 * 0.22 * point * (2 + 2 * 12.0 / 18) / std::cos(30 * 3.14159265358979 / 180)).epsilon(1e-5));

  // a stroke: one, its dabs after the first
  REQUIRE(plbBatchAddStrokeJSON(b, pen, R"({"points": [[4, 4], [24, 4]], "curve": "polyline"})") == PLB_ERROR_NONE);
  std::vector<PlbStroke> s = strokes_of(b);
  REQUIRE(s.size() == 1);
  CHECK(s[0].firstDab == 1);
  CHECK(s[0].dabCount == plbGetBatchSize(b) - 1);
  CHECK(s[0].dabCount == 21);  // 20 cells at spacing 1, both ends
  CHECK(s[0].kind == PLB_STROKE_LINE);
  CHECK(s[0].edge == -1);
  CHECK(s[0].step == -1);
  CHECK(s[0].region == -1);

  // a hatching mark whose clip (a U) lifts each stroke over the gap: two strokes per line
  const size_t before = plbGetBatchSize(b);
  REQUIRE(plbBatchAddStrokeJSON(b, pen, R"({"type": "hatching", "path": [[40, 20], [60, 20]], "extent": 30,
      "d": 0.25, "l": 1, "theta": 0, "noise": 0,
      "clip": [[30, 0], [70, 0], [70, 50], [30, 50], [30, 27], [65, 27], [65, 13], [30, 13]]})") == PLB_ERROR_NONE);
  s = strokes_of(b);
  std::vector<PlbDab> all = dabs_of(b);
  REQUIRE(s.size() > 3);
  size_t mark_dabs = 0;
  for (size_t k = 1; k < s.size(); ++k) {
    INFO("stroke " << k);
    CHECK(s[k].kind == PLB_STROKE_HATCHING);
    CHECK(s[k].firstDab == s[k - 1].firstDab + s[k - 1].dabCount);  // contiguous, in order
    mark_dabs += s[k].dabCount;
    // within a stroke the dabs are one spacing apart: no stroke spans the gap the clip cut
    for (uint64_t i = s[k].firstDab + 1; i < s[k].firstDab + s[k].dabCount; ++i)
      CHECK(std::hypot(all[i].x - all[i - 1].x, all[i].y - all[i - 1].y) < 1.01);
  }
  CHECK(mark_dabs == plbGetBatchSize(b) - before);
  // each line of the mark crosses the gap (y 13 to 27) once: twice as many strokes as lines
  size_t lines = 0;
  for (size_t k = 1; k < s.size(); ++k) lines += all[s[k].firstDab].y < 13;
  CHECK(s.size() - 1 == 2 * lines);

  // a stroke that fails adds no stroke; bad ranges and NULLs are errors
  CHECK(plbBatchAddStrokeJSON(b, pen, R"({"points": [[1, 2], [3]]})") == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetBatchStrokeCount(b) == s.size());
  PlbDab one;
  CHECK(plbGetBatchDabs(b, plbGetBatchSize(b), &one, 1) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetBatchDabs(b, 0, nullptr, 1) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetBatchDabs(b, plbGetBatchSize(b), nullptr, 0) == PLB_ERROR_NONE);
  PlbStroke st;
  CHECK(plbGetBatchStrokes(b, 1, &st, s.size()) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetBatchStrokes(nullptr, 0, &st, 1) == PLB_ERROR_INVALID_HANDLE);
  CHECK(plbGetBatchStrokeCount(nullptr) == 0);
  take(nullptr);
  take(f.dev);
  // a tool's dabs say so, without a grade
  PlbPencil eraser = plbNewPencil(f.dev);
  REQUIRE(plbSetPencilString(eraser, "tool", "eraser") == PLB_ERROR_NONE);
  REQUIRE(plbCommitPencil(eraser) == PLB_ERROR_NONE);
  REQUIRE(plbBatchAddDab(b, eraser, 5.f, 5.f, 1.f, 0.f, 0.f) == PLB_ERROR_NONE);
  REQUIRE(plbGetBatchDabs(b, plbGetBatchSize(b) - 1, &one, 1) == PLB_ERROR_NONE);
  CHECK(one.tool == PLB_ERASER);
  CHECK(std::string(one.grade).empty());
  CHECK(one.pencil == 1);  // the batch's second pencil state
  CHECK(plbClearBatch(b) == PLB_ERROR_NONE);
  CHECK(plbGetBatchStrokeCount(b) == 0);
  plbReleasePencil(eraser);
  plbReleaseBatch(b);
  plbReleasePencil(pen);
}

namespace {
// What the strokes callback saw.
struct Seen {
  std::vector<PlbStroke> strokes;
  std::vector<PlbDab> dabs;
  std::vector<std::string> names;
  bool ranges_ok = true;
  int calls = 0, cancel_after = -1;
};
int seen_strokes(void* user, const char* name, const PlbStroke* s, size_t n, const PlbDab* d, size_t m) {
  Seen& seen = *static_cast<Seen*>(user);
  ++seen.calls;
  const uint64_t base = seen.dabs.size();
  uint64_t in_strokes = 0;
  for (size_t i = 0; i < n; ++i) {
    seen.ranges_ok = seen.ranges_ok && s[i].firstDab + s[i].dabCount <= m;
    in_strokes += s[i].dabCount;
    PlbStroke k = s[i];
    k.firstDab += base;
    seen.strokes.push_back(k);
    seen.names.push_back(name ? name : "(null)");
  }
  seen.ranges_ok = seen.ranges_ok && in_strokes == m;  // in renders every dab is in a stroke
  seen.dabs.insert(seen.dabs.end(), d, d + m);
  return seen.calls != seen.cancel_after;
}
}  // namespace

TEST_CASE("a render hands out its strokes as it draws them; the report counts them", "[strokes][render]") {
  Fixture f;
  REQUIRE(plbWriteDemoModels(".") == PLB_ERROR_NONE);
  const char* scene = R"({"model": "cube.obj", "paper": {"size_mm": 19.2}, "steps": [
      {"name": "sketch", "outline": "sketchy"},
      {"name": "mass", "shading": "mass"},
      {"name": "lines", "outline": "uniform", "shading": "hatching"}]})";
  PlbRenderOptions opt;
  plbDefaultRenderOptions(&opt);
  CHECK(opt.strokes == nullptr);
  Seen seen;
  opt.strokes = seen_strokes;
  opt.strokesUserPtr = &seen;
  PlbRenderReport rep{};
  rep.size = sizeof rep;
  PlbPaper paper = nullptr;
  REQUIRE(plbRenderSceneJSON(f.dev, scene, ".", &opt, &paper, &rep) == PLB_ERROR_NONE);
  CHECK(seen.ranges_ok);
  REQUIRE(rep.outlineStrokes > 0);
  REQUIRE(rep.shadingStrokes > 0);
  CHECK(seen.strokes.size() == rep.outlineStrokes + rep.shadingStrokes);
  uint64_t outline_dabs = 0, shading_dabs = 0, outline = 0;
  int last_step = 0;
  for (const PlbStroke& s : seen.strokes) {
    CHECK(s.step >= last_step);  // in drawing order
    last_step = s.step;
    CHECK(s.repeat == 0);
    if (s.kind == PLB_STROKE_OUTLINE) {
      ++outline, outline_dabs += s.dabCount;
      CHECK(s.edge >= PLB_EDGE_BOUNDARY);
      CHECK(s.edge <= PLB_EDGE_SHADOW);
      CHECK(s.region == -1);
      CHECK(s.step != 1);  // the mass step draws no outline
    } else {
      shading_dabs += s.dabCount;
      // mass is laid in zigzags, hatching in hatching marks (table 6.2), each in a region
      CHECK(s.kind == (s.step == 1 ? PLB_STROKE_ZIGZAG : PLB_STROKE_HATCHING));
      CHECK(s.region >= 0);
      CHECK(s.step != 0);
    }
  }
  CHECK(outline == rep.outlineStrokes);
  CHECK(outline_dabs == rep.outlineDabs);
  CHECK(shading_dabs == rep.shadingDabs);
  CHECK(seen.names.front() == "sketch");
  CHECK(seen.names.back() == "lines");
  // the report as JSON counts them too
  const std::string json = plbGetRenderReportJSON(&rep);
  CHECK(json.find("\"outline_strokes\": " + std::to_string(rep.outlineStrokes)) != std::string::npos);

  // the strokes as SVG, one path each
  const std::string svg = (fs::absolute("render_strokes.svg")).string();
  PlbSvgOptions so;
  plbDefaultSvgOptions(&so);
  CHECK(so.size == sizeof so);
  CHECK(so.millimetres == 0);
  const char* names[] = {"sketch", "mass", "lines"};
  so.stepNames = names;
  so.stepNameCount = 3;
  const float dpi = plbGetPaperFloat(paper, "dpi");
  REQUIRE(plbWriteStrokesSVG(svg.c_str(), rep.width, rep.height, dpi, seen.strokes.data(), seen.strokes.size(),
                             seen.dabs.data(), seen.dabs.size(), &so) == PLB_ERROR_NONE);
  const std::string text = text_of(svg);
  CHECK(text.rfind("<?xml", 0) == 0);
  CHECK(count_of(text, "<path ") == seen.strokes.size());
  CHECK(text.find("inkscape:label=\"step 2 (mass)\"") != std::string::npos);
  CHECK(text.find("inkscape:label=\"shading: zigzag\"") != std::string::npos);
  CHECK(text.find("xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"") != std::string::npos);
  // 96 cells at the paper's dpi, in mm
  char mm[32];
  std::snprintf(mm, sizeof mm, "%.3f", std::max(rep.width, rep.height) * 25.4 / dpi);
  std::string mm_text = mm;  // the writer drops trailing zeros (19.2 mm: 96 cells at 127 dpi)
  while (mm_text.back() == '0') mm_text.pop_back();
  if (mm_text.back() == '.') mm_text.pop_back();
  CHECK(text.find("=\"" + mm_text + "mm\"") != std::string::npos);
  fs::remove(svg);
  plbReleasePaper(paper);

  // the callback cancels
  seen = Seen{};
  seen.cancel_after = 2;
  CHECK(plbRenderSceneJSON(f.dev, scene, ".", &opt, &paper, nullptr) == PLB_ERROR_CANCELLED);
  CHECK(seen.calls == 2);
  take(f.dev);
}

TEST_CASE("options and reports of 0.1.0's size are read and filled up to their size", "[strokes][render]") {
  Fixture f;
  REQUIRE(plbWriteDemoModels(".") == PLB_ERROR_NONE);
  // 0.1.0's structs ended before the fields added since; the bytes past them must stay as they were
  struct OldOptions {
    PlbRenderOptions o;
    unsigned char tail[64];
  } old_opt;
  std::memset(&old_opt, 0xab, sizeof old_opt);
  plbDefaultRenderOptions(&old_opt.o);
  old_opt.o.size = offsetof(PlbRenderOptions, up);
  old_opt.o.paperSize = 64;
  old_opt.o.dpi = 10;  // 0.1.0's options have no paperMm: the A5 paper at 10 dpi is 83 cells
  // garbage where a newer caller has its strokes callback: never read
  std::memset(reinterpret_cast<unsigned char*>(&old_opt.o) + offsetof(PlbRenderOptions, up), 0xab,
              sizeof(PlbRenderOptions) - offsetof(PlbRenderOptions, up));
  struct OldReport {
    PlbRenderReport r;
    unsigned char tail[64];
  } old_rep;
  std::memset(&old_rep, 0xcd, sizeof old_rep);
  old_rep.r.size = offsetof(PlbRenderReport, outlineStrokes);
  PlbPaper paper = nullptr;
  REQUIRE(plbRenderScene(f.dev, "cube.obj", &old_opt.o, &paper, &old_rep.r) == PLB_ERROR_NONE);
  CHECK(std::max(old_rep.r.width, old_rep.r.height) == 83);
  CHECK(old_rep.r.outlineDabs > 0);
  CHECK(old_rep.r.size == offsetof(PlbRenderReport, outlineStrokes));
  const unsigned char* past = reinterpret_cast<const unsigned char*>(&old_rep.r) + offsetof(PlbRenderReport, outlineStrokes);
  bool untouched = true;
  for (size_t i = 0; i < sizeof(old_rep) - offsetof(PlbRenderReport, outlineStrokes); ++i) untouched = untouched && past[i] == 0xcd;
  CHECK(untouched);
  // such a report also reads back as JSON (the newer counts as 0)
  const char* json = plbGetRenderReportJSON(&old_rep.r);
  REQUIRE(json);
  CHECK(std::string(json).find("\"outline_strokes\": 0") != std::string::npos);
  plbReleasePaper(paper);
  // smaller than 0.1.0's is still refused
  old_rep.r.size = offsetof(PlbRenderReport, outlineStrokes) - 1;
  CHECK(plbRenderScene(f.dev, "cube.obj", nullptr, &paper, &old_rep.r) == PLB_ERROR_INVALID_ARGUMENT);
  old_opt.o.size = offsetof(PlbRenderOptions, up) - 1;
  CHECK(plbRenderScene(f.dev, "cube.obj", &old_opt.o, &paper, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  take(f.dev);
}

TEST_CASE("the SVG writer refuses bad input and leaves no file", "[strokes]") {
  const fs::path dir = fs::absolute("svg_checks");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "s.svg").string();
  PlbDab d[2]{};
  d[0].x = 1, d[0].y = 1, d[0].pressure = 0.5f, d[0].width = 1, std::strcpy(d[0].grade, "HB");
  d[1] = d[0], d[1].x = 5;
  PlbStroke s{};
  s.firstDab = 0, s.dabCount = 2, s.step = -1, s.edge = -1, s.region = -1;
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, &s, 1, d, 2, nullptr) == PLB_ERROR_NONE);
  CHECK(count_of(text_of(path), "<path ") == 1);
  take(nullptr);
  PlbStroke past = s;
  past.firstDab = 1;  // its second dab would be d[2]
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, &past, 1, d, 2, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  past = s, past.dabCount = 0;
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, &past, 1, d, 2, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteStrokesSVG(path.c_str(), 0, 8, 150, &s, 1, d, 2, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 0, &s, 1, d, 2, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, NAN, &s, 1, d, 2, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, nullptr, 1, d, 2, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteStrokesSVG(nullptr, 8, 8, 150, &s, 1, d, 2, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  PlbDab nan_dab[2] = {d[0], d[1]};
  nan_dab[1].y = NAN;
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, &s, 1, nan_dab, 2, nullptr) == PLB_ERROR_OUT_OF_RANGE);
  PlbSvgOptions so;
  plbDefaultSvgOptions(&so);
  so.size = 4;
  CHECK(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, &s, 1, d, 2, &so) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteStrokesSVG((dir / "no" / "s.svg").string().c_str(), 8, 8, 150, &s, 1, d, 2, nullptr) == PLB_ERROR_IO);
  const char* msg = nullptr;
  CHECK(plbGetDeviceError(nullptr, &msg) == PLB_ERROR_INVALID_ARGUMENT);  // the first error is kept
  CHECK(std::string(msg).find("stroke 0") != std::string::npos);
  // a step name with XML's special characters is escaped
  const char* names[] = {"a <b> & \"c\""};
  plbDefaultSvgOptions(&so);
  so.stepNames = names;
  so.stepNameCount = 1;
  s.step = 0;
  REQUIRE(plbWriteStrokesSVG(path.c_str(), 8, 8, 150, &s, 1, d, 2, &so) == PLB_ERROR_NONE);
  CHECK(text_of(path).find("step 1 (a &lt;b&gt; &amp; &quot;c&quot;)") != std::string::npos);
  // only the good file is left
  size_t files = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++files;
  CHECK(files == 1);
  fs::remove_all(dir);
}

TEST_CASE("save options: defaults, and what a format cannot store is refused", "[io]") {
  Fixture f;
  PlbSaveOptions o;
  plbDefaultSaveOptions(&o);
  CHECK(o.size == sizeof o);
  CHECK(o.bits == 0);
  CHECK(o.alpha == 0);
  CHECK(o.tint == 0);
  CHECK(o.paper[0] == 1.f);
  CHECK(o.graphite[0] == Approx(0x33 / 255.0));
  CHECK(o.graphite[2] == Approx(0x3b / 255.0));
  const fs::path dir = fs::absolute("save_options");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto at = [&](const char* name) { return (dir / name).string(); };
  const float px[4] = {0.f, 0.25f, 0.5f, 1.f};
  // every format OpenImageIO writes, by extension, with its default depth
  for (const char* name : {"a.png", "a.jpg", "a.jpeg", "a.webp", "a.tif", "a.exr", "a.bmp", "a.tga", "a.pgm"}) {
    INFO(name);
    CHECK(plbWriteImage(at(name).c_str(), 2, 2, px, nullptr) == PLB_ERROR_NONE);
    int w = 0, h = 0;
    CHECK(plbReadImageLuminance(at(name).c_str(), &w, &h, nullptr, 0) == PLB_ERROR_NONE);
    CHECK((w == 2 && h == 2));
  }
  // what the format cannot store
  o.alpha = 1;
  CHECK(plbWriteImage(at("alpha.jpg").c_str(), 2, 2, px, &o) == PLB_ERROR_INVALID_ARGUMENT);
  const char* msg = nullptr;
  CHECK(plbGetDeviceError(nullptr, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(msg).find("alpha") != std::string::npos);
  plbDefaultSaveOptions(&o);
  o.bits = 16;
  CHECK(plbWriteImage(at("deep.jpg").c_str(), 2, 2, px, &o) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbGetDeviceError(nullptr, &msg) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(msg).find("16 bits") != std::string::npos);
  CHECK(plbWriteImage(at("deep.webp").c_str(), 2, 2, px, &o) == PLB_ERROR_INVALID_ARGUMENT);
  o.bits = 8;
  CHECK(plbWriteImage(at("shallow.exr").c_str(), 2, 2, px, &o) == PLB_ERROR_INVALID_ARGUMENT);
  // bad options
  o.bits = 12;
  CHECK(plbWriteImage(at("x.png").c_str(), 2, 2, px, &o) == PLB_ERROR_OUT_OF_RANGE);
  plbDefaultSaveOptions(&o);
  o.alpha = o.tint = 1;
  CHECK(plbWriteImage(at("x.png").c_str(), 2, 2, px, &o) == PLB_ERROR_INVALID_ARGUMENT);
  plbDefaultSaveOptions(&o);
  o.tint = 1;
  o.paper[1] = NAN;
  CHECK(plbWriteImage(at("x.png").c_str(), 2, 2, px, &o) == PLB_ERROR_OUT_OF_RANGE);
  o.paper[1] = 1.5f;
  CHECK(plbWriteImage(at("x.png").c_str(), 2, 2, px, &o) == PLB_ERROR_OUT_OF_RANGE);
  plbDefaultSaveOptions(&o);
  o.size = 4;
  CHECK(plbWriteImage(at("x.png").c_str(), 2, 2, px, &o) == PLB_ERROR_INVALID_ARGUMENT);
  // names OpenImageIO writes no file by
  CHECK(plbWriteImage(at("x.svg").c_str(), 2, 2, px, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteImage(at("x.null").c_str(), 2, 2, px, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteImage(at("noextension").c_str(), 2, 2, px, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteImage(at("x.png").c_str(), 0, 2, px, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbWriteImage(at("x.png").c_str(), 2, 2, nullptr, nullptr) == PLB_ERROR_INVALID_ARGUMENT);
  take(nullptr);
  // a refused file leaves nothing behind: the formats' files only
  size_t files = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++files;
  CHECK(files == 9);
  // the paper's entry points: the same checks, fields to .exr only
  PlbPaper p = plbNewPaper(f.dev, 8, 8);
  REQUIRE(plbCommitPaper(p) == PLB_ERROR_NONE);
  plbDefaultSaveOptions(&o);
  o.alpha = 1;
  CHECK(plbSavePaperImageWithOptions(p, at("paper.png").c_str(), &o) == PLB_ERROR_NONE);
  CHECK(plbSavePaperImageWithOptions(p, at("paper.jpg").c_str(), &o) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSavePaperImageWithOptions(p, nullptr, &o) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSavePaperImageWithOptions(p, at("plain.png").c_str(), nullptr) == PLB_ERROR_NONE);
  CHECK(plbSavePaperFields(p, at("fields.exr").c_str()) == PLB_ERROR_NONE);
  CHECK(plbSavePaperFields(p, at("fields.png").c_str()) == PLB_ERROR_INVALID_ARGUMENT);
  CHECK(plbSavePaperFields(nullptr, at("fields.exr").c_str()) == PLB_ERROR_INVALID_HANDLE);
  take(nullptr);
  take(f.dev);
  PlbPaper raw = plbNewPaper(f.dev, 8, 8);  // not committed
  CHECK(plbSavePaperFields(raw, at("raw.exr").c_str()) == PLB_ERROR_INVALID_OPERATION);
  take(f.dev);
  plbReleasePaper(raw);
  plbReleasePaper(p);
  fs::remove_all(dir);
}
