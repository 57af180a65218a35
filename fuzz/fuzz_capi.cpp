// Fuzz target: a random sequence of C API calls. The input is a program of one-byte opcodes and
// their operands: devices (the host reference only: fast, and no OpenCL compiler), pencils,
// small papers and batches are created, set, committed, used and released, with handles chosen
// from a small table that also holds released, NULL, wrong-type and made-up handles. Errors are
// expected; what must hold is that nothing crashes and every call keeps the handle contract of
// plumbago.h: an invalid handle is PLB_ERROR_INVALID_HANDLE (or the NULL/NaN/-1 failure value),
// a valid one never is. Every object the program made is released at its end, so leaks show.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "plumbago/plumbago.h"

// c_calls.c: fields outside the enum, passed as C passes them
extern "C" PlbError plbfuzz_read_paper_field(PlbPaper paper, int field, float* dst, size_t count);
extern "C" PlbError plbfuzz_read_tool_buffer(PlbPaper paper, PlbPencil tool, int field, float* dst, size_t count);

namespace {

using plbfuzz::Reader;

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_capi: API contract broken: %s\n", what);
  std::abort();
}

template <class H>
struct Slot {
  H h = nullptr;
  int refs = 0;  // the user's references as the program holds them (0: released or never made)
  int width = 0, height = 0;  // papers
};

constexpr int kDevices = 3, kPencils = 5, kPapers = 4, kBatches = 4;

struct State {
  Slot<PlbDevice> dev[kDevices];
  Slot<PlbPencil> pen[kPencils];
  Slot<PlbPaper> pap[kPapers];
  Slot<PlbBatch> bat[kBatches];
  int callback_depth = 0;
  unsigned long errors_seen = 0;
};

State g;  // one program at a time; static so that error callbacks never see a dead frame
int g_stack_marker;
bool g_trace = false;  // PLB_FUZZ_TRACE=1: each call and its result on stderr (for reading an input)

// A live slot of a table whose handle equals h.
template <class H, int N>
bool live_in(const Slot<H> (&t)[N], const void* h) {
  for (const auto& s : t)
    if (s.refs > 0 && s.h == h) return true;
  return false;
}

// Some handle of another type (a live or released one), or a made-up value.
const void* other_handle(Reader& r, int not_this) {
  const void* c[4] = {g.dev[r.pick(kDevices)].h, g.pen[r.pick(kPencils)].h, g.pap[r.pick(kPapers)].h,
                      g.bat[r.pick(kBatches)].h};
  const void* h = c[(not_this + 1 + int(r.pick(3))) % 4];
  return h ? h : reinterpret_cast<const void*>(uintptr_t(0x18));
}

// Chooses a handle for a parameter of type H (table t, type index `self`); valid says whether the
// API must accept it.
template <class H, int N>
H choose(Reader& r, Slot<H> (&t)[N], int self, bool& valid) {
  const uint8_t b = r.byte();
  const void* h;
  switch (b % 10) {
    case 0: h = nullptr; break;
    case 1: h = other_handle(r, self); break;
    case 2: {
      // never issued: handles are odd multiples of 8 from 1 up; a stack address; all ones
      static const uintptr_t made_up[] = {0x8, 0x10, uintptr_t(-1), uintptr_t(-8)};
      h = b & 0x80 ? static_cast<const void*>(&g_stack_marker) : reinterpret_cast<const void*>(made_up[(b >> 4) & 3]);
      break;
    }
    default: h = t[(b / 10) % N].h; break;
  }
  valid = h && live_in(t, h);
  return static_cast<H>(const_cast<void*>(h));
}

// A call that returns PlbError: INVALID_HANDLE exactly when a handle was invalid.
void check(PlbError e, bool handles_valid) {
  if (g_trace) std::fprintf(stderr, "  -> %d%s\n", int(e), handles_valid ? "" : " (invalid handle)");
  if (int(e) < 0 || int(e) > int(PLB_ERROR_CANCELLED)) broken("an unknown error code");
  if (e == PLB_ERROR_INVALID_HANDLE && handles_valid) broken("a valid handle was refused");
  if (e != PLB_ERROR_INVALID_HANDLE && !handles_valid) broken("an invalid handle was accepted");
}

void on_error(void* user, PlbError code, const char* message) {
  if (user != &g) broken("the error callback got another user pointer");
  if (!message) broken("the error callback got a NULL message");
  if (code == PLB_ERROR_NONE || int(code) > int(PLB_ERROR_CANCELLED)) broken("the error callback got a bad code");
  ++g.errors_seen;
  // the callback may call the API, even a call that fails again (once here, not forever)
  if (g.callback_depth == 0) {
    ++g.callback_depth;
    if (plbGetBatchSize(nullptr) != 0) broken("plbGetBatchSize(NULL) is not 0");
    --g.callback_depth;
  }
}

// Names: each object's own, the other object's, unknown ones and NULL.
const char* const kPencilNames[] = {"grade", "tool", "tip", "tip_polygon", "point_size", "width_mm", "plr_lift",
                                    "plr_deposit", "t", "c", "c_location", "ci", "ci_vertices", "ba_table",
                                    "da_table", "dpi", "nonsense", "", nullptr};
const char* const kPaperNames[] = {"dpi", "weight", "Fs", "Fv", "M", "accuracy", "effects", "texture", "seed",
                                   "height_image", "width", "height", "memory_mb", "last_apply_dabs",
                                   "last_apply_grains", "last_apply_seconds", "last_apply_launches", "grade",
                                   "nonsense", "", nullptr};
const char* const kDeviceNames[] = {"name", "kind", "version", "notice", "compute_units", "global_memory_mb",
                                    "max_allocation_mb", "program_builds", "last_build_us", "nonsense", nullptr};

std::string g_text;  // keeps a string value alive for the call

const char* pencil_string(Reader& r) {
  static const char* const v[] = {"HB", "2B", "8B", "9H", "F", "10B", "pencil", "tortillon", "stump", "eraser",
                                  "typical", "broad", "chisel", "kneaded", "custom", "", nullptr, "<text>"};
  const char* s = r.pick(v);
  if (s && std::string(s) == "<text>") return (g_text = r.text(24)).c_str();
  return s;
}

const char* paper_string(Reader& r) {
  static std::string image = plbfuzz::scratch_dir() + "/tooth.png", text = plbfuzz::scratch_dir() + "/text.png",
                     missing = plbfuzz::scratch_dir() + "/missing.png";
  static const char* const v[] = {"flat", "smooth", "semi-rough", "rough", "image", "exact", "sparse:1", "sparse:16",
                                  "sparse:0", "sparse:17", "sparse:", "sparse:-3", "sparse:99999999999", "auto",
                                  "all", "", nullptr, "<image>", "<text-file>", "<missing>", "<text>"};
  const char* s = r.pick(v);
  if (!s) return s;
  const std::string k = s;
  if (k == "<image>") return image.c_str();
  if (k == "<text-file>") return text.c_str();
  if (k == "<missing>") return missing.c_str();
  if (k == "<text>") return (g_text = r.text(24)).c_str();
  return s;
}

// Paper sides: small ones, the edges of the valid range and beyond it.
int side(Reader& r) {
  static const int v[] = {1, 2, 3, 8, 16, 24, 33, 48, 0, -1, (1 << 20) + 1, 2147483647};
  const size_t k = r.byte() % 32;  // mostly small, valid sides
  return k < 12 ? v[k] : 4 + int(k);
}

// A count near the one the call needs (cells, values), or far from it.
size_t count_near(Reader& r, size_t need) {
  switch (r.byte() % 8) {
    case 0: return 0;
    case 1: return need + 1;
    case 2: return need ? need - 1 : 1;
    case 3: return size_t(r.byte());
    default: return need;
  }
}

// A buffer of `count` values from the input (NULL sometimes, with any count).
struct Values {
  std::vector<float> v;
  bool null = false;
  const float* data() const { return null ? nullptr : v.data(); }
};
Values values(Reader& r, size_t count, bool intensities) {
  Values out;
  out.null = r.byte() % 16 == 0;
  out.v.resize(count);
  const uint8_t mode = r.byte();
  for (size_t i = 0; i < count; ++i) {
    // mostly a smooth pattern (cheap on the input), sometimes a value from the input
    if (mode % 4 == 0 && !r.done()) out.v[i] = r.number();
    else out.v[i] = intensities ? float((i * (mode | 1)) % 97) / 96.f : float((i * 7 + mode) % 11) / 10.f;
  }
  return out;
}

size_t paper_cells(const Slot<PlbPaper>& s) { return size_t(s.width) * size_t(s.height); }
// The slot of a handle in the paper table (for its size), if live.
const Slot<PlbPaper>* paper_slot(PlbPaper h) {
  for (const auto& s : g.pap)
    if (s.refs > 0 && s.h == h) return &s;
  return nullptr;
}

template <class H, int N, class Release>
void drop(Slot<H> (&t)[N], size_t i, Release release) {
  while (t[i].refs > 0) release(t[i].h), --t[i].refs;
}

// The stroke JSON of plbBatchAddStrokeJSON: a few shapes with numbers from the input, or raw text.
std::string stroke_json(Reader& r) {
  char buf[512];
  const float a = r.number(), b = r.number(), c = r.number(), d = r.number();
  switch (r.byte() % 5) {
    case 0:
      std::snprintf(buf, sizeof buf, "{\"points\": [[%g, %g], [%g, %g]], \"spacing\": %g}", a, b, c, d,
                    0.5 + r.byte() / 16.0);
      return buf;
    case 1:
      std::snprintf(buf, sizeof buf,
                    "{\"curve\": \"bezier\", \"points\": [[%g, %g], [20, 5], [%g, %g]], "
                    "\"character\": {\"pressure\": [[0, %g], [1, 0.2]], \"waviness\": %g}}",
                    a, b, c, d, double(r.number()), double(r.byte() % 8));
      return buf;
    case 2:
      std::snprintf(buf, sizeof buf,
                    "{\"type\": \"%s\", \"path\": [[%g, %g], [%g, %g]], \"extent\": %g, \"d\": %g, "
                    "\"noise\": %g, \"clip\": [[0, 0], [40, 0], [40, 40]]}",
                    r.byte() & 1 ? "hatching" : "zigzag", a, b, c, d,
                    double(r.byte()), 0.02 + r.byte() / 255.0, double(r.byte() % 2) * 0.3);
      return buf;
    case 3:
      std::snprintf(buf, sizeof buf, "{\"type\": \"feathering\", \"path\": [[0, 0], [%g, %g]], \"extent\": 12}", a,
                    b);
      return buf;
    default: return r.text(200);
  }
}

// Retains or releases a handle chosen from table t (type index `self`), counting the program's
// references to a valid one.
template <class H, int N>
void retain_or_release(Reader& r, Slot<H> (&t)[N], int self, void (*retain)(H), void (*release)(H)) {
  bool valid = false;
  H h = choose(r, t, self, valid);
  const bool more = r.byte() & 1;
  more ? retain(h) : release(h);
  for (auto& s : t)
    if (valid && s.h == h) s.refs += more ? 1 : -1;
}

// Sets a pencil's or paper's parameter: kind 0 an int, 1 a float, else a string (string_of).
template <class H>
void set_scalar(Reader& r, H h, const char* name, int kind, bool valid, PlbError (*set_int)(H, const char*, int),
                PlbError (*set_float)(H, const char*, float), PlbError (*set_string)(H, const char*, const char*),
                const char* (*string_of)(Reader&)) {
  if (kind == 0) check(set_int(h, name, int(r.u32())), valid);
  else if (kind == 1) check(set_float(h, name, r.number()), valid);
  else check(set_string(h, name, string_of(r)), valid);
}

// A new pencil or batch of a chosen device into a slot of table t (what the slot held dropped).
template <class H, int N>
void new_object(Reader& r, Slot<H> (&t)[N], H (*make)(PlbDevice), void (*release)(H), const char* broken_when) {
  bool valid = false;
  const size_t i = r.pick(N);
  PlbDevice d = choose(r, g.dev, 0, valid);
  H h = make(d);
  if (valid != (h != nullptr)) broken(broken_when);
  if (h) drop(t, i, release), t[i] = {h, 1};
}

// The operations: each reads its operands from the input, makes one or a few calls and checks
// the handle contract of each.

// A device, in one of the device slots.
void new_device(Reader& r) {
  static const char* const configs[] = {"reference", "REFERENCE", "", nullptr};
  const size_t i = r.pick(kDevices);
  drop(g.dev, i, plbReleaseDevice);
  PlbDevice d = plbNewDevice(r.pick(configs));
  if (!d) broken("the reference device did not open");
  g.dev[i] = {d, 1};
}

void retain_release_device(Reader& r) { retain_or_release(r, g.dev, 0, plbRetainDevice, plbReleaseDevice); }

void device_error(Reader& r) {
  bool v1 = false;
  PlbDevice d = r.byte() & 1 ? nullptr : choose(r, g.dev, 0, v1);
  const char* msg = nullptr;
  const bool want = r.byte() & 1;
  const PlbError e = plbGetDeviceError(d, want ? &msg : nullptr);
  if (int(e) < 0 || int(e) > int(PLB_ERROR_CANCELLED)) broken("plbGetDeviceError: an unknown code");
  if (want && !msg) broken("plbGetDeviceError: a NULL message");
}

void device_error_function(Reader& r) {
  bool v1 = false;
  PlbDevice d = r.byte() & 1 ? nullptr : choose(r, g.dev, 0, v1);
  plbSetDeviceErrorFunction(d, r.byte() & 1 ? on_error : nullptr, &g);
}

void device_property(Reader& r) {
  bool v1 = false;
  PlbDevice d = choose(r, g.dev, 0, v1);
  const char* name = r.pick(kDeviceNames);
  if (r.byte() & 1) {
    const char* s = plbGetDeviceString(d, name);
    if (!v1 && s) broken("plbGetDeviceString accepted an invalid handle");
  } else {
    const int64_t n = plbGetDeviceInt(d, name);
    if (!v1 && n != -1) broken("plbGetDeviceInt accepted an invalid handle");
  }
}

// A pencil.
void new_pencil(Reader& r) {
  new_object(r, g.pen, plbNewPencil, plbReleasePencil, "plbNewPencil: NULL exactly for an invalid device");
}

void retain_release_pencil(Reader& r) { retain_or_release(r, g.pen, 1, plbRetainPencil, plbReleasePencil); }

void set_pencil(Reader& r) {
  bool v1 = false;
  PlbPencil p = choose(r, g.pen, 1, v1);
  const char* name = r.pick(kPencilNames);
  const int kind = r.byte() % 4;
  if (kind < 3)
    return set_scalar(r, p, name, kind, v1, plbSetPencilInt, plbSetPencilFloat, plbSetPencilString, pencil_string);
  const size_t n = r.byte() % 4 == 0 ? 4097 : r.byte() % 72;
  Values x = values(r, n, false);
  for (size_t k = 0; k < n && r.byte() % 2; ++k) x.v[k] = x.v[k] * 8 - 4;  // tip coordinates
  check(plbSetPencilFloats(p, name, x.data(), n), v1);
}

void get_pencil_float(Reader& r) {
  bool v1 = false;
  PlbPencil p = choose(r, g.pen, 1, v1);
  const float f = plbGetPencilFloat(p, r.pick(kPencilNames));
  if (!v1 && !std::isnan(f)) broken("plbGetPencilFloat accepted an invalid handle");
}

void commit_pencil(Reader& r) {
  bool v1 = false;
  PlbPencil p = choose(r, g.pen, 1, v1);
  check(plbCommitPencil(p), v1);
}

// A paper.
void new_paper(Reader& r) {
  bool v1 = false;
  const size_t i = r.pick(kPapers);
  PlbDevice d = choose(r, g.dev, 0, v1);
  const int w = side(r), h = side(r);
  PlbPaper p = plbNewPaper(d, w, h);
  if (g_trace) std::fprintf(stderr, "  paper %dx%d\n", w, h);
  if (!v1 && p) broken("plbNewPaper accepted an invalid device");
  if (p) {
    drop(g.pap, i, plbReleasePaper);
    g.pap[i] = {p, 1, w, h};
  }
}

void retain_release_paper(Reader& r) { retain_or_release(r, g.pap, 2, plbRetainPaper, plbReleasePaper); }

void set_paper(Reader& r) {
  bool v1 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  const char* name = r.pick(kPaperNames);
  set_scalar(r, p, name, r.byte() % 3, v1, plbSetPaperInt, plbSetPaperFloat, plbSetPaperString, paper_string);
}

void get_paper(Reader& r) {
  bool v1 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  const char* name = r.pick(kPaperNames);
  if (r.byte() & 1) {
    const float f = plbGetPaperFloat(p, name);
    if (!v1 && !std::isnan(f)) broken("plbGetPaperFloat accepted an invalid handle");
    const Slot<PlbPaper>* s = paper_slot(p);
    if (s && name && std::string(name) == "width" && f != float(s->width)) broken("the paper's width changed");
  } else {
    const char* s = plbGetPaperString(p, name);
    if (!v1 && s) broken("plbGetPaperString accepted an invalid handle");
  }
}

void commit_or_clear_paper(Reader& r) {
  bool v1 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  check(r.byte() % 4 ? plbCommitPaper(p) : plbClearPaper(p), v1);
}

// Read-outs.
void read_paper(Reader& r) {
  bool v1 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  const Slot<PlbPaper>* s = paper_slot(p);
  const size_t n = count_near(r, s ? paper_cells(*s) : 16);
  const bool null = r.byte() % 16 == 0;
  switch (r.byte() % 3) {
    case 0: {
      std::vector<float> dst(n);
      const int field = int(r.byte() % 9) - 1;  // -1 .. 7: two outside the enum
      check(plbfuzz_read_paper_field(p, field, null ? nullptr : dst.data(), n), v1);
      break;
    }
    case 1: {
      std::vector<uint8_t> dst(n);
      check(plbReadPaperIntensity8(p, null ? nullptr : dst.data(), n), v1);
      break;
    }
    default: {
      std::vector<uint16_t> dst(n);
      check(plbReadPaperIntensity16(p, null ? nullptr : dst.data(), n), v1);
    }
  }
}

void set_paper_heights(Reader& r) {
  bool v1 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  const Slot<PlbPaper>* s = paper_slot(p);
  const size_t n = count_near(r, s ? paper_cells(*s) : 16);
  const Values x = values(r, n, true);
  check(plbSetPaperHeights(p, x.data(), n), v1);
}

// Tool buffers.
void tool_buffer(Reader& r) {
  bool v1 = false, v2 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  PlbPencil t = choose(r, g.pen, 1, v2);
  switch (r.byte() % 3) {
    case 0: {
      const int side = plbGetToolBufferSide(p, t);
      if (!(v1 && v2) && side != -1) broken("plbGetToolBufferSide accepted an invalid handle");
      break;
    }
    case 1: {
      const int side = (v1 && v2) ? plbGetToolBufferSide(p, t) : 3;
      const size_t n = count_near(r, size_t(std::max(side, 0)) * size_t(std::max(side, 0)));
      std::vector<float> dst(n);
      const int field = int(r.byte() % 8) - 1;
      check(plbfuzz_read_tool_buffer(p, t, field, r.byte() % 16 ? dst.data() : nullptr, n), v1 && v2);
      break;
    }
    default: check(plbClearToolBuffer(p, t), v1 && v2);
  }
}

void save_paper_image(Reader& r) {
  bool v1 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  static const char* const names[] = {"out.png", "out.tif", "out.exr", "out.bmp", "out", "", "missing/out.png",
                                      ".", nullptr};
  const char* name = r.pick(names);
  std::string path = name ? plbfuzz::scratch_dir() + "/" + name : "";
  if (name && !*name) path = "";
  check(plbSavePaperImage(p, name ? path.c_str() : nullptr), v1);
}

// A batch.
void new_batch(Reader& r) {
  new_object(r, g.bat, plbNewBatch, plbReleaseBatch, "plbNewBatch: NULL exactly for an invalid device");
}

void retain_release_batch(Reader& r) { retain_or_release(r, g.bat, 3, plbRetainBatch, plbReleaseBatch); }

// Dabs.
void add_dab(Reader& r) {
  bool v1 = false, v2 = false;
  PlbBatch b = choose(r, g.bat, 3, v1);
  PlbPencil p = choose(r, g.pen, 1, v2);
  const size_t before = plbGetBatchSize(b);
  const float x = r.number(), y = r.number(), pr = r.number(), sl = r.number(), ro = r.number();
  const PlbError e = plbBatchAddDab(b, p, x, y, pr, sl, ro);
  check(e, v1 && v2);
  if (v1 && plbGetBatchSize(b) != before + (e == PLB_ERROR_NONE ? 1 : 0))
    broken("plbBatchAddDab added other than one dab (or any on failure)");
}

void add_dabs(Reader& r) {
  bool v1 = false, v2 = false;
  PlbBatch b = choose(r, g.bat, 3, v1);
  PlbPencil p = choose(r, g.pen, 1, v2);
  const size_t count = r.byte() % 24, stride = r.byte() % 10;
  Values x = values(r, count * stride, false);
  for (size_t k = 0; k < x.v.size(); ++k)
    if (k % std::max<size_t>(stride, 1) < 2) x.v[k] *= 48;  // positions on the paper
  const size_t before = plbGetBatchSize(b);
  const PlbError e = plbBatchAddDabs(b, p, x.data(), count, stride);
  check(e, v1 && v2);
  if (v1 && plbGetBatchSize(b) != before + (e == PLB_ERROR_NONE ? count : 0))
    broken("plbBatchAddDabs added a part of the records");
}

void add_stroke_json(Reader& r) {
  bool v1 = false, v2 = false;
  PlbBatch b = choose(r, g.bat, 3, v1);
  PlbPencil p = choose(r, g.pen, 1, v2);
  const std::string json = stroke_json(r);
  const size_t before = plbGetBatchSize(b);
  const PlbError e = plbBatchAddStrokeJSON(b, p, r.byte() % 16 ? json.c_str() : nullptr);
  check(e, v1 && v2);
  if (v1 && e != PLB_ERROR_NONE && plbGetBatchSize(b) != before) broken("a failed stroke left dabs");
}

void clear_or_size_batch(Reader& r) {
  bool v1 = false;
  PlbBatch b = choose(r, g.bat, 3, v1);
  if (r.byte() & 1) {
    check(plbClearBatch(b), v1);
    if (v1 && plbGetBatchSize(b) != 0) broken("plbClearBatch left dabs");
  } else {
    const size_t n = plbGetBatchSize(b);
    if (!v1 && n != 0) broken("plbGetBatchSize accepted an invalid handle");
  }
}

void apply_batch(Reader& r) {
  bool v1 = false, v2 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  PlbBatch b = choose(r, g.bat, 3, v2);
  check(plbApplyBatch(p, b), v1 && v2);
}

// Image-based rendering.
void draw_image(Reader& r) {
  bool v1 = false, v2 = false, v3 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  PlbPencil pen = choose(r, g.pen, 1, v2);
  const Slot<PlbPaper>* s = paper_slot(p);
  const size_t n = count_near(r, s ? paper_cells(*s) : 16);
  const Values x = values(r, n, true);
  switch (r.byte() % 3) {
    case 0: check(plbDrawImageTone(p, pen, x.data(), n, r.number()), v1 && v2); break;
    case 1: check(plbRubPaper(p, pen, r.number()), v1 && v2); break;
    default: {
      PlbPencil dark = r.byte() & 1 ? nullptr : choose(r, g.pen, 1, v3);
      if (!dark) v3 = true;
      PlbImageToneOptions o;
      plbDefaultImageToneOptions(&o);
      // passes 1 and 2 and a calibration now and then keep a call in milliseconds (the
      // defaults, 16 passes calibrated, take a third of a second here: options are never NULL)
      o.passes = int(r.byte() % 3);  // 0 is refused
      o.calibrate = r.byte() % 4 == 0;
      if (r.byte() % 4 == 0) o.tooth = r.number();
      if (r.byte() % 4 == 0) o.extraPressure = r.number();
      if (r.byte() % 16 == 0) o.size = 0;
      o.drawn = r.byte() % 4 == 0;  // the drawn method (issue 22): edge lines, hatching layers
      check(plbDrawImage(p, pen, dark, x.data(), n, &o), v1 && v2 && v3);
    }
  }
}

void smudge_image(Reader& r) {
  bool v1 = false, v2 = false, v3 = false;
  PlbPaper p = choose(r, g.pap, 2, v1);
  PlbPencil bl = choose(r, g.pen, 1, v2);
  PlbPencil er = r.byte() & 1 ? nullptr : choose(r, g.pen, 1, v3);
  if (!er) v3 = true;
  const Slot<PlbPaper>* s = paper_slot(p);
  const size_t n = count_near(r, s ? paper_cells(*s) : 16);
  const Values x = values(r, n, true);
  PlbSmudgeOptions o;
  plbDefaultSmudgeOptions(&o);
  // valid spacings and lengths that keep a call short on a small paper, and invalid ones
  // (valid lengths up to 1000 are left out: spacing 1 and length 1000 on a 28 x 48 paper are
  // 1.3 million blender dabs, 1.3 s in a release build and over 10 s here: slow, not wrong)
  static const float spacings[] = {6, 1, 2.5f, 48, 0.5f, 0, -3, 1e7f, __builtin_inff(), __builtin_nanf("")};
  static const float lengths[] = {24, 1, 64, 0.5f, 1000.5f, 1e20f, -__builtin_inff(), __builtin_nanf("")};
  if (r.byte() % 2) o.spacing = r.pick(spacings);
  if (r.byte() % 2) o.length = r.pick(lengths);
  if (r.byte() % 4 == 0) o.blendPressure = r.number();
  if (r.byte() % 4 == 0) o.highlight = r.number();
  if (r.byte() % 4 == 0) o.erasePressure = r.number();
  o.seed = r.byte();
  if (r.byte() % 16 == 0) o.size = 1;
  if (g_trace)
    std::fprintf(stderr, "  smudge %dx%d spacing %g length %g eraser %d\n", s ? s->width : 0, s ? s->height : 0,
                 double(o.spacing), double(o.length), er != nullptr);
  check(plbSmudgeImage(p, bl, er, x.data(), n, r.byte() % 8 ? &o : nullptr), v1 && v2 && v3);
}

// Measuring (no handles).
void measure_image(Reader& r) {
  static const int sides[] = {1, 2, 7, 16, 40, 0, -3};
  const int w = r.pick(sides), h = r.pick(sides);
  const size_t n = size_t(std::max(w, 0)) * size_t(std::max(h, 0));
  const Values img = values(r, n, true), ref = values(r, n, true);
  if (r.byte() & 1) {
    PlbImageMetrics m{};
    m.size = r.byte() % 8 ? sizeof m : 8;
    plbMeasureImage(img.data(), w, h, r.byte() & 1 ? ref.data() : nullptr, r.byte() % 16 ? &m : nullptr);
  } else {
    double a, b, c, d;
    static const int sizes[] = {8, 16, 32, 4, 12, 0, -8, 1024, 2048};
    const int x0 = int(r.byte() % 40) - 4, y0 = int(r.byte() % 40) - 4, size = r.pick(sizes);
    if (r.byte() & 1)
      plbMeasureAnisotropy(img.data(), w, h, x0, y0, size, &a, &b, &c, r.byte() % 16 ? &d : nullptr);
    else
      plbMeasureTexture(img.data(), w, h, x0, y0, size, &a, &b, r.byte() % 16 ? &c : nullptr);
  }
}

// Image files (no handles).
void image_files(Reader& r) {
  static const char* const names[] = {"tooth.png", "out.png", "out.tif", "out.exr", "text.png", "missing.png",
                                      "grey.png", "grey.exr", "grey.xyz"};
  const std::string path = plbfuzz::scratch_dir() + "/" + r.pick(names);
  if (r.byte() & 1) {
    int w = -1, h = -1;
    if (plbReadImageLuminance(path.c_str(), &w, &h, nullptr, 0) == PLB_ERROR_NONE) {
      if (w < 1 || h < 1 || int64_t(w) * h > 4096) return;  // images here are small: a bigger one is the harness's
      const size_t n = count_near(r, size_t(w) * size_t(h));
      std::vector<float> dst(n);
      plbReadImageLuminance(path.c_str(), &w, &h, dst.data(), n);
    }
  } else {
    static const int sides[] = {1, 3, 16, 0, -1};
    const int w = r.pick(sides), h = r.pick(sides);
    const Values x = values(r, size_t(std::max(w, 0)) * size_t(std::max(h, 0)), true);
    plbWriteGreyImage(path.c_str(), w, h, x.data());
  }
}

// The library's tables (no handles).
void library_tables(Reader& r) {
  static const char* const objects[] = {"pencil", "paper", "scene", "device", nullptr};
  static const char* const names[] = {"dpi", "point_size", "grade", "paper.size", "repeat", "seed",
                                      "outline.pressure", "nonsense", nullptr};
  double lo = 0, hi = 0;
  plbGetFieldRange(r.pick(objects), r.pick(names), &lo, r.byte() % 16 ? &hi : nullptr);
  if (plbGetVersion() <= 0 || !plbGetVersionString()) broken("no version");
}

// Strokes as data: the batch's dabs and strokes read back.
void read_batch(Reader& r) {
  bool v1 = false;
  PlbBatch b = choose(r, g.bat, 3, v1);
  const size_t n = plbGetBatchSize(b), ns = plbGetBatchStrokeCount(b);
  if (!v1 && (n != 0 || ns != 0)) broken("plbGetBatchSize/StrokeCount accepted an invalid handle");
  const size_t first = r.byte() % 4 ? 0 : size_t(r.byte() % 8);
  const bool null = r.byte() % 16 == 0;
  if (r.byte() & 1) {
    const size_t count = count_near(r, n > first ? n - first : 0);
    std::vector<PlbDab> dst(count + 1);
    const PlbError e = plbGetBatchDabs(b, first, null ? nullptr : dst.data(), count);
    check(e, v1);
    if (v1 && !null && first + count <= n && e != PLB_ERROR_NONE) broken("plbGetBatchDabs refused a range inside the batch");
    if (v1 && first + count > n && e == PLB_ERROR_NONE) broken("plbGetBatchDabs read past the batch");
  } else {
    const size_t count = count_near(r, ns > first ? ns - first : 0);
    std::vector<PlbStroke> dst(count + 1);
    const PlbError e = plbGetBatchStrokes(b, first, null ? nullptr : dst.data(), count);
    check(e, v1);
    if (v1 && first + count > ns && e == PLB_ERROR_NONE) broken("plbGetBatchStrokes read past the strokes");
    if (e == PLB_ERROR_NONE && !null)
      for (size_t k = 0; k < count; ++k)
        if (dst[k].firstDab + dst[k].dabCount > n) broken("a stroke indexes dabs outside its batch");
  }
}

// Files with options: images, fields, strokes as SVG (no other handles than a paper/batch).
void write_files(Reader& r) {
  bool v1 = false;
  static const char* const names[] = {"o.png", "o.tif", "o.exr", "o.jpg", "o.webp", "o.svg", "o.xyz", "no/dir/o.png"};
  const std::string path = plbfuzz::scratch_dir() + "/" + r.pick(names);
  PlbSaveOptions so;
  plbDefaultSaveOptions(&so);
  static const int bits[] = {0, 8, 16, 32, 12, -1};
  so.bits = r.pick(bits);
  so.alpha = r.byte() & 1;
  so.tint = r.byte() & 1;
  if (r.byte() % 4 == 0) so.paper[r.pick(3)] = r.number();
  if (r.byte() % 4 == 0) so.graphite[r.pick(3)] = r.number();
  if (r.byte() % 8 == 0) so.size = r.byte();  // a size of another version (or none)
  const PlbSaveOptions* opt = r.byte() % 8 ? &so : nullptr;
  switch (r.byte() % 4) {
    case 0: {
      PlbPaper p = choose(r, g.pap, 2, v1);
      check(plbSavePaperImageWithOptions(p, path.c_str(), opt), v1);
      break;
    }
    case 1: {
      PlbPaper p = choose(r, g.pap, 2, v1);
      check(plbSavePaperFields(p, path.c_str()), v1);
      break;
    }
    case 2: {
      static const int sides[] = {1, 3, 16, 0, -1};
      const int w = r.pick(sides), h = r.pick(sides);
      const Values x = values(r, size_t(std::max(w, 0)) * size_t(std::max(h, 0)), true);
      plbWriteImage(path.c_str(), w, h, x.data(), opt);
      break;
    }
    default: {  // a batch's strokes, or strokes made up from the input
      PlbBatch b = choose(r, g.bat, 3, v1);
      std::vector<PlbDab> dabs(v1 ? plbGetBatchSize(b) : 0);
      std::vector<PlbStroke> strokes(v1 ? plbGetBatchStrokeCount(b) : 0);
      if (!dabs.empty() && plbGetBatchDabs(b, 0, dabs.data(), dabs.size()) != PLB_ERROR_NONE) broken("plbGetBatchDabs");
      if (!strokes.empty() && plbGetBatchStrokes(b, 0, strokes.data(), strokes.size()) != PLB_ERROR_NONE)
        broken("plbGetBatchStrokes");
      if (r.byte() % 4 == 0 && !strokes.empty()) {  // a stroke pointing elsewhere, or of another kind
        PlbStroke& st = strokes[r.pick(strokes.size())];
        switch (r.byte() % 4) {
          case 0: st.firstDab = r.u32(); break;
          case 1: st.dabCount = uint64_t(r.u32()) << 32 | r.u32(); break;
          case 2: st.kind = int(r.u32()); break;
          default: st.step = int(r.u32()); break;
        }
      }
      if (r.byte() % 8 == 0 && !dabs.empty()) dabs[r.pick(dabs.size())].x = r.number();
      PlbSvgOptions sv;
      plbDefaultSvgOptions(&sv);
      sv.millimetres = r.byte() & 1;
      static const char* const steps[] = {"sketch", "", "a <layer> & \"name\""};
      if (r.byte() & 1) sv.stepNames = steps, sv.stepNameCount = r.byte() % 4;  // 0..3 names
      static const int sides[] = {48, 1, 0, -4, 1 << 21};
      plbWriteStrokesSVG(path.c_str(), r.pick(sides), r.pick(sides), r.number(), r.byte() % 16 ? strokes.data() : nullptr,
                         strokes.size(), dabs.data(), dabs.size(), r.byte() % 8 ? &sv : nullptr);
    }
  }
}

// The most common calls again: commit, a dab, an apply.
void commit_pencil_and_paper(Reader& r) {
  bool v1 = false, v2 = false;
  PlbPencil p = choose(r, g.pen, 1, v1);
  check(plbCommitPencil(p), v1);
  PlbPaper pp = choose(r, g.pap, 2, v2);
  check(plbCommitPaper(pp), v2);
}

// The operations by opcode (the input byte modulo 40). The order is the stored corpus's
// (fuzz/corpus/capi): an entry moved sends those inputs to other calls.
struct Operation {
  const char* name;
  void (*run)(Reader& r);
};
const Operation kOperations[] = {
    {"new_device", new_device},  // 0
    {"retain_release_device", retain_release_device},  // 1
    {"device_error", device_error},  // 2
    {"device_error_function", device_error_function},  // 3
    {"device_property", device_property},  // 4
    {"new_pencil", new_pencil},  // 5
    {"retain_release_pencil", retain_release_pencil},  // 6
    {"set_pencil", set_pencil},  // 7
    {"get_pencil_float", get_pencil_float},  // 8
    {"commit_pencil", commit_pencil},  // 9
    {"new_paper", new_paper},  // 10
    {"retain_release_paper", retain_release_paper},  // 11
    {"set_paper", set_paper},  // 12
    {"get_paper", get_paper},  // 13
    {"commit_or_clear_paper", commit_or_clear_paper},  // 14
    {"read_paper", read_paper},  // 15
    {"set_paper_heights", set_paper_heights},  // 16
    {"tool_buffer", tool_buffer},  // 17
    {"save_paper_image", save_paper_image},  // 18
    {"new_batch", new_batch},  // 19
    {"retain_release_batch", retain_release_batch},  // 20
    {"add_dab", add_dab},  // 21
    {"add_dab", add_dab},  // 22
    {"add_dabs", add_dabs},  // 23
    {"add_stroke_json", add_stroke_json},  // 24
    {"clear_or_size_batch", clear_or_size_batch},  // 25
    {"apply_batch", apply_batch},  // 26
    {"apply_batch", apply_batch},  // 27
    {"draw_image", draw_image},  // 28
    {"smudge_image", smudge_image},  // 29
    {"measure_image", measure_image},  // 30
    {"image_files", image_files},  // 31
    {"library_tables", library_tables},  // 32
    {"read_batch", read_batch},  // 33
    {"write_files", write_files},  // 34
    {"write_files", write_files},  // 35
    {"commit_pencil_and_paper", commit_pencil_and_paper},  // 36
    {"commit_pencil_and_paper", commit_pencil_and_paper},  // 37
    {"commit_pencil_and_paper", commit_pencil_and_paper},  // 38
    {"commit_pencil_and_paper", commit_pencil_and_paper},  // 39
};
constexpr int kOperationCount = int(sizeof kOperations / sizeof kOperations[0]);
static_assert(kOperationCount == 40, "the opcodes of the stored corpus: 40 operations");

// One call. Returns false at the end of the program.
bool step(Reader& r) {
  if (r.done()) return false;
  const int op = r.byte() % kOperationCount;
  if (g_trace) std::fprintf(stderr, "call %d (%s)\n", op, kOperations[op].name);
  kOperations[op].run(r);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // NULL and "" configs open $PLUMBAGO_DEVICE: the reference, never an OpenCL compiler
  setenv("PLUMBAGO_DEVICE", "reference", 1);
  g_trace = std::getenv("PLB_FUZZ_TRACE") != nullptr;
  const std::string dir = plbfuzz::scratch_dir();
  const float grey[16] = {0, 0.2f, 0.4f, 0.6f, 0.8f, 1, 0.5f, 0.25f, 0.75f, 0.1f, 0.9f, 0.3f, 0.7f, 0.6f, 0.4f, 0.2f};
  if (plbWriteGreyImage((dir + "/tooth.png").c_str(), 4, 4, grey) != PLB_ERROR_NONE) std::abort();
  const uint8_t text[] = "not an image\n";
  plbfuzz::write_file("text.png", text, sizeof text - 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader r(data, size);
  g.errors_seen = 0;
  for (int calls = 0; calls < 256; ++calls) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!step(r)) break;
    if (g_trace)
      std::fprintf(stderr, "  %.0f us\n", std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  // the program's end: every reference it holds is dropped, the callbacks removed, the errors read
  for (size_t i = 0; i < kBatches; ++i) drop(g.bat, i, plbReleaseBatch);
  for (size_t i = 0; i < kPapers; ++i) drop(g.pap, i, plbReleasePaper);
  for (size_t i = 0; i < kPencils; ++i) drop(g.pen, i, plbReleasePencil);
  for (size_t i = 0; i < kDevices; ++i) drop(g.dev, i, plbReleaseDevice);
  g = State{};
  plbSetDeviceErrorFunction(nullptr, nullptr, nullptr);
  plbGetDeviceError(nullptr, nullptr);
  return 0;
}
