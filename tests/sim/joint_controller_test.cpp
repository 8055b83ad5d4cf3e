#include "sim/joint_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// knee-like joint 0 (-130..1 deg), hip-pitch-like joint 1 (-25..100 deg), a slow joint 2 and a
// joint 3 whose range excludes 0
robot_models::RobotModel TestModel() {
  robot_models::RobotModel model;
  model.name = "controller_test";
  auto add = [&](const char* name, double lower_deg, double upper_deg, double max_speed) {
    robot_models::Joint joint;
    joint.name = name;
    joint.lower_rad = lower_deg * kRad;
    joint.upper_rad = upper_deg * kRad;
    joint.max_speed_rad_s = max_speed;
    joint.max_torque_nm = 10;
    model.joints.push_back(joint);
  };
  add("knee", -130, 1, 6.1395);
  add("hip", -25, 100, 6.1395);
  add("slow", -90, 90, 3.47234);   // type 2's ankle roll cap
  add("offset", 10, 60, 8.80667);  // cap above the agent's 6.1395
  return model;
}

TEST(JointControllerTest, PdLawInDegreesSentAsRadPerSecond) {
  JointController c(TestModel());
  // hip: target 10 deg from 0: err 10, err_prev 0 → 0.15*10 + 0.01*10 = 1.6 rad/s
  auto v = c.Command({0, 0, 0, 20 * kRad}, {kNaN, 10 * kRad, kNaN, kNaN}, {1, 1, 1, 1});
  EXPECT_NEAR(v[1], 1.6, 1e-12);
  // knee without a target holds the initial target 0: err 0
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  // offset joint: initial target 0 clamps to its lower limit 10 deg; err -10 → -1.6
  EXPECT_NEAR(v[3], -1.6, 1e-12);
  EXPECT_NEAR(c.Targets()[3], 10 * kRad, 1e-15);
  // hip at 4 deg: err 6, err_prev 10 → 0.9 - 0.04 = 0.86 (target kept, NaN = no change)
  v = c.Command({0, 4 * kRad, 0, 20 * kRad}, {kNaN, kNaN, kNaN, kNaN}, {1, 1, 1, 1});
  EXPECT_NEAR(v[1], 0.86, 1e-12);
  EXPECT_NEAR(c.PreviousErrors()[1], 6, 1e-12);
  // overshoot to 12 deg: err -2, err_prev 6 → -0.3 - 0.08 = -0.38
  v = c.Command({0, 12 * kRad, 0, 20 * kRad}, {kNaN, kNaN, kNaN, kNaN}, {1, 1, 1, 1});
  EXPECT_NEAR(v[1], -0.38, 1e-12);
}

TEST(JointControllerTest, ScaleMultipliesTheWholeLaw) {
  JointController c(TestModel());
  auto v = c.Command({0, 0, 0, 10 * kRad}, {-5 * kRad, 10 * kRad, 0, kNaN}, {3, 2.5, 1, 1});
  EXPECT_NEAR(v[0], 3 * (0.15 * -5 + 0.01 * -5), 1e-12);  // -2.4
  EXPECT_NEAR(v[1], 2.5 * 1.6, 1e-12);                    // 4.0
  // the D term is scaled too: hip at 5 deg, err 5, err_prev 10 → 2.5 * (0.75 - 0.05) = 1.75
  v = c.Command({0, 5 * kRad, 0, 10 * kRad}, {kNaN, kNaN, kNaN, kNaN}, {3, 2.5, 1, 1});
  EXPECT_NEAR(v[1], 1.75, 1e-12);
}

TEST(JointControllerTest, VelocityClampedToAgentCapAndJointMaxSpeed) {
  JointController c(TestModel());
  // hip 60 deg error: 0.15*60 + 0.6 = 9.6 → 6.1395; knee -100 deg error → -6.1395;
  // slow joint 60 deg → its own 3.47234; offset joint (cap 8.8) still at the agent's 6.1395
  auto v =
      c.Command({0, 0, 0, 10 * kRad}, {-100 * kRad, 60 * kRad, 60 * kRad, 60 * kRad}, {1, 1, 1, 1});
  EXPECT_EQ(v[0], -kUtMaxSpeedRadS);
  EXPECT_EQ(v[1], kUtMaxSpeedRadS);
  EXPECT_EQ(v[2], 3.47234);
  EXPECT_EQ(v[3], kUtMaxSpeedRadS);
  // a strike scale just saturates: 12.8 * (0.15*1 + 0.01*1) = 2.048 is below the cap, 12.8*1.6 not
  JointController d(TestModel());
  v = d.Command({0, 0, 0, 10 * kRad}, {1 * kRad, 10 * kRad, kNaN, kNaN}, {12.8, 12.8, 1, 1});
  EXPECT_NEAR(v[0], 2.048, 1e-12);
  EXPECT_EQ(v[1], kUtMaxSpeedRadS);
}

TEST(JointControllerTest, TargetsClampedToLimitsBeforeThePd) {
  JointController c(TestModel());
  // hip target 120 deg beyond its 100 limit: err is 100 - 90 = 10 → 1.6 (not 30 → 4.8)
  auto v = c.Command({0, 90 * kRad, 0, 10 * kRad}, {kNaN, 120 * kRad, kNaN, kNaN}, {1, 1, 1, 1});
  EXPECT_NEAR(v[1], 1.6, 1e-12);
  EXPECT_EQ(c.Targets()[1], 100 * kRad);
  // a knee pushed past its stop (+5.9 deg, as in the strike) with target 1: err -4.9
  v = c.Command({5.9 * kRad, 100 * kRad, 0, 10 * kRad}, {20 * kRad, kNaN, kNaN, kNaN},
                {1, 1, 1, 1});
  EXPECT_NEAR(v[0], 0.15 * -4.9 + 0.01 * -4.9, 1e-12);
}

TEST(JointControllerTest, ErrPrevIsPerJointAndResetClearsIt) {
  JointController c(TestModel());
  const std::vector<double> angles = {0, 0, 0, 10 * kRad};
  const std::vector<double> targets = {kNaN, 10 * kRad, 20 * kRad, kNaN};
  auto first = c.Command(angles, targets, {1, 1, 1, 1});
  auto second = c.Command(angles, targets, {1, 1, 1, 1});
  // same error twice: the D term vanishes the second time
  EXPECT_NEAR(first[1], 1.6, 1e-12);
  EXPECT_NEAR(second[1], 1.5, 1e-12);
  EXPECT_NEAR(first[2], 3.2, 1e-12);
  EXPECT_NEAR(second[2], 3.0, 1e-12);
  c.Reset();
  EXPECT_EQ(c.Targets()[1], 0.0);
  EXPECT_EQ(c.PreviousErrors()[1], 0.0);
  auto again = c.Command(angles, targets, {1, 1, 1, 1});
  EXPECT_EQ(again, first);
}

TEST(JointControllerTest, FollowsLikeAFirstOrderLagOfAbout012s) {
  // an ideal joint that moves at the commanded speed: angle += v * 0.02 s
  JointController c(TestModel());
  std::vector<double> angles = {0, 0, 0, 10 * kRad};
  const double target = 30 * kRad;
  double prev_err = target;
  double err_after_6 = 0;
  for (int k = 0; k < 60; ++k) {
    auto v = c.Command(angles, {kNaN, target, kNaN, kNaN}, {1, 1, 1, 1});
    for (size_t j = 0; j < angles.size(); ++j) angles[j] += v[j] * 0.02;
    const double err = target - angles[1];
    EXPECT_GE(err, 0) << k;  // no overshoot
    EXPECT_LT(err, prev_err) << k;
    prev_err = err;
    if (k == 5) err_after_6 = err;
  }
  // 0.15 (rad/s per deg) is 8.6 /s: tau = 0.116 s, so about e^-1 of the error is left at 0.12 s
  EXPECT_GT(err_after_6 / target, 0.2);
  EXPECT_LT(err_after_6 / target, 0.45);
  EXPECT_LT(prev_err, 0.01 * kRad);
}

TEST(JointControllerTest, SizeMismatchIsAProgrammingError) {
  JointController c(TestModel());
  EXPECT_THROW(c.Command({0, 0, 0}, {0, 0, 0, 0}, {1, 1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(c.Command({0, 0, 0, 0}, {0, 0, 0, 0}, {1, 1, 1}), std::invalid_argument);
}

TEST(JointControllerTest, StopRuleKeepsThePreviousCommandAtOrBeyondAStop) {
  const double lo = -130 * kRad, hi = 1 * kRad;
  EXPECT_EQ(ApplyStopRule(0.0, lo, hi, 2.0, -3.0), -3.0);        // inside: new command
  EXPECT_EQ(ApplyStopRule(hi, lo, hi, 2.0, -3.0), 2.0);          // at the upper stop
  EXPECT_EQ(ApplyStopRule(5.9 * kRad, lo, hi, 2.0, -3.0), 2.0);  // beyond it (the strike's knee)
  EXPECT_EQ(ApplyStopRule(lo, lo, hi, -1.0, 4.0), -1.0);         // at the lower stop
  EXPECT_EQ(ApplyStopRule(-131 * kRad, lo, hi, -1.0, 4.0), -1.0);
  EXPECT_EQ(ApplyStopRule(std::nextafter(hi, 0.0), lo, hi, 2.0, -3.0), -3.0);
}

}  // namespace
}  // namespace sim
