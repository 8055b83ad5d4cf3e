#include "learning/reward.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace learning {
namespace {

TEST(RewardTest, PaperEquation4) {
  EXPECT_DOUBLE_EQ(GoalReward(0.0), 100.0);
  EXPECT_DOUBLE_EQ(GoalReward(0.5), 105.0);
  EXPECT_DOUBLE_EQ(GoalReward(-0.5), 105.0);
  EXPECT_DOUBLE_EQ(GoalReward(1.0), 110.0);
  EXPECT_DOUBLE_EQ(KickReward(true, -0.8), 108.0);
  EXPECT_EQ(KickReward(false, 0.8), 0.0);
  const RewardSpec spec{50.0, 2.0};
  EXPECT_DOUBLE_EQ(GoalReward(-1.0, spec), 52.0);
}

TEST(RewardTest, Validation) {
  EXPECT_NO_THROW(ValidateRewardSpec(RewardSpec{}));
  EXPECT_THROW(ValidateRewardSpec(RewardSpec{std::nan(""), 10.0}), core::InputError);
  EXPECT_THROW(ValidateRewardSpec(RewardSpec{100.0, INFINITY}), core::InputError);
}

}  // namespace
}  // namespace learning
