// Exact placements: the CSV contract (header dx_m,dy_m,dyaw_deg, one kick per row), bad files
// refused naming file, line, field and what was expected, and a placement that puts the robot
// exactly where the server's move does, with the launch measured as the server measures it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sim/kick_context.h"
#include "sim/kick_placements.h"

namespace {

std::string ErrorOf(const std::string& text) {
  try {
    sim::ParsePlacements(text, "p.csv");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KickPlacements, ParsesRowsAndComments) {
  const auto p = sim::ParsePlacements("# from the server\ndx_m,dy_m,dyaw_deg\n0.001,-0.002,1.5\n\n0,0,0\n",
                                      "p.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].dx_m, 0.001);
  EXPECT_EQ(p[0].dy_m, -0.002);
  EXPECT_EQ(p[0].dyaw_deg, 1.5);
}

TEST(KickPlacements, BadFilesNameFileLineFieldAndExpected) {
  EXPECT_NE(ErrorOf("dx,dy,dyaw\n0,0,0\n").find("p.csv:1: header 'dx,dy,dyaw': expected 'dx_m,dy_m,dyaw_deg'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("dx_m,dy_m,dyaw_deg\n0,x,0\n").find("p.csv:2: field 'dy_m' 'x': expected a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("dx_m,dy_m,dyaw_deg\n0,0,nan\n").find("field 'dyaw_deg'"), std::string::npos);
  EXPECT_NE(ErrorOf("dx_m,dy_m,dyaw_deg\n0,0\n").find("p.csv:2: 2 fields: expected 3"),
            std::string::npos);
  EXPECT_NE(ErrorOf("dx_m,dy_m,dyaw_deg\n0.7,0,0\n").find("field 'dx_m' 0.7: expected within -0.5..0.5 m"),
            std::string::npos);
  EXPECT_NE(ErrorOf("dx_m,dy_m,dyaw_deg\n").find("no placement rows"), std::string::npos);
}

TEST(KickPlacements, PlacementIsExactAndLaunchIsMeasuredLikeTheServer) {
  sim::KickContext ctx(sim::KickContextOptions{});
  sim::KickScenario base;
  const sim::KickOutcome o = ctx.Run(sim::WithPlacement(base, {0.004, -0.003, 1.0}));
  EXPECT_NEAR(o.stand.p_W.x(), -0.202 + 0.004, 1e-12);
  EXPECT_NEAR(o.stand.p_W.y(), -0.053 - 0.003, 1e-12);
  EXPECT_NEAR(o.stand.heading_rad, 1.0 * M_PI / 180.0, 1e-12);
  ASSERT_TRUE(o.touched);
  ASSERT_TRUE(o.ball_moved);
  // the server's conventions: contact counted from the percept of the first kick frame (2.62 s
  // there), the launch a backward difference over the first moved step
  EXPECT_NEAR(o.time_to_contact_s, 2.62, 0.041);
  EXPECT_GE(o.ball_moved_s, o.time_to_contact_s - 1e-9);
  EXPECT_GT(o.launch_velocity_W.x(), 3.0);
  EXPECT_EQ(o.terminal, sim::KickTerminal::kRest);
  // the same placement twice: bit-identical
  const sim::KickOutcome again = ctx.Run(sim::WithPlacement(base, {0.004, -0.003, 1.0}));
  EXPECT_EQ(again.kick_range_m, o.kick_range_m);
  EXPECT_EQ(again.launch_velocity_W, o.launch_velocity_W);
}

}  // namespace
