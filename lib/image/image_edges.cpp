#include "image/image_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "image/metrics.h"
#include "strokes/polyline.h"

namespace plb {

namespace {
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Non-maximum suppression: the cells whose magnitude (at least `low`) is a maximum along the
// gradient, the direction rounded to one of the four axes and diagonals.
std::vector<uint8_t> thin_ridges(const std::vector<float>& mag, const std::vector<float>& gx,
                                 const std::vector<float>& gy, int w, int h, double low) {
  std::vector<uint8_t> ridge(mag.size(), 0);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const size_t c = size_t(y) * w + x;
      if (mag[c] < low) continue;
      double a = std::atan2(gy[c], gx[c]);
      if (a < 0) a += kPi;
      const int sector = int(std::floor(a / (kPi / 4) + 0.5)) % 4;  // 0: x, 1: diagonal, 2: y, 3: anti-diagonal
      const int dx = kDx[sector], dy = kDy[sector];
      const float m1 = mag[size_t(y + dy) * w + (x + dx)], m2 = mag[size_t(y - dy) * w + (x - dx)];
      if (mag[c] >= m1 && mag[c] > m2) ridge[c] = 1;
    }
  return ridge;
}

// Hysteresis: the ridge cells 8-connected to one of at least `high`.
std::vector<uint8_t> hysteresis(const std::vector<uint8_t>& ridge, const std::vector<float>& mag, int w, int h,
                                double high) {
  std::vector<uint8_t> edge(ridge.size(), 0);
  std::vector<size_t> stack;
  for (size_t c = 0; c < ridge.size(); ++c) {
    if (!ridge[c] || edge[c] || mag[c] < high) continue;
    edge[c] = 1;
    stack.push_back(c);
    while (!stack.empty()) {
      const size_t q = stack.back();
      stack.pop_back();
      const int x = int(q % size_t(w)), y = int(q / size_t(w));
      for (int k = 0; k < 8; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const size_t n = size_t(ny) * w + nx;
        if (ridge[n] && !edge[n]) edge[n] = 1, stack.push_back(n);
      }
    }
  }
  return edge;
}

// Walks from cell c through unvisited edge cells, the 4-neighbours first (so a diagonal step
// never skips a cell of the chain), appending their centres.
void walk(std::vector<uint8_t>& edge, int w, int h, size_t c, std::vector<Vec2>& out) {
  for (;;) {
    const int x = int(c % size_t(w)), y = int(c / size_t(w));
    size_t next = SIZE_MAX;
    for (int pass = 0; pass < 2 && next == SIZE_MAX; ++pass)
      for (int k = pass; k < 8; k += 2) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const size_t n = size_t(ny) * w + nx;
        if (edge[n] == 1) {
          next = n;
          break;
        }
      }
    if (next == SIZE_MAX) return;
    edge[next] = 2;
    out.push_back(Vec2{double(next % size_t(w)) + 0.5, double(next / size_t(w)) + 0.5});
    c = next;
  }
}

int neighbours(const std::vector<uint8_t>& edge, int w, int h, size_t c) {
  const int x = int(c % size_t(w)), y = int(c / size_t(w));
  int n = 0;
  for (int k = 0; k < 8; ++k) {
    const int nx = x + kDx[k], ny = y + kDy[k];
    n += nx >= 0 && ny >= 0 && nx < w && ny < h && edge[size_t(ny) * w + nx] != 0;
  }
  return n;
}

// The edge cells linked into chains: from the ends of open chains first, then around loops.
std::vector<std::vector<Vec2>> link_chains(std::vector<uint8_t> edge, int w, int h) {
  std::vector<std::vector<Vec2>> chains;
  for (int round = 0; round < 2; ++round)
    for (size_t c = 0; c < edge.size(); ++c) {
      if (edge[c] != 1 || (round == 0 && neighbours(edge, w, h, c) != 1)) continue;
      edge[c] = 2;
      std::vector<Vec2> fwd{Vec2{double(c % size_t(w)) + 0.5, double(c / size_t(w)) + 0.5}}, back;
      walk(edge, w, h, c, fwd);
      walk(edge, w, h, c, back);  // a start inside a chain (loops) goes the other way too
      std::reverse(back.begin(), back.end());
      back.insert(back.end(), fwd.begin(), fwd.end());
      chains.push_back(std::move(back));
    }
  return chains;
}
}  // namespace

void smoothed_gradient(const std::vector<float>& img, int w, int h, double sigma, std::vector<float>& gx,
                       std::vector<float>& gy, std::vector<float>& mag) {
  const std::vector<float> s = gaussian_blur(GreyView{w, h, img.data()}, sigma);
  gx.assign(s.size(), 0.f), gy.assign(s.size(), 0.f), mag.assign(s.size(), 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto v = [&](int i, int j) { return s[size_t(std::clamp(j, 0, h - 1)) * w + std::clamp(i, 0, w - 1)]; };
      const size_t c = size_t(y) * w + x;
      gx[c] = 0.5f * (v(x + 1, y) - v(x - 1, y));
      gy[c] = 0.5f * (v(x, y + 1) - v(x, y - 1));
      mag[c] = std::hypot(gx[c], gy[c]);
    }
}

std::vector<EdgeLine> edge_lines(const std::vector<float>& img, int w, int h, const EdgeOptions& opt) {
  std::vector<float> gx, gy, mag;
  smoothed_gradient(img, w, h, opt.sigma, gx, gy, mag);
  const std::vector<uint8_t> edge = hysteresis(thin_ridges(mag, gx, gy, w, h, opt.low), mag, w, h, opt.high);
  std::vector<EdgeLine> lines;
  for (std::vector<Vec2>& chain : link_chains(edge, w, h)) {
    EdgeLine l;
    for (const Vec2& p : chain) l.strength += mag[size_t(p.y) * w + size_t(p.x)];
    l.strength /= double(chain.size());
    l.points = simplify_polyline(chain, opt.simplify);
    for (size_t i = 1; i < l.points.size(); ++i)
      l.length += std::hypot(l.points[i].x - l.points[i - 1].x, l.points[i].y - l.points[i - 1].y);
    if (l.length >= opt.min_length) lines.push_back(std::move(l));
  }
  std::sort(lines.begin(), lines.end(), [](const EdgeLine& a, const EdgeLine& b) { return a.length > b.length; });
  return lines;
}

}  // namespace plb
