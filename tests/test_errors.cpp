// Failure paths that need the internals: a kernel that does not build, and no OpenCL platform.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "core/errors.h"
#include "device/opencl/cl_device.h"
#include "support.h"

using plbtest::error_of;

TEST_CASE("a failed program build returns its build log", "[errors]") {
  auto dev = plbtest::opencl_device();
  std::string message;
  const auto build = [&] {
    plb::cl_context(*dev).program(plb::kDabProgram, "#define PLB_DAMAGE 0\n#define PLB_LOCAL 64",
                                  "__kernel void broken(__global float* p) { p[0] = undeclared_name; }\n");
  };
  CHECK(error_of(build, &message) == PLB_ERROR_BUILD_FAILED);
  CHECK(message.find("Build log") != std::string::npos);
  CHECK(message.find("undeclared_name") != std::string::npos);
}

TEST_CASE("programs are built once per device and option set", "[errors]") {
  auto dev = plbtest::opencl_device();
  int before = dev->program_builds();
  plb::cl_context(*dev).program(plb::kDabProgram, "#define PLB_DAMAGE 1\n#define PLB_LOCAL 64");
  int once = dev->program_builds();
  plb::cl_context(*dev).program(plb::kDabProgram, "#define PLB_DAMAGE 1\n#define PLB_LOCAL 64");
  CHECK(dev->program_builds() == once);
  CHECK(once - before <= 1);
}

TEST_CASE("a program started on a thread is built once, and its failure reaches the caller", "[errors]") {
  // ClContext::prebuild starts a build on a thread of its own; program() then waits for that
  // build instead of starting another, and a failed build throws its log at the caller that needs
  // the program, and is tried again by the next (as a build on the caller's thread is).
  auto dev = plb::Device::open("opencl");  // a context of its own: nothing built yet
  plb::ClContext& ctx = plb::cl_context(*dev);
  const std::string ok = "#define PLB_DAMAGE 0\n#define PLB_LOCAL 64\n#define PLB_PREBUILD_TEST 1";
  const int before = dev->program_builds();
  ctx.prebuild(plb::kDabProgram, ok);
  ctx.prebuild(plb::kDabProgram, ok);  // already started: no second build
  CHECK(ctx.program(plb::kDabProgram, ok) != nullptr);
  CHECK(dev->program_builds() == before + 1);
  CHECK(dev->build_seconds() > 0);
  const std::string bad = "#define PLB_LOCAL 64\n#error prebuild_failure_marker";
  ctx.prebuild(plb::kDabProgram, bad);
  std::string message;
  CHECK(error_of([&] { ctx.program(plb::kDabProgram, bad); }, &message) == PLB_ERROR_BUILD_FAILED);
  CHECK(message.find("prebuild_failure_marker") != std::string::npos);
  CHECK(dev->program_builds() == before + 2);
  CHECK(error_of([&] { ctx.program(plb::kDabProgram, bad); }) == PLB_ERROR_BUILD_FAILED);
  CHECK(dev->program_builds() == before + 3);  // tried again
}

// Run by ctest with OCL_ICD_VENDORS pointing at an empty folder: no platform at all.
TEST_CASE("no OpenCL platform: opencl is an error, auto falls back", "[noplatform]") {
  CHECK(plb::cl_enumerate().empty());
  std::string message;
  CHECK(error_of([&] { plb::Device::open("opencl"); }, &message) == PLB_ERROR_NO_DEVICE);
  CHECK(message.find("no OpenCL platform") != std::string::npos);
  auto d = plb::Device::open("auto");
  CHECK(d->is_reference());
  CHECK(d->notice.find("host reference") != std::string::npos);
}
