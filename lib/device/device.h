// A device: the host reference or one OpenCL device, chosen by a config string.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "device/paper_state.h"
#include "device/result_cache.h"

namespace plb {

class ClContext;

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

  bool is_reference() const { return !cl_; }
  std::unique_ptr<PaperState> new_paper(int width, int height) const;
  const std::shared_ptr<ClContext>& cl() const { return cl_; }

  // Results simulated on this device (tone value charts), bounded; see result_cache.h.
  ResultCache& results() const { return results_; }

  std::string name, kind, version, notice;
  int compute_units = 1;
  uint64_t global_mem = 0, max_alloc = 0;

 private:
  std::shared_ptr<ClContext> cl_;
  mutable ResultCache results_{kResultCacheEntries};
};

}  // namespace plb
