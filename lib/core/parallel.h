// Worker threads that never lose an exception: the first one thrown on any thread (the caller's
// included) is carried to the caller after every thread has joined.
#pragma once
#include <cstddef>
#include <functional>

namespace plb {

// Runs work() on `threads` threads, the calling one among them (fewer if the system cannot start
// more), joins them all, then rethrows the first exception any of them threw. work() should
// poll stop() between items and return early once it is true (another thread has failed).
void run_workers(size_t threads, const std::function<void(const std::function<bool()>& stop)>& work);

// Runs body(first, last) over [0, n) in contiguous bands, one per thread (at most 8, one per 64
// items), through run_workers.
void parallel_bands(size_t n, const std::function<void(size_t first, size_t last)>& body);

}  // namespace plb
