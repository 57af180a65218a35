// OpenCL: device discovery, one context and in-order queue per opened device, and a program
// cache keyed by (kernel files, defines).
#pragma once
#define CL_USE_DEPRECATED_OPENCL_1_2_APIS
#include <CL/cl.h>

#include <cstdint>
#include <future>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace plb {

struct ClDeviceInfo {
  int platform = 0, device = 0;
  std::string platform_name, name, version;
  cl_device_type type = 0;
  int compute_units = 1;
  uint64_t global_mem = 0, max_alloc = 0;
  int vector_width = 1;     // CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT
  size_t max_work_group = 1;  // CL_DEVICE_MAX_WORK_GROUP_SIZE
};

// Lists every OpenCL device of every platform; empty when there is no platform (no throw).
std::vector<ClDeviceInfo> cl_enumerate();

// Throws PLB_ERROR_DEVICE_FAILURE (or OUT_OF_MEMORY) when err is not CL_SUCCESS.
void cl_check(cl_int err, const char* what);

// The files of cl/ a program is built from, in order.
using ClFiles = std::vector<std::string>;
inline const ClFiles kDabProgram{"shared.h", "model.cl", "dab.cl"};
// The intensity readback on its own: a render needs it with the fused kernel, and without
// dab.cl it builds in a fraction of the time (a cold PoCL cache: 0.2 s against 0.7 s).
inline const ClFiles kReadbackProgram{"shared.h", "model.cl", "readback.cl"};
inline const ClFiles kRasterProgram{"shared.h", "triangle.h", "raster.cl"};

class ClContext {
 public:
  explicit ClContext(const ClDeviceInfo& info);
  ~ClContext();
  ClContext(const ClContext&) = delete;
  ClContext& operator=(const ClContext&) = delete;

  // Returns the program of these files and feature defines, building it on first use. A failed
  // build throws PLB_ERROR_BUILD_FAILED with the build log. `extra_source` is appended (tests
  // use it to check the failure path).
  cl_program program(const ClFiles& files, const std::string& defines,
                     const std::string& extra_source = "");
  // Starts building that program on a thread of its own, unless it is built or being built:
  // program() then waits for it (and throws what the build threw). Renders start the programs
  // they will need before the host parses and plans, so that builds run beside that work and
  // beside each other (PoCL builds programs on several threads at once).
  void prebuild(const ClFiles& files, const std::string& defines);
  // Waits until no build started by prebuild is running (their results stay for program()).
  void wait_builds() const;
  // Builds under way now.
  int builds_running() const;
  // Returns a kernel of a cached program (kernels are cached too; use under lock()).
  cl_kernel kernel(const ClFiles& files, const std::string& defines, const char* name);
  std::mutex& lock() { return mutex_; }
  int builds() const;
  double last_build_seconds() const;
  // The wall time of every build so far, summed (builds on other threads included).
  double build_seconds() const;

  const ClDeviceInfo info;
  cl_context context = nullptr;
  cl_command_queue queue = nullptr;

 private:
  // The program of these files, defines and extra source: found, or built here (wait) or on a
  // thread of its own (!wait).
  std::shared_future<cl_program> start(const ClFiles& files, const std::string& defines,
                                       const std::string& extra, bool wait);
  cl_program build(const std::string& source);
  std::mutex mutex_;
  mutable std::mutex programs_mutex_;  // programs_ and the build figures
  std::map<std::string, std::shared_future<cl_program>> programs_;
  std::map<std::string, cl_kernel> kernels_;
  int builds_ = 0;
  double last_build_seconds_ = 0, build_seconds_ = 0;
};

// Owns one cl_mem.
class ClBuffer {
 public:
  ClBuffer() = default;
  ClBuffer(ClContext& ctx, size_t bytes, cl_mem_flags flags = CL_MEM_READ_WRITE);
  // A buffer on fresh host memory, all zeros (CL_MEM_USE_HOST_PTR on an anonymous mapping, given
  // back when the implementation destroys the buffer), for devices that compute in the host's
  // memory (CPU devices): no page is touched before the device writes it, so a field of zeros
  // needs no fill, and a large one is advised onto 2 MiB pages. Needs host_zeros_available().
  static ClBuffer host_zeros(ClContext& ctx, size_t bytes);
  static bool host_zeros_available();
  ~ClBuffer();
  ClBuffer(ClBuffer&& o) noexcept : mem_(o.mem_), bytes_(o.bytes_) { o.mem_ = nullptr; o.bytes_ = 0; }
  ClBuffer& operator=(ClBuffer&& o) noexcept;
  cl_mem get() const { return mem_; }
  size_t bytes() const { return bytes_; }

 private:
  cl_mem mem_ = nullptr;
  size_t bytes_ = 0;
};

// Sets kernel argument i to a buffer or a plain value (throws on failure).
inline void set_arg(cl_kernel k, cl_uint i, const ClBuffer& b) {
  cl_mem m = b.get();
  cl_check(clSetKernelArg(k, i, sizeof(cl_mem), &m), "clSetKernelArg");
}
template <class T>
void set_arg(cl_kernel k, cl_uint i, const T& v) {
  cl_check(clSetKernelArg(k, i, sizeof(T), &v), "clSetKernelArg");
}
// Sets arguments first, first + 1, ... in order; returns the index after the last.
template <class... Args>
cl_uint set_args_at(cl_kernel k, cl_uint first, const Args&... args) {
  cl_uint i = first;
  (set_arg(k, i++, args), ...);
  return i;
}
// Sets arguments 0, 1, ... in order; returns the index after the last.
template <class... Args>
cl_uint set_args(cl_kernel k, const Args&... args) {
  return set_args_at(k, 0, args...);
}

}  // namespace plb
