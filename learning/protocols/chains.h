#pragma once
// Kick chains (seed paper §II: the robot kicks until a goal or a fail): many chains at once, one
// kick of every live chain per round, so a round's kicks run over the worker processes. The aims
// the evaluations compare: the learned greedy policy, the paper's hand-coded kick beside the
// goalie, and the hand-coded chain that walks the ball to the goal first.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "learning/field_grid.h"
#include "learning/kick_actions.h"
#include "learning/protocols/kick_mdp.h"
#include "learning/protocols/stand.h"
#include "learning/q_table.h"
#include "sim/goalie.h"

namespace protocols {

// the kick angle for a ball at (x, y)
using AimFn = std::function<double(double x, double y)>;

struct Chain {
  double x = 0, y = 0;  // m, the ball now
  int kicks = 0;
  bool done = false, scored = false;
  // with RunChains(record): the start, then where each kick left the ball
  std::vector<Eigen::Vector2d> path;
};

// a chain not yet kicked, with the ball at `ball`
inline Chain ChainFrom(const Eigen::Vector2d& ball) {
  Chain c;
  c.x = ball.x(), c.y = ball.y();
  return c;
}

// the seed of kick `kick` of chain `chain` in a RunChains with `seed`
std::uint64_t ChainKickSeed(std::uint64_t seed, int chain, int kick);

// up to max_kicks kicks per chain; a chain ends on a goal, a failure, or its last kick
void RunChains(KickMdp& mdp, std::vector<Chain>& chains, const AimFn& aim, int max_kicks,
               std::uint64_t seed, int jobs, bool record = false);
int Goals(const std::vector<Chain>& chains);

// one chain kicked through `kick` (e.g. a recording monitor::KickLog), each kick from where the
// last one left the ball, until a goal, a failure or max_kicks
void ReplayChain(const Stand& stand, double x, double y, const AimFn& aim, int max_kicks,
                 const std::function<std::uint64_t(int kick)>& seed_of_kick,
                 const std::function<sim::KickOutcome(const sim::KickScenario&)>& kick);

// where the striker takes the goalie's y to be for a ball at (x, y): its positioning point for the
// ball when it dives (sim::Goalie::PositionFor, goal line at line_x), else the goal centre's 0
learning::GoalieYFn StrikersGoalieY(sim::GoalieMode mode, const sim::GoalieSpec& spec, double line_x);
learning::GoalieYFn StrikersGoalieY(sim::KickContext& context);
// the actions of a table learned in `aim`, with the gap kick beside context's goalie if gap_action;
// without a context, beside a goalie of `mode` at the default spec on sim's field
learning::KickActions ActionsFor(learning::AimFrame aim, bool gap_action, sim::KickContext& context);
learning::KickActions ActionsFor(learning::AimFrame aim, bool gap_action, sim::GoalieMode mode);

// the greedy action of `table` in the block of (x, y) on `grid`, its angle per `actions`; off the
// grid the straight action
AimFn GreedyAim(const learning::FieldGrid& grid, const learning::QTable& table,
                const learning::KickActions& actions);
// the seed paper's hand-coded kick: the middle of the larger gap beside StrikersGoalieY
AimFn GapKickAim(sim::KickContext& context);
// the hand-coded chain: at the goal centre while the ball is farther than shot_range_m from it,
// then the gap kick
AimFn HandCodedChainAim(sim::KickContext& context, double shot_range_m);

}  // namespace protocols
