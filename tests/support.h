// Helpers shared by the tests: devices, papers and seeded random batches built on the
// library's internals (the reference and the OpenCL device side by side).
#pragma once
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "model/dab.h"
#include "device/device.h"
#include "model/grades.h"
#include "device/paper.h"
#include "model/paper_texture.h"
#include "device/reference/reference_paper.h"
#include "scene/render.h"

namespace plbtest {

// The library error code f throws (PLB_ERROR_NONE if none), and its message if asked.
inline PlbError error_of(const std::function<void()>& f, std::string* message = nullptr) {
  if (message) message->clear();
  try {
    f();
  } catch (const plb::Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  return PLB_ERROR_NONE;
}

// Writes text to a file (a path in the test's working folder) and returns the path.
inline std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// A small deterministic generator for test inputs (not the library's hash, so tests do not
// depend on what they test).
struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 1) {}
  uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  double uniform(double a = 0, double b = 1) { return a + (b - a) * double(next() >> 11) * 0x1.0p-53; }
  int integer(int a, int b) { return a + int(next() % uint64_t(b - a + 1)); }
};

// Returns the shared OpenCL device (PoCL here), opened once per process.
std::shared_ptr<plb::Device> opencl_device();
// Returns a reference device.
std::shared_ptr<plb::Device> reference_device();

struct PaperSpec {
  int width = 32, height = 32;
  std::string texture = "semi-rough";
  int seed = 1;
  double dpi = 100, weight = 0.3, Fs = 500, Fv = 2000, M = 0.98;
  double hold = 0;  // the paper parameter's default (the thesis's F_t in every cell)
};
std::unique_ptr<plb::Paper> make_paper(const std::shared_ptr<plb::Device>& dev, const PaperSpec& s);

// A pencil with the given parameters committed.
plb::PencilState pencil_state(const std::string& grade, const std::string& tip,
                              double point_size = 1.0, double c = 1.0, double ci = 0.6);

// Adds one dab to a batch.
void add_dab(plb::DabBatch& b, const plb::PencilState& p, int key, float x, float y, float pr,
             float slant = 0, float rot = 0);

// A seeded random batch on a paper of the given size: mixed grades, tips (custom included),
// pressures (0 and 1 included), slants up to the bound, positions partly off the paper, and
// sometimes all dabs piled near one spot.
plb::DabBatch random_batch(Rng& rng, int width, int height, int dabs);

// Runs the batch on a host reference paper made like make_paper(spec) would make it, and returns
// it (its threshold marks and tool buffers included).
std::unique_ptr<plb::ReferencePaper> run_reference(const PaperSpec& spec, const plb::DabBatch& batch);

// A small scene of one step: a uniform outline and `shading` matched to a chart of `chart_size`
// entries of at most `max_passes` passes (quick to render).
// The paper (longest side, mm) that is `cells` cells at `dpi`: tests keep their papers small.
inline double paper_mm_for(int cells, double dpi = 127) { return cells * 25.4 / dpi; }

plb::SceneSpec quick_scene(const std::string& model, int size, const std::string& shading, int chart_size,
                           int max_passes);

// Reads a field into a vector.
std::vector<float> field(plb::Paper& p, PlbField f);

}  // namespace plbtest
