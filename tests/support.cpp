#include "support.h"

#include <cstdlib>

#include "core/errors.h"

namespace plbtest {

std::shared_ptr<plb::Device> opencl_device() {
  static std::shared_ptr<plb::Device> d = plb::Device::open("opencl");
  return d;
}
std::shared_ptr<plb::Device> reference_device() {
  static std::shared_ptr<plb::Device> d = plb::Device::open("reference");
  return d;
}

std::unique_ptr<plb::Paper> make_paper(const std::shared_ptr<plb::Device>& dev, const PaperSpec& s) {
  auto p = std::make_unique<plb::Paper>(dev, s.width, s.height);
  p->pending.set_string("texture", s.texture);
  p->pending.set_int("seed", s.seed);
  p->pending.set_float("dpi", s.dpi);
  p->pending.set_float("weight", s.weight);
  p->pending.set_float("Fs", s.Fs);
  p->pending.set_float("Fv", s.Fv);
  p->pending.set_float("M", s.M);
  p->pending.set_float("hold", s.hold);
  // ctest runs the hard cases once more under each approximate mode (tests/CMakeLists.txt)
  if (const char* mode = std::getenv("PLB_TEST_ACCURACY")) p->pending.set_string("accuracy", mode);
  p->commit();
  return p;
}

plb::PencilState pencil_state(const std::string& grade, const std::string& tip, double point_size,
                              double c, double ci) {
  plb::ParamSet ps("pencil");
  ps.set_string("grade", grade);
  ps.set_string("tip", tip);
  ps.set_float("point_size", point_size);
  ps.set_float("c", c);
  ps.set_float("ci", ci);
  return plb::make_pencil_state(ps);
}

void add_dab(plb::DabBatch& b, const plb::PencilState& p, int key, float x, float y, float pr,
             float slant, float rot) {
  const float r[5] = {x, y, pr, slant, rot};
  plb::PencilState s = p;
  if (!s.id) s.id = uint64_t(key) + 1000;  // tests name their tools by key
  b.add(s, 1, r, 1, 5);
}

plb::DabBatch random_batch(Rng& rng, int width, int height, int dabs) {
  static const char* tips[] = {"typical", "broad", "chisel"};
  plb::DabBatch b;
  const int npencils = rng.integer(1, 4);
  std::vector<plb::PencilState> pencils;
  for (int i = 0; i < npencils; ++i) {
    plb::ParamSet ps("pencil");
    ps.set_string("grade", plb::grade(rng.integer(0, plb::kGradeCount - 1)).name);
    if (rng.uniform() < 0.2) {
      // a custom star-shaped polygon: random radii around the centre
      int nv = rng.integer(3, 9);
      std::vector<float> poly;
      for (int k = 0; k < nv; ++k) {
        double a = 6.283185307 * (k + rng.uniform(0.1, 0.9)) / nv, r = rng.uniform(0.1, 0.5);
        poly.push_back(float(r * std::cos(a)));
        poly.push_back(float(r * std::sin(a)));
      }
      ps.set_floats("tip_polygon", poly);
      ps.set_string("tip", "custom");
    } else {
      ps.set_string("tip", tips[rng.integer(0, 2)]);
    }
    ps.set_float("point_size", rng.uniform(0.4, 1.6));
    ps.set_float("c", rng.uniform(0.05, 1));
    ps.set_float("ci", rng.uniform(0.05, 1));
    pencils.push_back(plb::make_pencil_state(ps));
  }
  const bool pile = rng.uniform() < 0.3;
  const double px = rng.uniform(0, width), py = rng.uniform(0, height);
  for (int i = 0; i < dabs; ++i) {
    int pi = rng.integer(0, npencils - 1);
    float x, y;
    if (pile) {
      x = float(px + rng.uniform(-2, 2));
      y = float(py + rng.uniform(-2, 2));
    } else {
      x = float(rng.uniform(-8, width + 8));
      y = float(rng.uniform(-8, height + 8));
    }
    double u = rng.uniform();
    float pr = u < 0.1 ? 0.f : u < 0.2 ? 1.f : float(rng.uniform());
    float slant = rng.uniform() < 0.1 ? float(plb::kMaxSlantDeg) : float(rng.uniform(0, plb::kMaxSlantDeg));
    float rot = float(rng.uniform(-360, 360));
    add_dab(b, pencils[size_t(pi)], pi, x, y, pr, slant, rot);
  }
  return b;
}

std::unique_ptr<plb::ReferencePaper> run_reference(const PaperSpec& spec, const plb::DabBatch& batch) {
  auto ref = std::make_unique<plb::ReferencePaper>(spec.width, spec.height);
  ref->reset(*plb::procedural_heights(spec.texture, spec.width, spec.height, uint32_t(spec.seed)));
  plb::PaperGeometry g{spec.width, spec.height, spec.dpi, spec.M};
  plb::PaperConstants k{spec.Fs, spec.Fv, spec.weight, spec.hold};
  plb::ReferencePaper* r = ref.get();
  ref->apply(plb::prepare_batch(batch, g, spec.weight, 0, batch.dabs.size(),
                                [r](uint64_t id, int R) { return r->tools.slot(id, R); }),
             k);
  return ref;
}

std::vector<float> field(plb::Paper& p, PlbField f) {
  std::vector<float> v(size_t(p.width()) * size_t(p.height()));
  p.read(f, v.data());
  return v;
}

plb::SceneSpec quick_scene(const std::string& model, int size, const std::string& shading, int chart_size,
                           int max_passes) {
  plb::SceneSpec s;
  s.model = model;
  s.paper_mm = paper_mm_for(size);  // `size` cells
  plb::StepSpec st;
  st.outline.method = plb::OutlineMethod::Uniform;
  st.shading.method = plb::parse_method<plb::ShadingMethod>(shading);
  st.shading.chart.size = chart_size;
  st.shading.chart.max_passes = max_passes;
  s.steps = {st};
  return s;
}

}  // namespace plbtest
