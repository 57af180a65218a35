#include "checks.h"

#include <cstring>
#include <string>

#include "core/errors.h"
#include "core/image_io.h"

namespace plb::capi {

void check_cells(const Paper& p, const void* buffer, size_t count) {
  if (!buffer) fail(PLB_ERROR_INVALID_ARGUMENT, "the destination is NULL");
  const size_t need = size_t(p.width()) * size_t(p.height());
  if (count != need)
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the paper has " + std::to_string(need) + " cells");
}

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
