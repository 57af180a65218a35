// The per-thread error state and the error callbacks; NULL means the device-less errors.
#include "entry.h"

using namespace plb;
using namespace plb::capi;

extern "C" {

PLB_API PlbError plbGetDeviceError(PlbDevice d, const char** outMessage) {
  if (!d) return take_error(nullptr, outMessage);
  Ref<PlbDeviceImpl> dev(d, "plbGetDeviceError");
  return take_error(dev.get(), outMessage);  // a bad handle: its own error, device-less
}

PLB_API void plbSetDeviceErrorFunction(PlbDevice d, PlbErrorFunction func, void* userPtr) {
  if (!d) {
    set_global_error_function(func, userPtr);
    return;
  }
  Ref<PlbDeviceImpl> dev(d, "plbSetDeviceErrorFunction");
  if (!dev) return;
  std::lock_guard<std::mutex> g(dev.get()->callback_mutex);
  dev.get()->callback = func;
  dev.get()->callback_user = userPtr;
}

}  // extern "C"
