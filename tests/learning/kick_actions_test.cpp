#include "learning/kick_actions.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace learning
