// Dabs: one placement of the tip (3.4). A batch holds raw dabs and the pencil states they use;
// preparing it for a paper evaluates every tip (3.4.1) into the flat records that both the
// host reference and the kernels read (cl/plumbago_common.cl names the fields).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "tip.h"

namespace plb {

struct RawDab {
  float x, y, pressure, slant, rotation;
  int32_t pencil;  // index into DabBatch::pencils
};

struct DabBatch {
  std::vector<RawDab> dabs;
  std::vector<PencilState> pencils;
  std::vector<const void*> pencil_keys;  // identity of each pencil state, to share entries
  std::vector<uint64_t> pencil_versions;
  // Validates and appends dabs (all or none); throws PLB_ERROR_OUT_OF_RANGE on NaN, infinite
  // or out-of-range values. key/version identify the pencil's committed state.
  void add(const PencilState& pencil, const void* key, uint64_t version, const float* records,
           size_t count, size_t stride);
  void clear();
};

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
  size_t count = 0;
  int max_area = 0;          // largest box (cells), for scratch sizing
  bool any_damage = false;   // some dab has da > 0 (with paper weight > 0)
  int box(size_t d, int k) const { return di[d * 8 + k]; }
  int area(size_t d) const {
    int w = box(d, 2) - box(d, 0), h = box(d, 3) - box(d, 1);
    return (w > 0 && h > 0) ? w * h : 0;
  }
};

// Largest footprint box one dab may have (cells); larger tips are an error, not a slow crawl.
constexpr int kMaxDabArea = 1 << 22;

// Evaluates the tips of dabs [first, last) for the paper.
PreparedBatch prepare_batch(const DabBatch& batch, const PaperGeometry& paper, double weight,
                            size_t first, size_t last);

}  // namespace plb
