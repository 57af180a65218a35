// The host engine's dab loop: chapter 3 in float on one thread, the equations of cl/model.cl
// compiled for the host with PLB_REAL = float (host_loop.cpp), each dab's rows streamed through
// registers and a few row buffers instead of the kernel's scratch planes. It is the "host"
// device's paper (host_device.cpp) and the tight loop `plumbago bench` measures the fused kernel
// against (docs/accuracy.md, "The kernel and the loop").
#pragma once
#include <cstdint>
#include <vector>

#include "device/paper_state.h"
#include "model/dab.h"

namespace plb {

class HostLoopPaper {
 public:
  HostLoopPaper(int width, int height);
  // Applies dabs [0, batch.count) in order.
  void apply(const PreparedBatch& batch, const PaperConstants& k);
  // Sets the heights (and their relief) and clears lead and saturation; tool buffers stay.
  void reset(const Heights& heights);
  // Sets the relief of the heights as made (plb_capacity reads it where the hold is on).
  void set_relief(const Heights& heights);

  int width, height;
  std::vector<float> h, G, C, W, S;
  std::vector<float> relief;  // empty until a reset or set_relief makes it
  HostToolBuffers<float> tools;

 private:
  // Row buffers of the dab being drawn, reused from dab to dab (host_loop.cpp).
  std::vector<float> rows_;
};

}  // namespace plb
