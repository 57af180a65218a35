// The host reference back end: papers in double precision (reference_paper.h) and visibility
// on the host, one thread.
#pragma once
#include <memory>
#include <string>

#include "device/device.h"

namespace plb {

class ReferenceDevice final : public Device {
 public:
  explicit ReferenceDevice(const std::string& notice);
  bool is_reference() const override { return true; }
  std::unique_ptr<PaperState> new_paper(int width, int height) const override;
  VisibilityResult compute_visibility(const VisibilityInput& in) const override;
};

// Visibility on the host in double precision (reference_visibility.cpp).
VisibilityResult compute_visibility_host(const VisibilityInput& in);

}  // namespace plb
