#pragma once
// `kicklab render policy`'s picture: a phase-2 policy's blocks, in plain numbers (render knows no
// learner), drawn as RenderPolicyMap with its title and value label.
#include <string>
#include <vector>

#include "render/image.h"
#include "sim/specs.h"

namespace render {

// one block of the policy's grid
struct PolicyBlock {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m
  bool visited = false;  // the learner acted in it: an arrow
  bool start = false;    // a start block of the training: drawn even if never visited
  double greedy_angle_rad = 0, max_q = 0;  // of a visited block
};

struct PolicyChart {
  Image image;
  int drawn_blocks = 0;   // visited or start
  int learned_blocks = 0; // visited
};

// the visited and start blocks, a visited block's value max_q / q_max (the largest reward) clamped
// to [0, 1]; titled with `goalie`, and with `learned_vs` too when the policy was learned against
// another goalie
PolicyChart RenderPolicyChart(const std::vector<PolicyBlock>& blocks, double q_max,
                              const std::string& goalie, const std::string& learned_vs,
                              const sim::FieldSpec& field, int w, int h);

}  // namespace render
