#include "learning/protocols/confirm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/progress.h"
#include "core/seed_streams.h"
#include "learning/baseline.h"
#include "learning/protocols/chains.h"

namespace protocols {
namespace {

// one confirmation chain: its first kick is `action`, then the greedy policy
struct ConfirmChain {
  int action = 0;
  std::uint64_t seed = 0;  // ConfirmChainSeed: the start, then the kicks
  double x = 0, y = 0;     // the ball now
  bool done = false;
  double discounted_return = 0;
};

bool Contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// rounds of candidates per block at most (a block whose Q-values all tie could take 362 / top)
constexpr int kMaxRounds = 8;

// up to `top` actions of `block` in greedy order, not in `skip`, with Q at least `at_least`
std::vector<int> Candidates(const learning::QTable& table, int block, int top, const std::vector<int>& skip,
                            double at_least) {
  std::vector<int> excluded = skip, picked;
  while (static_cast<int>(picked.size()) < top && static_cast<int>(excluded.size()) < table.NumActions()) {
    const int a = table.GreedyActionExcept(block, excluded);
    if (table.Value(block, a) < at_least) break;
    picked.push_back(a);
    excluded.push_back(a);
  }
  return picked;
}

// kicks every chain to its end (a goal, a failure or the learner's kick limit), one kick of every
// live chain per round, over the workers
void RunConfirmChains(KickMdp& mdp, const learning::QLearner& learner, std::vector<ConfirmChain>& chains,
                      int jobs, ConfirmSummary& summary) {
  const learning::QLearnerConfig& config = learner.Config();
  const AimFn greedy = GreedyAim(learner.Grid(), learner.Table(), learner.Actions());
  double discount = 1.0;  // gamma^k
  for (int k = 0; k < config.max_kicks_per_episode; ++k, discount *= config.gamma) {
    std::vector<ConfirmChain*> live;
    std::vector<MdpKick> kicks;
    for (ConfirmChain& c : chains) {
      if (c.done) continue;
      live.push_back(&c);
      const double angle = k == 0 ? learner.Actions().Angle(c.action, c.x, c.y) : greedy(c.x, c.y);
      kicks.push_back({c.x, c.y, angle, ChainKickSeed(c.seed, 0, k)});
    }
    if (live.empty()) return;
    const auto transitions = mdp.Transitions(kicks, jobs);
    summary.kicks += static_cast<std::int64_t>(kicks.size());
    for (std::size_t i = 0; i < live.size(); ++i) {
      ConfirmChain& c = *live[i];
      const learning::KickOutcomeLite& t = transitions[i];
      c.x = t.final_x;
      c.y = t.final_y;
      if (t.terminal == learning::KickTerminal::kGoal)
        c.discounted_return = discount * learning::GoalReward(t.ball_y_for_reward, config.reward);
      // like the learner's episodes: a chain whose ball rests off the grid ends unscored
      c.done = t.terminal != learning::KickTerminal::kContinue || learner.Grid().BlockOf(c.x, c.y) < 0;
    }
  }
}

}  // namespace

void ValidateConfirmOptions(const ConfirmOptions& o, int num_actions) {
  if (o.chains < 1 || o.chains > 100000)
    throw core::InputError("confirm: chains per candidate: expected an integer in [1, 100000], got " +
                           std::to_string(o.chains));
  if (o.top < 1 || o.top > num_actions)
    throw core::InputError("confirm: candidates per block: expected an integer in [1, " +
                           std::to_string(num_actions) + "], got " + std::to_string(o.top));
  if (!(o.within_m >= 0 && o.within_m <= 100))
    throw core::InputError("confirm: distance from the goal centre: expected metres in [0, 100] (0: every "
                           "start block), got " + std::to_string(o.within_m));
}

ConfirmSummary ConfirmGreedy(KickMdp& mdp, learning::QLearner& learner, const std::vector<int>& blocks,
                             const ConfirmOptions& o, std::uint64_t seed, int jobs, bool progress_lines) {
  const learning::QTable& table = learner.Table();
  ValidateConfirmOptions(o, table.NumActions());
  const learning::FieldGrid& grid = learner.Grid();
  const double goal_x = learning::BaselineConfig{}.goal_x;
  std::vector<int> near;
  for (int b : blocks)
    if (o.within_m == 0 || learning::DistanceFromGoal(grid, b, goal_x) <= o.within_m) near.push_back(b);
  const std::vector<int> order = learning::FromTheGoalOutward(grid, near, goal_x);
  const core::Progress progress(progress_lines);
  ConfirmSummary summary;
  summary.blocks = static_cast<int>(order.size());
  for (std::size_t bi = 0; bi < order.size(); ++bi) {
    const int b = order[bi];
    const int before = table.GreedyAction(b);
    std::vector<int> confirmed;
    int rounds = 0;
    std::vector<int> candidates = Candidates(table, b, o.top, {}, -INFINITY);
    if (learner.Actions().HasGapKick() && !Contains(candidates, learning::kGapAction))
      candidates.push_back(learning::kGapAction);
    while (!candidates.empty()) {
      std::vector<ConfirmChain> chains;
      for (int a : candidates) {
        for (int i = 0; i < o.chains; ++i) {
          ConfirmChain c;
          c.action = a;
          c.seed = core::ConfirmChainSeed(seed, b, a, i);
          core::Rng rng(c.seed);
          const Eigen::Vector2d start = mdp.StartIn(b, rng);
          c.x = start.x(), c.y = start.y();
          chains.push_back(c);
        }
      }
      RunConfirmChains(mdp, learner, chains, jobs, summary);
      summary.chains += static_cast<std::int64_t>(chains.size());
      for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
        double sum = 0;  // in chain order: the same sum for any job count
        for (int i = 0; i < o.chains; ++i) sum += chains[ci * o.chains + i].discounted_return;
        learner.SetEstimate(b, candidates[ci], sum / o.chains, static_cast<std::uint32_t>(o.chains));
        confirmed.push_back(candidates[ci]);
      }
      // an action never confirmed may still read as high as the best confirmed mean (a tie goes
      // by the action's place, not its visits): confirm those too, for at most kMaxRounds rounds
      double best_confirmed = -INFINITY;
      for (int a : confirmed) best_confirmed = std::max(best_confirmed, table.Value(b, a));
      const bool settled = Contains(confirmed, table.GreedyAction(b));
      candidates.clear();
      if (!settled && ++rounds < kMaxRounds)
        candidates = Candidates(table, b, o.top, confirmed, best_confirmed);
    }
    if (!Contains(confirmed, table.GreedyAction(b))) ++summary.unsettled;
    if (table.GreedyAction(b) != before) ++summary.changed;
    char line[200];
    std::snprintf(line, sizeof line, "confirm: block %zu/%zu (%.2f, %.2f): %zu actions, greedy %d -> %d",
                  bi + 1, order.size(), grid.Centre(b).x(), grid.Centre(b).y(), confirmed.size(), before,
                  table.GreedyAction(b));
    progress.Report(line, static_cast<double>(bi + 1), static_cast<double>(order.size()));
  }
  return summary;
}

}  // namespace protocols
