#include "learning/baseline.h"

#include <cmath>

#include <gtest/gtest.h>

#include "learning/kick_actions.h"
#include "core/error.h"

namespace learning {
namespace {

TEST(BaselineTest, AimsIntoLargerGap) {
  // goalie at y = 0.3: gaps [-1.05, 0.2] (1.25 m) and [0.4, 1.05] (0.65 m)
  BaselineKick k = HandCodedKick(12.0, 0.0, 0.3);
  EXPECT_DOUBLE_EQ(k.target_y, 0.5 * (-1.05 + 0.2));
  EXPECT_LT(k.angle, 0.0);  // toward -y
  // goalie at y = -0.3: the +y gap is larger
  k = HandCodedKick(12.0, 0.0, -0.3);
  EXPECT_DOUBLE_EQ(k.target_y, 0.5 * (-0.2 + 1.05));
  EXPECT_GT(k.angle, 0.0);
}

TEST(BaselineTest, TieGoesToPlusY) {
  const BaselineKick k = HandCodedKick(10.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(k.target_y, 0.5 * (0.1 + 1.05));
  EXPECT_GT(k.angle, 0.0);
}

TEST(BaselineTest, AngleConventionAndAction) {
  // ball on the axis, target straight ahead: ball at y = target
  const BaselineKick straight = HandCodedKick(10.0, 0.575, 0.0);
  EXPECT_NEAR(straight.angle, 0.0, 1e-12);
  EXPECT_EQ(straight.action, kStraightAction);
  // ball at y = 2 kicks toward -y
  const BaselineKick k = HandCodedKick(12.0, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(k.angle, std::atan2(0.575 - 2.0, 3.0));
  EXPECT_LT(k.angle, 0.0);
  EXPECT_EQ(k.action, ActionOfAngle(k.angle));
  EXPECT_LT(k.action, kStraightAction);
}

TEST(BaselineTest, GoalieHalfWidthAndClipping) {
  BaselineConfig c;
  c.goalie_half_width = 0.3;
  // goalie at 0.5: gaps [-1.05, 0.2] and [0.8, 1.05]
  EXPECT_DOUBLE_EQ(HandCodedKick(12.0, 0.0, 0.5, c).target_y, 0.5 * (-1.05 + 0.2));
  // goalie beyond the +y post: the whole mouth is the -y gap
  EXPECT_DOUBLE_EQ(HandCodedKick(12.0, 0.0, 3.0, c).target_y, 0.0);
}

TEST(BaselineTest, RejectsBadInput) {
  using core::InputError;
  EXPECT_THROW(HandCodedKick(15.0, 0.0, 0.0), InputError);
  EXPECT_THROW(HandCodedKick(std::nan(""), 0.0, 0.0), InputError);
  BaselineConfig c;
  c.goalie_half_width = -0.1;
  EXPECT_THROW(HandCodedKick(12.0, 0.0, 0.0, c), InputError);
  c = BaselineConfig{};
  c.post_y = 0.0;
  EXPECT_THROW(HandCodedKick(12.0, 0.0, 0.0, c), InputError);
}

}  // namespace
}  // namespace learning
