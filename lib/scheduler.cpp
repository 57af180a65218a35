#include "scheduler.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace plb {

namespace {
struct Box {
  int x0, y0, x1, y1;  // half-open
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  void grow(const Box& o) {
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
  }
};

struct UnionFind {
  std::vector<int32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t find(int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int32_t a, int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the earliest dab is the root
  }
};
}  // namespace

Lanes schedule_lanes(const PreparedBatch& b, int max_lanes) {
  // Buckets of a coarse grid hold, per cluster, the union of its dabs' boxes inside the bucket.
  // A new dab joins every cluster whose union box in a shared bucket meets its box. Testing
  // union boxes rather than single dabs may merge clusters that do not quite touch: that costs
  // concurrency, never correctness.
  constexpr int kBucket = 16;
  struct Entry {
    int32_t root;
    Box box;
  };
  std::unordered_map<int64_t, std::vector<Entry>> grid;
  UnionFind uf(b.count);
  std::vector<uint8_t> live(b.count, 0);
  for (size_t d = 0; d < b.count; ++d) {
    if (!b.area(d)) continue;
    live[d] = 1;
    Box box{b.box(d, 0), b.box(d, 1), b.box(d, 2), b.box(d, 3)};
    int bx0 = box.x0 / kBucket, bx1 = (box.x1 - 1) / kBucket;
    int by0 = box.y0 / kBucket, by1 = (box.y1 - 1) / kBucket;
    for (int pass = 0; pass < 2; ++pass)
      for (int by = by0; by <= by1; ++by)
        for (int bx = bx0; bx <= bx1; ++bx) {
          auto& entries = grid[(int64_t(by) << 32) | uint32_t(bx)];
          Box clip{std::max(box.x0, bx * kBucket), std::max(box.y0, by * kBucket),
                   std::min(box.x1, (bx + 1) * kBucket), std::min(box.y1, (by + 1) * kBucket)};
          if (pass == 0) {  // join the clusters this dab meets
            for (auto& e : entries)
              if (e.box.overlaps(clip)) uf.unite(e.root, int32_t(d));
          } else {  // record the dab under its cluster, merging entries of merged clusters
            int32_t me = uf.find(int32_t(d));
            Box merged = clip;
            std::vector<Entry> kept;
            for (auto& e : entries) {
              if (uf.find(e.root) == me) merged.grow(e.box);
              else kept.push_back(e);
            }
            kept.push_back(Entry{me, merged});
            entries.swap(kept);
          }
        }
  }
  // Clusters in order of their first dab; their dabs in batch order.
  std::unordered_map<int32_t, int32_t> cluster_of_root;
  std::vector<std::vector<int32_t>> clusters;
  std::vector<int64_t> cost;
  for (size_t d = 0; d < b.count; ++d) {
    if (!live[d]) continue;
    int32_t r = uf.find(int32_t(d));
    auto it = cluster_of_root.find(r);
    if (it == cluster_of_root.end()) {
      it = cluster_of_root.emplace(r, int32_t(clusters.size())).first;
      clusters.emplace_back();
      cost.push_back(0);
    }
    clusters[size_t(it->second)].push_back(int32_t(d));
    cost[size_t(it->second)] += b.area(d);
  }
  // Pack clusters into lanes: largest first onto the least loaded lane (ties: lowest index).
  // Deterministic, and the result does not depend on it: clusters share no cell.
  size_t nlanes = std::min(clusters.size(), size_t(std::max(1, max_lanes)));
  std::vector<size_t> by_cost(clusters.size());
  std::iota(by_cost.begin(), by_cost.end(), size_t(0));
  std::stable_sort(by_cost.begin(), by_cost.end(),
                   [&](size_t a, size_t c) { return cost[a] > cost[c]; });
  std::vector<std::vector<size_t>> lane_clusters(nlanes);
  std::vector<int64_t> load(nlanes, 0);
  for (size_t c : by_cost) {
    size_t best = size_t(std::min_element(load.begin(), load.end()) - load.begin());
    lane_clusters[best].push_back(c);
    load[best] += cost[c];
  }
  Lanes out;
  for (auto& lc : lane_clusters) {
    std::sort(lc.begin(), lc.end());
    out.start.push_back(int32_t(out.order.size()));
    for (size_t c : lc) out.order.insert(out.order.end(), clusters[c].begin(), clusters[c].end());
    out.count.push_back(int32_t(out.order.size()) - out.start.back());
  }
  return out;
}

}  // namespace plb
