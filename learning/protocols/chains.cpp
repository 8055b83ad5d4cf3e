#include "learning/protocols/chains.h"

#include <cmath>

#include "core/seed_streams.h"
#include "learning/baseline.h"
#include "learning/kick_actions.h"
#include "sim/goalie.h"
#include "sim/specs.h"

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

learning::GoalieYFn StrikersGoalieY(sim::GoalieMode mode, const sim::GoalieSpec& spec, double line_x) {
  if (mode != sim::GoalieMode::kDiving) return [](double, double) { return 0.0; };
  const double distance = spec.distance_from_line_m;
  return [distance, line_x](double x, double y) {
    return sim::Goalie::PositionFor({x, y}, line_x, distance, nullptr).y();
  };
}

learning::GoalieYFn StrikersGoalieY(sim::KickContext& ctx) {
  return StrikersGoalieY(ctx.Setup().goalie_mode, ctx.Setup().goalie_spec,
                         ctx.GetWorld().Field().HalfLength());
}

learning::KickActions ActionsFor(learning::AimFrame aim, bool gap_action, sim::KickContext& ctx) {
  return learning::KickActions(aim, gap_action ? StrikersGoalieY(ctx) : learning::GoalieYFn{});
}

learning::KickActions ActionsFor(learning::AimFrame aim, bool gap_action, sim::GoalieMode mode) {
  return learning::KickActions(
      aim, gap_action ? StrikersGoalieY(mode, sim::GoalieSpec{}, sim::FieldSpec{}.HalfLength())
                      : learning::GoalieYFn{});
}

AimFn GreedyAim(const learning::FieldGrid& grid, const learning::QTable& table,
                const learning::KickActions& actions) {
  return [&grid, &table, actions](double x, double y) {
    const int b = grid.BlockOf(x, y);
    const int action = b < 0 ? learning::kStraightAction : table.GreedyAction(b);
    return actions.Angle(action, x, y);
  };
}

AimFn GapKickAim(sim::KickContext& ctx) {
  const learning::GoalieYFn goalie_y = StrikersGoalieY(ctx);
  return [goalie_y](double x, double y) { return learning::HandCodedKick(x, y, goalie_y(x, y)).angle; };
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
