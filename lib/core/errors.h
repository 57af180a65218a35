// Errors inside the library: thrown as plb::Error, turned into PlbError codes at the C boundary.
#pragma once
#include <stdexcept>
#include <string>

#include "plumbago/plumbago.h"

namespace plb {

class Error : public std::runtime_error {
 public:
  Error(PlbError code, const std::string& message) : std::runtime_error(message), code_(code) {}
  PlbError code() const { return code_; }

 private:
  PlbError code_;
};

// Throws an Error with the code and message.
[[noreturn]] void fail(PlbError code, const std::string& message);

}  // namespace plb
