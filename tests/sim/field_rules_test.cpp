#include "sim/field_rules.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "sim/scenarios.h"

namespace sim {
namespace {

const FieldSpec kField;
const BallSpec kBall;
constexpr double kR = 0.042;
const Eigen::Vector3d kForward(1, 0, 0);

BallZone Centre(double x, double y, double z, const Eigen::Vector3d& v = kForward) {
  return ClassifyBall(Eigen::Vector3d(x, y, z), v, kField, kBall, GoalRule::kCentreOverLine);
}
BallZone Whole(double x, double y, double z, const Eigen::Vector3d& v = kForward) {
  return ClassifyBall(Eigen::Vector3d(x, y, z), v, kField, kBall, GoalRule::kWholeBallOverLine);
}

TEST(FieldRulesTest, CentreRuleFiresJustPastTheLine) {
  EXPECT_EQ(Centre(15.001, 0, kR), BallZone::kGoalRight);
  EXPECT_EQ(Centre(14.999, 0, kR), BallZone::kInPlay);
  EXPECT_EQ(Centre(-15.001, 0, kR, -kForward), BallZone::kGoalLeft);
  EXPECT_EQ(Centre(-14.999, 0, kR, -kForward), BallZone::kInPlay);
  // the rule is geometric: the direction of travel does not matter
  EXPECT_EQ(Centre(15.001, 0, kR, -kForward), BallZone::kGoalRight);
}

TEST(FieldRulesTest, CentreRuleRespectsPostsAndBar) {
  // inside the mouth (|y| < 1.05) vs on the post (the wall is centred on |y| = 1.07)
  EXPECT_EQ(Centre(15.2, 1.04, kR), BallZone::kGoalRight);
  EXPECT_EQ(Centre(15.2, -1.04, kR), BallZone::kGoalRight);
  EXPECT_NE(Centre(15.2, 1.06, kR), BallZone::kGoalRight);
  EXPECT_NE(Centre(15.2, -1.06, kR), BallZone::kGoalRight);
  EXPECT_NE(Centre(-15.2, 1.06, kR), BallZone::kGoalLeft);
  // sensor box top at 0.8: its sphere test reaches z < 0.8 + r
  EXPECT_EQ(Centre(15.2, 0, 0.83), BallZone::kGoalRight);
  EXPECT_NE(Centre(15.2, 0, 0.85), BallZone::kGoalRight);
  EXPECT_EQ(Centre(15.2, 0, 0.85), BallZone::kOut);
  // behind the goal (back of the sensor box at 15.558, plus r)
  EXPECT_EQ(Centre(15.7, 0, kR), BallZone::kOut);
  EXPECT_EQ(Centre(-15.7, 0, kR), BallZone::kOut);
  // beside the goal, over the goal line
  EXPECT_EQ(Centre(15.2, 2.0, kR), BallZone::kOut);
}

TEST(FieldRulesTest, BallOutOnlyWhenWhollyOverALine) {
  const double edge = 10 + kR + 0.001;
  for (double side : {-1.0, 1.0}) {
    EXPECT_EQ(Centre(3, side * (edge + 1e-4), kR), BallZone::kOut) << side;
    EXPECT_EQ(Centre(3, side * (edge - 1e-4), kR), BallZone::kInPlay) << side;
    // goal line outside the mouth
    const double goal_edge = 15 + kR + 0.001;
    EXPECT_EQ(Centre(side * (goal_edge + 1e-4), 5, kR), BallZone::kOut) << side;
    EXPECT_EQ(Centre(side * (goal_edge - 1e-4), 5, kR), BallZone::kInPlay) << side;
    EXPECT_EQ(Whole(3, side * (edge + 1e-4), kR), BallZone::kOut) << side;
    EXPECT_EQ(Whole(3, side * (edge - 1e-4), kR), BallZone::kInPlay) << side;
  }
  EXPECT_EQ(Centre(0, 0, kR), BallZone::kInPlay);
}

TEST(FieldRulesTest, WholeBallRuleNeedsTheBallPastTheLine) {
  EXPECT_EQ(Whole(15.041, 0, kR), BallZone::kInPlay);
  EXPECT_EQ(Whole(15.043, 0, kR), BallZone::kGoalRight);
  EXPECT_EQ(Whole(-15.041, 0, kR, -kForward), BallZone::kInPlay);
  EXPECT_EQ(Whole(-15.043, 0, kR, -kForward), BallZone::kGoalLeft);
  // the path traced back to the line must cross it inside the mouth and under the bar
  EXPECT_EQ(Whole(15.1, 1.0, kR, Eigen::Vector3d(1, 1, 0)), BallZone::kGoalRight);   // y 0.9 at line
  EXPECT_EQ(Whole(15.1, 1.0, kR, Eigen::Vector3d(1, -1, 0)), BallZone::kOut);        // y 1.1 at line
  EXPECT_EQ(Whole(15.1, 0, 0.75, Eigen::Vector3d(1, 0, -1)), BallZone::kOut);        // z 0.85
  EXPECT_EQ(Whole(15.1, 0, 0.75, Eigen::Vector3d(1, 0, 1)), BallZone::kGoalRight);   // z 0.65
  EXPECT_EQ(Whole(15.3, 1.06, kR), BallZone::kOut);  // on the post
}

TEST(FieldRulesTest, ZoneNames) {
  EXPECT_EQ(std::string(BallZoneName(BallZone::kInPlay)), "in_play");
  EXPECT_EQ(std::string(BallZoneName(BallZone::kGoalLeft)), "goal_left");
  EXPECT_EQ(std::string(BallZoneName(BallZone::kGoalRight)), "goal_right");
  EXPECT_EQ(std::string(BallZoneName(BallZone::kOut)), "out");
}

// physical: a ball rolled into the right goal in the world is scored there
TEST(FieldRulesTest, BallRolledIntoTheGoalScoresRight) {
  auto world = MakeDefaultWorld(0);
  const BallRollResult r =
      RunBallRoll(*world, Eigen::Vector2d(12.0, 0.3), Eigen::Vector3d(6, 0, 0), 10.0);
  EXPECT_EQ(r.outcome, BallZone::kGoalRight);
  EXPECT_GT(r.final_W.x(), 15.0);
  EXPECT_LT(r.final_W.x(), 15.05);  // detected in the first step past the line
  const BallRollResult l =
      RunBallRoll(*world, Eigen::Vector2d(-12.0, -0.3), Eigen::Vector3d(-6, 0, 0), 10.0);
  EXPECT_EQ(l.outcome, BallZone::kGoalLeft);
}

// physical: a ball rolled at a post's front face (the side wall centred on |y| = 1.07) bounces off.
// Launch speeds 5..7.5 m/s from x = 13 reach the post at about 1.5..2.7 m/s; 12 m/s at about 6.6.
TEST(FieldRulesTest, BallRolledAtAPostBouncesOff) {
  for (double y : {1.07, -1.07}) {
    for (double v0 : {5.0, 6.0, 7.0, 7.5, 12.0}) {
      auto world = MakeDefaultWorld(0);
      world->PlaceBall(Eigen::Vector3d(13.0, y, kR), Eigen::Vector3d(v0, 0, 0));
      double max_x = 0, min_vx = 0;
      for (int c = 0; c < 100; ++c) {
        ASSERT_EQ(world->Step(), StepStatus::kOk);
        ASSERT_NE(world->BallZoneNow(), BallZone::kGoalRight) << "cycle " << c << " y " << y << " v0 " << v0;
        max_x = std::max(max_x, world->BallPosition().x());
        min_vx = std::min(min_vx, world->BallVelocity().x());
      }
      // stopped at the post's front face (x = 15); the soft contact lets the centre sink a little past it
      EXPECT_LT(max_x, 15.0 + kR) << y << " " << v0;
      EXPECT_LT(min_vx, -0.5) << y << " " << v0;  // and bounced back
      EXPECT_LT(world->BallPosition().x(), 14.95) << y << " " << v0;
    }
  }
}

// A ball moving more than one radius (0.042 m) per step can land with its centre inside the 0.04 m
// thick side wall; ODE's sphere-box test then pushes it out through the nearest face, the inner
// one, and the ball rolls into the goal. Measured: launches of 8, 9 and 10 m/s from x = 13 (3.6 to
// 4.6 m/s at the post) score; 7.5 and 12 m/s bounce. Discrete collision on the same geometry and
// step as SimSpark, so the real server shares it and kicklab keeps it (README "Deviations and
// known behaviour"); below that speed a ball at the post never scores.
TEST(FieldRulesTest, BallAtThePostCentreBelowTunnellingSpeedNeverScores) {
  for (double v0 : {5.0, 6.0, 7.0, 7.5}) {
    auto world = MakeDefaultWorld(0);
    world->PlaceBall(Eigen::Vector3d(13.0, 1.07, kR), Eigen::Vector3d(v0, 0, 0));
    bool scored = false;
    for (int c = 0; c < 100 && !scored; ++c) {
      ASSERT_EQ(world->Step(), StepStatus::kOk);
      scored = world->BallZoneNow() == BallZone::kGoalRight;
    }
    EXPECT_FALSE(scored) << "v0 " << v0 << ": tunnelled through the post, ball at "
                         << world->BallPosition().transpose();
  }
}

}  // namespace
}  // namespace sim
