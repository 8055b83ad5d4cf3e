#include "learning/protocols/kick_mdp.h"

#include <utility>

namespace protocols {

learning::KickOutcomeLite ToTransition(const sim::KickOutcome& o) {
  learning::KickOutcomeLite lite;
  lite.final_x = o.ball_final.x();
  lite.final_y = o.ball_final.y();
  lite.ball_y_for_reward = o.ball_final.y();
  const bool clean = !o.fell && !o.goalie_touched;
  if (o.terminal == sim::KickTerminal::kGoal && clean) {
    lite.terminal = learning::KickTerminal::kGoal;
  } else if ((o.terminal == sim::KickTerminal::kRest || o.terminal == sim::KickTerminal::kTimeLimit) &&
             clean) {
    lite.terminal = learning::KickTerminal::kContinue;
  } else {
    lite.terminal = learning::KickTerminal::kFail;
  }
  return lite;
}

KickMdp::KickMdp(sim::KickContext& context, Stand stand, learning::FieldGrid grid,
                 learning::RewardSpec reward)
    : context_(context), stand_(std::move(stand)), grid_(grid), reward_(reward) {
  learning::ValidateRewardSpec(reward_);
}

Eigen::Vector2d KickMdp::StartIn(int block, core::Rng& rng) const {
  return grid_.UniformPointIn(block, rng);
}

std::vector<sim::KickOutcome> KickMdp::Run(const std::vector<MdpKick>& kicks, int jobs) {
  std::vector<sim::KickScenario> scenarios;
  scenarios.reserve(kicks.size());
  for (const MdpKick& k : kicks)
    scenarios.push_back(ScenarioFor(stand_, k.ball_x, k.ball_y, k.angle, k.seed));
  return sim::RunKicks(context_, scenarios, jobs);
}

MdpStep KickMdp::StepOf(const MdpKick& kick, sim::KickOutcome outcome) const {
  MdpStep s;
  s.outcome = std::move(outcome);
  s.transition = ToTransition(s.outcome);
  s.block = grid_.BlockOf(kick.ball_x, kick.ball_y);
  const bool goal = s.transition.terminal == learning::KickTerminal::kGoal;
  s.reward = learning::KickReward(goal, s.transition.ball_y_for_reward, reward_);
  // as the Q-learner takes it: a ball at rest off the grid is out of the field, a failure
  if (s.transition.terminal == learning::KickTerminal::kContinue)
    s.next_block = grid_.BlockOf(s.transition.final_x, s.transition.final_y);
  s.terminal = s.next_block < 0;
  return s;
}

MdpStep KickMdp::Step(const MdpKick& kick) { return Step(std::vector<MdpKick>{kick}, 1)[0]; }

std::vector<MdpStep> KickMdp::Step(const std::vector<MdpKick>& kicks, int jobs) {
  std::vector<sim::KickOutcome> outcomes = Run(kicks, jobs);
  std::vector<MdpStep> steps;
  steps.reserve(kicks.size());
  for (std::size_t i = 0; i < kicks.size(); ++i) steps.push_back(StepOf(kicks[i], std::move(outcomes[i])));
  return steps;
}

std::vector<learning::KickOutcomeLite> KickMdp::Transitions(const std::vector<MdpKick>& kicks,
                                                            int jobs) {
  std::vector<learning::KickOutcomeLite> lite;
  lite.reserve(kicks.size());
  for (const sim::KickOutcome& o : Run(kicks, jobs)) lite.push_back(ToTransition(o));
  return lite;
}

}  // namespace protocols
