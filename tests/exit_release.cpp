// A device released at the very end of the process: a static wrapper object destroyed after
// the main thread's thread_local objects, and a thread_local one destroyed at its thread's end
// after the library's per-thread error state (found by fuzz_strokes, whose static device freed
// the destroyed error map: a use after free that AddressSanitizer reports, .ci/sanitizers).
// Both record an error first, so the per-thread error state exists when they are released.
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "plumbago/plumbago.hpp"

namespace {
int g_errors = 0;
void count(void*, PlbError, const char*) { ++g_errors; }

plumbago::Device g_device("reference");

// Released after everything else at exit: reports how many errors the callback saw.
struct Report {
  ~Report() {
    // an error after the thread's error state is gone still reaches the callback
    plbSetDeviceErrorFunction(nullptr, count, nullptr);
    plbReleasePaper(nullptr);
    const char* message = nullptr;
    const PlbError e = plbGetDeviceError(nullptr, &message);
    std::printf("exit_release: %d errors seen at exit, last query %d\n", g_errors, int(e));
    // the callback saw the error; nothing is recorded once the thread's state is gone
    if (g_errors != 1 || e != PLB_ERROR_NONE || !message || *message) std::abort();
  }
} g_report;
}  // namespace

int main() {
  // the thread's own device, created before its first error: destroyed after the error state
  std::thread t([] {
    static thread_local plumbago::Device dev("reference");
    plbReleasePencil(nullptr);  // an error: the thread's error state exists now
    plbGetDeviceError(nullptr, nullptr);
    plbNewPaper(dev.get(), 0, 0);  // an error on the device's own slot
  });
  t.join();
  // the static device keeps an error slot of this thread until exit
  if (plbNewPaper(g_device.get(), -1, 1) != nullptr) return 1;
  std::printf("exit_release: main done\n");
  return 0;
}
