#include "device/opencl/opencl_device.h"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "device/opencl/cl_sources.h"
#include "core/errors.h"
#include "model/scheduler.h"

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
// Work-group sizes are fixed per program (each new local size is another PoCL compile): 64 for
// ordinary tips, 8 for batches whose every dab covers at most 64 cells (one-cell pencils of the
// image pipeline), where 56 of 64 work-items would idle.
constexpr int kLocalSize = 64;
constexpr int kSmallLocalSize = 8;
constexpr int kSmallDabArea = 64;
constexpr int kSegment = 32;    // dabs a lane runs in order before the next level may start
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
  for (auto& p : programs_) clReleaseProgram(p.second);
  if (queue) clReleaseCommandQueue(queue);
  if (context) clReleaseContext(context);
}

cl_program ClContext::program(const std::string& defines, const std::string& extra_source) {
  const std::string key = defines + "\n//extra\n" + extra_source;
  auto it = programs_.find(key);
  if (it != programs_.end()) return it->second;
  std::string src =
      "#define PLB_REAL float\n#define PLB_LONG long\n#define PLB_INLINE static inline\n"
      "#define PLB_FMIN min\n#define PLB_FMAX max\n" + defines + "\n";
  for (const auto& s : cl_sources()) src += std::string("// ---- ") + s.name + "\n" + s.text + "\n";
  src += extra_source;
  const char* text = src.c_str();
  size_t len = src.size();
  cl_int err = CL_SUCCESS;
  cl_program prog = clCreateProgramWithSource(context, 1, &text, &len, &err);
  cl_check(err, "clCreateProgramWithSource");
  cl_device_id dev = device_id(info);
  auto t0 = std::chrono::steady_clock::now();
  // Subnormals are flushed: they only arise in decaying tool buffers, where they are slow.
  err = clBuildProgram(prog, 1, &dev, "-cl-std=CL1.2 -cl-denorms-are-zero", nullptr, nullptr);
  last_build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  ++builds_;
  programs_[key] = prog;
  return prog;
}

cl_kernel ClContext::kernel(const std::string& defines, const char* name) {
  const std::string key = defines + "|" + name;
  auto it = kernels_.find(key);
  if (it != kernels_.end()) return it->second;
  cl_int err = CL_SUCCESS;
  cl_kernel k = clCreateKernel(program(defines), name, &err);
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

namespace {


class ClPaper final : public PaperState {
 public:
  ClPaper(std::shared_ptr<ClContext> ctx, int w, int h) : ctx_(std::move(ctx)), w_(w), h_(h) {
    const size_t cells = size_t(w) * size_t(h), field = cells * sizeof(float);
    const uint64_t total = 5ull * field;
    if (total > ctx_->info.global_mem)
      fail(PLB_ERROR_OUT_OF_MEMORY,
           "a " + std::to_string(w) + "x" + std::to_string(h) + " paper needs " +
               std::to_string(total >> 20) + " MiB but '" + ctx_->info.name + "' has " +
               std::to_string(ctx_->info.global_mem >> 20) + " MiB");
    for (auto* b : {&hgt_, &G_, &C_, &W_, &S_}) *b = ClBuffer(*ctx_, field);
    dummy_ = ClBuffer(*ctx_, 4);
  }

  void configure(const PaperEffects& fx, bool fresh) override {
    std::lock_guard<std::mutex> g(ctx_->lock());
    fx_ = fx;
    const size_t bytes = size_t(w_) * size_t(h_) * sizeof(float);
    const bool want_h = fx.all || fx.textured || fx.damage, want_s = fx.all || fx.saturation;
    // a buffer that appears stands for the constant it replaced
    if (want_h && !hgt_.get()) {
      hgt_ = ClBuffer(*ctx_, bytes);
      cl_check(clEnqueueFillBuffer(ctx_->queue, hgt_.get(), &const_h_, sizeof(float), 0, bytes, 0, nullptr, nullptr),
               "fill heights");
    }
    if (want_s && !S_.get()) {
      const float one = 1.f;
      S_ = ClBuffer(*ctx_, bytes);
      cl_check(clEnqueueFillBuffer(ctx_->queue, S_.get(), &one, sizeof(float), 0, bytes, 0, nullptr, nullptr),
               "fill saturation");
    }
    if (fresh) {
      if (!want_h) hgt_ = ClBuffer();
      if (!want_s) S_ = ClBuffer();
    }
    cl_check(clFinish(ctx_->queue), "configure");
  }

  std::string effects() const override {
    std::string e = hgt_.get() ? (fx_.textured ? "texture" : "heights") : "flat paper (no heights buffer)";
    e += fx_.damage || fx_.all ? ", damage" : ", no damage";
    e += S_.get() ? ", saturation" : ", no saturation (M = 1, no S buffer)";
    e += tools_.bytes() > 4 ? ", blender/eraser buffers" : ", no blender or eraser buffers";
    if (fx_.all) e += " (effects = all)";
    return e;
  }

  void reset(const std::vector<float>& heights) override {
    std::lock_guard<std::mutex> g(ctx_->lock());
    const size_t bytes = heights.size() * sizeof(float);
    if (hgt_.get())
      cl_check(clEnqueueWriteBuffer(ctx_->queue, hgt_.get(), CL_TRUE, 0, bytes, heights.data(), 0,
                                    nullptr, nullptr),
               "upload heights");
    const_h_ = heights.empty() ? fx_.flat_height : heights[0];
    const float zero = 0.f, one = 1.f;
    for (auto* b : {&G_, &C_, &W_})
      cl_check(clEnqueueFillBuffer(ctx_->queue, b->get(), &zero, sizeof(float), 0, bytes, 0,
                                   nullptr, nullptr),
               "clear lead");
    if (S_.get())
      cl_check(clEnqueueFillBuffer(ctx_->queue, S_.get(), &one, sizeof(float), 0, bytes, 0,
                                   nullptr, nullptr),
               "clear saturation");
    // Finishing here makes a device that cannot back the buffers fail now, at commit.
    cl_check(clFinish(ctx_->queue), "clFinish");
  }

  // The effect defines of a batch's kernels (PLB_DAMAGE, PLB_TOOLS, PLB_SATURATION, PLB_CONST_H).
  std::string effect_defines(const PreparedBatch& b) const {
    const bool all = fx_.all;
    std::string d = std::string("#define PLB_DAMAGE ") + (all || b.any_damage ? "1" : "0") +
                    "\n#define PLB_TOOLS " + (all || b.any_tool ? "1" : "0") +
                    "\n#define PLB_SATURATION " + (S_.get() ? "1" : "0");
    if (!hgt_.get()) {
      char v[64];
      std::snprintf(v, sizeof v, "%.9gf", double(const_h_));
      d += std::string("\n#define PLB_CONST_H 1\n#define PLB_HCONST ") + v;
    }
    return d;
  }

  void apply(const PreparedBatch& b, const PaperConstants& k) override {
    if (!b.count) return;
    const bool cpu = (ctx_->info.type & CL_DEVICE_TYPE_CPU) != 0;
    int max_lanes = ctx_->info.compute_units * (cpu ? 2 : 16);
    // scratch: ps per cell and 12 values per grain for each lane's largest box, under 256 MiB
    const size_t area = size_t(std::max(b.max_area, 1));
    // batched:K groups dabs K at a time (never blenders or erasers: those batches run exactly)
    const int group = b.any_tool ? 1 : std::max(k.group, 1);
    max_lanes = int(std::max<size_t>(1, std::min<size_t>(size_t(max_lanes),
                                                         (size_t(256) << 20) / (52 * area * size_t(group)))));
    Schedule sch = schedule_dabs(b, group > 1 ? group : kSegment, max_lanes);
    if (sch.launches.empty()) return;
    std::lock_guard<std::mutex> g(ctx_->lock());
    upload(di_, b.di);
    upload(df_, b.df);
    upload(vxy_, b.vxy);
    upload(vv_, b.vv);
    upload(order_, sch.order);
    upload(start_, sch.start);
    upload(count_, sch.count);
    const size_t scratch = sch.max_lanes() * 13 * area * size_t(group) * sizeof(float);
    if (scratch_.bytes() < scratch) scratch_ = ClBuffer(*ctx_, scratch);
    // Only the effects the batch uses are compiled: damage, and blenders/erasers.
    const int local_size = b.max_area <= kSmallDabArea ? kSmallLocalSize : kLocalSize;
    if (b.any_damage && !hgt_.get()) fail(PLB_ERROR_UNKNOWN, "damage on paper configured without heights");
    const std::string defines = effect_defines(b) + "\n#define PLB_LOCAL " + std::to_string(local_size);
    if (!tools_.get()) tools_ = ClBuffer(*ctx_, 4);
    if (group > 1) {
      upload(first_, sch.segment_first);
      const std::string gdefines = defines + "\n#define PLB_GROUP " + std::to_string(group);
      cl_kernel kern = ctx_->kernel(gdefines, "plb_apply_groups");
      cl_uint a = 0;
      for (auto* buf : {&hgt_, &G_, &C_, &W_, &S_}) set_arg(kern, a++, buf->get() ? *buf : dummy_);
      set_arg(kern, a++, cl_int(w_));
      set_arg(kern, a++, cl_int(h_));
      for (auto* buf : {&di_, &df_, &vxy_, &vv_, &start_, &count_, &order_, &first_, &scratch_})
        set_arg(kern, a++, *buf);
      set_arg(kern, a++, cl_int(area));
      set_arg(kern, a++, cl_float(k.Fs));
      set_arg(kern, a++, cl_float(k.Fv));
      set_arg(kern, a++, cl_float(k.weight));
      const cl_uint lane_base_arg = a;
      for (const auto& l : sch.launches) {
        set_arg(kern, lane_base_arg, cl_int(l.first_lane));
        size_t local = size_t(local_size), global = size_t(l.lanes) * size_t(local_size);
        cl_check(clEnqueueNDRangeKernel(ctx_->queue, kern, 1, nullptr, &global, &local, 0, nullptr, nullptr),
                 "enqueue plb_apply_groups");
      }
      launches_ += sch.launches.size();
      cl_check(clFinish(ctx_->queue), "plb_apply_groups");
      return;
    }
    cl_kernel kern = ctx_->kernel(defines, "plb_apply_dabs");
    cl_uint a = 0;
    for (auto* buf : {&hgt_, &G_, &C_, &W_, &S_}) set_arg(kern, a++, buf->get() ? *buf : dummy_);
    set_arg(kern, a++, cl_int(w_));
    set_arg(kern, a++, cl_int(h_));
    for (auto* buf : {&di_, &df_, &vxy_, &vv_, &start_, &count_, &order_, &scratch_})
      set_arg(kern, a++, *buf);
    set_arg(kern, a++, cl_int(area));
    set_arg(kern, a++, cl_float(k.Fs));
    set_arg(kern, a++, cl_float(k.Fv));
    set_arg(kern, a++, cl_float(k.weight));
    set_arg(kern, a++, tools_);
    const cl_uint lane_base_arg = a;
    // Arguments are captured at enqueue, so one kernel object serves every level.
    for (const auto& l : sch.launches) {
      set_arg(kern, lane_base_arg, cl_int(l.first_lane));
      size_t local = size_t(local_size), global = size_t(l.lanes) * size_t(local_size);
      cl_check(clEnqueueNDRangeKernel(ctx_->queue, kern, 1, nullptr, &global, &local, 0, nullptr,
                                      nullptr),
               "enqueue plb_apply_dabs");
    }
    launches_ += sch.launches.size();
    cl_check(clFinish(ctx_->queue), "plb_apply_dabs");
  }

  void read(PlbField field, float* out, double Ft) override {
    std::lock_guard<std::mutex> g(ctx_->lock());
    const size_t cells = size_t(w_) * size_t(h_), bytes = cells * sizeof(float);
    const ClBuffer* src = nullptr;
    ClBuffer tmp;
    // fields held as constants
    if (field == PLB_FIELD_HEIGHT && !hgt_.get()) {
      std::fill(out, out + cells, const_h_);
      return;
    }
    if (field == PLB_FIELD_SATURATION && !S_.get()) {
      std::fill(out, out + cells, 1.0f);
      return;
    }
    switch (field) {
      case PLB_FIELD_HEIGHT: src = &hgt_; break;
      case PLB_FIELD_GRAPHITE: src = &G_; break;
      case PLB_FIELD_CLAY: src = &C_; break;
      case PLB_FIELD_WAX: src = &W_; break;
      case PLB_FIELD_SATURATION: src = &S_; break;
      case PLB_FIELD_INTENSITY: {
        tmp = ClBuffer(*ctx_, bytes);
        cl_kernel kern = ctx_->kernel("#define PLB_DAMAGE 0\n#define PLB_TOOLS 0\n#define PLB_LOCAL 64",
                                      "plb_intensity_field");
        set_arg(kern, 0, G_);
        set_arg(kern, 1, tmp);
        set_arg(kern, 2, cl_int(cells));
        set_arg(kern, 3, cl_float(Ft));
        size_t local = kLocalSize;
        size_t global = (cells + local - 1) / local * local;
        cl_check(clEnqueueNDRangeKernel(ctx_->queue, kern, 1, nullptr, &global, &local, 0,
                                        nullptr, nullptr),
                 "enqueue plb_intensity_field");
        src = &tmp;
        break;
      }
    }
    if (!src) fail(PLB_ERROR_OUT_OF_RANGE, "unknown paper field");
    cl_check(clEnqueueReadBuffer(ctx_->queue, src->get(), CL_TRUE, 0, bytes, out, 0, nullptr,
                                 nullptr),
             "read back");
  }

  size_t launches() const override { return launches_; }

  ToolSlot tool_slot(uint64_t id, int R) override {
    auto it = slots_.find(id);
    if (it != slots_.end() && it->second.R == R) return it->second;
    std::vector<float> data(tool_buffer_floats(R), 0.f);
    if (it != slots_.end()) {  // a resized footprint keeps what overlaps
      std::vector<float> old;
      int oldR = 0;
      read_tool_buffer(id, &oldR, old);
      data = relayout_tool_buffer(old.data(), oldR, R);
    }
    std::lock_guard<std::mutex> g(ctx_->lock());
    const size_t offset = tool_floats_, need = (offset + data.size()) * sizeof(float);
    if (tools_.bytes() < need) {  // grow, keeping every buffer
      ClBuffer bigger(*ctx_, need * 2);
      if (offset)
        cl_check(clEnqueueCopyBuffer(ctx_->queue, tools_.get(), bigger.get(), 0, 0,
                                     offset * sizeof(float), 0, nullptr, nullptr),
                 "grow tool buffers");
      tools_ = std::move(bigger);
    }
    cl_check(clEnqueueWriteBuffer(ctx_->queue, tools_.get(), CL_TRUE, offset * sizeof(float),
                                  data.size() * sizeof(float), data.data(), 0, nullptr, nullptr),
             "upload tool buffer");
    tool_floats_ += data.size();
    if (tool_floats_ > size_t(INT32_MAX)) fail(PLB_ERROR_OUT_OF_MEMORY, "too many tool buffers");
    ToolSlot slot{int32_t(offset), R};
    slots_[id] = slot;
    return slot;
  }

  bool read_tool_buffer(uint64_t id, int* R, std::vector<float>& out) override {
    auto it = slots_.find(id);
    if (it == slots_.end()) return false;
    *R = it->second.R;
    out.resize(tool_buffer_floats(*R));
    std::lock_guard<std::mutex> g(ctx_->lock());
    cl_check(clEnqueueReadBuffer(ctx_->queue, tools_.get(), CL_TRUE,
                                 size_t(it->second.offset) * sizeof(float), out.size() * sizeof(float),
                                 out.data(), 0, nullptr, nullptr),
             "read tool buffer");
    return true;
  }

  void clear_tool_buffer(uint64_t id) override {
    auto it = slots_.find(id);
    if (it == slots_.end()) return;
    std::lock_guard<std::mutex> g(ctx_->lock());
    const float zero = 0.f;
    cl_check(clEnqueueFillBuffer(ctx_->queue, tools_.get(), &zero, sizeof(float),
                                 size_t(it->second.offset) * sizeof(float),
                                 tool_buffer_floats(it->second.R) * sizeof(float), 0, nullptr, nullptr),
             "clear tool buffer");
    cl_check(clFinish(ctx_->queue), "clear tool buffer");
  }

  size_t bytes() const override {
    size_t n = 0;
    for (auto* b : {&hgt_, &G_, &C_, &W_, &S_, &di_, &df_, &vxy_, &vv_, &order_, &start_,
                    &count_, &first_, &scratch_, &tools_})
      n += b->bytes();
    return n;
  }

 private:
  template <class T>
  void upload(ClBuffer& buf, const std::vector<T>& v) {
    const size_t bytes = std::max<size_t>(v.size() * sizeof(T), 4);
    if (buf.bytes() < bytes) buf = ClBuffer(*ctx_, bytes + bytes / 2);
    if (!v.empty())
      cl_check(clEnqueueWriteBuffer(ctx_->queue, buf.get(), CL_TRUE, 0, v.size() * sizeof(T),
                                    v.data(), 0, nullptr, nullptr),
               "upload dabs");
  }

  std::shared_ptr<ClContext> ctx_;
  int w_, h_;
  ClBuffer hgt_, G_, C_, W_, S_;
  ClBuffer di_, df_, vxy_, vv_, order_, start_, count_, first_, scratch_, dummy_;
  PaperEffects fx_;
  float const_h_ = 0.5f;
  size_t launches_ = 0;
  ClBuffer tools_;  // every blender and eraser buffer of this paper, allocated on first use
  size_t tool_floats_ = 0;
  std::map<uint64_t, ToolSlot> slots_;
};

}  // namespace

std::unique_ptr<PaperState> new_cl_paper(const std::shared_ptr<ClContext>& ctx, int width,
                                         int height) {
  return std::make_unique<ClPaper>(ctx, width, height);
}

}  // namespace plb
