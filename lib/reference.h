// The host reference: chapter 3 in double precision, one dab after another, one grain at a
// time (scatter), on the same prepared dabs as the device. It is the "reference" device and the
// ground truth of the device tests.
#pragma once
#include <cstdint>
#include <vector>

#include "dab.h"

namespace plb {

struct PaperConstants {
  double Fs = 500, Fv = 2000, weight = 0.3;
};

class ReferencePaper {
 public:
  ReferencePaper(int width, int height);
  // Applies dabs [0, batch.count) in order.
  void apply(const PreparedBatch& batch, const PaperConstants& k);
  // Sets heights and clears lead, saturation and the ambiguity marks.
  void reset(const std::vector<float>& heights);

  int width, height;
  std::vector<double> h, G, C, W, S;
  // Cells where a threshold decision (flat grain, zero height sum, saturation T >= L) was taken
  // within rounding distance of its threshold: float and double may take different branches
  // there, so the device tests compare those cells with a looser tolerance.
  std::vector<uint8_t> near_threshold;
};

}  // namespace plb
