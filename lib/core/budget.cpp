#include "core/budget.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "core/errors.h"

namespace plb {

uint64_t env_number(const char* name, uint64_t fallback) {
  const char* e = std::getenv(name);
  if (!e || !*e) return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(e, &end, 10);
  if (*end != '\0' || v == 0 || e[0] == '-')
    fail(PLB_ERROR_INVALID_ARGUMENT, std::string(name) + "='" + e + "' is not a positive integer");
  return v;
}

uint64_t host_memory() {
  // once: the budgets are checked per batch call (plbBatchAddDab adds one dab a call)
  static const uint64_t bytes = [] {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    return (pages > 0 && size > 0) ? uint64_t(pages) * uint64_t(size) : (uint64_t(8) << 30);
  }();
  return bytes;
}

uint64_t max_batch_dabs() {
  return env_number("PLUMBAGO_MAX_DABS", std::min<uint64_t>(100000000, host_memory() / 4 / 32));
}

uint64_t max_render_bytes() {
  const uint64_t mb = env_number("PLUMBAGO_MAX_MEMORY_MB", host_memory() / 2 >> 20);
  return mb > (UINT64_MAX >> 20) ? UINT64_MAX : mb << 20;
}

void over_budget(const std::string& what, uint64_t need, uint64_t budget, const char* unit, const char* env) {
  fail(PLB_ERROR_OUT_OF_MEMORY, what + " needs " + std::to_string(need) + " " + unit + "; the budget is " +
                                    std::to_string(budget) + " " + unit + " (" + env + ": set it higher to allow more)");
}

}  // namespace plb
