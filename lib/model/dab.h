// Dabs: one placement of the tip (3.4). A batch holds raw dabs and the pencil states they use;
// preparing it for a paper evaluates every tip (3.4.1) into the flat records that both the
// host reference and the kernels read (cl/shared.h names the fields).
#pragma once
#include <cstdint>
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "model/tip.h"
#include "plumbago/plumbago.h"

namespace plb {

struct RawDab {
  float x, y, pressure, slant, rotation;
  float size = 1, coefficients = 1;  // the stroke's point size and c, c_i scales (5.1)
  int32_t pencil = 0;                // index into DabBatch::pencils
};

// What drew a stroke (the C API's PlbStroke fields, whose kind and edge values these are).
struct StrokeTag {
  int32_t kind = 0;     // PlbStrokeKind: a stroke (5.1), a mark's stroke (5.2) or an outline (6.2)
  int32_t edge = -1;    // outlines: the PlbEdgeKind along most of its length
  int32_t step = -1, repeat = -1;    // renders: the drawing step and its repetition
  int32_t region = -1, shadow = 0;   // render shading: the region shaded, and in cast shadow
};

// One stroke of a batch: a run of consecutive dabs the hand lays in one movement, a stroke
// (5.1) or one stroke of a mark (5.2) between the places where its clip lifts it.
struct StrokeRun {
  size_t first = 0, count = 0;
  StrokeTag tag;
};

struct DabBatch {
  std::vector<RawDab> dabs;
  std::vector<PencilState> pencils;
  std::vector<uint64_t> pencil_versions;  // with PencilState::id, which entry a dab shares
  // The strokes among the dabs, in order (dabs added one by one belong to none). Only the
  // strokes' data (plbGetBatchStrokes, SVG) reads them; applying a batch ignores them.
  std::vector<StrokeRun> strokes;
  // Validates and appends dabs (all or none); throws PLB_ERROR_OUT_OF_RANGE on NaN, infinite
  // or out-of-range values. pencil.id and version identify the committed state. A record is
  // x, y, pressure, slant, rotation, then optionally (stride >= 6, 7) a point size scale in
  // [0, 8] and a pressure distribution coefficient scale in [0, 4].
  void add(const PencilState& pencil, uint64_t version, const float* records, size_t count,
           size_t stride);
  void clear();
  // Drops the dabs from index `size` on and the strokes that start there; a stroke that
  // reaches past it is cut there (a failed expansion takes back what it added).
  void truncate(size_t size);
  // Keeps the dabs from `from` on whose keep[d - from] is nonzero, in order; a stroke loses its
  // dropped dabs and splits where they were (the pencil is lifted there).
  void keep_dabs(size_t from, const std::vector<uint8_t>& keep);
};

// The C API's form of dab i of the batch: its record, the footprint's largest extent in mm and
// its pencil's tool and grade.
PlbDab public_dab(const DabBatch& batch, size_t i);
// The C API's form of a stroke; its firstDab is counted from `base` (the first dab copied).
PlbStroke public_stroke(const StrokeRun& run, size_t base = 0);

// Where a blender's or eraser's buffer lives in the paper's tool storage.
struct ToolSlot {
  int32_t offset = 0;  // first float; entry e holds G, C, W at offset + 3e
  int32_t R = 0;       // entries (u, v) in [-R, R]^2
};
// Returns the slot of tool `id` with half-size R, making or resizing it (keeping what overlaps).
using ToolSlotFn = std::function<ToolSlot(uint64_t id, int R)>;

struct PaperGeometry {
  int width = 0, height = 0;
  double dpi = 150, M = 0.98;
};

// The cells a dab may change and read: the bounding box of the cell centres its tip can cover,
// grown by one cell (the corners of touched grains), clipped to the paper. Half-open.
struct PreparedBatch {
  std::vector<int32_t> di;   // PLB_DAB_INTS per dab
  std::vector<float> df;     // PLB_DAB_REALS per dab
  std::vector<int32_t> vxy;  // fixed-point vertices
  std::vector<float> vv;     // p * c_i per vertex
  std::vector<int32_t> resource;  // per dab: the tool buffer it uses (index), or -1
  int virtual_x0 = 0;        // the scheduler's stand-in boxes for buffers start here
  size_t count = 0;
  int max_area = 0;          // largest box (cells), for scratch sizing
  bool any_damage = false;   // some dab has da > 0 (with paper weight > 0)
  bool any_tool = false;     // some dab is a blender or eraser
  int box(size_t d, int k) const { return di[d * 16 + k]; }
  int area(size_t d) const {
    int w = box(d, 2) - box(d, 0), h = box(d, 3) - box(d, 1);
    return (w > 0 && h > 0) ? w * h : 0;
  }
};

// Returns a buffer of half-size newR holding the entries of `old` (half-size oldR) that overlap
// it, centred; PLB_TOOL_ENTRY_FLOATS values per entry. A shrinking footprint keeps what overlaps (4.3.2).
template <class T>
std::vector<T> relayout_tool_buffer(const T* old, int oldR, int newR) {
  const int ns = 2 * newR + 1, os = 2 * oldR + 1;
  std::vector<T> out(size_t(ns) * size_t(ns) * PLB_TOOL_ENTRY_FLOATS, T(0));
  for (int v = -std::min(oldR, newR); v <= std::min(oldR, newR); ++v)
    for (int u = -std::min(oldR, newR); u <= std::min(oldR, newR); ++u)
      for (int k = 0; k < PLB_TOOL_ENTRY_FLOATS; ++k)
        out[(size_t(v + newR) * ns + size_t(u + newR)) * PLB_TOOL_ENTRY_FLOATS + k] =
            old[(size_t(v + oldR) * os + size_t(u + oldR)) * PLB_TOOL_ENTRY_FLOATS + k];
  return out;
}
// Returns the number of floats a buffer of half-size R takes.
inline size_t tool_buffer_floats(int R) { return size_t(2 * R + 1) * size_t(2 * R + 1) * PLB_TOOL_ENTRY_FLOATS; }

// The tool buffers of a paper held on the host (the reference in double, the host loop in
// float): every buffer in one array, one after another, found by the tool's id.
template <class T>
struct HostToolBuffers {
  std::vector<T> data;
  std::map<uint64_t, ToolSlot> slots;
  // The slot of a tool's buffer, made or resized on demand (ToolSlotFn).
  ToolSlot slot(uint64_t id, int R) {
    auto it = slots.find(id);
    if (it != slots.end() && it->second.R == R) return it->second;
    ToolSlot s{int32_t(data.size()), R};
    std::vector<T> fresh(tool_buffer_floats(R), T(0));
    if (it != slots.end()) fresh = relayout_tool_buffer(&data[size_t(it->second.offset)], it->second.R, R);
    data.insert(data.end(), fresh.begin(), fresh.end());
    slots[id] = s;
    return s;
  }
  // A tool's buffer, 3 values (G, C, W) per entry, or nullptr if it has none.
  const T* buffer(uint64_t id, int* R) const {
    auto it = slots.find(id);
    if (it == slots.end()) return nullptr;
    if (R) *R = it->second.R;
    return &data[size_t(it->second.offset)];
  }
  void clear(uint64_t id) {
    auto it = slots.find(id);
    if (it != slots.end()) std::fill_n(data.begin() + it->second.offset, tool_buffer_floats(it->second.R), T(0));
  }
  // Copies a tool's buffer as floats (PaperState::read_tool_buffer); false if it has none.
  bool read(uint64_t id, int* R, std::vector<float>& out) const {
    const T* b = buffer(id, R);
    if (!b) return false;
    out.assign(b, b + tool_buffer_floats(*R));
    return true;
  }
};

// How far (1/PLB_FIXED_ONE cells, in x or y) dab d's tip vertices and the cell centres of the
// cells [x0, x1] x [y0, y1] lie from its main point. The fan's integers fit 32 bits when this is
// below 16384 (64 cells: cross products stay below 2^31; PLB_NARROW in cl/dab.cl).
inline int64_t fan_reach(const PreparedBatch& b, size_t d, int x0, int y0, int x1, int y1) {
  const int32_t* di = &b.di[d * PLB_DAB_INTS];
  const int64_t cx = di[PLB_DI_CX], cy = di[PLB_DI_CY], one = PLB_FIXED_ONE, half = one / 2;
  int64_t reach = 0;
  auto far = [&](int64_t x, int64_t y) { reach = std::max({reach, x < cx ? cx - x : x - cx, y < cy ? cy - y : y - cy}); };
  far(x0 * one + half, y0 * one + half);
  far(x1 * one + half, y1 * one + half);
  for (int v = 0; v < di[PLB_DI_NVERTS]; ++v)
    far(b.vxy[2 * size_t(di[PLB_DI_VFIRST] + v)], b.vxy[2 * size_t(di[PLB_DI_VFIRST] + v) + 1]);
  return reach;
}

// Largest footprint box one dab may have (cells); larger tips are an error, not a slow crawl.
constexpr int kMaxDabArea = 1 << 22;

// Evaluates the tips of dabs [first, last) for the paper. Blenders and erasers get their buffer
// slots from `slots` (needed only when the batch has tools).
PreparedBatch prepare_batch(const DabBatch& batch, const PaperGeometry& paper, double weight,
                            size_t first, size_t last, const ToolSlotFn& slots = nullptr);

// The buffer half-size of a tool in cells: its polygon's reach at full pressure, plus room for
// the shears' rounding (up to about 1.5 cells).
int tool_radius(const PencilState& pen, double dpi);

}  // namespace plb
