#include "model/dab.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/grades.h"
#include "model/model_host.h"
#include "core/budget.h"
#include "core/errors.h"
#include "core/geometry.h"

namespace plb {

void DabBatch::add(const PencilState& pencil, uint64_t version, const float* records,
                   size_t count, size_t stride) {
  if (count && !records) fail(PLB_ERROR_INVALID_ARGUMENT, "dab records are NULL");
  if (stride < 5) fail(PLB_ERROR_INVALID_ARGUMENT, "dab record stride must be at least 5 floats");
  const uint64_t budget = max_batch_dabs();
  if (count > budget || dabs.size() > budget - count)
    over_budget("a batch of " + std::to_string(dabs.size()) + " + " + std::to_string(count) + " dabs",
                uint64_t(dabs.size()) + count, budget, "dabs", "PLUMBAGO_MAX_DABS");
  for (size_t i = 0; i < count; ++i) {
    const float* r = records + i * stride;
    for (int k = 0; k < 5; ++k)
      if (!std::isfinite(r[k]))
        fail(PLB_ERROR_OUT_OF_RANGE, "dab " + std::to_string(i) + " has a NaN or infinite " +
                                         (k < 2 ? "position" : k == 2 ? "pressure" : k == 3 ? "slant" : "rotation"));
    if (r[2] < 0.f || r[2] > 1.f)
      fail(PLB_ERROR_OUT_OF_RANGE, "dab " + std::to_string(i) + " pressure " +
                                       std::to_string(r[2]) + " is outside [0, 1]");
    if (r[3] < 0.f || r[3] > float(kMaxSlantDeg))
      fail(PLB_ERROR_OUT_OF_RANGE, "dab " + std::to_string(i) + " slant " + std::to_string(r[3]) +
                                       " is outside [0, 75] degrees");
    if (stride >= 6 && !(r[5] >= 0.f && r[5] <= 8.f))
      fail(PLB_ERROR_OUT_OF_RANGE, "dab " + std::to_string(i) + " point size scale is outside [0, 8]");
    if (stride >= 7 && !(r[6] >= 0.f && r[6] <= 4.f))
      fail(PLB_ERROR_OUT_OF_RANGE, "dab " + std::to_string(i) + " coefficient scale is outside [0, 4]");
  }
  int32_t idx = -1;
  for (size_t k = 0; k < pencils.size(); ++k)
    if (pencils[k].id == pencil.id && pencil_versions[k] == version) idx = int32_t(k);
  if (idx < 0) {
    idx = int32_t(pencils.size());
    pencils.push_back(pencil);
    pencil_versions.push_back(version);
  }
  if (dabs.capacity() < dabs.size() + count)  // grow geometrically: one dab at a time is common
    dabs.reserve(std::max(dabs.size() + count, 2 * dabs.capacity()));
  for (size_t i = 0; i < count; ++i) {
    const float* r = records + i * stride;
    dabs.push_back(RawDab{r[0], r[1], r[2], r[3], r[4], stride >= 6 ? r[5] : 1.f,
                          stride >= 7 ? r[6] : 1.f, idx});
  }
}

void DabBatch::clear() {
  dabs.clear();
  pencils.clear();
  pencil_versions.clear();
  strokes.clear();
}

void DabBatch::truncate(size_t size) {
  if (size >= dabs.size()) return;
  dabs.resize(size);
  while (!strokes.empty() && strokes.back().first >= size) strokes.pop_back();
  if (!strokes.empty()) strokes.back().count = std::min(strokes.back().count, size - strokes.back().first);
}

void DabBatch::keep_dabs(size_t from, const std::vector<uint8_t>& keep) {
  // new index of each kept dab; the strokes that reach past `from` are cut into the runs of
  // their kept dabs
  std::vector<size_t> at(dabs.size() - std::min(from, dabs.size()), SIZE_MAX);
  size_t kept = from;
  for (size_t d = from; d < dabs.size(); ++d)
    if (keep[d - from]) at[d - from] = kept, dabs[kept++] = dabs[d];
  dabs.resize(kept);
  std::vector<StrokeRun> runs;
  for (const StrokeRun& s : strokes) {
    if (s.first + s.count <= from) {
      runs.push_back(s);
      continue;
    }
    StrokeRun r = s;
    r.count = 0;
    for (size_t d = s.first; d < s.first + s.count; ++d) {
      const size_t to = d < from ? d : at[d - from];
      if (to == SIZE_MAX) {  // dropped: the stroke is lifted here
        if (r.count) runs.push_back(r);
        r.count = 0;
        continue;
      }
      if (!r.count) r.first = to;
      ++r.count;
    }
    if (r.count) runs.push_back(r);
  }
  strokes.swap(runs);
}

static_assert(int(ToolKind::Pencil) == PLB_PENCIL && int(ToolKind::Tortillon) == PLB_TORTILLON &&
              int(ToolKind::Stump) == PLB_STUMP && int(ToolKind::Eraser) == PLB_ERASER,
              "PlbTool names the kernels' tool kinds");

PlbDab public_dab(const DabBatch& batch, size_t i) {
  const RawDab& r = batch.dabs[i];
  const PencilState& pen = batch.pencils[size_t(r.pencil)];
  PlbDab d{};
  d.x = r.x, d.y = r.y, d.pressure = r.pressure, d.slant = r.slant, d.rotation = r.rotation;
  d.size = r.size, d.coefficients = r.coefficients;
  double reach = 0;  // the farthest vertex from the tip's centre, in tip units
  for (size_t k = 0; k + 1 < pen.polygon.size(); k += 2) reach = std::max(reach, std::hypot(pen.polygon[k], pen.polygon[k + 1]));
  // tip_scale_cells at 25.4 dpi is the scale in mm; a pencil's slant stretches it (fig. 3.11)
  const double stretch = pen.is_tool() ? 1.0 : 1.0 / std::cos(double(r.slant) * kPi / 180.0);
  d.width = float(2 * reach * tip_scale_cells(pen, 25.4, r.pressure) * double(r.size) * stretch);
  d.pencil = r.pencil;
  d.tool = int32_t(pen.tool);
  if (!pen.is_tool() && pen.grade >= 0 && pen.grade < kGradeCount) {
    const char* name = grade(pen.grade).name;
    for (size_t k = 0; k + 1 < sizeof d.grade && name[k]; ++k) d.grade[k] = name[k];
  }
  return d;
}

PlbStroke public_stroke(const StrokeRun& run, size_t base) {
  PlbStroke s{};
  s.firstDab = uint64_t(run.first - base), s.dabCount = uint64_t(run.count);
  s.kind = run.tag.kind, s.edge = run.tag.edge;
  s.step = run.tag.step, s.repeat = run.tag.repeat;
  s.region = run.tag.region, s.shadow = run.tag.shadow;
  return s;
}

int tool_radius(const PencilState& pen, double dpi) {
  double r = 0;
  for (size_t i = 0; i < pen.polygon.size() / 2; ++i)
    r = std::max(r, std::hypot(pen.polygon[2 * i], pen.polygon[2 * i + 1]));
  return int(std::ceil(r * tip_scale_cells(pen, dpi, 1.0))) + 3;
}

namespace {

// Rotation by beta as (half turn?, shear a, shear b) in 16.16 fixed point (Paeth's three shears:
// x -= tan(beta/2) y, y += sin(beta) x, x -= tan(beta/2) y), with beta brought into [-90, 90].
void tool_rotation(double beta_deg, int32_t& flip, int32_t& a, int32_t& b) {
  double beta = std::remainder(beta_deg, 360.0);  // (-180, 180]
  flip = 0;
  if (beta > 90) {
    beta -= 180;
    flip = 1;
  } else if (beta < -90) {
    beta += 180;
    flip = 1;
  }
  const double r = beta * kPi / 180.0;
  a = int32_t(std::llround(-std::tan(r / 2) * 65536.0));
  b = int32_t(std::llround(std::sin(r) * 65536.0));
}

int64_t to_fixed(double v) { return int64_t(std::llround(v * PLB_FIXED_ONE)); }

// The pencil's constants of one dab, written even for dabs that touch nothing.
void write_pencil_constants(const PencilState& pen, const PaperGeometry& paper, float pressure,
                            int32_t* di, float* df) {
  df[PLB_DF_GP] = float(pen.graphite);
  df[PLB_DF_CP] = float(pen.clay);
  df[PLB_DF_WP] = float(pen.wax);
  df[PLB_DF_BA] = float(pen.bite);
  df[PLB_DF_DA] = float(pen.damage);
  df[PLB_DF_MSAT] = float(std::pow(paper.M, double(pressure)));  // M^p, eq. 3.13
  di[PLB_DI_KIND] = int32_t(pen.tool);
  df[PLB_DF_LIFT] = float(pen.plr_lift);
  df[PLB_DF_DEPOSIT] = float(pen.plr_deposit);
  df[PLB_DF_T] = float(pen.t);
}

// Snaps the tip's vertices to fixed point into fx and writes the dab's cell box into di.
// False when the dab changes nothing (far away or off the paper).
bool write_cell_box(const PlacedTip& tip, const PaperGeometry& paper, std::vector<int64_t>& fx,
                    int32_t* di) {
  const size_t nv = tip.value.size();
  // Far off the paper the fixed-point vertices could overflow: such dabs change nothing.
  double lim = 4.0 * double(std::max(paper.width, paper.height)) + 1e5;
  bool far = false;
  for (size_t i = 0; i < 2 * nv; ++i) far |= !(std::fabs(tip.xy[i]) < lim);
  if (far) return false;
  fx.resize(2 * nv);
  int64_t x0 = to_fixed(tip.xy[0]), x1 = x0, y0 = to_fixed(tip.xy[1]), y1 = y0;
  for (size_t i = 0; i < nv; ++i) {
    fx[2 * i] = to_fixed(tip.xy[2 * i]);
    fx[2 * i + 1] = to_fixed(tip.xy[2 * i + 1]);
    x0 = std::min(x0, fx[2 * i]);
    x1 = std::max(x1, fx[2 * i]);
    y0 = std::min(y0, fx[2 * i + 1]);
    y1 = std::max(y1, fx[2 * i + 1]);
  }
  // Cells whose centre (i + 1/2) lies in the fixed-point bounds, grown by one cell (the other
  // corners of touched grains), clipped to the paper. Computed from the snapped vertices, so
  // the box holds every cell the exact inside test can accept.
  const double one = PLB_FIXED_ONE, half = PLB_FIXED_ONE / 2;
  double cx0 = std::ceil((double(x0) - half) / one) - 1;
  double cx1 = std::floor((double(x1) - half) / one) + 2;
  double cy0 = std::ceil((double(y0) - half) / one) - 1;
  double cy1 = std::floor((double(y1) - half) / one) + 2;
  cx0 = std::max(cx0, 0.0);
  cy0 = std::max(cy0, 0.0);
  cx1 = std::min(cx1, double(paper.width));
  cy1 = std::min(cy1, double(paper.height));
  if (cx0 >= cx1 || cy0 >= cy1) return false;  // entirely off the paper
  if ((cx1 - cx0) * (cy1 - cy0) > double(kMaxDabArea))
    fail(PLB_ERROR_OUT_OF_RANGE,
         "a dab's tip covers more than 4M cells at this dpi; lower point_size or dpi");
  di[PLB_DI_BX0] = int32_t(cx0);
  di[PLB_DI_BY0] = int32_t(cy0);
  di[PLB_DI_BX1] = int32_t(cx1);
  di[PLB_DI_BY1] = int32_t(cy1);
  return true;
}

// A blender's or eraser's dab: its buffer slot, placement and rotation, and its resource index.
void write_tool(const RawDab& d, const PencilState& pen, double dpi, const ToolSlotFn& slots,
                int& R, int32_t* di, std::vector<uint64_t>& resource_ids, int32_t& resource) {
  if (!slots) fail(PLB_ERROR_INVALID_OPERATION, "blender dabs need a paper's tool buffers");
  if (R < 0) R = tool_radius(pen, dpi);
  // its buffer (as the host reference holds it, in double) against the host budget: one stump
  // dab of 50 mm at 4800 dpi made a buffer 9,457 cells on a side, 4.3 GB on a 16x16 paper
  const uint64_t bytes = tool_buffer_floats(R) * sizeof(double), budget = max_render_bytes();
  if (bytes > budget)
    over_budget("a blender's or eraser's buffer " + std::to_string(2 * R + 1) + " cells on a side (its width at " +
                    std::to_string(int(dpi)) + " dpi)",
                bytes >> 20, budget >> 20, "MiB", "PLUMBAGO_MAX_MEMORY_MB");
  ToolSlot slot = slots(pen.id, R);
  di[PLB_DI_BUF] = slot.offset;
  di[PLB_DI_BUFR] = slot.R;
  di[PLB_DI_BASEX] = int32_t(std::floor(d.x));
  di[PLB_DI_BASEY] = int32_t(std::floor(d.y));
  tool_rotation(d.rotation, di[PLB_DI_FLIP], di[PLB_DI_SHA], di[PLB_DI_SHB]);
  auto it = std::find(resource_ids.begin(), resource_ids.end(), pen.id);
  resource = int32_t(it - resource_ids.begin());
  if (it == resource_ids.end()) resource_ids.push_back(pen.id);
}
}  // namespace

PreparedBatch prepare_batch(const DabBatch& batch, const PaperGeometry& paper, double weight,
                            size_t first, size_t last, const ToolSlotFn& slots) {
  PreparedBatch out;
  out.count = last - first;
  out.di.assign(out.count * PLB_DAB_INTS, 0);
  out.df.assign(out.count * PLB_DAB_REALS, 0.f);
  out.resource.assign(out.count, -1);
  out.virtual_x0 = paper.width + 64;
  std::vector<uint64_t> resource_ids;
  std::vector<int64_t> fx;                                // one dab's fixed-point vertices
  std::vector<int> radius(batch.pencils.size(), -1);      // tool buffer half-size, per pencil
  for (size_t n = 0; n < out.count; ++n) {
    const RawDab& d = batch.dabs[first + n];
    const PencilState& pen = batch.pencils[d.pencil];
    int32_t* di = &out.di[n * PLB_DAB_INTS];
    float* df = &out.df[n * PLB_DAB_REALS];
    write_pencil_constants(pen, paper, d.pressure, di, df);
    if (d.pressure <= 0.f) continue;  // pressure 0: no cell has ps > 0, nothing changes
    if (pen.zero_area) continue;  // a tip of zero area touches nothing (no slivers from rounding)
    PlacedTip tip = place_tip(pen, paper.dpi, d.x, d.y, d.pressure, d.slant, d.rotation, d.size,
                              d.coefficients);
    if (!write_cell_box(tip, paper, fx, di)) continue;
    const size_t nv = tip.value.size();
    di[PLB_DI_VFIRST] = int32_t(out.vv.size());
    di[PLB_DI_NVERTS] = int32_t(nv);
    di[PLB_DI_CX] = int32_t(to_fixed(tip.cx));
    di[PLB_DI_CY] = int32_t(to_fixed(tip.cy));
    df[PLB_DF_CVAL] = float(tip.cvalue);
    for (size_t i = 0; i < nv; ++i) {
      out.vxy.push_back(int32_t(fx[2 * i]));
      out.vxy.push_back(int32_t(fx[2 * i + 1]));
      out.vv.push_back(float(tip.value[i]));
    }
    out.max_area = std::max(out.max_area, out.area(n));
    if (pen.is_tool()) {
      write_tool(d, pen, paper.dpi, slots, radius[size_t(d.pencil)], di, resource_ids,
                 out.resource[n]);
      out.any_tool = true;
    } else if (pen.damage > 0 && weight > 0) {
      out.any_damage = true;
    }
  }
  if (out.vv.empty()) {  // keep device buffers non-empty
    out.vxy.assign(2, 0);
    out.vv.assign(1, 0.f);
  }
  return out;
}

}  // namespace plb
