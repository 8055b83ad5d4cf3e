#include "learning/protocols/kick_mdp.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "learning/reward.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

sim::KickOutcome Outcome(sim::KickTerminal terminal, double x, double y) {
  sim::KickOutcome o;
  o.terminal = terminal;
  o.ball_final = {x, y, 0.11};
  return o;
}

TEST(KickMdpTest, ToTransitionMapsEverySimOutcome) {
  using LT = learning::KickTerminal;
  EXPECT_EQ(ToTransition(Outcome(sim::KickTerminal::kGoal, 15.2, 0.4)).terminal, LT::kGoal);
  EXPECT_EQ(ToTransition(Outcome(sim::KickTerminal::kGoal, 15.2, 0.4)).ball_y_for_reward, 0.4);
  EXPECT_EQ(ToTransition(Outcome(sim::KickTerminal::kRest, 3, 1)).terminal, LT::kContinue);
  EXPECT_EQ(ToTransition(Outcome(sim::KickTerminal::kTimeLimit, 3, 1)).terminal, LT::kContinue);
  EXPECT_EQ(ToTransition(Outcome(sim::KickTerminal::kRest, 3, 1)).final_x, 3);
  sim::KickOutcome touched = Outcome(sim::KickTerminal::kGoal, 15.2, 0);
  touched.goalie_touched = true;
  EXPECT_EQ(ToTransition(touched).terminal, LT::kFail);
  sim::KickOutcome fell = Outcome(sim::KickTerminal::kRest, 3, 1);
  fell.fell = true;
  EXPECT_EQ(ToTransition(fell).terminal, LT::kFail);
  for (auto t : {sim::KickTerminal::kOut, sim::KickTerminal::kOwnGoal, sim::KickTerminal::kGoalie,
                 sim::KickTerminal::kInvalid})
    EXPECT_EQ(ToTransition(Outcome(t, 3, 1)).terminal, LT::kFail);
}

TEST(KickMdpTest, BatchedStepsAreBitIdenticalForAnyJobCountAndMatchSingleSteps) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  const std::vector<MdpKick> kicks = {{12, 0, 0.0, 1}, {11, 2, -0.1, 2}, {0, 0, 0.3, 3}};
  const auto one = mdp.Step(kicks, 1);
  const auto two = mdp.Step(kicks, 2);
  ASSERT_EQ(one.size(), kicks.size());
  ASSERT_EQ(two.size(), kicks.size());
  for (std::size_t i = 0; i < kicks.size(); ++i) {
    EXPECT_EQ(sim::EncodeOutcome(one[i].outcome), sim::EncodeOutcome(two[i].outcome)) << i;
    EXPECT_EQ(sim::EncodeOutcome(one[i].outcome), sim::EncodeOutcome(mdp.Step(kicks[i]).outcome)) << i;
    EXPECT_EQ(one[i].block, mdp.Grid().BlockOf(kicks[i].ball_x, kicks[i].ball_y));
    const bool goal = one[i].transition.terminal == learning::KickTerminal::kGoal;
    EXPECT_EQ(one[i].reward, learning::KickReward(goal, one[i].transition.ball_y_for_reward));
    EXPECT_EQ(one[i].terminal, one[i].next_block < 0);
    if (!one[i].terminal) {
      EXPECT_EQ(one[i].next_block,
                mdp.Grid().BlockOf(one[i].transition.final_x, one[i].transition.final_y));
    }
  }
  const auto lite = mdp.Transitions(kicks, 2);
  for (std::size_t i = 0; i < kicks.size(); ++i) {
    EXPECT_EQ(lite[i].terminal, one[i].transition.terminal);
    EXPECT_EQ(lite[i].final_x, one[i].transition.final_x);
  }
}

TEST(KickMdpTest, StartsAreInsideTheBlock) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  core::Rng rng(5);
  const int block = mdp.Grid().BlockOf(12, 0);
  for (int i = 0; i < 20; ++i) {
    const auto p = mdp.StartIn(block, rng);
    EXPECT_EQ(mdp.Grid().BlockOf(p.x(), p.y()), block);
  }
}

TEST(KickMdpTest, RejectsANonFiniteReward) {
  learning::RewardSpec bad;
  bad.lambda = std::numeric_limits<double>::infinity();
  EXPECT_THROW(KickMdp(testing::CachedContext(), Stand{}, learning::FieldGrid(), bad), core::InputError);
}

}  // namespace
}  // namespace protocols
