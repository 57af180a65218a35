// The host back end ("host"): papers in float on the host, one thread, drawn by the dab loop of
// host_loop.cpp; visibility as the reference computes it. It is opened by name only (auto keeps
// choosing OpenCL, then the reference), and `plumbago bench` runs it beside the kernel as the
// tight loop of the same arithmetic.
#include <algorithm>

#include "core/budget.h"
#include "core/errors.h"
#include "device/back_end.h"
#include "device/host/host_loop.h"
#include "device/reference/reference_device.h"

namespace plb {

namespace {

class HostState final : public PaperState {
 public:
  HostState(int w, int h) : p_(w, h) {}
  std::string effects() const override { return "all effects (host loop, float)"; }
  void reset(const Heights& heights) override { p_.reset(heights); }
  void set_relief(const Heights& heights) override { p_.set_relief(heights); }
  void apply(const PreparedBatch& b, const PaperConstants& k) override { p_.apply(b, k); }
  void read(PlbField field, float* out, double Ft) override {
    const std::vector<float>* src = nullptr;
    switch (field) {
      case PLB_FIELD_HEIGHT: src = &p_.h; break;
      case PLB_FIELD_GRAPHITE: src = &p_.G; break;
      case PLB_FIELD_CLAY: src = &p_.C; break;
      case PLB_FIELD_WAX: src = &p_.W; break;
      case PLB_FIELD_SATURATION: src = &p_.S; break;
      case PLB_FIELD_INTENSITY: {
        const float ft = float(Ft);
        for (size_t i = 0; i < p_.G.size(); ++i) out[i] = std::min(std::max(1.0f - p_.G[i] / ft, 0.0f), 1.0f);
        return;
      }
    }
    if (!src) fail(PLB_ERROR_OUT_OF_RANGE, "unknown paper field");
    std::copy(src->begin(), src->end(), out);
  }
  size_t bytes() const override {
    return (p_.h.size() * 5 + p_.relief.size() + p_.tools.data.size()) * sizeof(float);
  }
  ToolSlot tool_slot(uint64_t id, int R) override { return p_.tools.slot(id, R); }
  bool read_tool_buffer(uint64_t id, int* R, std::vector<float>& out) override { return p_.tools.read(id, R, out); }
  void clear_tool_buffer(uint64_t id) override { p_.tools.clear(id); }

 private:
  HostLoopPaper p_;
};

class HostDevice final : public Device {
 public:
  explicit HostDevice(const std::string& notice_text) {
    name = "Host loop";
    kind = "host";
    version = "float, one thread";
    notice = notice_text;
    global_mem = host_memory();
    max_alloc = host_memory();
  }
  std::unique_ptr<PaperState> new_paper(int width, int height) const override {
    const uint64_t need = uint64_t(width) * uint64_t(height) * 6 * sizeof(float);
    const uint64_t have = host_memory() / 2;
    if (need > have)
      fail(PLB_ERROR_OUT_OF_MEMORY, "a " + std::to_string(width) + "x" + std::to_string(height) + " paper needs " +
                                        std::to_string(need >> 20) + " MiB on the host loop; at most " +
                                        std::to_string(have >> 20) + " MiB may be used");
    try {
      return std::make_unique<HostState>(width, height);
    } catch (const std::bad_alloc&) {
      fail(PLB_ERROR_OUT_OF_MEMORY, "out of host memory for a host loop paper");
    }
  }
  VisibilityResult compute_visibility(const VisibilityInput& in) const override {
    return compute_visibility_host(in);
  }
};

}  // namespace

// Rank 0 after the reference: auto never prefers it, "host" opens it.
BackEnd host_back_end() {
  auto devices = [] {
    auto open = [](const std::string& notice) -> std::shared_ptr<Device> { return std::make_shared<HostDevice>(notice); };
    return std::vector<DeviceCandidate>{{"host", "host loop", "Host loop (float, one thread; the bench's tight loop)", 0, open}};
  };
  auto open = [](const std::string&, const std::string& lc) -> std::shared_ptr<Device> {
    return lc == "host" ? std::make_shared<HostDevice>("") : nullptr;
  };
  return {"host", "the host loop", "host", /*by_name=*/false, devices, open, "", nullptr, ""};
}

}  // namespace plb
