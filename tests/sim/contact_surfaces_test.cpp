#include "sim/contact_surfaces.h"

#include <gtest/gtest.h>

namespace sim {
namespace {

using K = SurfaceKind;

// one row of simspark-world.md §4 "Effective pairs"; bounce 0 = no bounce
struct Row {
  K a, b;
  const char* name;
  double bounce, bounce_vel, soft_erp, soft_cfm, slip;
};

void ExpectRow(const Row& row, const Surface& s) {
  SCOPED_TRACE(row.name);
  EXPECT_EQ(s.bounce_on, row.bounce > 0);
  if (row.bounce > 0) {
    EXPECT_DOUBLE_EQ(s.bounce, row.bounce);
    EXPECT_DOUBLE_EQ(s.bounce_vel, row.bounce_vel);
  }
  EXPECT_TRUE(s.soft_erp_on);
  EXPECT_DOUBLE_EQ(s.soft_erp, row.soft_erp);
  EXPECT_TRUE(s.soft_cfm_on);
  EXPECT_DOUBLE_EQ(s.soft_cfm, row.soft_cfm);
  EXPECT_TRUE(s.slip_on);
  EXPECT_DOUBLE_EQ(s.slip, row.slip);
}

TEST(ContactSurfacesTest, EffectivePairsMatchTheSpecTable) {
  const Row rows[] = {
      {K::kRobot, K::kGround, "robot-ground", 0, 0, 0.4, 1e-4, 5e-3},
      {K::kBall, K::kGround, "ball-ground", 0.8, 0.8, 0.35, 0.05, 0.3025},
      {K::kBall, K::kRobot, "ball-robot", 0.8, 0.8, 0.55, 0.02505, 0.3025},
      {K::kRobot, K::kRobot, "robot-robot", 0, 0, 0.6, 1e-4, 5e-3},
      {K::kBall, K::kStatic, "ball-post", 0.8, 1.4, 0.5, 0.05, 0.6},
      {K::kRobot, K::kStatic, "robot-post", 0.8, 2.0, 0.6, 1e-4, 5e-3},
  };
  for (const Row& row : rows) {
    ExpectRow(row, PairSurface(row.a, row.b));
    ExpectRow(row, PairSurface(row.b, row.a));  // the order of the two geoms does not matter
  }
}

TEST(ContactSurfacesTest, SideSurfacesAsConfigured) {
  const Surface ground = SideSurface(K::kGround);
  EXPECT_FALSE(ground.bounce_on);
  EXPECT_TRUE(ground.soft_erp_on);
  EXPECT_DOUBLE_EQ(ground.soft_erp, 0.2);
  EXPECT_FALSE(ground.soft_cfm_on);  // the plane's bool CFM call is rejected by the parser
  EXPECT_TRUE(ground.slip_on);
  EXPECT_DOUBLE_EQ(ground.slip, 5e-3);
  const Surface wall = SideSurface(K::kStatic);
  EXPECT_TRUE(wall.bounce_on);
  EXPECT_DOUBLE_EQ(wall.bounce, 0.8);
  EXPECT_DOUBLE_EQ(wall.bounce_vel, 2.0);
  EXPECT_FALSE(wall.soft_erp_on);
  EXPECT_FALSE(wall.soft_cfm_on);
  EXPECT_FALSE(wall.slip_on);
}

TEST(ContactSurfacesTest, CombinationAveragesCopiesOrLeavesOff) {
  Surface a, b;
  a.soft_erp_on = true;
  a.soft_erp = 0.3;
  b.soft_erp_on = true;
  b.soft_erp = 0.7;
  a.slip_on = true;
  a.slip = 0.1;  // only one side: copied
  const Surface s = CombineSurfaces(a, b);
  EXPECT_TRUE(s.soft_erp_on);
  EXPECT_DOUBLE_EQ(s.soft_erp, 0.5);
  EXPECT_TRUE(s.slip_on);
  EXPECT_DOUBLE_EQ(s.slip, 0.1);
  EXPECT_FALSE(s.soft_cfm_on);  // neither side
  EXPECT_FALSE(s.bounce_on);
  // two static geoms: only the default bounce
  const Surface ss = PairSurface(K::kStatic, K::kStatic);
  EXPECT_TRUE(ss.bounce_on);
  EXPECT_FALSE(ss.soft_erp_on);
  EXPECT_FALSE(ss.slip_on);
}

}  // namespace
}  // namespace sim
