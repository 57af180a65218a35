#include "device/opencl/cl_device.h"

#include "core/errors.h"

namespace plb {

ClDevice::ClDevice(const ClDeviceInfo& info, const std::string& notice_text)
    : ctx_(std::make_shared<ClContext>(info)) {
  name = info.name;
  kind = "opencl";
  version = info.version;
  notice = notice_text;
  compute_units = info.compute_units;
  global_mem = info.global_mem;
  max_alloc = info.max_alloc;
}

std::unique_ptr<PaperState> ClDevice::new_paper(int width, int height) const {
  return new_cl_paper(ctx_, width, height);
}

VisibilityResult ClDevice::compute_visibility(const VisibilityInput& in) const {
  return cl_visibility(*ctx_, in);
}

ClContext& cl_context(const Device& device) {
  const auto* cl = dynamic_cast<const ClDevice*>(&device);
  if (!cl) fail(PLB_ERROR_INVALID_OPERATION, "device '" + device.name + "' is not an OpenCL device");
  return cl->context();
}

}  // namespace plb
