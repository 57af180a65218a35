#include "checks.h"

#include <cstring>
#include <string>

#include "core/errors.h"
#include "core/image_io.h"

namespace plb::capi {

int field_code(const PlbField& field) {
  int v = 0;
  static_assert(sizeof(PlbField) == sizeof(int), "PlbField is an int-sized enum");
  std::memcpy(&v, &field, sizeof v);
  return v;
}

PlbSaveOptions save_options_of(const PlbSaveOptions* options) {
  if (!options) return default_save_options();
  check_size(*options, "PlbSaveOptions", "plbDefaultSaveOptions");
  return *options;
}

}  // namespace plb::capi
