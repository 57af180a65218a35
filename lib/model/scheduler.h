// Orders prepared dabs for the device: dabs that share a cell of their grown boxes keep their
// batch order; dabs that do not may run concurrently.
//
// The batch is cut into segments of consecutive dabs. A segment runs in order inside one
// work-group (a lane). Segment B depends on an earlier segment A when their boxes meet; its level
// is one more than the highest level it depends on. Segments of one level never meet, so one
// kernel launch runs a whole level, and the launches run level after level. A stroke on one spot
// is a chain of levels; many strokes side by side form a wavefront whose width is the
// concurrency.
#pragma once
#include <cstdint>
#include <vector>

#include "model/dab.h"

namespace plb {

struct Schedule {
  std::vector<int32_t> order;         // dab indices, lane after lane, batch order in a lane
  std::vector<int32_t> start, count;  // per lane: its range in order
  std::vector<int32_t> segment_first;  // per order entry: 1 where a segment starts
  struct Launch {
    int32_t first_lane, lanes;
  };
  std::vector<Launch> launches;       // in order; each covers whole lanes
  size_t max_lanes() const;
};

// Returns the schedule of dabs [0, batch.count); dabs that touch no cell are left out.
// segment: dabs per segment; max_lanes: lanes per launch at most (independent segments of a
// level are packed together beyond that, balanced by area).
Schedule schedule_dabs(const PreparedBatch& batch, int segment, int max_lanes);

}  // namespace plb
