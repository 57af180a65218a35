#include "device/device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "device/opencl/cl_device.h"
#include "device/reference/reference_device.h"

namespace plb {

namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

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

}  // namespace

std::vector<DeviceEntry> Device::list() {
  std::vector<DeviceEntry> out;
  out.push_back({"reference", "Host reference (double precision, one thread)"});
  for (const auto& d : cl_enumerate()) {
    std::ostringstream c;
    c << "opencl:platform=" << d.platform << ",device=" << d.device;
    out.push_back({c.str(), describe(d)});
  }
  return out;
}

std::shared_ptr<Device> Device::open(const std::string& config_in) {
  std::string config = config_in;
  if (config.empty()) {
    const char* env = std::getenv("PLUMBAGO_DEVICE");
    config = (env && *env) ? env : "auto";
  }
  auto make_reference = [](const std::string& notice) -> std::shared_ptr<Device> {
    return std::make_shared<ReferenceDevice>(notice);
  };
  auto make_cl = [](const ClDeviceInfo& info, const std::string& notice) -> std::shared_ptr<Device> {
    return std::make_shared<ClDevice>(info, notice);
  };
  const std::string lc = lower(config);
  if (lc == "reference") return make_reference("");
  auto all = cl_enumerate();
  auto best = std::max_element(all.begin(), all.end(),
                               [](const ClDeviceInfo& a, const ClDeviceInfo& b) { return rank(a) < rank(b); });
  if (lc == "auto") {
    if (all.empty())
      return make_reference("no OpenCL platform or device found; using the host reference");
    return make_cl(*best, "auto chose " + describe(*best));
  }
  if (all.empty())
    fail(PLB_ERROR_NO_DEVICE, "no OpenCL platform found for device '" + config +
                                  "' (install an OpenCL driver, e.g. pocl-opencl-icd, or use "
                                  "--device reference)");
  if (lc == "opencl") return make_cl(*best, "");
  if (lc.rfind("opencl:", 0) == 0) {
    int plat = -1, devi = 0;
    std::stringstream ss(lc.substr(7));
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
    for (const auto& d : all)
      if (d.platform == plat && d.device == devi) return make_cl(d, "");
    fail(PLB_ERROR_NO_DEVICE, "no OpenCL device " + std::to_string(devi) + " on platform " +
                                  std::to_string(plat) + " (`plumbago devices` lists them)");
  }
  for (const auto& d : all)
    if (lower(d.name).find(lc) != std::string::npos) return make_cl(d, "");
  fail(PLB_ERROR_NO_DEVICE, "no device matches '" + config +
                                "': use auto, reference, opencl, opencl:platform=N,device=M or a "
                                "part of a device name (`plumbago devices` lists them)");
}

}  // namespace plb
