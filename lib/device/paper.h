// Library objects behind the C handles: pencils (parameters + committed state), papers
// (parameters + state on a device), and the application of dab batches.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/dab.h"
#include "device/device.h"
#include "model/paper_texture.h"
#include "model/params.h"

namespace plb {

class Pencil {
 public:
  Pencil();
  ParamSet pending{"pencil"};
  // Validates pending and makes it the committed state.
  void commit();
  const PencilState& state() const { return state_; }
  const ParamSet& committed() const { return committed_; }
  uint64_t version() const { return version_; }
  uint64_t id() const { return id_; }

 private:
  uint64_t id_;
  ParamSet committed_{"pencil"};
  PencilState state_;
  uint64_t version_ = 0;
};

// sparse:K on a batch: the dabs kept (every K-th of each run of consecutive dabs of one pencil,
// each within 4 cells of the one before; blenders and erasers all) and, per kept dab, how many
// dabs it stands for.
DabBatch thin_strokes(const DabBatch& batch, int K, std::vector<int>& stands_for);
// Scales a prepared dab to stand for n dabs: its bite n times, its saturation factor M^p to the
// power n, and its damage as n dabs would lower a corner towards the depth plane D_l (each by
// the share da * w of what is left: 1 - (1 - da w)^n in one; `weight` is the paper's w).
void stand_for(PreparedBatch& b, size_t d, int n, double weight);

// Largest paper side accepted (cells); fixed-point tip vertices stay far from overflow.
constexpr int kMaxPaperSide = 1 << 20;

class Paper {
 public:
  Paper(std::shared_ptr<Device> device, int width, int height);
  ParamSet pending{"paper"};
  void commit();
  void clear();
  // Starts building, beside the caller's work, what drawing on the committed paper will need
  // (PaperState::prebuild); does nothing before the first commit.
  void prebuild() {
    if (state_) state_->prebuild();
  }
  // Applies the batch's dabs in order (in chunks, so huge batches need bounded memory).
  void apply(const DabBatch& batch);
  // Copies a field; out holds width*height floats.
  void read(PlbField field, float* out);
  // Returns a blender's or eraser's buffer on this paper (3 floats G, C, W per entry, side x
  // side entries), empty with side 0 if the tool has not touched this paper.
  std::vector<float> tool_buffer(uint64_t id, int* side);
  void clear_tool_buffer(uint64_t id);
  // Replaces the heights (validated, in [0,1]) and clears the lead.
  void set_heights(std::vector<float> heights);
  const ParamSet& committed() const { return committed_; }
  bool is_committed() const { return state_ != nullptr; }
  int width() const { return width_; }
  int height() const { return height_; }
  size_t bytes() const { return state_ ? state_->bytes() : 0; }
  // The effects the state simulates and the buffers it holds (empty before the first commit).
  std::string effects() const { return state_ ? state_->effects() : std::string(); }
  // Figures of the last apply(): dabs that touched the paper, grains examined (the grains of
  // their grown boxes), wall time in seconds and kernel launches.
  struct ApplyStats {
    double dabs = 0, grains = 0, seconds = 0, launches = 0;
  };
  const ApplyStats& last_apply() const { return last_; }
  // The device the paper lives on (a swatch of the same paper is made on it).
  const std::shared_ptr<Device>& device() const { return device_; }

 private:
  PaperConstants constants() const;
  std::shared_ptr<Device> device_;
  int width_, height_;
  ParamSet committed_{"paper"};
  std::unique_ptr<PaperState> state_;
  // the undamaged heights, for clear(); shared with the texture cache (procedural_heights)
  std::shared_ptr<const Heights> heights_;
  ApplyStats last_;
};

}  // namespace plb
