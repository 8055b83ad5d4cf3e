#include "learning/protocols/angle_bound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/kick_actions.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

TEST(AngleBoundTest, CandidatesAimAtTheMouth) {
  const learning::FieldGrid grid;
  const int block = grid.BlockOf(12, 0);
  const auto c = grid.Centre(block);
  const auto actions = BoundCandidates(grid, block, 4, 2.05);
  ASSERT_FALSE(actions.empty());
  for (int a : actions) {
    EXPECT_EQ((a - learning::kStraightAction) % 4, 0);
    const double y = c.y() + (15 - c.x()) * std::tan(learning::AngleOfAction(a));
    EXPECT_LE(std::abs(y), 2.05);
  }
}

TEST(AngleBoundTest, BestAngleIsACandidateAndItsRatesArePercentages) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  const int block = mdp.Grid().BlockOf(13, 0);
  const AngleBound b = BestFixedAngle(mdp, mdp.Grid(), block, 1, 30, 3, 2);
  EXPECT_EQ(b.angles, static_cast<int>(BoundCandidates(mdp.Grid(), block, 30, 2.05).size()));
  EXPECT_EQ(b.kicks_total, b.angles + 1);
  EXPECT_TRUE(b.best_rate == 0 || b.best_rate == 100);
  EXPECT_TRUE(b.fresh_rate == 0 || b.fresh_rate == 100);
}

}  // namespace
}  // namespace protocols
