#include "tools/policy_eval.h"

#include "learning/field_grid.h"
#include "learning/kick_actions.h"
#include "learning/rng.h"

namespace tools {

nlohmann::json EvaluateGreedy(sim::KickContext& ctx, const learning::QTable& table, const Stand& stand,
                              const std::vector<int>& blocks, int kicks, std::uint64_t seed,
                              int jobs) {
  const learning::FieldGrid grid;
  std::vector<sim::KickScenario> scenarios;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const double angle = learning::AngleOfAction(table.GreedyAction(blocks[i]));
    for (int k = 0; k < kicks; ++k) {
      learning::Rng rng = learning::Rng::ForStream(seed ^ 0x5eedULL, i * 100000 + k);
      const auto ball = grid.UniformPointIn(blocks[i], rng);
      scenarios.push_back(ScenarioFor(stand, ball.x(), ball.y(), angle, rng.NextU64()));
    }
  }
  const auto outcomes = sim::RunKicks(ctx, scenarios, jobs);
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    int goals = 0;
    for (int k = 0; k < kicks; ++k)
      goals += ToLite(outcomes[i * kicks + k]).terminal == learning::KickTerminal::kGoal ? 1 : 0;
    const auto c = grid.Centre(blocks[i]);
    out.push_back({{"block", blocks[i]}, {"x", c.x()}, {"y", c.y()}, {"kicks", kicks},
                   {"success_rate", kicks ? 100.0 * goals / kicks : 0.0}});
  }
  return out;
}

}  // namespace tools
