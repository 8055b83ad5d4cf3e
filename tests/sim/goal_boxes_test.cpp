#include "sim/goal_boxes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sim {
namespace {

int Count(const std::vector<GoalBox>& boxes, GoalBox::Part part) {
  int n = 0;
  for (const GoalBox& b : boxes) n += b.part == part;
  return n;
}

// the numbers of docs/spec/simspark-world.md §2, goal structure
TEST(GoalBoxesTest, RectangularGoalsAsTheSpecGivesThem) {
  const std::vector<GoalBox> boxes = GoalBoxes(FieldSpec{});
  ASSERT_EQ(boxes.size(), 8u);
  EXPECT_EQ(Count(boxes, GoalBox::Part::kSideWall), 4);
  for (const GoalBox& b : boxes) {
    EXPECT_EQ(b.tilt_y_rad, 0.0);
    const double side = b.centre.x() > 0 ? 1 : -1;
    switch (b.part) {
      case GoalBox::Part::kSideWall:
        EXPECT_NEAR(b.centre.x(), side * 15.3, 1e-12);
        EXPECT_NEAR(std::abs(b.centre.y()), 1.07, 1e-12);
        EXPECT_TRUE(b.size.isApprox(Eigen::Vector3d(0.6, 0.04, 0.8)));
        break;
      case GoalBox::Part::kBackWall:
        EXPECT_NEAR(b.centre.x(), side * 15.58, 1e-12);
        EXPECT_TRUE(b.size.isApprox(Eigen::Vector3d(0.04, 2.1, 0.8)));
        break;
      case GoalBox::Part::kRoof:
        EXPECT_NEAR(b.centre.z(), 0.82, 1e-12);
        EXPECT_TRUE(b.size.isApprox(Eigen::Vector3d(0.6, 2.18, 0.04)));
        break;
    }
  }
  EXPECT_LT(boxes.front().centre.x(), 0);  // the -x goal first
}

TEST(GoalBoxesTest, OldGoalsHaveTheTiltedBackWallAndNoRoof) {
  FieldSpec f;
  f.goal_roof = false;
  const std::vector<GoalBox> boxes = GoalBoxes(f);
  ASSERT_EQ(boxes.size(), 6u);
  EXPECT_EQ(Count(boxes, GoalBox::Part::kRoof), 0);
  for (const GoalBox& b : boxes) {
    if (b.part != GoalBox::Part::kBackWall) continue;
    const double side = b.centre.x() > 0 ? 1 : -1;
    EXPECT_NEAR(b.centre.x(), side * 15.36, 1e-12);
    EXPECT_DOUBLE_EQ(b.tilt_y_rad, side * M_PI / 6);  // mirror images of each other
  }
}

}  // namespace
}  // namespace sim
