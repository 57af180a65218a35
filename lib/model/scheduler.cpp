#include "model/scheduler.h"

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

struct Segment {
  std::vector<int32_t> dabs;
  std::vector<Box> boxes;  // the dabs' boxes, for the exact overlap test
  std::vector<int32_t> resources;  // tool buffers its dabs use
  Box bound{0, 0, 0, 0};
  int64_t area = 0;
  int level = 0;
};
// 1. segments of consecutive dabs that touch the paper
std::vector<Segment> build_segments(const PreparedBatch& b, int seg_len) {
  std::vector<Segment> segs;
  for (size_t d = 0; d < b.count; ++d) {
    if (!b.area(d)) continue;
    Box box{b.box(d, 0), b.box(d, 1), b.box(d, 2), b.box(d, 3)};
    // A segment ends when full, or where the path jumps (the dab does not meet the previous
    // one): a new stroke then starts its own segment instead of waiting for the old stroke.
    if (segs.empty() || int(segs.back().dabs.size()) >= seg_len || !segs.back().boxes.back().overlaps(box)) {
      segs.emplace_back();
      segs.back().bound = box;
    }
    Segment& s = segs.back();
    s.dabs.push_back(int32_t(d));
    s.boxes.push_back(box);
    s.bound.grow(box);
    s.area += b.area(d);
    const int32_t r = b.resource.empty() ? -1 : b.resource[d];
    if (r >= 0 && std::find(s.resources.begin(), s.resources.end(), r) == s.resources.end())
      s.resources.push_back(r);
  }
  // A tool buffer is shared by all dabs of its tool, wherever they are: it stands in the level
  // computation as a box of its own outside the paper, so its dabs keep their order too.
  for (auto& s : segs)
    for (int32_t r : s.resources) {
      int x = b.virtual_x0 + 32 * r;
      s.boxes.push_back(Box{x, 0, x + 1, 1});
    }
  return segs;
}

// 2. levels. A coarse grid remembers, per bucket, the boxes (clipped to the bucket) of the
// segments that drew there, with their levels; a new segment's level is one above the highest
// level among the entries that meet one of its dabs' boxes. An entry is dropped when a later
// entry of at least its level covers its box: whatever meets the old box meets the new one
// and gets a higher level from it. Union boxes can only add dependencies, never lose one.
// Returns the highest level (-1 with no segments).
int assign_levels(std::vector<Segment>& segs) {
  constexpr int kBucket = 16;
  struct Entry {
    int level;
    Box box;
  };
  auto covers = [](const Box& a, const Box& b) {
    return a.x0 <= b.x0 && a.y0 <= b.y0 && a.x1 >= b.x1 && a.y1 >= b.y1;
  };
  std::unordered_map<int64_t, std::vector<Entry>> grid;
  auto key = [](int bx, int by) { return (int64_t(by) << 32) | uint32_t(bx); };
  int max_level = -1;
  std::unordered_map<int64_t, Box> mine;  // this segment's boxes per bucket
  for (auto& s : segs) {
    int level = 0;
    mine.clear();
    for (const Box& box : s.boxes)
      for (int by = box.y0 / kBucket; by <= (box.y1 - 1) / kBucket; ++by)
        for (int bx = box.x0 / kBucket; bx <= (box.x1 - 1) / kBucket; ++bx) {
          Box clip{std::max(box.x0, bx * kBucket), std::max(box.y0, by * kBucket),
                   std::min(box.x1, (bx + 1) * kBucket), std::min(box.y1, (by + 1) * kBucket)};
          auto m = mine.find(key(bx, by));
          if (m == mine.end()) mine.emplace(key(bx, by), clip);
          else m->second.grow(clip);
          auto it = grid.find(key(bx, by));
          if (it == grid.end()) continue;
          for (const Entry& e : it->second)
            if (e.level + 1 > level && e.box.overlaps(box)) level = e.level + 1;
        }
    s.level = level;
    max_level = std::max(max_level, level);
    for (const auto& m : mine) {
      auto& entries = grid[m.first];
      entries.erase(std::remove_if(entries.begin(), entries.end(),
                                   [&](const Entry& e) { return e.level <= level && covers(m.second, e.box); }),
                    entries.end());
      entries.push_back(Entry{level, m.second});
    }
  }
  return max_level;
}

// 3. one launch per level; its segments packed into lanes (largest first onto the least
// loaded lane). Segments of a level share no cell, so the packing changes only the time.
Schedule pack_launches(const std::vector<Segment>& segs, int max_level, int max_lanes) {
  std::vector<std::vector<size_t>> by_level(size_t(max_level + 1));
  for (size_t i = 0; i < segs.size(); ++i) by_level[size_t(segs[i].level)].push_back(i);
  Schedule out;
  for (auto& members : by_level) {
    const size_t nl = std::min(members.size(), size_t(max_lanes));
    std::stable_sort(members.begin(), members.end(),
                     [&](size_t a, size_t c) { return segs[a].area > segs[c].area; });
    std::vector<std::vector<size_t>> lanes(nl);
    std::vector<int64_t> load(nl, 0);
    for (size_t m : members) {
      size_t best = size_t(std::min_element(load.begin(), load.end()) - load.begin());
      lanes[best].push_back(m);
      load[best] += segs[m].area;
    }
    // A level of one lane after a level of one lane (a stroke that chains on itself) joins that
    // lane: it runs after it in the same work-group, one launch instead of two.
    const bool join = nl == 1 && !out.launches.empty() && out.launches.back().lanes == 1;
    if (!join) out.launches.push_back({int32_t(out.start.size()), int32_t(nl)});
    for (auto& lane : lanes) {
      if (join) {
        for (size_t m : lane) {
          out.order.insert(out.order.end(), segs[m].dabs.begin(), segs[m].dabs.end());
          out.segment_first.push_back(1);
          out.segment_first.insert(out.segment_first.end(), segs[m].dabs.size() - 1, 0);
        }
        out.count.back() = int32_t(out.order.size()) - out.start.back();
        continue;
      }
      std::sort(lane.begin(), lane.end());
      out.start.push_back(int32_t(out.order.size()));
      for (size_t m : lane) {
        out.order.insert(out.order.end(), segs[m].dabs.begin(), segs[m].dabs.end());
        out.segment_first.push_back(1);
        out.segment_first.insert(out.segment_first.end(), segs[m].dabs.size() - 1, 0);
      }
      out.count.push_back(int32_t(out.order.size()) - out.start.back());
    }
  }
  return out;
}
}  // namespace

size_t Schedule::max_lanes() const {
  size_t m = 0;
  for (const auto& l : launches) m = std::max(m, size_t(l.lanes));
  return m;
}

Schedule schedule_dabs(const PreparedBatch& b, int seg_len, int max_lanes) {
  seg_len = std::max(seg_len, 1);
  max_lanes = std::max(max_lanes, 1);
  std::vector<Segment> segs = build_segments(b, seg_len);
  const int max_level = assign_levels(segs);
  return pack_launches(segs, max_level, max_lanes);
}

}  // namespace plb
