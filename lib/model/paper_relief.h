// The paper's relief, which the hold's capacity follows (plb_capacity in cl/model.cl).
#pragma once
#include <vector>

#include "model/paper_texture.h"

namespace plb {

// The paper's relief (the hold of docs/model.md, step 9): the heights smoothed over about two
// grains (a binomial 5 x 5 filter four times, sigma 2 cells, edges clamped), less their mean, over
// their mean; zeros where the mean is zero (or the heights are not width x height). A hold follows
// the paper's rises and hollows at the scale of its grains, not the height of each cell, which on
// its own makes a tone noise. Plain arithmetic, contraction off: the same bits on every machine.
std::vector<float> paper_relief(const Heights& heights, int width, int height);

}  // namespace plb
