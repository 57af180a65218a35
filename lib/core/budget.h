// Budgets for totals (docs/scenes.md, "Limits"): what one batch, one mark and one render may
// hold, refused before the large allocation with a message that names the budget and how to
// raise it. Each is read from its environment variable at each check (so a test or a server can
// set it), else its default.
#pragma once
#include <cstdint>
#include <string>

namespace plb {

// A positive integer from the environment variable `name`, or `fallback` when it is unset or
// empty; PLB_ERROR_INVALID_ARGUMENT naming the variable when it is anything else.
uint64_t env_number(const char* name, uint64_t fallback);

// The host's physical memory (bytes), 8 GiB when unknown.
uint64_t host_memory();

// Dabs one batch may hold (a render's step, a mark's expansion): PLUMBAGO_MAX_DABS, default
// 10^8 (3.2 GB of records) or what a quarter of the host's memory holds, the smaller.
uint64_t max_batch_dabs();
// Host memory one render may plan for (paper fields, the analysis's buffers, the tone chart's
// swatch, the tools' buffers): PLUMBAGO_MAX_MEMORY_MB, default half the host's memory.
uint64_t max_render_bytes();

// Throws PLB_ERROR_OUT_OF_MEMORY: "<what> needs <need> <unit>; the budget is <budget> (<env>: set
// it higher to allow more)".
[[noreturn]] void over_budget(const std::string& what, uint64_t need, uint64_t budget, const char* unit,
                              const char* env);

}  // namespace plb
