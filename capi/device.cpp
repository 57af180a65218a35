// Devices: the list, creation, references and properties.
#include "entry.h"

using namespace plb;
using namespace plb::capi;

namespace {
const char* device_entry(int index, bool config) {
  auto l = Device::list();
  if (index < 0 || index >= int(l.size()))
    fail(PLB_ERROR_OUT_OF_RANGE, "device index " + std::to_string(index) + " is out of range");
  const auto& e = l[size_t(index)];
  return returned<Text::Device>(config ? e.config : e.description);
}
}  // namespace

extern "C" {

PLB_API int plbGetDeviceCount(void) {
  return value(nullptr, 0, [] { return int(Device::list().size()); });
}

PLB_API const char* plbGetDeviceConfig(int index) {
  return value(nullptr, (const char*)nullptr, [&] { return device_entry(index, true); });
}

PLB_API const char* plbGetDeviceDescription(int index) {
  return value(nullptr, (const char*)nullptr, [&] { return device_entry(index, false); });
}

PLB_API PlbDevice plbNewDevice(const char* config) {
  return value(nullptr, PlbDevice(nullptr), [&] {
    auto impl = std::make_unique<PlbDeviceImpl>();
    impl->device = Device::open(config ? config : "");
    register_object(impl.get());
    return handle_of(impl.release());
  });
}

PLB_RETAIN_RELEASE(Device)

PLB_API const char* plbGetDeviceString(PlbDevice d, const char* name) {
  return value("plbGetDeviceString", (const char*)nullptr, [&](PlbDeviceImpl& dev) {
    const std::string n = checked_name(name);
    const Device& x = *dev.device;
    if (n == "name") return returned<Text::Device>(x.name);
    if (n == "kind") return returned<Text::Device>(x.kind);
    if (n == "version") return returned<Text::Device>(x.version);
    if (n == "notice") return returned<Text::Device>(x.notice);
    fail(PLB_ERROR_UNKNOWN_PARAMETER, "devices have no string property '" + n + "'");
  }, d);
}

PLB_API int64_t plbGetDeviceInt(PlbDevice d, const char* name) {
  return value("plbGetDeviceInt", int64_t(-1), [&](PlbDeviceImpl& dev) -> int64_t {
    const std::string n = checked_name(name);
    const Device& x = *dev.device;
    if (n == "compute_units") return x.compute_units;
    if (n == "global_memory_mb") return int64_t(x.global_mem >> 20);
    if (n == "max_allocation_mb") return int64_t(x.max_alloc >> 20);
    // program builds: the OpenCL device's kernel cache (0 on the reference)
    if (n == "program_builds") return x.program_builds();
    if (n == "last_build_us") return int64_t(x.last_build_seconds() * 1e6);
    fail(PLB_ERROR_UNKNOWN_PARAMETER, "devices have no integer property '" + n + "'");
  }, d);
}

}  // extern "C"
