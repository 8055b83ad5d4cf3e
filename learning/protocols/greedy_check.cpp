#include "learning/protocols/greedy_check.h"

#include "learning/kick_actions.h"
#include "core/seed_streams.h"

namespace protocols {

std::vector<GreedyCheck> CheckGreedy(KickMdp& mdp, const learning::QTable& table,
                                     const learning::KickActions& actions, const std::vector<int>& blocks,
                                     int kicks, std::uint64_t seed, int jobs) {
  std::vector<MdpKick> batch;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const int action = table.GreedyAction(blocks[i]);
    for (int k = 0; k < kicks; ++k) {
      core::Rng rng = core::GreedyCheckRng(seed, i, k);
      const auto ball = mdp.StartIn(blocks[i], rng);
      const double angle = actions.Angle(action, ball.x(), ball.y());
      batch.push_back({ball.x(), ball.y(), angle, rng.NextU64()});
    }
  }
  const auto transitions = mdp.Transitions(batch, jobs);
  std::vector<GreedyCheck> checks;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    int goals = 0;
    for (int k = 0; k < kicks; ++k)
      goals += transitions[i * kicks + k].terminal == learning::KickTerminal::kGoal ? 1 : 0;
    const auto c = mdp.Grid().Centre(blocks[i]);
    checks.push_back({blocks[i], c.x(), c.y(), kicks, kicks ? 100.0 * goals / kicks : 0.0});
  }
  return checks;
}

nlohmann::json GreedyChecksJson(const std::vector<GreedyCheck>& checks) {
  nlohmann::json out = nlohmann::json::array();
  for (const GreedyCheck& c : checks)
    out.push_back({{"block", c.block}, {"x", c.x}, {"y", c.y}, {"kicks", c.kicks},
                   {"success_rate", c.success_rate}});
  return out;
}

}  // namespace protocols
