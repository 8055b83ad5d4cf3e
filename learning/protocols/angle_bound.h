#pragma once
// The best any single fixed kick angle does from a block: the ceiling on a tabular policy's first
// kick there, since the MDP gives a block one angle for every ball position inside it. evaluate
// --angle-bound reports it beside the learned rate, so a shortfall can be told apart as learning
// (learned below the ceiling) or physics (the ceiling itself is low).
#include <cstdint>
#include <vector>

#include "learning/field_grid.h"
#include "learning/protocols/kick_mdp.h"

namespace protocols {

struct AngleBound {
  double best_rate = 0;      // percent of single kicks that scored with the best angle
  double best_angle_rad = 0;
  // the best angle again over as many fresh kicks: the best of many noisy rates is biased up, this
  // one is not (and, being one angle's rate, is at most the true ceiling)
  double fresh_rate = 0;
  int angles = 0;            // candidate angles kicked
  int kicks_total = 0;       // including the fresh kicks
};

// candidates: every `stride`-th action whose ray from the block centre meets the goal line
// (x = half_length) within `half_width_m` of the goal's centre; `kicks` single kicks each from
// uniform ball positions in the block, seeded per (angle, kick); ties keep the angle nearer 0; then
// `kicks` fresh kicks with the best angle
std::vector<int> BoundCandidates(const learning::FieldGrid& grid, int block, int stride,
                                 double half_width_m);
// `block` of `grid` (Table III's blocks are the paper's grid, whatever the policy's)
AngleBound BestFixedAngle(KickMdp& mdp, const learning::FieldGrid& grid, int block, int kicks,
                          int stride, std::uint64_t seed, int jobs);

}  // namespace protocols
