// The joint angle an agent reads is the server's hinge percept: a float in degrees printed with two
// decimals.
#include "sim/agent_link.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(AgentLinkTest, PerceivedAngleIsRoundedToAHundredthOfADegree) {
  EXPECT_NEAR(sim::PerceivedJointAngleRad(12.3449 * kDeg), 12.34 * kDeg, 1e-15);
  EXPECT_NEAR(sim::PerceivedJointAngleRad(12.3451 * kDeg), 12.35 * kDeg, 1e-15);
  EXPECT_NEAR(sim::PerceivedJointAngleRad(-70.004 * kDeg), -70.00 * kDeg, 1e-15);
  EXPECT_NEAR(sim::PerceivedJointAngleRad(-0.006 * kDeg), -0.01 * kDeg, 1e-15);
  EXPECT_EQ(sim::PerceivedJointAngleRad(0.004 * kDeg), 0.0);
  // over a sweep: always a whole number of hundredths, never more than half of one away
  for (double deg = -130.0; deg <= 130.0; deg += 0.0137) {
    const double seen = sim::PerceivedJointAngleRad(deg * kDeg) / kDeg;
    EXPECT_NEAR(seen * 100, std::round(seen * 100), 1e-6) << deg;
    EXPECT_LE(std::abs(seen - deg), 0.005 + 1e-6) << deg;
  }
}

}  // namespace
