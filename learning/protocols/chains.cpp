#include "learning/protocols/chains.h"

#include <cmath>

#include "core/seed_streams.h"
#include "learning/baseline.h"
#include "learning/kick_actions.h"
#include "sim/goalie.h"

namespace protocols {

std::uint64_t ChainKickSeed(std::uint64_t seed, int chain, int kick) {
  return core::GridSeed(seed, chain, kick, 7);
}

void RunChains(KickMdp& mdp, std::vector<Chain>& chains, const AimFn& aim, int max_kicks,
               std::uint64_t seed, int jobs, bool record) {
  if (record)
    for (Chain& c : chains) c.path.assign(1, Eigen::Vector2d(c.x, c.y));
  for (int round = 0; round < max_kicks; ++round) {
    std::vector<int> live;
    std::vector<MdpKick> kicks;
    for (int i = 0; i < static_cast<int>(chains.size()); ++i) {
      if (chains[i].done) continue;
      live.push_back(i);
      kicks.push_back({chains[i].x, chains[i].y, aim(chains[i].x, chains[i].y), ChainKickSeed(seed, i, round)});
    }
    if (live.empty()) return;
    const auto transitions = mdp.Transitions(kicks, jobs);
    for (std::size_t k = 0; k < live.size(); ++k) {
      Chain& c = chains[live[k]];
      const learning::KickOutcomeLite& lite = transitions[k];
      ++c.kicks;
      c.x = lite.final_x;
      c.y = lite.final_y;
      if (record) c.path.emplace_back(c.x, c.y);
      if (lite.terminal == learning::KickTerminal::kGoal) c.done = c.scored = true;
      if (lite.terminal == learning::KickTerminal::kFail) c.done = true;
    }
  }
}

int Goals(const std::vector<Chain>& chains) {
  int goals = 0;
  for (const Chain& c : chains) goals += c.scored ? 1 : 0;
  return goals;
}

void ReplayChain(const Stand& stand, double x, double y, const AimFn& aim, int max_kicks,
                 const std::function<std::uint64_t(int)>& seed_of_kick,
                 const std::function<sim::KickOutcome(const sim::KickScenario&)>& kick) {
  for (int k = 0; k < max_kicks; ++k) {
    const learning::KickOutcomeLite lite =
        ToTransition(kick(ScenarioFor(stand, x, y, aim(x, y), seed_of_kick(k))));
    x = lite.final_x;
    y = lite.final_y;
    if (lite.terminal != learning::KickTerminal::kContinue) break;
  }
}

AimFn GreedyAim(const learning::FieldGrid& grid, const learning::QTable& table,
                learning::AimFrame aim) {
  return [&grid, &table, aim](double x, double y) {
    const int b = grid.BlockOf(x, y);
    const int action = b < 0 ? learning::kStraightAction : table.GreedyAction(b);
    return learning::KickAngle(aim, action, x, y);
  };
}

AimFn GapKickAim(sim::KickContext& ctx) {
  return [&ctx](double x, double y) {
    double goalie_y = 0.0;
    if (ctx.Setup().goalie_mode == sim::GoalieMode::kDiving)
      goalie_y = sim::Goalie::PositionFor({x, y}, ctx.GetWorld().Field().HalfLength(),
                                          ctx.Setup().goalie_spec.distance_from_line_m, nullptr)
                     .y();
    return learning::HandCodedKick(x, y, goalie_y).angle;
  };
}

AimFn HandCodedChainAim(sim::KickContext& ctx, double shot_range_m) {
  const AimFn gap = GapKickAim(ctx);
  return [gap, shot_range_m](double x, double y) {
    const learning::BaselineConfig goal;
    const double dx = goal.goal_x - x;
    // a ball on or behind the goal line (only at the field's edge) is kicked straight
    if (dx <= 0.0) return 0.0;
    if (std::hypot(dx, y) > shot_range_m) return std::atan2(-y, dx);
    return gap(x, y);
  };
}

}  // namespace protocols
