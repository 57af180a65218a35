#include "strokes/polyline.h"

#include <cmath>
#include <cstdint>
#include <utility>

namespace plb {

std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& p, double tol, ClosedRuns closed) {
  if (p.size() < 3) return p;
  std::vector<uint8_t> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<size_t, size_t>> todo{{0, p.size() - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const double dx = p[b].x - p[a].x, dy = p[b].y - p[a].y, len = std::hypot(dx, dy);
    double worst = -1;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      const double across = std::fabs((p[i].x - p[a].x) * dy - (p[i].y - p[a].y) * dx);
      const double d = len > 1e-12                     ? across / len
                       : closed == ClosedRuns::Collapse ? across / 1e-12
                                                        : std::hypot(p[i].x - p[a].x, p[i].y - p[a].y);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tol) {
      keep[at] = 1;
      todo.push_back({a, at});
      todo.push_back({at, b});
    }
  }
  std::vector<Vec2> out;
  for (size_t i = 0; i < p.size(); ++i)
    if (keep[i]) out.push_back(p[i]);
  return out;
}

}  // namespace plb
