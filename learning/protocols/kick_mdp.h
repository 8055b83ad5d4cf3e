#pragma once
// The seed paper's kick MDP (§II.B–F) over the physics: a state is the ball's block on the
// FieldGrid, an action is a kick angle, a step is one simulated kick from the phase-1 stand. This
// is the one place that maps a sim::KickOutcome to an MDP transition (ToTransition); phase 2,
// evaluate, the greedy checks and the Python environment all go through it.
//
//   sim::KickContext context(options);          // the world, built once
//   protocols::KickMdp mdp(context, stand);
//   MdpStep s = mdp.Step({x, y, angle, seed});   // one kick in this process
//   auto steps = mdp.Step(kicks, jobs);          // many, over worker processes
//
// Determinism: a step depends only on its MdpKick (the seed included), never on the steps before
// it or on `jobs`, so batched steps are bit-identical for any job count.
#include <cstdint>
#include <vector>

#include "learning/field_grid.h"
#include "learning/q_learning.h"
#include "learning/reward.h"
#include "learning/protocols/stand.h"
#include "core/rng.h"
#include "sim/kick_context.h"

namespace protocols {

// goal → kGoal with the ball's y; the goalie touched it, it left the field, an own goal, the
// striker fell, or the episode was invalid → kFail; at rest (or time limit) on the field →
// kContinue from where the ball stopped
learning::KickOutcomeLite ToTransition(const sim::KickOutcome& outcome);

struct MdpKick {
  double ball_x = 0, ball_y = 0;  // m, the ball before the kick
  double angle = 0;               // rad, 0 = +x (towards the opponent goal)
  std::uint64_t seed = 0;         // the simulator seed (placement error, noise)
};

struct MdpStep {
  sim::KickOutcome outcome;               // the physics
  learning::KickOutcomeLite transition;  // what the learner sees
  double reward = 0;                      // Eq. 4: a goal earns lambda + phi * |ballY|, else 0
  int block = -1;                         // the ball's block before the kick (-1: off the grid)
  int next_block = -1;                    // after it; -1 when the step is terminal
  bool terminal = true;                   // a goal, a failure, or the ball at rest off the grid
};

class KickMdp {
 public:
  KickMdp(sim::KickContext& context, Stand stand,
          learning::FieldGrid grid = learning::FieldGrid(), learning::RewardSpec reward = {});

  // a uniform random ball position in `block` (the start of an episode), drawn from `rng`
  Eigen::Vector2d StartIn(int block, core::Rng& rng) const;

  MdpStep Step(const MdpKick& kick);
  // worker processes (1 = this process, 0 = all cores); results in kick order
  std::vector<MdpStep> Step(const std::vector<MdpKick>& kicks, int jobs);
  // only the transitions (what phase 2 and the evaluations need)
  std::vector<learning::KickOutcomeLite> Transitions(const std::vector<MdpKick>& kicks, int jobs);

  sim::KickContext& Context() { return context_; }
  const sim::KickContext& Context() const { return context_; }
  const Stand& GetStand() const { return stand_; }
  const learning::FieldGrid& Grid() const { return grid_; }
  const learning::RewardSpec& Reward() const { return reward_; }

 private:
  std::vector<sim::KickOutcome> Run(const std::vector<MdpKick>& kicks, int jobs);
  MdpStep StepOf(const MdpKick& kick, sim::KickOutcome outcome) const;

  sim::KickContext& context_;
  Stand stand_;
  learning::FieldGrid grid_;
  learning::RewardSpec reward_;
};

}  // namespace protocols
