#include "core/errors.h"

namespace plb {

void fail(PlbError code, const std::string& message) { throw Error(code, message); }

const char* error_name(PlbError code) {
  switch (code) {
    case PLB_ERROR_NONE: return "PLB_ERROR_NONE";
    case PLB_ERROR_UNKNOWN: return "PLB_ERROR_UNKNOWN";
    case PLB_ERROR_INVALID_ARGUMENT: return "PLB_ERROR_INVALID_ARGUMENT";
    case PLB_ERROR_INVALID_HANDLE: return "PLB_ERROR_INVALID_HANDLE";
    case PLB_ERROR_UNKNOWN_PARAMETER: return "PLB_ERROR_UNKNOWN_PARAMETER";
    case PLB_ERROR_WRONG_TYPE: return "PLB_ERROR_WRONG_TYPE";
    case PLB_ERROR_OUT_OF_RANGE: return "PLB_ERROR_OUT_OF_RANGE";
    case PLB_ERROR_INVALID_OPERATION: return "PLB_ERROR_INVALID_OPERATION";
    case PLB_ERROR_OUT_OF_MEMORY: return "PLB_ERROR_OUT_OF_MEMORY";
    case PLB_ERROR_NO_DEVICE: return "PLB_ERROR_NO_DEVICE";
    case PLB_ERROR_BUILD_FAILED: return "PLB_ERROR_BUILD_FAILED";
    case PLB_ERROR_IO: return "PLB_ERROR_IO";
    case PLB_ERROR_DEVICE_FAILURE: return "PLB_ERROR_DEVICE_FAILURE";
    case PLB_ERROR_CANCELLED: return "PLB_ERROR_CANCELLED";
  }
  return "PLB_ERROR_?";
}

}  // namespace plb
