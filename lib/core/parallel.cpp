#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace plb {

void run_workers(size_t threads, const std::function<void(const std::function<bool()>& stop)>& work) {
  std::atomic<bool> failed{false};
  std::exception_ptr first;
  std::mutex m;
  const std::function<bool()> stop = [&] { return failed.load(std::memory_order_relaxed); };
  const auto guarded = [&] {
    try {
      work(stop);
    } catch (...) {
      std::lock_guard<std::mutex> g(m);
      if (!first) first = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(guarded);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones started and this one do the work
    }
  }
  guarded();
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

void parallel_bands(size_t n, const std::function<void(size_t first, size_t last)>& body) {
  const size_t threads = std::max<size_t>(1, std::min<size_t>({8, std::thread::hardware_concurrency(), n / 64 + 1}));
  std::atomic<size_t> next{0};
  run_workers(threads, [&](const std::function<bool()>& stop) {
    for (size_t t; !stop() && (t = next.fetch_add(1)) < threads;) body(n * t / threads, n * (t + 1) / threads);
  });
}

}  // namespace plb
