#include "stroke_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "json_file.h"

namespace plbcli {

void read_stroke_file_paper(const std::string& path, StrokeFilePaper& paper) {
  const nlohmann::json doc = read_json_file(path, "stroke file");
  if (!doc.is_object() || !doc.contains("paper")) return;
  const auto& p = doc["paper"];
  if (!p.is_object()) throw std::runtime_error(path + ": paper: expected an object");
  for (const auto& kv : p.items())
    if (kv.key() != "width" && kv.key() != "height" && kv.key() != "dpi" && kv.key() != "texture")
      throw std::runtime_error(path + ": paper." + kv.key() + ": unknown field (width, height, dpi, texture)");
  // numbers are read as doubles and checked before they are converted: a width of 3e9 taken
  // as an int was undefined (seen under UBSan with fuzz_strokes), and 4294967297 wrapped to 1
  const auto number = [&](const char* key, double lo, double hi, bool integer, double fallback) {
    if (!p.contains(key)) return fallback;
    const auto& v = p[key];
    const double d = v.is_number() ? v.get<double>() : std::nan("");
    if (!(d >= lo && d <= hi) || (integer && d != std::floor(d)))
      throw std::runtime_error(path + ": paper." + key + ": expected " + (integer ? "an integer" : "a number") +
                               " in " + std::to_string(int64_t(lo)) + ".." + std::to_string(int64_t(hi)));
    return d;
  };
  paper.width = int(number("width", 1, 1 << 20, true, paper.width));
  paper.height = int(number("height", 1, 1 << 20, true, paper.height));
  paper.dpi = float(number("dpi", 1, 1e6, false, paper.dpi));  // the paper checks its own range
  if (p.contains("texture")) {
    if (!p["texture"].is_string()) throw std::runtime_error(path + ": paper.texture: expected a string");
    paper.texture = p["texture"].get<std::string>();
  }
}

long apply_stroke_file(const plumbago::Device& dev, plumbago::Paper& paper, const std::string& path,
                       plumbago::StrokeSet* strokes) {
  using nlohmann::json;
  const json doc = read_json_file(path, "stroke file");
  if (!doc.is_object() || !doc.contains("items") || !doc["items"].is_array())
    throw std::runtime_error(path + ": expected an object with an \"items\" array (docs/strokes.md)");
  for (const auto& kv : doc.items())
    if (kv.key() != "items" && kv.key() != "paper")
      throw std::runtime_error(path + ": " + kv.key() + ": unknown field (items, paper)");
  long total = 0;
  const auto& items = doc["items"];
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string where = "items[" + std::to_string(i) + "]";
    const auto& it = items[i];
    // the item's pencil, blender or eraser
    plumbago::Pencil pen(dev);
    plumbago::Batch b(dev);
    try {
      if (!it.is_object()) throw std::runtime_error("expected an object");
      for (const char* k : {"tool", "grade", "tip"})
        if (it.contains(k)) pen.set(k, it[k].get<std::string>());
      for (const char* k : {"point_size", "width_mm", "t"})
        if (it.contains(k)) pen.set(k, it[k].get<double>());
      pen.commit();
      const std::string text = it.dump();
      try {
        b.add_stroke(pen, text);
      } catch (const plumbago::ApiError& e) {
        std::string m = e.what();
        if (m.rfind("item", 0) == 0) m = m.substr(4);  // "item.points[1]: ..." -> ".points[1]: ..."
        else m = ": " + m;
        throw std::runtime_error(path + ": " + where + m);
      }
    } catch (const plumbago::ApiError& e) {
      throw std::runtime_error(path + ": " + where + ": " + e.what());
    } catch (const json::exception& e) {
      throw std::runtime_error(path + ": " + where + ": " + e.what());
    }
    paper.apply(b);
    if (strokes) strokes->append(b);
    total += long(b.size());
  }
  return total;
}

}  // namespace plbcli
