// A paper state held in the buffers of one OpenCL context; dab batches run as the kernels of
// cl/dab.cl in the levels of model/scheduler.h.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "core/errors.h"
#include "device/opencl/cl_device.h"
#include "model/paper_relief.h"
#include "model/scheduler.h"

namespace plb {

namespace {

// The work-group size of the readback kernel.
constexpr int kLocalSize = 64;
constexpr int kSegment = 32;    // dabs a lane runs in order before the next level may start
// The fused kernel reads whole chunks of up to 16 lanes past a row's last cell (and masks them):
// the paper's fields hold this many bytes more than their cells, so those reads stay inside.
constexpr size_t kSlack = 64 * sizeof(float);

// The lanes of the fused kernel's chunks: the device's preferred float vector width, a power of
// two up to 16. PLUMBAGO_CL_VECTOR_WIDTH overrides it (a tuning and test knob).
int fused_vector_width(const ClDeviceInfo& info) {
  int want = info.vector_width;
  if (const char* e = std::getenv("PLUMBAGO_CL_VECTOR_WIDTH")) want = std::atoi(e);
  int v = 1;
  while (v * 2 <= std::min(want, 16)) v *= 2;
  return v;
}

// Whether the paper's fields live in host memory the state maps (ClBuffer::host_zeros): on CPU
// devices, unless PLUMBAGO_CL_HOST_FIELDS=0 (a test knob: the device's own buffers, filled).
bool host_fields(const ClDeviceInfo& info) {
  const char* e = std::getenv("PLUMBAGO_CL_HOST_FIELDS");
  if (e && std::string(e) == "0") return false;
  return (info.type & CL_DEVICE_TYPE_CPU) && ClBuffer::host_zeros_available();
}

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
    for (auto* b : {&hgt_, &G_, &C_, &W_, &S_}) *b = new_field(field + kSlack);
    lead_zero_ = host_fields_;
    dummy_ = ClBuffer(*ctx_, 4);
  }

  void configure(const PaperEffects& fx, bool fresh) override {
    std::lock_guard<std::mutex> g(ctx_->lock());
    fx_ = fx;
    const size_t bytes = size_t(w_) * size_t(h_) * sizeof(float);
    const bool want_h = fx.all || fx.textured || fx.damage, want_s = fx.all || fx.saturation;
    // a buffer that appears stands for the constant it replaced
    if (want_h && !hgt_.get()) {
      hgt_ = new_field(bytes + kSlack);
      fill(hgt_, const_h_, 0, bytes, "fill heights");
    }
    if (!fx.hold) rel_ = ClBuffer();  // made again from the heights when the hold returns
    if (want_s && !S_.get()) {
      S_ = new_field(bytes + kSlack);
      fill(S_, 1.f, 0, bytes, "fill saturation");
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
    if (rel_.get()) e += ", hold (relief buffer)";
    if (fx_.all) e += " (effects = all)";
    return e;
  }

  void reset(const Heights& heights) override {
    std::lock_guard<std::mutex> g(ctx_->lock());
    const size_t bytes = heights.size() * sizeof(float);
    if (hgt_.get())
      cl_check(clEnqueueWriteBuffer(ctx_->queue, hgt_.get(), CL_TRUE, 0, bytes, heights.data(), 0,
                                    nullptr, nullptr),
               "upload heights");
    if (fx_.hold) upload_relief(heights);
    const_h_ = heights.empty() ? fx_.flat_height : heights[0];
    if (!lead_zero_)
      for (auto* b : {&G_, &C_, &W_}) fill(*b, 0.f, 0, bytes, "clear lead");
    lead_zero_ = false;
    if (S_.get()) fill(S_, 1.f, 0, bytes, "clear saturation");
    // Finishing here makes a device that cannot back the buffers fail now, at commit.
    cl_check(clFinish(ctx_->queue), "clFinish");
  }

  void set_relief(const Heights& heights) override {
    std::lock_guard<std::mutex> g(ctx_->lock());
    if (fx_.hold) upload_relief(heights);
  }

  // The programs a drawing on this paper will use, started on threads of their own: the fused
  // kernel for pencil batches (damage where the paper takes it, the narrow fan that strokes of
  // ordinary tips use) and the intensity readback.
  void prebuild() override {
    ctx_->prebuild(kDabProgram, fused_defines(fx_.damage, false, true, fx_.hold && rel_.get()));
    ctx_->prebuild(kReadbackProgram, intensity_defines());
  }

  static std::string intensity_defines() {
    return "#define PLB_LOCAL " + std::to_string(kLocalSize);
  }

  // The defines of the fused kernel for a batch (apply_fused): its effects, the work-group's
  // size, the vector width, the fan's integers and the hold.
  std::string fused_defines(bool damage, bool tools, bool narrow, bool hold) const {
    const bool cpu = (ctx_->info.type & CL_DEVICE_TYPE_CPU) != 0;
    const int V = fused_vector_width(ctx_->info);
    const int local_size = cpu ? 1 : int(std::min<size_t>(64, ctx_->info.max_work_group));
    return effect_defines(damage, tools) + "\n#define PLB_LOCAL " + std::to_string(local_size) +
           "\n#define PLB_VW " + std::to_string(V) + "\n#define PLB_GREAL float" +
           (V > 1 ? std::to_string(V) : std::string()) + "\n#define PLB_NARROW " + (narrow ? "1" : "0") +
           "\n#define PLB_HOLD " + (hold ? "1" : "0");
  }

  // The effect defines of a batch's kernels (PLB_DAMAGE, PLB_TOOLS, PLB_SATURATION, PLB_CONST_H).
  std::string effect_defines(bool damage, bool tools) const {
    const bool all = fx_.all;
    std::string d = std::string("#define PLB_DAMAGE ") + (all || damage ? "1" : "0") +
                    "\n#define PLB_TOOLS " + (all || tools ? "1" : "0") +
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
    apply_fused(b, k);
  }

  // Exact batches of every kind of dab: the fused kernel (cl/dab.cl) over the level schedule, a
  // lane per work-group clipped to the whole paper.
  void apply_fused(const PreparedBatch& b, const PaperConstants& k) {
    const bool cpu = (ctx_->info.type & CL_DEVICE_TYPE_CPU) != 0;
    const int V = fused_vector_width(ctx_->info);
    // On a CPU a work-item already computes a chunk of V lanes; one per work-group keeps the
    // barriers free. Elsewhere a work-group shares each phase's chunks.
    const int local_size = cpu ? 1 : int(std::min<size_t>(64, ctx_->info.max_work_group));
    int max_bw = 1, max_bh = 1;
    // PLB_NARROW: the fan's integers fit 32 bits when every vertex, and every cell centre a chunk
    // may compute (the box and V cells either side), is within 16384/256 = 64 cells of its
    // dab's main point in both coordinates (cl/dab.cl)
    int64_t reach = 0;
    for (size_t d = 0; d < b.count; ++d) {
      if (!b.area(d)) continue;
      const int32_t* di = &b.di[d * PLB_DAB_INTS];
      if (di[PLB_DI_KIND] == PLB_TOOL_PENCIL) {  // blenders and erasers use no scratch
        max_bw = std::max(max_bw, b.box(d, 2) - b.box(d, 0));
        max_bh = std::max(max_bh, b.box(d, 3) - b.box(d, 1));
      }
      reach = std::max(reach, fan_reach(b, d, b.box(d, 0) - V, b.box(d, 1) - 1, b.box(d, 2) + V, b.box(d, 3) + 1));
    }
    const bool narrow = reach < 16384;
    // a dab's region (cl/dab.cl): at most its box's rows plus one, and its columns rounded out to
    // whole chunks (at most 2V - 2 more) plus a chunk either side
    const size_t plane = size_t(max_bw + 4 * V) * size_t(max_bh + 2);
    const size_t lane_bytes = PLB_SCRATCH_FLOATS * sizeof(float) * plane;
    int max_lanes = ctx_->info.compute_units * (cpu ? 8 : 16);
    max_lanes = int(std::max<size_t>(1, std::min<size_t>(size_t(max_lanes), (size_t(256) << 20) / lane_bytes)));
    Schedule sch = schedule_dabs(b, kSegment, max_lanes);
    if (sch.launches.empty()) return;
    std::vector<int32_t> clip;
    clip.reserve(sch.start.size() * 4);
    for (size_t l = 0; l < sch.start.size(); ++l) clip.insert(clip.end(), {0, 0, w_, h_});
    std::lock_guard<std::mutex> g(ctx_->lock());
    upload(di_, b.di);
    upload(df_, b.df);
    upload(vxy_, b.vxy);
    upload(vv_, b.vv);
    upload(order_, sch.order);
    upload(start_, sch.start);
    upload(count_, sch.count);
    upload(clip_, clip);
    const size_t scratch = sch.max_lanes() * lane_bytes;
    if (scratch_.bytes() < scratch) scratch_ = ClBuffer(*ctx_, scratch);
    if (b.any_damage && !hgt_.get()) fail(PLB_ERROR_UNKNOWN, "damage on paper configured without heights");
    if (!tools_.get()) tools_ = ClBuffer(*ctx_, 4);
    const std::string defines = fused_defines(b.any_damage, b.any_tool, narrow, k.hold > 0 && rel_.get());
    cl_kernel kern = ctx_->kernel(kDabProgram, defines, "plb_apply_fused");
    cl_uint a = set_args(kern, field(hgt_), field(G_), field(C_), field(W_), field(S_), cl_int(w_), cl_int(h_),
                         di_, df_, vxy_, vv_, start_, count_, order_);
    a = set_args_at(kern, a, scratch_, cl_int(plane), clip_, cl_float(k.Fs), cl_float(k.Fv), cl_float(k.weight),
                    field(rel_), cl_float(k.hold), tools_);
    for (const auto& l : sch.launches) {
      set_arg(kern, a, cl_int(l.first_lane));
      size_t local = size_t(local_size), global = size_t(l.lanes) * size_t(local_size);
      cl_check(clEnqueueNDRangeKernel(ctx_->queue, kern, 1, nullptr, &global, &local, 0, nullptr, nullptr),
               "enqueue plb_apply_fused");
    }
    launches_ += sch.launches.size();
    cl_check(clFinish(ctx_->queue), "plb_apply_fused");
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
        cl_kernel kern = ctx_->kernel(kReadbackProgram, intensity_defines(), "plb_intensity_field");
        set_args(kern, G_, tmp, cl_int(cells), cl_float(Ft));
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
    fill(tools_, 0.f, size_t(it->second.offset) * sizeof(float),
         tool_buffer_floats(it->second.R) * sizeof(float), "clear tool buffer");
    cl_check(clFinish(ctx_->queue), "clear tool buffer");
  }

  size_t bytes() const override {
    size_t n = 0;
    for (auto* b : {&hgt_, &rel_, &G_, &C_, &W_, &S_, &di_, &df_, &vxy_, &vv_, &order_, &start_,
                    &count_, &clip_, &scratch_, &tools_})
      n += b->bytes();
    return n;
  }

 private:
  // A field's buffer: on a CPU device fresh host memory, zeros that cost nothing until written
  // (the first commit of a large paper then fills only S and uploads only the heights).
  ClBuffer new_field(size_t bytes) {
    return host_fields_ ? ClBuffer::host_zeros(*ctx_, bytes) : ClBuffer(*ctx_, bytes);
  }
  // The relief buffer (plb_capacity), made from the heights as made; the lock is held.
  void upload_relief(const Heights& heights) {
    const size_t cells = size_t(w_) * size_t(h_), bytes = cells * sizeof(float);
    const std::vector<float> r = paper_relief(heights, w_, h_);
    if (!rel_.get()) rel_ = new_field(bytes + kSlack);
    cl_check(clEnqueueWriteBuffer(ctx_->queue, rel_.get(), CL_TRUE, 0, bytes, r.data(), 0, nullptr, nullptr),
             "upload relief");
  }
  // A buffer the state holds, or a stand-in where it holds a constant instead.
  const ClBuffer& field(const ClBuffer& b) const { return b.get() ? b : dummy_; }
  void fill(const ClBuffer& b, float value, size_t offset, size_t bytes, const char* what) {
    cl_check(clEnqueueFillBuffer(ctx_->queue, b.get(), &value, sizeof(float), offset, bytes, 0, nullptr, nullptr),
             what);
  }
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
  const bool host_fields_ = host_fields(ctx_->info);
  bool lead_zero_ = false;  // G, C and W are fresh zeros: the next reset need not clear them
  ClBuffer hgt_, rel_, G_, C_, W_, S_;  // rel_: paper_relief of the heights, where fx_.hold
  ClBuffer di_, df_, vxy_, vv_, order_, start_, count_, clip_, scratch_, dummy_;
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
