#include "core/errors.h"

namespace plb {

void fail(PlbError code, const std::string& message) { throw Error(code, message); }

}  // namespace plb
