#include "device/device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "core/errors.h"
#include "device/back_end.h"

namespace plb {

namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Whether a config (lower case) is one of a back end's: its word, or its word and a colon.
bool is_config_of(const BackEnd& b, const std::string& lc) {
  return lc == b.word || lc.rfind(b.word + ":", 0) == 0;
}

// Every device of every back end that was built (those matched by name only, if asked).
std::vector<DeviceCandidate> all_devices(bool by_name_only) {
  std::vector<DeviceCandidate> out;
  for (const auto& b : back_ends()) {
    if (!b.devices || (by_name_only && !b.by_name)) continue;
    for (auto& d : b.devices()) out.push_back(std::move(d));
  }
  return out;
}

// "auto, reference, host, opencl, opencl:platform=N,device=M or a part of a device name"
std::string usage_hint() {
  std::vector<std::string> items{"auto"};
  bool by_name = false;
  for (const auto& b : back_ends()) {
    if (!b.left_out_by.empty()) continue;
    if (!b.syntax.empty()) items.push_back(b.syntax);
    by_name = by_name || b.by_name;
  }
  if (by_name) items.push_back("a part of a device name");
  std::string s = items.front();
  for (size_t i = 1; i < items.size(); ++i) s += (i + 1 == items.size() ? " or " : ", ") + items[i];
  return s;
}

// auto: the device of the highest rank; the reference, with the reasons, when no other back
// end has one.
std::shared_ptr<Device> open_auto() {
  auto all = all_devices(false);
  if (all.empty()) fail(PLB_ERROR_NO_DEVICE, "no back end can open a device");
  auto best = std::max_element(all.begin(), all.end(), [](const DeviceCandidate& a, const DeviceCandidate& b) {
    return a.rank < b.rank;
  });
  if (best->rank > 0) return best->open("auto chose " + best->description);
  std::string why;
  for (const auto& b : back_ends())
    if (!b.none_found.empty()) why += (why.empty() ? "" : "; ") + b.none_found;
  return best->open(why.empty() ? "" : why + "; using the " + best->name);
}

// A part of a device name, in the back ends' order.
std::shared_ptr<Device> open_by_name(const std::string& config, const std::string& lc) {
  auto all = all_devices(true);
  for (auto& d : all)
    if (lower(d.name).find(lc) != std::string::npos) return d.open("");
  if (all.empty())
    for (const auto& b : back_ends())
      if (b.no_device_error) fail(PLB_ERROR_NO_DEVICE, b.no_device_error(config));
  fail(PLB_ERROR_NO_DEVICE, "no device matches '" + config + "': use " + usage_hint() +
                                " (`plumbago devices` lists them)");
}

}  // namespace

BackEnd left_out_back_end(const std::string& word, const std::string& title, const std::string& option) {
  return {word, title, "", /*by_name=*/false, nullptr, nullptr, "this library was built without " + title,
          nullptr, option};
}

std::vector<DeviceEntry> Device::list() {
  std::vector<DeviceEntry> out;
  for (const auto& d : all_devices(false)) out.push_back({d.config, d.description});
  return out;
}

std::shared_ptr<Device> Device::open(const std::string& config_in) {
  std::string config = config_in;
  if (config.empty()) {
    const char* env = std::getenv("PLUMBAGO_DEVICE");
    config = (env && *env) ? env : "auto";
  }
  const std::string lc = lower(config);
  for (const auto& b : back_ends()) {
    if (!is_config_of(b, lc)) continue;
    if (!b.left_out_by.empty())
      fail(PLB_ERROR_NO_DEVICE, "device '" + config + "' needs " + b.title +
                                    ", but this library was built without it (-D" + b.left_out_by +
                                    "=OFF): use " + usage_hint());
    if (auto d = b.open(config, lc)) return d;
  }
  if (lc == "auto") return open_auto();
  return open_by_name(config, lc);
}

}  // namespace plb
