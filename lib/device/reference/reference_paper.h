// The host reference: chapter 3 in double precision, one dab after another, one grain at a
// time (scatter), on the same prepared dabs as the device. It is the "reference" device and the
// ground truth of the device tests.
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "core/memory.h"
#include "device/paper_state.h"
#include "model/dab.h"
#include "model/paper_texture.h"

namespace plb {

// The reference's fields: a fresh field of zeros costs nothing until written (a 4096² paper's
// five fields are 640 MiB).
template <class T>
using HostField = ZeroedVector<T>;

class ReferencePaper {
 public:
  ReferencePaper(int width, int height);
  // Applies dabs [0, batch.count) in order.
  void apply(const PreparedBatch& batch, const PaperConstants& k);
  // Sets heights and clears lead, saturation and the ambiguity marks (tool buffers stay).
  void reset(const Heights& heights);

  int width, height;
  HostField<double> h, G, C, W, S;
  HostField<double> relief;  // paper_relief of the heights as reset (plb_capacity)
  // Threshold decisions taken within rounding distance of the threshold, where float and double
  // may branch differently, so the device tests compare those cells more loosely:
  // near_flat marks cells next to a zero-height-sum decision (eq. 3.6); near_saturation
  // counts the saturation tests (T >= L) that were close. Once a cell's lead may have diverged,
  // "close" widens from 1e-4 to 5% relative, the most one flip (one factor M^p) moves it.
  HostField<uint8_t> near_flat;
  HostField<uint16_t> near_saturation;
  HostToolBuffers<double> tools;

 private:
  // Clears lead, saturation and the marks of n cells.
  void clear_fields(size_t n);
};

}  // namespace plb
