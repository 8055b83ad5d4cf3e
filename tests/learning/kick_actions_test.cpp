#include "learning/kick_actions.h"

#include <cmath>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "core/error.h"

namespace learning {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(KickActionsTest, AngleOfAction) {
  EXPECT_EQ(kNumActions, 361);
  EXPECT_EQ(kStraightAction, 180);
  EXPECT_DOUBLE_EQ(AngleOfAction(0), -kPi / 2);
  EXPECT_DOUBLE_EQ(AngleOfAction(kNumActions - 1), kPi / 2);
  EXPECT_EQ(AngleOfAction(kStraightAction), 0.0);
  EXPECT_DOUBLE_EQ(AngleOfAction(kStraightAction + 1) - AngleOfAction(kStraightAction), kActionStep);
  EXPECT_DOUBLE_EQ(kActionStep * (kNumActions - 1), kPi);
  // symmetric about angle 0
  for (int k = 0; k <= kStraightAction; ++k) {
    EXPECT_EQ(AngleOfAction(kStraightAction + k), -AngleOfAction(kStraightAction - k));
  }
  EXPECT_THROW(AngleOfAction(-1), std::out_of_range);
  EXPECT_THROW(AngleOfAction(kNumActions), std::out_of_range);
}

TEST(KickActionsTest, ActionOfAngleRoundTripAndNearest) {
  for (int a = 0; a < kNumActions; ++a) EXPECT_EQ(ActionOfAngle(AngleOfAction(a)), a);
  const double step = kActionStep;
  EXPECT_EQ(ActionOfAngle(0.4 * step), kStraightAction);
  EXPECT_EQ(ActionOfAngle(0.6 * step), kStraightAction + 1);
  EXPECT_EQ(ActionOfAngle(-0.6 * step), kStraightAction - 1);
  EXPECT_EQ(ActionOfAngle(kPi / 4), kStraightAction + (kNumActions - 1) / 4);
  EXPECT_EQ(ActionOfAngle(2.0), kNumActions - 1);
  EXPECT_EQ(ActionOfAngle(-2.0), 0);
  EXPECT_THROW(ActionOfAngle(std::nan("")), std::invalid_argument);
}

TEST(KickActionsTest, GoalFrameMeasuresFromTheBearingOfTheGoalCentre) {
  for (int a : {0, 17, kStraightAction, kNumActions - 1})
    EXPECT_EQ(KickAngle(AimFrame::kField, a, 3.0, -4.0), AngleOfAction(a));
  // the straight action aims at the goal centre from anywhere, so two balls of one 0.5 x 0.67 m
  // block kick in different directions
  EXPECT_DOUBLE_EQ(KickAngle(AimFrame::kGoal, kStraightAction, 12.0, 2.0), std::atan2(-2.0, 3.0));
  EXPECT_DOUBLE_EQ(KickAngle(AimFrame::kGoal, kStraightAction, 12.4, 2.6), std::atan2(-2.6, 2.6));
  EXPECT_DOUBLE_EQ(KickAngle(AimFrame::kGoal, kStraightAction + 10, 12.0, 0.0), 10 * kActionStep);
  // one action aims at nearly one point of the goal line across a block (the limit it removes)
  const auto at_line = [](double x, double y, int a) {
    return y + (15.0 - x) * std::tan(KickAngle(AimFrame::kGoal, a, x, y));
  };
  const int a = kStraightAction + 25;
  EXPECT_NEAR(at_line(12.0, 0.0, a), at_line(12.0, 0.6, a), 0.05);
  EXPECT_GT(std::abs(at_line(12.0, 0.0, a) - at_line(12.0, 0.6, a)),
            0.0);  // nearly, not exactly: the line turns with the bearing
  // wrapped into (-pi, pi]: a ball level with the goal line on the left, kicked far to the left
  EXPECT_DOUBLE_EQ(KickAngle(AimFrame::kGoal, kNumActions - 1, 15.0, -1.0), kPi);
  EXPECT_NEAR(KickAngle(AimFrame::kGoal, kNumActions - 1, 15.5, -1.0), -kPi + std::atan(0.5), 1e-12);
  EXPECT_THROW(KickAngle(AimFrame::kGoal, kNumActions, 0.0, 0.0), std::out_of_range);
  EXPECT_EQ(ParseAimFrame("--aim", "goal"), AimFrame::kGoal);
  EXPECT_EQ(AimFrameName(ParseAimFrame("--aim", "field")), "field");
  try {
    ParseAimFrame("--aim", "Goal");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "--aim: expected 'field' or 'goal', got 'Goal'");
  }
}

// the gap kick is the hand-coded kick from the exact ball position beside the modelled goalie; a set
// without a goalie model has only the angles
TEST(KickActionsTest, TheGapKickAimsFromTheExactBallBesideTheModelledGoalie) {
  const KickActions angles(AimFrame::kGoal);
  EXPECT_FALSE(angles.HasGapKick());
  EXPECT_EQ(angles.Count(), kNumActions);
  EXPECT_THROW(angles.Angle(kGapAction, 12.0, 1.0), std::out_of_range);
  const auto goalie_y = [](double, double y) { return 0.3 * y; };
  const KickActions with_gap(AimFrame::kGoal, goalie_y);
  EXPECT_TRUE(with_gap.HasGapKick());
  EXPECT_EQ(with_gap.Count(), kNumActions + 1);
  const std::pair<double, double> balls[] = {{12.0, 1.0}, {12.4, 1.3}, {3.0, -6.0}};
  for (const auto& [x, y] : balls)
    EXPECT_EQ(with_gap.Angle(kGapAction, x, y), HandCodedKick(x, y, 0.3 * y).angle) << x << ", " << y;
  // two balls of one block: two directions, each at the middle of its own larger gap
  EXPECT_NE(with_gap.Angle(kGapAction, 12.0, 1.0), with_gap.Angle(kGapAction, 12.4, 1.3));
  for (int a : {0, kStraightAction, kNumActions - 1})
    EXPECT_EQ(with_gap.Angle(a, 12.0, 1.0), KickAngle(AimFrame::kGoal, a, 12.0, 1.0));
  EXPECT_EQ(with_gap.Angle(kGapAction, 15.0, 0.5), 0.0);  // on the goal line: straight
  EXPECT_THROW(with_gap.Angle(kGapAction + 1, 12.0, 1.0), std::out_of_range);
  EXPECT_THROW(with_gap.Angle(-1, 12.0, 1.0), std::out_of_range);
}

}  // namespace
}  // namespace learning
