#include "learning/protocols/angle_bound.h"

#include <cmath>
#include <cstdlib>

#include "learning/kick_actions.h"
#include "core/seed_streams.h"

namespace protocols {

std::vector<int> BoundCandidates(const learning::FieldGrid& grid, int block, int stride,
                                 double half_width_m) {
  const Eigen::Vector2d c = grid.Centre(block);
  const double goal_x = grid.Length() / 2;
  std::vector<int> actions;
  for (int a = learning::kStraightAction % stride; a < learning::kNumActions; a += stride) {
    const double angle = learning::AngleOfAction(a);
    if (std::cos(angle) <= 1e-9) continue;  // parallel to the goal line
    const double y_at_line = c.y() + (goal_x - c.x()) * std::tan(angle);
    if (std::abs(y_at_line) <= half_width_m) actions.push_back(a);
  }
  return actions;
}

AngleBound BestFixedAngle(KickMdp& mdp, const learning::FieldGrid& grid, int block, int kicks,
                          int stride, std::uint64_t seed, int jobs) {
  // the mouth (2.1 m wide) plus 1 m beyond each post: the goalie's dive covers up to ~1 m
  const std::vector<int> actions = BoundCandidates(grid, block, stride, 1.05 + 1.0);
  // `kicks` single kicks of each action in `of`, the k-th of round `round` seeded by (round, a, k)
  auto goals_of = [&](const std::vector<int>& of, std::uint64_t round) {
    std::vector<MdpKick> batch;
    for (int a : of)
      for (int k = 0; k < kicks; ++k) {
        core::Rng rng(core::GridSeed(seed, round, static_cast<std::uint64_t>(a), k));
        const auto ball = grid.UniformPointIn(block, rng);
        batch.push_back({ball.x(), ball.y(), learning::AngleOfAction(a), rng.NextU64()});
      }
    const auto transitions = mdp.Transitions(batch, jobs);
    std::vector<int> goals(of.size(), 0);
    for (std::size_t i = 0; i < transitions.size(); ++i)
      if (transitions[i].terminal == learning::KickTerminal::kGoal) ++goals[i / kicks];
    return goals;
  };
  const std::vector<int> goals = goals_of(actions, 0);
  AngleBound bound;
  bound.angles = static_cast<int>(actions.size());
  bound.kicks_total = bound.angles * kicks;
  int best_goals = -1, best_action = learning::kStraightAction;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const int a = actions[i];
    const bool nearer_zero = std::abs(a - learning::kStraightAction) <
                             std::abs(best_action - learning::kStraightAction);
    if (goals[i] > best_goals || (goals[i] == best_goals && nearer_zero))
      best_goals = goals[i], best_action = a;
  }
  if (best_goals < 0) return bound;  // no candidate angle reaches the goal line
  bound.best_rate = 100.0 * best_goals / kicks;
  bound.best_angle_rad = learning::AngleOfAction(best_action);
  bound.fresh_rate = 100.0 * goals_of({best_action}, 1)[0] / kicks;
  bound.kicks_total += kicks;
  return bound;
}

}  // namespace protocols
