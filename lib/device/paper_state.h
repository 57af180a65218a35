// The state of a paper (heights, G, C, W, S) where it lives: host (reference) or device.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "model/dab.h"
#include "model/paper_texture.h"
#include "plumbago/plumbago.h"

namespace plb {

// The paper parameters a batch of dabs reads: the lead that fills a grain's surface (Fs) and
// volume (Fv), and the damage weight (lib/model/params.cpp).
struct PaperConstants {
  double Fs = 500, Fv = 2000, weight = 0.03;
  // How a cell's capacity follows the paper's relief (plb_capacity in cl/model.cl): 0 is the
  // thesis's F_t in every cell.
  double hold = 0;
};

// The effects a paper can show, worked out from its parameters at commit (docs/accuracy.md).
// Devices allocate only the buffers these need and compile kernels with only these.
struct PaperEffects {
  bool all = false;         // the paper parameter effects = all: every buffer and every effect
  bool damage = true;       // weight > 0: dabs may lower the heights
  bool saturation = true;   // M < 1: the saturation factor S changes
  bool textured = true;     // the heights are not one constant
  float flat_height = 0.5f;  // the constant height of untextured paper
  bool hold = false;         // hold > 0 on textured paper: the capacity follows the relief
};

class PaperState {
 public:
  virtual ~PaperState() = default;
  // Sets the effects. fresh: a reset follows, so buffers may also be dropped; otherwise buffers
  // are only added (filled with the constant they stood for), never dropped.
  virtual void configure(const PaperEffects&, bool /*fresh*/) {}
  // Names the effects simulated and the buffers held, for the API.
  virtual std::string effects() const { return "all effects (host reference)"; }
  // Sets the heights (and the relief made from them, paper_relief) and clears all lead (S = 1).
  virtual void reset(const Heights& heights) = 0;
  // Sets the relief (paper_relief) of the heights as made, where the effects ask for it and a
  // commit turned the hold on without a reset (a reset makes it from the heights it is given).
  virtual void set_relief(const Heights& /*heights*/) {}
  // Starts building, beside the caller's work, what drawing on this paper will need (OpenCL
  // programs); nothing where nothing is built.
  virtual void prebuild() {}
  // Applies prepared dabs in order.
  virtual void apply(const PreparedBatch& batch, const PaperConstants& k) = 0;
  // Copies a field (width*height floats) to out.
  virtual void read(PlbField field, float* out, double Ft) = 0;
  // Returns the memory the state holds (bytes).
  virtual size_t bytes() const = 0;
  // Returns the kernel launches made so far (0 on the host).
  virtual size_t launches() const { return 0; }
  // Returns the slot of a blender's or eraser's buffer, making or resizing it (ToolSlotFn).
  virtual ToolSlot tool_slot(uint64_t id, int R) = 0;
  // Copies a tool's buffer (3 floats per entry: G, C, W); returns false if it has none.
  virtual bool read_tool_buffer(uint64_t id, int* R, std::vector<float>& out) = 0;
  // Empties a tool's buffer.
  virtual void clear_tool_buffer(uint64_t id) = 0;
};

}  // namespace plb
