#include "device/opencl/context.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "device/opencl/cl_sources.h"
#include "core/errors.h"
#include "core/memory.h"

namespace plb {

namespace {
// Reads a string property through one of OpenCL's two-call query functions.
template <class Object, class Info, class Query>
std::string info_string(Query query, Object o, Info what) {
  size_t n = 0;
  if (query(o, what, 0, nullptr, &n) != CL_SUCCESS || !n) return "";
  std::string s(n, '\0');
  query(o, what, n, &s[0], nullptr);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}
std::string cl_string(cl_device_id d, cl_device_info what) { return info_string(clGetDeviceInfo, d, what); }
std::string platform_string(cl_platform_id p, cl_platform_info what) {
  return info_string(clGetPlatformInfo, p, what);
}
std::vector<cl_platform_id> platforms() {
  cl_uint n = 0;
  if (clGetPlatformIDs(0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::vector<cl_platform_id> p(n);
  if (clGetPlatformIDs(n, p.data(), nullptr) != CL_SUCCESS) return {};
  return p;
}
std::vector<cl_device_id> devices_of(cl_platform_id p) {
  cl_uint n = 0;
  if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::vector<cl_device_id> d(n);
  if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, n, d.data(), nullptr) != CL_SUCCESS) return {};
  return d;
}
cl_device_id device_id(const ClDeviceInfo& info) {
  auto ps = platforms();
  if (info.platform >= int(ps.size())) fail(PLB_ERROR_NO_DEVICE, "OpenCL platform vanished");
  auto ds = devices_of(ps[size_t(info.platform)]);
  if (info.device >= int(ds.size())) fail(PLB_ERROR_NO_DEVICE, "OpenCL device vanished");
  return ds[size_t(info.device)];
}

// Finds an embedded file of cl/ by name.
const char* source_text(const std::string& name) {
  for (const auto& s : cl_sources())
    if (name == s.name) return s.text;
  fail(PLB_ERROR_UNKNOWN, "no embedded kernel file " + name);
}

std::string cache_key(const ClFiles& files) {
  std::string key;
  for (const auto& f : files) key += f + "|";
  return key;
}
}  // namespace

void cl_check(cl_int err, const char* what) {
  if (err == CL_SUCCESS) return;
  std::ostringstream o;
  o << what << " failed (OpenCL error " << err << ")";
  if (err == CL_MEM_OBJECT_ALLOCATION_FAILURE || err == CL_OUT_OF_RESOURCES ||
      err == CL_OUT_OF_HOST_MEMORY || err == CL_INVALID_BUFFER_SIZE)
    fail(PLB_ERROR_OUT_OF_MEMORY, o.str() + ": the device ran out of memory");
  fail(PLB_ERROR_DEVICE_FAILURE, o.str());
}

std::vector<ClDeviceInfo> cl_enumerate() {
  std::vector<ClDeviceInfo> out;
  auto ps = platforms();
  for (size_t p = 0; p < ps.size(); ++p) {
    auto ds = devices_of(ps[p]);
    for (size_t d = 0; d < ds.size(); ++d) {
      ClDeviceInfo i;
      i.platform = int(p);
      i.device = int(d);
      i.platform_name = platform_string(ps[p], CL_PLATFORM_NAME);
      i.name = cl_string(ds[d], CL_DEVICE_NAME);
      i.version = cl_string(ds[d], CL_DEVICE_VERSION);
      clGetDeviceInfo(ds[d], CL_DEVICE_TYPE, sizeof(i.type), &i.type, nullptr);
      cl_uint cu = 1;
      clGetDeviceInfo(ds[d], CL_DEVICE_MAX_COMPUTE_UNITS, sizeof(cu), &cu, nullptr);
      i.compute_units = int(std::max<cl_uint>(cu, 1));
      cl_ulong gm = 0, ma = 0;
      clGetDeviceInfo(ds[d], CL_DEVICE_GLOBAL_MEM_SIZE, sizeof(gm), &gm, nullptr);
      clGetDeviceInfo(ds[d], CL_DEVICE_MAX_MEM_ALLOC_SIZE, sizeof(ma), &ma, nullptr);
      i.global_mem = gm;
      i.max_alloc = ma;
      cl_uint vw = 1;
      clGetDeviceInfo(ds[d], CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT, sizeof(vw), &vw, nullptr);
      i.vector_width = int(std::max<cl_uint>(vw, 1));
      size_t wg = 1;
      clGetDeviceInfo(ds[d], CL_DEVICE_MAX_WORK_GROUP_SIZE, sizeof(wg), &wg, nullptr);
      i.max_work_group = std::max<size_t>(wg, 1);
      out.push_back(i);
    }
  }
  return out;
}

ClContext::ClContext(const ClDeviceInfo& i) : info(i) {
  cl_device_id dev = device_id(info);
  cl_int err = CL_SUCCESS;
  context = clCreateContext(nullptr, 1, &dev, nullptr, nullptr, &err);
  cl_check(err, "clCreateContext");
  queue = clCreateCommandQueue(context, dev, 0, &err);
  if (err != CL_SUCCESS) {
    clReleaseContext(context);
    cl_check(err, "clCreateCommandQueue");
  }
}

ClContext::~ClContext() {
  for (auto& k : kernels_) clReleaseKernel(k.second);
  for (auto& p : programs_) {
    try {
      clReleaseProgram(p.second.get());  // waits for a build still running
    } catch (...) {  // a failed build left no program
    }
  }
  if (queue) clReleaseCommandQueue(queue);
  if (context) clReleaseContext(context);
}

namespace {

std::string program_key(const std::string& files_key, const std::string& defines, const std::string& extra) {
  return files_key + "\n" + defines + "\n//extra\n" + extra;
}

std::string program_source(const ClFiles& files, const std::string& defines, const std::string& extra) {
  std::string src =
      "#define PLB_REAL float\n#define PLB_LONG long\n#define PLB_INLINE static inline\n"
      "#define PLB_FMIN min\n#define PLB_FMAX max\n" + defines + "\n";
  for (const auto& f : files) src += "// ---- " + f + "\n" + source_text(f) + "\n";
  return src + extra;
}

}  // namespace

cl_program ClContext::program(const ClFiles& files, const std::string& defines,
                              const std::string& extra_source) {
  return start(files, defines, extra_source, true).get();
}

void ClContext::prebuild(const ClFiles& files, const std::string& defines) { start(files, defines, "", false); }

std::shared_future<cl_program> ClContext::start(const ClFiles& files, const std::string& defines,
                                                const std::string& extra, bool wait) {
  const std::string key = program_key(cache_key(files), defines, extra);
  std::shared_future<cl_program> f;
  std::promise<cl_program> made;
  {
    std::lock_guard<std::mutex> g(programs_mutex_);
    auto it = programs_.find(key);
    if (it != programs_.end()) {
      // a failed build is tried again by the next caller that needs it (its log may differ)
      bool failed = false;
      if (wait && it->second.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        try {
          it->second.get();
        } catch (...) {
          failed = true;
        }
      }
      if (!failed) return it->second;
      programs_.erase(it);
    }
    f = made.get_future().share();
    programs_[key] = f;
  }
  // the source is put together only for a build (a program found needs none), and what that
  // throws reaches the caller as a failed build's error does
  auto run = [this, files, defines, extra](std::promise<cl_program> p) {
    try {
      p.set_value(build(program_source(files, defines, extra)));
    } catch (...) {
      p.set_exception(std::current_exception());
    }
  };
  if (wait) run(std::move(made));
  else std::thread(run, std::move(made)).detach();
  return f;
}

void ClContext::wait_builds() const {
  std::vector<std::shared_future<cl_program>> running;
  {
    std::lock_guard<std::mutex> g(programs_mutex_);
    for (const auto& p : programs_) running.push_back(p.second);
  }
  for (const auto& f : running) f.wait();
}

int ClContext::builds_running() const {
  std::lock_guard<std::mutex> g(programs_mutex_);
  int n = 0;
  for (const auto& p : programs_) n += p.second.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
  return n;
}

int ClContext::builds() const {
  std::lock_guard<std::mutex> g(programs_mutex_);
  return builds_;
}

double ClContext::last_build_seconds() const {
  std::lock_guard<std::mutex> g(programs_mutex_);
  return last_build_seconds_;
}

double ClContext::build_seconds() const {
  std::lock_guard<std::mutex> g(programs_mutex_);
  return build_seconds_;
}

cl_program ClContext::build(const std::string& src) {
  const char* text = src.c_str();
  size_t len = src.size();
  cl_int err = CL_SUCCESS;
  cl_program prog = clCreateProgramWithSource(context, 1, &text, &len, &err);
  cl_check(err, "clCreateProgramWithSource");
  cl_device_id dev = device_id(info);
  auto t0 = std::chrono::steady_clock::now();
  // Subnormals are flushed: they only arise in decaying tool buffers, where they are slow.
  err = clBuildProgram(prog, 1, &dev, "-cl-std=CL1.2 -cl-denorms-are-zero", nullptr, nullptr);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    std::lock_guard<std::mutex> g(programs_mutex_);
    last_build_seconds_ = took, build_seconds_ += took, ++builds_;
  }
  if (err != CL_SUCCESS) {
    size_t n = 0;
    clGetProgramBuildInfo(prog, dev, CL_PROGRAM_BUILD_LOG, 0, nullptr, &n);
    std::string log(n, '\0');
    if (n) clGetProgramBuildInfo(prog, dev, CL_PROGRAM_BUILD_LOG, n, &log[0], nullptr);
    clReleaseProgram(prog);
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    fail(PLB_ERROR_BUILD_FAILED, "OpenCL program failed to build on '" + info.name +
                                     "' (error " + std::to_string(err) + "). Build log:\n" + log);
  }
  return prog;
}

cl_kernel ClContext::kernel(const ClFiles& files, const std::string& defines, const char* name) {
  const std::string key = cache_key(files) + defines + "|" + name;
  auto it = kernels_.find(key);
  if (it != kernels_.end()) return it->second;
  cl_int err = CL_SUCCESS;
  cl_kernel k = clCreateKernel(program(files, defines), name, &err);
  cl_check(err, "clCreateKernel");
  kernels_[key] = k;
  return k;
}

ClBuffer::ClBuffer(ClContext& ctx, size_t bytes, cl_mem_flags flags) : bytes_(bytes) {
  if (bytes > ctx.info.max_alloc)
    fail(PLB_ERROR_OUT_OF_MEMORY, "a buffer of " + std::to_string(bytes >> 20) +
                                      " MiB exceeds the device's largest allocation (" +
                                      std::to_string(ctx.info.max_alloc >> 20) + " MiB)");
  cl_int err = CL_SUCCESS;
  mem_ = clCreateBuffer(ctx.context, flags, std::max<size_t>(bytes, 4), nullptr, &err);
  cl_check(err, "clCreateBuffer");
}
bool ClBuffer::host_zeros_available() {
#if defined(__linux__)
  return true;
#else
  return false;
#endif
}

ClBuffer ClBuffer::host_zeros(ClContext& ctx, size_t bytes) {
  bytes = std::max<size_t>(bytes, 4);
  if (bytes > ctx.info.max_alloc)
    fail(PLB_ERROR_OUT_OF_MEMORY, "a buffer of " + std::to_string(bytes >> 20) +
                                      " MiB exceeds the device's largest allocation (" +
                                      std::to_string(ctx.info.max_alloc >> 20) + " MiB)");
  ClBuffer b;
#if defined(__linux__)
  struct Region {
    void* p;
    size_t bytes;
  };
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) fail(PLB_ERROR_OUT_OF_MEMORY, "cannot map " + std::to_string(bytes >> 20) + " MiB for a buffer");
  advise_huge_pages(p, bytes);
  cl_int err = CL_SUCCESS;
  cl_mem mem = clCreateBuffer(ctx.context, CL_MEM_READ_WRITE | CL_MEM_USE_HOST_PTR, bytes, p, &err);
  if (err != CL_SUCCESS) {
    munmap(p, bytes);
    cl_check(err, "clCreateBuffer");
  }
  auto* region = new Region{p, bytes};
  err = clSetMemObjectDestructorCallback(
      mem,
      [](cl_mem, void* user) {
        auto* r = static_cast<Region*>(user);
        munmap(r->p, r->bytes);
        delete r;
      },
      region);
  if (err != CL_SUCCESS) {
    clReleaseMemObject(mem);  // nothing used it: the mapping may go now
    munmap(p, bytes);
    delete region;
    cl_check(err, "clSetMemObjectDestructorCallback");
  }
  b.mem_ = mem;
  b.bytes_ = bytes;
#else
  (void)ctx;
  fail(PLB_ERROR_UNKNOWN, "host-backed buffers are not available on this system");
#endif
  return b;
}

ClBuffer::~ClBuffer() {
  if (mem_) clReleaseMemObject(mem_);
}
ClBuffer& ClBuffer::operator=(ClBuffer&& o) noexcept {
  if (this != &o) {
    if (mem_) clReleaseMemObject(mem_);
    mem_ = o.mem_;
    bytes_ = o.bytes_;
    o.mem_ = nullptr;
    o.bytes_ = 0;
  }
  return *this;
}

}  // namespace plb
