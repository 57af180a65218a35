// A device: one interface, with back ends for the host reference (reference/) and OpenCL
// (opencl/); open() chooses one by a config string.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "device/paper_state.h"
#include "device/result_cache.h"
#include "device/visibility.h"

namespace plb {

struct DeviceEntry {
  std::string config;       // opens this device
  std::string description;  // one line for `plumbago devices`
};

class Device {
 public:
  // Tone value charts a device keeps (each is a few hundred KiB).
  static constexpr size_t kResultCacheEntries = 64;

  // Opens a device from a config string (see plumbago.h); "" means $PLUMBAGO_DEVICE or auto.
  static std::shared_ptr<Device> open(const std::string& config);
  // Lists the devices that open() can choose, the reference first.
  static std::vector<DeviceEntry> list();

  virtual ~Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  virtual bool is_reference() const { return false; }
  // Returns a paper state held by this device; throws PLB_ERROR_OUT_OF_MEMORY when it cannot fit.
  virtual std::unique_ptr<PaperState> new_paper(int width, int height) const = 0;
  virtual VisibilityResult compute_visibility(const VisibilityInput& in) const = 0;
  // Kernel programs built so far, the last build's wall time and every build's, summed (none on
  // the host).
  virtual int program_builds() const { return 0; }
  virtual double last_build_seconds() const { return 0; }
  virtual double build_seconds() const { return 0; }
  // Starts building, beside the caller's work, what visibility will need (nothing on the host).
  virtual void prebuild_visibility() const {}
  // Waits until no build started beside the caller's work is running; builds under way now.
  virtual void wait_builds() const {}
  virtual int builds_running() const { return 0; }

  // Results simulated on this device (tone value charts), bounded; see result_cache.h.
  ResultCache& results() const { return results_; }

  std::string name, kind, version, notice;
  int compute_units = 1;
  uint64_t global_mem = 0, max_alloc = 0;

 protected:
  Device() = default;

 private:
  mutable ResultCache results_{kResultCacheEntries};
};

}  // namespace plb
