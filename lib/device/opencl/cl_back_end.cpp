// The OpenCL back end's factory: its devices, ranked for auto, and its configs ("opencl",
// "opencl:platform=N,device=M").
#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "device/back_end.h"
#include "device/opencl/cl_device.h"

namespace plb {

namespace {

// Higher is better: GPUs before accelerators before CPUs, then more compute units.
int64_t rank(const ClDeviceInfo& d) {
  int64_t kind = (d.type & CL_DEVICE_TYPE_GPU) ? 3 : (d.type & CL_DEVICE_TYPE_ACCELERATOR) ? 2 : 1;
  return kind * 100000 + d.compute_units;
}

std::string describe(const ClDeviceInfo& d) {
  std::ostringstream o;
  o << d.name << " [" << d.platform_name << "; " << d.version << "; " << d.compute_units
    << " compute units; " << (d.global_mem >> 20) << " MiB]";
  return o.str();
}

std::shared_ptr<Device> make(const ClDeviceInfo& info, const std::string& notice) {
  return std::make_shared<ClDevice>(info, notice);
}

std::vector<DeviceCandidate> devices() {
  std::vector<DeviceCandidate> out;
  for (const auto& d : cl_enumerate()) {
    std::ostringstream c;
    c << "opencl:platform=" << d.platform << ",device=" << d.device;
    out.push_back({c.str(), d.name, describe(d), rank(d),
                   [d](const std::string& notice) { return make(d, notice); }});
  }
  return out;
}

std::string no_platform(const std::string& config) {
  return "no OpenCL platform found for device '" + config +
         "' (install an OpenCL driver, e.g. pocl-opencl-icd, or use --device reference)";
}

// Reads "platform=N,device=M" (either may be left out: platform 0, device 0).
void parse_numbers(const std::string& config, const std::string& spec, int& plat, int& devi) {
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto eq = item.find('=');
    std::string key = item.substr(0, eq), val = eq == std::string::npos ? "" : item.substr(eq + 1);
    char* end = nullptr;
    long v = std::strtol(val.c_str(), &end, 10);
    if (eq == std::string::npos || val.empty() || *end || v < 0 || (key != "platform" && key != "device"))
      fail(PLB_ERROR_INVALID_ARGUMENT, "bad device config '" + config +
                                           "': expected opencl:platform=N,device=M");
    (key == "platform" ? plat : devi) = int(v);
  }
  if (plat < 0) plat = 0;
}

// "opencl": the best device; "opencl:platform=N,device=M": that one.
std::shared_ptr<Device> open(const std::string& config, const std::string& lc) {
  auto all = cl_enumerate();
  if (all.empty()) fail(PLB_ERROR_NO_DEVICE, no_platform(config));
  if (lc == "opencl") {
    auto best = std::max_element(all.begin(), all.end(), [](const ClDeviceInfo& a, const ClDeviceInfo& b) {
      return rank(a) < rank(b);
    });
    return make(*best, "");
  }
  int plat = -1, devi = 0;
  parse_numbers(config, lc.substr(7), plat, devi);
  for (const auto& d : all)
    if (d.platform == plat && d.device == devi) return make(d, "");
  fail(PLB_ERROR_NO_DEVICE, "no OpenCL device " + std::to_string(devi) + " on platform " +
                                std::to_string(plat) + " (`plumbago devices` lists them)");
}

}  // namespace

BackEnd opencl_back_end() {
  return {"opencl", "OpenCL", "opencl, opencl:platform=N,device=M", /*by_name=*/true, devices, open,
          "no OpenCL platform or device found", no_platform, /*left_out_by=*/""};
}

}  // namespace plb
