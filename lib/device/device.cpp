#include "device/device.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "device/opencl/opencl_device.h"

namespace plb {

namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

uint64_t host_memory() {
  long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return (pages > 0 && size > 0) ? uint64_t(pages) * uint64_t(size) : (uint64_t(8) << 30);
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

class ReferenceState final : public PaperState {
 public:
  ReferenceState(int w, int h) : ref_(w, h) {}
  void reset(const std::vector<float>& heights) override { ref_.reset(heights); }
  void apply(const PreparedBatch& b, const PaperConstants& k) override { ref_.apply(b, k); }
  void read(PlbField field, float* out, double Ft) override {
    const size_t n = ref_.h.size();
    const std::vector<double>* src = nullptr;
    switch (field) {
      case PLB_FIELD_HEIGHT: src = &ref_.h; break;
      case PLB_FIELD_GRAPHITE: src = &ref_.G; break;
      case PLB_FIELD_CLAY: src = &ref_.C; break;
      case PLB_FIELD_WAX: src = &ref_.W; break;
      case PLB_FIELD_SATURATION: src = &ref_.S; break;
      case PLB_FIELD_INTENSITY:
        for (size_t i = 0; i < n; ++i)
          out[i] = float(std::min(std::max(1.0 - ref_.G[i] / Ft, 0.0), 1.0));  // eq. 3.19
        return;
    }
    if (!src) fail(PLB_ERROR_OUT_OF_RANGE, "unknown paper field");
    for (size_t i = 0; i < n; ++i) out[i] = float((*src)[i]);
  }
  size_t bytes() const override {
    return ref_.h.size() * (5 * sizeof(double) + 3) + ref_.tools.size() * sizeof(double);
  }
  ToolSlot tool_slot(uint64_t id, int R) override { return ref_.tool_slot(id, R); }
  bool read_tool_buffer(uint64_t id, int* R, std::vector<float>& out) override {
    const double* b = ref_.tool_buffer(id, R);
    if (!b) return false;
    out.assign(b, b + tool_buffer_floats(*R));
    return true;
  }
  void clear_tool_buffer(uint64_t id) override { ref_.clear_tool_buffer(id); }
  ReferencePaper ref_;
};
}  // namespace

std::unique_ptr<PaperState> new_reference_paper(int width, int height) {
  const uint64_t need = uint64_t(width) * uint64_t(height) * (5 * sizeof(double) + 1);
  const uint64_t have = host_memory() / 2;
  if (need > have)
    fail(PLB_ERROR_OUT_OF_MEMORY, "a " + std::to_string(width) + "x" + std::to_string(height) +
                                      " paper needs " + std::to_string(need >> 20) +
                                      " MiB on the host reference; at most " +
                                      std::to_string(have >> 20) + " MiB may be used");
  try {
    return std::make_unique<ReferenceState>(width, height);
  } catch (const std::bad_alloc&) {
    fail(PLB_ERROR_OUT_OF_MEMORY, "out of host memory for a reference paper");
  }
}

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
  auto dev = std::make_shared<Device>();
  auto make_reference = [&](const std::string& notice) {
    dev->name = "Host reference";
    dev->kind = "reference";
    dev->version = "double precision";
    dev->notice = notice;
    dev->global_mem = host_memory();
    dev->max_alloc = host_memory();
    return dev;
  };
  auto make_cl = [&](const ClDeviceInfo& info, const std::string& notice) {
    dev->cl_ = std::make_shared<ClContext>(info);
    dev->name = info.name;
    dev->kind = "opencl";
    dev->version = info.version;
    dev->notice = notice;
    dev->compute_units = info.compute_units;
    dev->global_mem = info.global_mem;
    dev->max_alloc = info.max_alloc;
    return dev;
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

std::unique_ptr<PaperState> Device::new_paper(int width, int height) const {
  if (!cl_) return new_reference_paper(width, height);
  return new_cl_paper(cl_, width, height);
}

}  // namespace plb
