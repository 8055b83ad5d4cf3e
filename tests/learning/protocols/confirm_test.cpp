#include "learning/protocols/confirm.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/kick_actions.h"
#include "learning/protocols/chains.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

constexpr int kAway = 0;        // -90 degrees: along the goal line's side, never into the goal
constexpr int kOtherAway = 360;  // +90 degrees

// a learner that has kicked nothing, with a block 2 m before an empty goal
struct Untrained {
  learning::FieldGrid grid;
  int block = grid.BlockOf(13.0, 0.0);
  learning::QLearner learner{learning::QLearnerConfig{}, grid, {block}, 7};
};

TEST(ConfirmTest, LuckyValuesAreConfirmedAwayUntilTheGreedyActionIsAConfirmedOne) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Untrained u;
  learning::QLearner& l = u.learner;
  // two actions that never score read as the best, as after a lucky sample
  l.SetEstimate(u.block, kAway, 200.0, 1);
  l.SetEstimate(u.block, kOtherAway, 150.0, 1);
  ConfirmOptions o;
  o.chains = 3;
  o.top = 1;
  const ConfirmSummary s = ConfirmGreedy(mdp, l, {u.block}, o, 1, 1);
  const learning::QTable& t = l.Table();
  // round 1 confirms the first, round 2 the second (it still read above 0), round 3 the straight
  // kick (the first of the untried actions tied at 0 with the confirmed ones), which scores
  EXPECT_EQ(t.Value(u.block, kAway), 0.0);
  EXPECT_EQ(t.Value(u.block, kOtherAway), 0.0);
  EXPECT_EQ(t.Visits(u.block, kAway), 1u + 3u);
  EXPECT_EQ(t.Visits(u.block, kOtherAway), 1u + 3u);
  EXPECT_EQ(t.GreedyAction(u.block), learning::kStraightAction);
  EXPECT_EQ(t.Visits(u.block, learning::kStraightAction), 3u);
  EXPECT_GT(t.Value(u.block, learning::kStraightAction), 0.0);
  EXPECT_LE(t.Value(u.block, learning::kStraightAction), 110.5);
  EXPECT_EQ(s.chains, 9);
  EXPECT_GE(s.kicks, 9);
  EXPECT_EQ(s.changed, 1);
  EXPECT_EQ(s.unsettled, 0);
  // the learner's episodes are untouched: the estimates are a stage of their own
  EXPECT_EQ(l.Kicks(), 0);
}

TEST(ConfirmTest, TheSameTableForAnyJobCountAndTheGapKickIsACandidate) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  learning::QLearnerConfig config;
  config.gap_action = true;
  config.aim = learning::AimFrame::kGoal;
  const learning::FieldGrid grid;
  const int block = grid.BlockOf(12.0, 2.0);
  ConfirmOptions o;
  o.chains = 4;
  o.top = 2;
  std::vector<std::vector<double>> tables;
  for (int jobs : {1, 2}) {
    learning::QLearner l(config, grid, {block}, 7, StrikersGoalieY(mdp.Context()));
    ConfirmGreedy(mdp, l, {block}, o, 1, jobs);
    EXPECT_EQ(l.Table().Visits(block, learning::kGapAction), 4u);
    tables.push_back(l.Table().Values());
  }
  EXPECT_EQ(tables[0], tables[1]);
}

TEST(ConfirmTest, BadOptionsAreRefusedNamingThem) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Untrained u;
  ConfirmOptions o;
  o.chains = 0;
  try {
    ConfirmGreedy(mdp, u.learner, {u.block}, o, 1, 1);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("confirm: chains per candidate: expected an integer in [1, 100000], got 0"),
              std::string::npos) << e.what();
  }
  o.chains = 1;
  o.top = learning::kNumActions + 1;  // no gap kick: 361 actions
  EXPECT_THROW(ConfirmGreedy(mdp, u.learner, {u.block}, o, 1, 1), core::InputError);
  EXPECT_THROW(u.learner.SetEstimate(u.block, 0, NAN, 1), core::InputError);
  EXPECT_THROW(u.learner.SetEstimate(u.block, learning::kNumActions, 1.0, 1), core::InputError);
  o.top = 1;
  o.within_m = NAN;
  EXPECT_THROW(ConfirmGreedy(mdp, u.learner, {u.block}, o, 1, 1), core::InputError);
}

TEST(ConfirmTest, OnlyTheBlocksWithinTheDistanceAreConfirmed) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  const learning::FieldGrid grid;
  const int near = grid.BlockOf(13.0, 0.0), far = grid.BlockOf(10.0, 0.0);
  learning::QLearner l(learning::QLearnerConfig{}, grid, {near, far}, 7);
  ConfirmOptions o;
  o.chains = 1;
  o.top = 1;
  o.within_m = 3.0;  // (13.25, 0.33) is 1.8 m from the goal centre, (10.25, 0.33) 4.8 m
  const ConfirmSummary s = ConfirmGreedy(mdp, l, {far, near}, o, 1, 1);
  EXPECT_EQ(s.blocks, 1);
  EXPECT_EQ(l.Table().StateVisits(far), 0u);
  EXPECT_GE(l.Table().StateVisits(near), 1u);
}

}  // namespace
}  // namespace protocols
