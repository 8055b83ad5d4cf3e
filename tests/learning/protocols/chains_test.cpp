// ReplayChain, with made-up kicks instead of physics: each kick starts where the last one left the
// ball, with its aim and seed, and the chain ends on a goal, a failure or its last kick.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "learning/baseline.h"
#include "learning/field_grid.h"
#include "learning/protocols/chains.h"
#include "sim/goalie.h"
#include "sim/specs.h"

namespace {

struct FakeKicks {
  std::vector<sim::KickScenario> kicked;
  sim::KickTerminal last_terminal = sim::KickTerminal::kRest;
  int goal_at = -1;  // the kick that scores, or none
  sim::KickOutcome operator()(const sim::KickScenario& s) {
    kicked.push_back(s);
    sim::KickOutcome out;
    out.ball_final = {s.ball.x() + 2, s.ball.y() - 1, 0.04};
    out.terminal = static_cast<int>(kicked.size()) - 1 == goal_at ? sim::KickTerminal::kGoal : last_terminal;
    return out;
  }
};

void Replay(FakeKicks& fake, int max_kicks) {
  protocols::Stand stand;
  stand.radius_m = 0.19;
  protocols::ReplayChain(stand, 1, 2, [](double x, double y) { return x + 10 * y; }, max_kicks,
                         [](int kick) { return static_cast<std::uint64_t>(100 + kick); },
                         [&](const sim::KickScenario& s) { return fake(s); });
}

// learning keeps its own copy of the goal line (it does not link sim); the hand-coded chain aims at
// it while sim scores at the field's half-length, so the two must agree
TEST(HandCodedChain, AimsAtTheGoalLineSimScoresOn) {
  EXPECT_EQ(learning::BaselineConfig{}.goal_x, sim::FieldSpec{}.HalfLength());
  EXPECT_EQ(learning::FieldGrid{}.Length(), sim::FieldSpec{}.length_m);
}

// the striker's goalie: the diving goalie's positioning point, the standing goalie's goal centre;
// a table whose greedy action is the gap kick then aims as the hand-coded kick does
TEST(GreedyAim, TheGapActionAimsAsTheHandCodedKick) {
  const sim::GoalieSpec spec;
  const learning::GoalieYFn diving = protocols::StrikersGoalieY(sim::GoalieMode::kDiving, spec, 15.0);
  const learning::GoalieYFn standing = protocols::StrikersGoalieY(sim::GoalieMode::kStanding, spec, 15.0);
  EXPECT_EQ(diving(12.0, 2.0), sim::Goalie::PositionFor({12.0, 2.0}, 15.0, spec.distance_from_line_m, nullptr).y());
  EXPECT_GT(diving(12.0, 2.0), 0.0);
  EXPECT_EQ(standing(12.0, 2.0), 0.0);
  const learning::FieldGrid grid;
  learning::QTable table(grid.NumStates(), learning::kNumActions + 1, 0.0);
  const int block = grid.BlockOf(12.1, 1.9);
  table.SetValue(block, learning::kGapAction, 1.0);
  const protocols::AimFn aim =
      protocols::GreedyAim(grid, table, learning::KickActions(learning::AimFrame::kGoal, diving));
  for (const auto& [x, y] : {std::pair{12.1, 1.9}, std::pair{12.4, 1.4}})
    EXPECT_EQ(aim(x, y), learning::HandCodedKick(x, y, diving(x, y)).angle);
  // another block of the same table: its greedy straight kick, at the goal centre in the goal frame
  EXPECT_DOUBLE_EQ(aim(8.0, 1.0), std::atan2(-1.0, 7.0));
}

TEST(ReplayChain, EachKickStartsWhereTheLastLeftTheBall) {
  FakeKicks fake;
  Replay(fake, 3);
  ASSERT_EQ(fake.kicked.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const sim::KickScenario& s = fake.kicked[k];
    EXPECT_DOUBLE_EQ(s.ball.x(), 1 + 2 * k);
    EXPECT_DOUBLE_EQ(s.ball.y(), 2 - k);
    EXPECT_DOUBLE_EQ(s.kick_angle_rad, s.ball.x() + 10 * s.ball.y());
    EXPECT_EQ(s.seed, 100u + k);
    EXPECT_DOUBLE_EQ(s.radius_m, 0.19);
  }
}

TEST(ReplayChain, EndsOnAGoalOrAFailure) {
  FakeKicks goal;
  goal.goal_at = 1;
  Replay(goal, 5);
  EXPECT_EQ(goal.kicked.size(), 2u);
  FakeKicks out;
  out.last_terminal = sim::KickTerminal::kOut;
  Replay(out, 5);
  EXPECT_EQ(out.kicked.size(), 1u);
}

}  // namespace
