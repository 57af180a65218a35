#include "device/paper.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "core/errors.h"
#include "model/paper_texture.h"

namespace plb {

namespace {
uint64_t next_tool_id() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1);
}
}  // namespace

Pencil::Pencil() : id_(next_tool_id()) { commit(); }

void Pencil::commit() {
  PencilState s = make_pencil_state(pending);  // throws before anything changes
  s.id = id_;
  state_ = std::move(s);
  committed_ = pending;
  ++version_;
}

Paper::Paper(std::shared_ptr<Device> device, int width, int height)
    : device_(std::move(device)), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxPaperSide || height > kMaxPaperSide)
    fail(PLB_ERROR_OUT_OF_RANGE, "paper size " + std::to_string(width) + "x" +
                                     std::to_string(height) + " is outside 1.." +
                                     std::to_string(kMaxPaperSide) + " cells per side");
}

DabBatch thin_strokes(const DabBatch& batch, int K, std::vector<int>& stands_for) {
  DabBatch out;
  out.pencils = batch.pencils;
  out.pencil_versions = batch.pencil_versions;
  stands_for.clear();
  size_t run = 0;  // position in the current run of one pencil's dabs
  for (size_t i = 0; i < batch.dabs.size(); ++i) {
    const RawDab& d = batch.dabs[i];
    const bool tool = batch.pencils[size_t(d.pencil)].is_tool();
    const bool continues = i > 0 && !tool && batch.dabs[i - 1].pencil == d.pencil &&
                           std::hypot(d.x - batch.dabs[i - 1].x, d.y - batch.dabs[i - 1].y) <= 4.f;
    run = continues ? run + 1 : 0;
    if (tool || run % size_t(K) == 0) {
      out.dabs.push_back(d);
      stands_for.push_back(1);
    } else {
      ++stands_for.back();  // the kept dab before stands for this one too
    }
  }
  return out;
}

void stand_for(PreparedBatch& b, size_t d, int n, double weight) {
  if (n <= 1) return;
  float* df = &b.df[d * PLB_DAB_REALS];
  df[PLB_DF_BA] *= float(n);
  const double q = std::clamp(double(df[PLB_DF_DA]) * weight, 0.0, 1.0);
  if (weight > 0) df[PLB_DF_DA] = float((1 - std::pow(1 - q, n)) / weight);
  df[PLB_DF_MSAT] = std::pow(df[PLB_DF_MSAT], float(n));
}

PaperEffects effects_of(const ParamSet& p, const std::string& texture) {
  PaperEffects fx;
  fx.all = p.get_string("effects") == "all";
  fx.damage = p.get_float("weight") > 0;
  fx.saturation = p.get_float("M") < 1;
  fx.textured = texture != "flat";
  fx.flat_height = flat_paper_height();
  fx.hold = p.get_float("hold") > 0 && fx.textured;
  return fx;
}

void Paper::commit() {
  accuracy_mode(pending.get_string("accuracy"));  // validated before anything changes
  const bool remake = !state_ || pending.get_string("texture") != committed_.get_string("texture") ||
                      pending.get_int("seed") != committed_.get_int("seed") ||
                      pending.get_string("height_image") != committed_.get_string("height_image");
  if (remake) {
    const std::string tex = pending.get_string("texture");
    std::shared_ptr<const Heights> h;
    if (tex == "image") {
      if (pending.get_string("height_image").empty())
        fail(PLB_ERROR_INVALID_OPERATION, "texture = image needs height_image (a file path)");
      h = std::make_shared<const Heights>(image_heights(pending.get_string("height_image"), width_, height_));
    } else {
      // Allocate the state first: a paper too big for the device fails before generating.
      if (!state_) state_ = device_->new_paper(width_, height_);
      h = procedural_heights(tex, width_, height_, uint32_t(pending.get_int("seed")));
    }
    if (!state_) state_ = device_->new_paper(width_, height_);
    state_->configure(effects_of(pending, tex), true);
    state_->reset(*h);
    heights_ = std::move(h);
  } else {
    const PaperEffects fx = effects_of(pending, pending.get_string("texture"));
    state_->configure(fx, false);
    if (fx.hold && !(committed_.get_float("hold") > 0)) state_->set_relief(*heights_);
  }
  committed_ = pending;
}

void Paper::clear() {
  if (!state_) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
  state_->reset(*heights_);
}

PaperConstants Paper::constants() const {
  PaperConstants k;
  k.Fs = committed_.get_float("Fs");
  k.Fv = committed_.get_float("Fv");
  k.weight = committed_.get_float("weight");
  k.hold = committed_.get_float("hold");
  return k;
}

void Paper::apply(const DabBatch& all) {
  if (!state_) fail(PLB_ERROR_INVALID_OPERATION, "commit the paper before applying dabs");
  const int sparse = accuracy_mode(committed_.get_string("accuracy")).sparse;
  std::vector<int> stands;
  DabBatch thinned;
  if (sparse > 1) thinned = thin_strokes(all, sparse, stands);
  const DabBatch& batch = sparse > 1 ? thinned : all;
  PaperGeometry g;
  g.width = width_;
  g.height = height_;
  g.dpi = committed_.get_float("dpi");
  g.M = committed_.get_float("M");
  const PaperConstants k = constants();
  constexpr size_t kChunk = size_t(1) << 18;  // dabs prepared and scheduled together
  // Prepare every chunk before changing the paper, so an invalid dab leaves it unchanged.
  std::vector<PreparedBatch> chunks;
  for (size_t first = 0; first < batch.dabs.size(); first += kChunk) {
    chunks.push_back(prepare_batch(batch, g, k.weight, first,
                                   std::min(batch.dabs.size(), first + kChunk),
                                   [this](uint64_t id, int R) { return state_->tool_slot(id, R); }));
    if (sparse > 1)
      for (size_t d = 0; d < chunks.back().count; ++d) stand_for(chunks.back(), d, stands[first + d], k.weight);
  }
  ApplyStats st;
  for (const auto& c : chunks)
    for (size_t d = 0; d < c.count; ++d) {
      if (!c.area(d)) continue;
      st.dabs += 1;
      st.grains += double(c.box(d, 2) - c.box(d, 0) - 1) * double(c.box(d, 3) - c.box(d, 1) - 1);
    }
  auto t0 = std::chrono::steady_clock::now();
  const size_t launches0 = state_->launches();
  for (const auto& c : chunks) state_->apply(c, k);
  st.launches = double(state_->launches() - launches0);
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_ = st;
}

void Paper::read(PlbField field, float* out) {
  if (!state_) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
  state_->read(field, out, committed_.get_float("Fs") + committed_.get_float("Fv"));
}

}  // namespace plb

namespace plb {

std::vector<float> Paper::tool_buffer(uint64_t id, int* side) {
  if (!state_) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
  std::vector<float> out;
  int R = 0;
  if (!state_->read_tool_buffer(id, &R, out)) {
    *side = 0;
    return {};
  }
  *side = 2 * R + 1;
  return out;
}

void Paper::set_heights(std::vector<float> h) {
  if (!state_) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
  PaperEffects fx = effects_of(committed_, "image");  // heights from the caller: textured
  if (h.size() != size_t(width_) * size_t(height_))
    fail(PLB_ERROR_INVALID_ARGUMENT, "heights must hold width*height values");
  for (float v : h)
    if (!(v >= 0.f && v <= 1.f)) fail(PLB_ERROR_OUT_OF_RANGE, "heights must be in [0, 1]");
  auto kept = std::make_shared<const Heights>(h.begin(), h.end());
  state_->configure(fx, true);
  state_->reset(*kept);
  heights_ = std::move(kept);
}

void Paper::clear_tool_buffer(uint64_t id) {
  if (!state_) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
  state_->clear_tool_buffer(id);
}

}  // namespace plb
