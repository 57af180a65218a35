// Splits prepared dabs into lanes for one kernel launch: dabs whose grown boxes overlap
// (directly or through other dabs) share a lane and keep their batch order; different lanes
// share no cell and run concurrently, one work-group each.
#pragma once
#include <cstdint>
#include <vector>

#include "dab.h"

namespace plb {

struct Lanes {
  std::vector<int32_t> order;  // dab indices, lane after lane, batch order inside a lane
  std::vector<int32_t> start, count;
  size_t lanes() const { return start.size(); }
};

// Returns the lanes of dabs [0, batch.count): independent clusters packed into at most
// max_lanes lanes, balanced by footprint area. Dabs that touch no cell are left out.
Lanes schedule_lanes(const PreparedBatch& batch, int max_lanes);

}  // namespace plb
