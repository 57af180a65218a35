#include "swatch.h"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "labels.h"

namespace plbcli {

namespace {
// A white sheet that paper renderings are pasted into.
struct Sheet {
  int width, height;
  bool labels = true;
  std::vector<float> px;
  Sheet(int w, int h) : width(w), height(h), px(size_t(w) * size_t(h), 1.f) {}
  void paste(const std::vector<float>& img, int iw, int ih, int sx, int sy, int x, int y, int w, int h) {
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        int dx = x + i, dy = y + j, ix = sx + i, iy = sy + j;
        if (dx < 0 || dy < 0 || dx >= width || dy >= height || ix >= iw || iy >= ih) continue;
        px[size_t(dy) * width + dx] = img[size_t(iy) * iw + ix];
      }
  }
  // A label with the top of its capitals at y, drawn smaller where it would pass max_width
  // pixels (0: the sheet's right edge).
  void text(int x, int y, const std::string& s, int max_width = 0) {
    if (labels) draw_label(px, width, height, x, y, s, max_width);
  }
  void save(const std::string& path) const { plumbago::write_image(path, width, height, px); }
};

plumbago::Pencil pencil(const plumbago::Device& dev, const char* grade, const char* tip, float size = 1.f) {
  plumbago::Pencil p(dev);
  p.set("grade", grade).set("tip", tip).set("point_size", size).commit();
  return p;
}

plumbago::Paper paper(const plumbago::Device& dev, int w, int h, const char* texture, unsigned seed,
                      float dpi, float weight) {
  plumbago::Paper p(dev, w, h);
  p.set("texture", texture).set("seed", int(seed & 0x7fffffff)).set("dpi", dpi).set("weight", weight).commit();
  return p;
}

std::string pressure_label(float p) {
  char b[16];
  std::snprintf(b, sizeof b, "P.%d", int(std::lround(p * 10)));
  return b;
}
}  // namespace

void rub_square(plumbago::Batch& batch, const plumbago::Pencil& pen, float x0, float y0, float side,
                float angle, float pressure, float spacing, float slant) {
  const float a = angle * 3.14159265f / 180.f;
  const float dx = std::cos(a), dy = std::sin(a), nx = -dy, ny = dx;
  const float cx = x0 + side / 2, cy = y0 + side / 2, reach = side * 0.7072f;
  std::vector<float> rec;
  int line = 0;
  for (float o = -reach; o <= reach; o += spacing, ++line) {
    for (float t = -reach; t <= reach; t += 1.f) {
      float tt = (line % 2) ? -t : t;  // back and forth
      float x = cx + o * nx + tt * dx, y = cy + o * ny + tt * dy;
      if (x < x0 + 1 || y < y0 + 1 || x > x0 + side - 1 || y > y0 + side - 1) continue;
      rec.insert(rec.end(), {x, y, pressure, slant, angle});
    }
  }
  if (!rec.empty()) batch.add_dabs(pen, rec.data(), rec.size() / 5);
}

namespace {
// The sheet's layout and what its sections share: the device, the options and the dab count.
struct SwatchSheet {
  const plumbago::Device& dev;
  const SwatchOptions& opt;
  // the library's grades and procedural paper presets: a block of every grade on each preset
  const std::vector<std::string> grade_names = plumbago::names(plumbago::NameSet::Grade);
  const std::vector<std::string> presets = plumbago::names(plumbago::NameSet::PaperPreset);
  const int grade_count = int(grade_names.size()), preset_count = int(presets.size());
  const int S, gap = 8, label = 10, left = 84, top = 24;
  const int cellw, cellh, gridw, sheet_w, block_h, ey, big;
  Sheet sheet;
  long dabs = 0;

  SwatchSheet(const plumbago::Device& d, const SwatchOptions& o)
      : dev(d), opt(o), S(o.size), cellw(S + gap), cellh(S + label + gap), gridw(grade_count * cellw),
        sheet_w(left + gridw + gap), block_h(top + 3 * cellh), ey(top + preset_count * block_h),
        big(2 * S), sheet(sheet_w, preset_count * block_h + extra_height() + top) {
    sheet.labels = o.labels;
  }
  int extra_height() const {
    return top + 2 * (2 * S + label + gap) + gap + top + 2 * S + label + gap + 2 * (top + 2 * S + label + gap);
  }
  // Reports section i (from 1) of the preset blocks and the four sections after them.
  void progress(const std::string& what, int i) const {
    if (!opt.quiet) std::fprintf(stderr, "swatch: [%d/%d] %s\n", i, preset_count + 4, what.c_str());
  }
  void apply(plumbago::Paper& pap, const plumbago::Batch& batch) {
    pap.apply(batch);
    dabs += long(batch.size());
  }
  // Pastes a whole w x h paper's intensity at (x, y).
  void paste(const plumbago::Paper& pap, int w, int h, int x, int y) {
    sheet.paste(pap.read(plumbago::Field::Intensity), w, h, 0, 0, x, y, w, h);
  }
  // Labels a row of big swatches, one every big + gap cells from x.
  void labels(int x, int y, std::initializer_list<const char*> names) {
    int i = 0;
    for (const char* n : names) sheet.text(x + i++ * (big + gap), y, n, big + gap - 2);
  }
  plumbago::Pencil tool(const char* kind, float width_mm) const {
    plumbago::Pencil t(dev);
    t.set("tool", kind).set("width_mm", width_mm).commit();
    return t;
  }
  void add_stroke(plumbago::Paper& pap, const char* grade, const char* tip, const std::string& json) {
    plumbago::Pencil p(dev);
    p.set("grade", grade).set("tip", tip).commit();
    plumbago::Batch b(dev);
    try {
      b.add_stroke(p, json);
    } catch (const plumbago::ApiError& e) {
      throw std::runtime_error(std::string("swatch stroke: ") + e.what());
    }
    apply(pap, b);
  }

  void grades(int pi);
  void layering();
  void damage();
  void blenders();
  void strokes();
  void character_strokes(plumbago::Paper& pap, double colw);
  void marks(plumbago::Paper& pap, int w);
};

const float kPressures[3] = {0.3f, 0.6f, 0.9f};

// 1. every grade at three pressures on one paper preset
void SwatchSheet::grades(int pi) {
  const char* pressure_names[3] = {"LIGHT", "MEDIUM", "FIRM"};
  progress(presets[size_t(pi)] + " paper, " + std::to_string(3 * grade_count) + " swatches", pi + 1);
  plumbago::Paper pap = paper(dev, gridw, 3 * cellh, presets[size_t(pi)].c_str(), opt.seed + unsigned(pi), opt.dpi, 0.3f);
  plumbago::Batch batch(dev);
  std::vector<plumbago::Pencil> pens;
  for (int g = 0; g < grade_count; ++g) pens.push_back(pencil(dev, grade_names[size_t(g)].c_str(), "typical"));
  for (int r = 0; r < 3; ++r)
    for (int g = 0; g < grade_count; ++g)
      rub_square(batch, pens[size_t(g)], float(g * cellw), float(r * cellh), float(S), 45.f,
                 kPressures[r], 2.f, 30.f);
  apply(pap, batch);
  auto I = pap.read(plumbago::Field::Intensity);
  const int by = top + pi * block_h;
  std::string title = presets[size_t(pi)];
  for (auto& ch : title) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  sheet.text(8, by - 12 + 4, title + " PAPER");
  for (int r = 0; r < 3; ++r) {
    sheet.text(8, by + r * cellh + S / 2 - 8, pressure_names[r], left - 10);
    sheet.text(8, by + r * cellh + S / 2 + 2, pressure_label(kPressures[r]), left - 10);
    for (int g = 0; g < grade_count; ++g) {
      int x = left + g * cellw, y = by + r * cellh;
      sheet.paste(I, gridw, 3 * cellh, g * cellw, r * cellh, x, y, S, S);
      sheet.text(x, y + S + 2, grade_names[size_t(g)] + " " + pressure_label(kPressures[r]).substr(1), cellw - 2);
    }
  }
}

// 2. layering (fig. 3.25): soft then hard at a crossed angle, and hard then soft
void SwatchSheet::layering() {
  progress("layering, soft over hard and hard over soft (fig. 3.25)", preset_count + 1);
  const int w = 2 * (big + gap), h = big;
  plumbago::Paper pap = paper(dev, w, h, "semi-rough", opt.seed + 11, opt.dpi, 0.3f);
  plumbago::Batch batch(dev);
  auto soft = pencil(dev, "6B", "broad"), hard = pencil(dev, "6H", "broad");
  const float first = float(big) * 0.65f;
  // left: 6B at 0 degrees over the left part, then 6H at 60 degrees over the right part
  rub_square(batch, soft, 0, 0, first, 0.f, 0.35f, 2.f, 45.f);
  rub_square(batch, hard, float(big) - first, float(big) - first, first, 60.f, 0.35f, 2.f, 55.f);
  // right: 6H first, then 6B
  const float ox = float(big + gap);
  rub_square(batch, hard, ox, 0, first, 0.f, 0.35f, 2.f, 45.f);
  rub_square(batch, soft, ox + float(big) - first, float(big) - first, first, 60.f, 0.35f, 2.f, 55.f);
  apply(pap, batch);
  sheet.text(8, ey - 8, "LAYERS (FIG. 3.25), BROAD POINT, SLANT 45", left + 2 * (big + gap) + 4 * gap - 8 - gap);
  paste(pap, w, h, left, ey + 4);
  labels(left, ey + 4 + h + 2, {"6B THEN 6H", "6H THEN 6B"});
}

// 3. paper damage (fig. 3.27): 8H firm then HB light on rough paper, without and with damage
void SwatchSheet::damage() {
  progress("paper damage, 8H firm then HB light (fig. 3.27)", preset_count + 2);
  const int x0 = left + 2 * (big + gap) + 4 * gap;
  sheet.text(x0, ey - 8, "DAMAGE (FIG. 3.27): 8H FIRM, THEN HB LIGHT; ROUGH PAPER");
  for (int damaged = 0; damaged < 2; ++damaged) {
    const int w = 2 * (big + gap), h = big;
    plumbago::Paper pap = paper(dev, w, h, "rough", opt.seed + 21, opt.dpi, damaged ? 0.5f : 0.f);
    auto hard = pencil(dev, "8H", "broad"), soft = pencil(dev, "HB", "broad");
    for (int col = 0; col < 2; ++col) {
      const int passes = col ? 4 : 1;  // first applied, and after a while
      plumbago::Batch batch(dev);
      for (int k = 0; k < passes; ++k) rub_square(batch, hard, float(col * (big + gap)), 0, float(big), 0.f, 0.9f, 2.f, 30.f);
      for (int k = 0; k < passes; ++k) rub_square(batch, soft, float(col * (big + gap)), 0, float(big), 90.f, 0.3f, 2.f, 30.f);
      apply(pap, batch);
    }
    const int y = ey + 4 + damaged * (big + label + gap);
    paste(pap, w, h, x0, y);
    sheet.text(x0 + w + gap, y + h / 2 - 4, damaged ? "WEIGHT 0.5: DAMAGE" : "WEIGHT 0: NO DAMAGE");
    labels(x0, y + h + 2, {"1 PASS", "4 PASSES"});
  }
}

// 4. blenders and the kneaded eraser (figs. 4.11, 4.13) on semi-rough paper
void SwatchSheet::blenders() {
  progress("blending and erasing (figs. 4.11, 4.13)", preset_count + 3);
  const int by = ey + 4 + 2 * (big + label + gap) + top;
  sheet.text(8, by - 12, "BLENDERS AND ERASER (FIGS. 4.11, 4.13), SEMI-ROUGH PAPER");
  const int w = 4 * (big + gap), h = big;
  plumbago::Paper pap = paper(dev, w, h, "semi-rough", opt.seed + 31, opt.dpi, 0.f);
  auto soft = pencil(dev, "6B", "broad");
  // (b) vertical strokes for the stump swatch, instead of an even tone
  plumbago::Batch strokes(dev);
  for (float x = 4; x < float(big) - 4; x += 8) {
    std::vector<float> rec;
    for (float y = 2; y < float(big) - 2; y += 1) rec.insert(rec.end(), {float(big + gap) + x, y, 0.5f, 20.f, 90.f});
    strokes.add_dabs(soft, rec.data(), rec.size() / 5);
  }
  plumbago::Batch first(dev);
  rub_square(first, soft, 0, 0, float(big), 0.f, 0.2f, 4.f, 30.f);                       // tone for the tortillon
  rub_square(first, soft, float(2 * (big + gap)), 0, float(big), 0.f, 0.2f, 4.f, 30.f);  // tone for the eraser
  rub_square(first, soft, float(3 * (big + gap)), 0, float(big), 0.f, 0.2f, 4.f, 30.f);  // untouched tone
  apply(pap, first);
  apply(pap, strokes);
  // (a) a tortillon in circles over the right half of the tone, medium to low pressure
  auto tort = tool("tortillon", 3.f);
  plumbago::Batch circles(dev);
  {
    std::vector<float> rec;
    const float cx = float(big) * 0.7f, cy = float(big) * 0.5f;
    for (int i = 0; i < 2400; ++i) {
      float a = float(i) * 0.12f, r = 4.f + float(i % 400) * 0.035f;
      rec.insert(rec.end(), {cx + r * std::cos(a), cy + r * std::sin(a), 0.35f, 0.f, a * 57.3f});
    }
    circles.add_dabs(tort, rec.data(), rec.size() / 5);
  }
  apply(pap, circles);
  // (b) a stump rubbed horizontally across the lower half of the vertical strokes
  auto stump = tool("stump", 5.f);
  plumbago::Batch across(dev);
  for (float y = float(big) * 0.5f; y < float(big) - 4; y += 3) {
    std::vector<float> rec;
    for (float x = 2; x < float(big) - 2; x += 1) rec.insert(rec.end(), {float(big + gap) + x, y, 0.5f, 0.f, 0.f});
    across.add_dabs(stump, rec.data(), rec.size() / 5);
  }
  apply(pap, across);
  // (c) the kneaded eraser lifting a band of the tone
  auto eraser = tool("eraser", 4.f);
  plumbago::Batch lift(dev);
  for (int pass = 0; pass < 3; ++pass)
    for (float x = 6; x < float(big) - 6; x += 1) lift.add_dab(eraser, float(2 * (big + gap)) + x, float(big) * 0.5f, 0.8f, 0.f, 0.f);
  apply(pap, lift);
  paste(pap, w, h, left, by);
  labels(left, by + h + 2, {"TORTILLON", "STUMP ACROSS", "ERASER", "6B ALONE"});
}

struct CharacterRow {
  const char* label;
  const char* tip;
  const char* character;
};
const CharacterRow kCharacterRows[] = {
    {"PRESSURE", "typical", R"("pressure": [[0, 0.1], [1, 1]], "finger": 0)"},
    {"POINT SIZE", "typical", R"("point": [[0, 0.4], [1, 2.2]], "finger": 0)"},
    {"COEFFICIENTS", "broad", R"("coefficients": [[0, 0.2], [1, 1]], "finger": 0)"},
    {"WAVINESS", "typical", R"("waviness": [[0, 0], [1, 6]], "waviness_wavelength": 30, "finger": 0)"},
    {"FINGER DISTANCE", "typical", R"("waviness": 2, "finger": [[0, 0], [1, 1]])"},
    {"SLANT", "broad", R"("slant": [[0, 0], [1, 70]], "finger": 0)"},
    {"ROTATION", "chisel", R"("rotation": [[0, 0], [1, 180]], "finger": 0)"},
};
constexpr int kCharacterCount = int(sizeof(kCharacterRows) / sizeof(kCharacterRows[0]));

// 5. the stroke primitive (fig. 5.1): each character parameter varied along a stroke
void SwatchSheet::character_strokes(plumbago::Paper& pap, double colw) {
  for (int i = 0; i < kCharacterCount; ++i) {
    const double x0 = colw * i + 6, x1 = colw * (i + 1) - 6, y = big * 0.5;
    char pts[160];
    std::snprintf(pts, sizeof pts, "[[%.1f, %.1f], [%.1f, %.1f], [%.1f, %.1f]]", x0, y + 6, (x0 + x1) / 2,
                  y - 8, x1, y + 4);
    add_stroke(pap, "4B", kCharacterRows[i].tip,
               std::string(R"({"points": )") + pts + R"(, "seed": )" + std::to_string(i + 1) +
                   R"(, "character": {)" + kCharacterRows[i].character + "}}");
  }
}

// 6. mark-making (fig. 5.6): hatching, zigzag, feathering; one layer, then a second at another angle
void SwatchSheet::marks(plumbago::Paper& pap, int w) {
  const char* kinds[3] = {"hatching", "zigzag", "feathering"};
  const double mw = double(w) / 6;
  const int my = big + label + gap;
  for (int k = 0; k < 3; ++k)
    for (int layers = 1; layers <= 2; ++layers) {
      const double x0 = mw * (2 * k + layers - 1) + 6, x1 = x0 + mw - 12, yc = my + big * 0.5;
      for (int L = 0; L < layers; ++L) {
        char json[400];
        std::snprintf(json, sizeof json,
                      R"({"type": "%s", "path": [[%.1f, %.1f], [%.1f, %.1f]], "extent": %d, "d": 0.04,
                            "theta": %d, "noise": 0.2, "seed": %d, "clip": [[%.1f, %.1f], [%.1f, %.1f], [%.1f, %.1f], [%.1f, %.1f]],
                            "character": {"pressure": 0.5, "slant": 45}})",
                      kinds[k], x0, yc, x1, yc, big, L == 0 ? 0 : (k == 0 ? 10 : 45), 10 * k + L,
                      x0, yc - big / 2.0, x1, yc - big / 2.0, x1, yc + big / 2.0, x0, yc + big / 2.0);
        add_stroke(pap, "2B", "typical", json);
      }
    }
}

// 5 and 6 share one rough paper.
void SwatchSheet::strokes() {
  progress("strokes and mark-making (figs. 5.1, 5.6)", preset_count + 4);
  const int by = ey + 4 + 2 * (big + label + gap) + top + big + label + gap + top;
  const int w = sheet_w - left - gap, h = 2 * big + label + gap + top;
  plumbago::Paper pap = paper(dev, w, h, "rough", opt.seed + 41, opt.dpi, 0.f);
  const double colw = double(w) / kCharacterCount;
  character_strokes(pap, colw);
  marks(pap, w);
  auto I = pap.read(plumbago::Field::Intensity);
  sheet.text(8, by - 12, "STROKES (FIG. 5.1): ONE CHARACTER PARAMETER VARIED ALONG EACH; MARKS (FIG. 5.6)");
  sheet.paste(I, w, h, 0, 0, left, by, w, h);
  for (int i = 0; i < kCharacterCount; ++i)
    sheet.text(left + int(colw * i) + 6, by + big + 2, kCharacterRows[i].label, int(colw) - 8);
  const double mw = double(w) / 6;
  const int my = big + label + gap;
  const char* mlabels[6] = {"HATCHING", "2 LAYERS +10", "ZIGZAG", "2 LAYERS +45", "FEATHERING", "2 LAYERS +45"};
  for (int i = 0; i < 6; ++i) sheet.text(left + int(mw * i) + 6, by + my + big + 2, mlabels[i], int(mw) - 8);
}
}  // namespace

long render_swatch_sheet(const plumbago::Device& dev, const SwatchOptions& opt) {
  SwatchSheet s(dev, opt);
  s.sheet.text(8, 6, "PLUMBAGO SWATCHES: GRADES 9H TO 8B AT LIGHT, MEDIUM, FIRM PRESSURE (TABLE 3.2, FIG. 3.23)");
  for (int pi = 0; pi < s.preset_count; ++pi) s.grades(pi);
  s.layering();
  s.damage();
  s.blenders();
  s.strokes();
  s.sheet.save(opt.output);
  return s.dabs;
}

}  // namespace plbcli
