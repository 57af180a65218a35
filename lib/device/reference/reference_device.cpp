#include "device/reference/reference_device.h"

#include <unistd.h>

#include <algorithm>

#include "core/budget.h"
#include "core/errors.h"
#include "device/back_end.h"
#include "device/reference/reference_paper.h"

namespace plb {

namespace {

class ReferenceState final : public PaperState {
 public:
  ReferenceState(int w, int h) : ref_(w, h) {}
  void reset(const Heights& heights) override { ref_.reset(heights); }
  void apply(const PreparedBatch& b, const PaperConstants& k) override { ref_.apply(b, k); }
  void read(PlbField field, float* out, double Ft) override {
    const size_t n = ref_.h.size();
    const HostField<double>* src = nullptr;
    switch (field) {
      case PLB_FIELD_HEIGHT: src = &ref_.h; break;
      case PLB_FIELD_GRAPHITE: src = &ref_.G; break;
      case PLB_FIELD_CLAY: src = &ref_.C; break;
      case PLB_FIELD_WAX: src = &ref_.W; break;
      case PLB_FIELD_SATURATION: src = &ref_.S; break;
      case PLB_FIELD_INTENSITY:
        for (size_t i = 0; i < n; ++i)
          out[i] = float(std::min(std::max(1.0 - ref_.G[i] / Ft, 0.0), 1.0));  // eq. 3.19
        return;
    }
    if (!src) fail(PLB_ERROR_OUT_OF_RANGE, "unknown paper field");
    for (size_t i = 0; i < n; ++i) out[i] = float((*src)[i]);
  }
  size_t bytes() const override {
    return ref_.h.size() * (5 * sizeof(double) + 3) + ref_.tools.data.size() * sizeof(double);
  }
  ToolSlot tool_slot(uint64_t id, int R) override { return ref_.tools.slot(id, R); }
  bool read_tool_buffer(uint64_t id, int* R, std::vector<float>& out) override { return ref_.tools.read(id, R, out); }
  void clear_tool_buffer(uint64_t id) override { ref_.tools.clear(id); }

 private:
  ReferencePaper ref_;
};

}  // namespace

ReferenceDevice::ReferenceDevice(const std::string& notice_text) {
  name = "Host reference";
  kind = "reference";
  version = "double precision";
  notice = notice_text;
  global_mem = host_memory();
  max_alloc = host_memory();
}

std::unique_ptr<PaperState> ReferenceDevice::new_paper(int width, int height) const {
  const uint64_t need = uint64_t(width) * uint64_t(height) * (5 * sizeof(double) + 1);
  const uint64_t have = host_memory() / 2;
  if (need > have)
    fail(PLB_ERROR_OUT_OF_MEMORY, "a " + std::to_string(width) + "x" + std::to_string(height) +
                                      " paper needs " + std::to_string(need >> 20) +
                                      " MiB on the host reference; at most " +
                                      std::to_string(have >> 20) + " MiB may be used");
  try {
    return std::make_unique<ReferenceState>(width, height);
  } catch (const std::bad_alloc&) {
    fail(PLB_ERROR_OUT_OF_MEMORY, "out of host memory for a reference paper");
  }
}

VisibilityResult ReferenceDevice::compute_visibility(const VisibilityInput& in) const {
  return compute_visibility_host(in);
}

// The reference's factory: always there, rank 0 (auto's fallback), opened by "reference" alone.
BackEnd reference_back_end() {
  auto devices = [] {
    auto open = [](const std::string& notice) -> std::shared_ptr<Device> {
      return std::make_shared<ReferenceDevice>(notice);
    };
    return std::vector<DeviceCandidate>{
        {"reference", "host reference", "Host reference (double precision, one thread)", 0, open}};
  };
  auto open = [](const std::string&, const std::string& lc) -> std::shared_ptr<Device> {
    return lc == "reference" ? std::make_shared<ReferenceDevice>("") : nullptr;
  };
  return {"reference", "the host reference", "reference", /*by_name=*/false, devices, open, "", nullptr, ""};
}

}  // namespace plb
