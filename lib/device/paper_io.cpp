#include "device/paper_io.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/image_io.h"

namespace plb {

namespace {
template <class T>
void read_quantised(Paper& p, T* dst, float scale) {
  const std::vector<float> v = read_intensity(p);
  for (size_t i = 0; i < v.size(); ++i) dst[i] = T(std::lround(v[i] * scale));
}
}  // namespace

void require_committed(const Paper& p) {
  if (!p.is_committed()) fail(PLB_ERROR_INVALID_OPERATION, "the paper is not committed yet");
}

void check_cells(const Paper& p, const void* buffer, size_t count) {
  if (!buffer) fail(PLB_ERROR_INVALID_ARGUMENT, "the destination is NULL");
  const size_t need = size_t(p.width()) * size_t(p.height());
  if (count != need)
    fail(PLB_ERROR_INVALID_ARGUMENT, "the destination holds " + std::to_string(count) +
                                         " values; the paper has " + std::to_string(need) + " cells");
}

std::vector<float> read_intensity(Paper& p) {
  std::vector<float> v(size_t(p.width()) * size_t(p.height()));
  p.read(PLB_FIELD_INTENSITY, v.data());
  return v;
}

void read_intensity8(Paper& p, uint8_t* dst) { read_quantised(p, dst, 255.0f); }
void read_intensity16(Paper& p, uint16_t* dst) { read_quantised(p, dst, 65535.0f); }

std::vector<float> tool_component(Paper& p, uint64_t tool, int k, int* side) {
  const std::vector<float> buf = p.tool_buffer(tool, side);
  std::vector<float> out(size_t(*side) * size_t(*side));
  for (size_t i = 0; i < out.size(); ++i) out[i] = buf[3 * i + size_t(k)];
  return out;
}

double paper_number(const Paper& p, const std::string& n) {
  if (n == "width") return p.width();
  if (n == "height") return p.height();
  if (n == "memory_mb") return double(p.bytes()) / (1024.0 * 1024.0);
  if (n == "last_apply_dabs") return double(p.last_apply().dabs);
  if (n == "last_apply_grains") return double(p.last_apply().grains);
  if (n == "last_apply_seconds") return double(p.last_apply().seconds);
  if (n == "last_apply_launches") return double(p.last_apply().launches);
  return p.committed().get_number(n);
}

std::string paper_string(const Paper& p, const std::string& n) {
  if (n != "effects") return p.committed().get_string(n);
  require_committed(p);
  return p.effects();
}

void save_intensity(Paper& p, const std::string& path, const PlbSaveOptions& options) {
  require_committed(p);
  write_intensity(path, p.width(), p.height(), read_intensity(p), options);
}

void save_fields(Paper& p, const std::string& path) {
  require_committed(p);
  // named as docs/look.md lists them, in PlbField's order
  const std::vector<std::pair<std::string, PlbField>> fields = {
      {"intensity", PLB_FIELD_INTENSITY}, {"height", PLB_FIELD_HEIGHT}, {"graphite", PLB_FIELD_GRAPHITE},
      {"clay", PLB_FIELD_CLAY},           {"wax", PLB_FIELD_WAX},       {"saturation", PLB_FIELD_SATURATION}};
  std::vector<std::string> names;
  std::vector<std::vector<float>> planes;
  for (const auto& [name, field] : fields) {
    names.push_back(name);
    planes.emplace_back(size_t(p.width()) * size_t(p.height()));
    p.read(field, planes.back().data());
  }
  write_exr_channels(path, p.width(), p.height(), names, planes);
}

void set_pencil_floats(Pencil& pencil, const std::string& n, const std::vector<float>& values) {
  pencil.pending.set_floats(n, values);
  if (n == "tip_polygon" && !values.empty()) pencil.pending.set_string("tip", "custom");
}

}  // namespace plb
