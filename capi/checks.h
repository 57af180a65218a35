// The C API's argument checks that several shims share: a C enum argument as the caller passed
// it and an options struct by its size (a buffer against a paper's cells: device/paper_io.h).
#pragma once
#include <cstddef>
#include <string>

#include "core/errors.h"
#include "plumbago/plumbago.h"

namespace plb::capi {

// The field as the caller passed it, as an int: a C enum argument may hold any int (a value
// outside the enumerators is UB to load as the C++ enum type), so it is checked as an int.
int field_code(const PlbField& field);
// Throws PLB_ERROR_INVALID_ARGUMENT unless the caller's options struct is at least as large as
// this version's (its size field): "<name>.size is too small: start from <defaults>".
template <class C>
void check_size(const C& options, const char* name, const char* defaults) {
  if (options.size < sizeof(C))
    fail(PLB_ERROR_INVALID_ARGUMENT, std::string(name) + ".size is too small: start from " + defaults);
}
// The caller's save options (NULL: the defaults), their size checked.
PlbSaveOptions save_options_of(const PlbSaveOptions* options);

}  // namespace plb::capi
