// The back ends of the device layer. Each one registers a factory, a BackEnd, through one
// plb_back_end() line of lib/device/CMakeLists.txt, which writes the list back_ends() returns;
// Device::open and Device::list (device.cpp) consult that list and know no back end by name.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "device/device.h"

namespace plb {

// A device a back end can open now.
struct DeviceCandidate {
  std::string config;       // the config string that opens it (`plumbago devices` lists it)
  std::string name;         // its name (a part of it chooses it where its back end says by_name)
  std::string description;  // one line for `plumbago devices` and auto's notice
  // "auto" opens the highest: the reference is 0; a GPU 300000, an accelerator 200000 and a
  // CPU device 100000, each plus its compute units.
  int64_t rank = 0;
  std::function<std::shared_ptr<Device>(const std::string& notice)> open;
};

struct BackEnd {
  std::string word;    // its config word: "opencl" and "opencl:..." are its configs
  std::string title;   // its name in messages ("OpenCL")
  std::string syntax;  // its configs in the usage hint ("opencl, opencl:platform=N,device=M")
  bool by_name = true;  // whether a config that is a part of a device's name chooses it
  // Lists the devices it can open now, in its own order; empty when it has none (never throws).
  std::function<std::vector<DeviceCandidate>()> devices;
  // Opens a config whose first word is `word` (config as given, lc in lower case); returns
  // nullptr to leave it to the others; throws PLB_ERROR_NO_DEVICE or INVALID_ARGUMENT.
  std::function<std::shared_ptr<Device>(const std::string& config, const std::string& lc)> open;
  // When it has no device: the reason auto names ("no OpenCL platform or device found"), and the
  // error for a config that matched no device name; empty: it says nothing.
  std::string none_found;
  std::function<std::string(const std::string& config)> no_device_error;
  // The CMake option it was left out by (-DPLUMBAGO_OPENCL=OFF); empty when it is built.
  std::string left_out_by;
};

// Every back end, built or left out, in the order of the plb_back_end() lines (reference first).
const std::vector<BackEnd>& back_ends();

// A back end this library was built without: its configs fail with PLB_ERROR_NO_DEVICE.
BackEnd left_out_back_end(const std::string& word, const std::string& title, const std::string& option);

}  // namespace plb
