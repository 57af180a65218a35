// The OpenCL back end: one device's context and program cache, papers in its buffers
// (cl_paper.cpp) and visibility as kernels (cl_visibility.cpp).
#pragma once
#include <memory>
#include <string>

#include "device/device.h"
#include "device/opencl/context.h"

namespace plb {

class ClDevice final : public Device {
 public:
  ClDevice(const ClDeviceInfo& info, const std::string& notice);
  std::unique_ptr<PaperState> new_paper(int width, int height) const override;
  VisibilityResult compute_visibility(const VisibilityInput& in) const override;
  int program_builds() const override { return ctx_->builds(); }
  double last_build_seconds() const override { return ctx_->last_build_seconds(); }
  double build_seconds() const override { return ctx_->build_seconds(); }
  void prebuild_visibility() const override { ctx_->prebuild(kRasterProgram, ""); }
  void wait_builds() const override { ctx_->wait_builds(); }
  int builds_running() const override { return ctx_->builds_running(); }
  ClContext& context() const { return *ctx_; }

 private:
  std::shared_ptr<ClContext> ctx_;
};

// Returns the context of an OpenCL device; throws PLB_ERROR_INVALID_OPERATION for another kind.
ClContext& cl_context(const Device& device);

// Returns a paper state held in buffers of this context.
std::unique_ptr<PaperState> new_cl_paper(const std::shared_ptr<ClContext>& ctx, int width,
                                         int height);
// Runs visibility as the kernels of cl/raster.cl.
VisibilityResult cl_visibility(ClContext& ctx, const VisibilityInput& in);

}  // namespace plb
