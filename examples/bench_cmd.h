// `plumbago bench`: what accuracy costs in time (docs/accuracy.md). One table, measured in one
// run, of workloads x accuracy modes on a device, with the host reference on the same work and,
// on the drawing workloads, the host loop (the same float arithmetic in a loop on one thread:
// the bound the fused kernel is measured against).
#pragma once
#include <string>
#include <vector>

namespace plbcli {

struct BenchOptions {
  std::string device;                // the device under test ("" = opencl)
  std::vector<std::string> modes{"exact", "sparse:2", "sparse:4", "sparse:16"};
  std::vector<std::string> workloads;  // empty = all
  bool reference = true;             // also time the host reference
  bool loop = true;                  // also time the host loop (the kernel's bound) on the drawing workloads
  bool scaling = true;               // paper 512..4096 and strokes 1,000..100,000
  bool quick = false;                // smaller workloads (a smoke run)
  bool figures = true;               // commit 4096², swatch sheet, scenes at 768 and church at 2048
  std::string json;                  // write the results here too
  std::string scenes;                // the scene files' folder ("" = the bundled scenes)
  unsigned seed = 1;
};

// The workloads --workloads chooses from, in the table's order.
const std::vector<std::string>& bench_workloads();
// Runs the suite, prints the table; returns the process exit code.
int run_bench(const BenchOptions& o);

}  // namespace plbcli
