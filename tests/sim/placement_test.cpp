#include "sim/stand_placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.202, kO = 0.053;  // the seed paper's stand

// the ball in the torso's frame: x forward (along the heading), y to the torso's left
Eigen::Vector2d BallInTorsoFrame(const StandPose& pose, const Eigen::Vector2d& ball) {
  const Eigen::Vector2d d = ball - pose.p_W;
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

TEST(PlacementTest, StraightKickStandsBehindAndRightOfTheBall) {
  const Eigen::Vector2d ball(1.5, -2.0);
  const StandPose p = StandForKick(ball, kR, kO, 0.0);
  EXPECT_NEAR(p.p_W.x(), ball.x() - kR, 1e-12);
  EXPECT_NEAR(p.p_W.y(), ball.y() - kO, 1e-12);
  EXPECT_DOUBLE_EQ(p.heading_rad, 0.0);
}

TEST(PlacementTest, BallIsOnTheTorsosLeftForAnyAngle) {
  const Eigen::Vector2d ball(-3.0, 4.0);
  const StandPose q = StandForKick(ball, kR, kO, kPi / 2);
  EXPECT_NEAR(q.heading_rad, kPi / 2, 1e-12);
  // facing +y: behind is -y and the torso's right is +x
  EXPECT_NEAR(q.p_W.x(), ball.x() + kO, 1e-12);
  EXPECT_NEAR(q.p_W.y(), ball.y() - kR, 1e-12);
  for (double a : {-2.5, -kPi / 2, -0.3, 0.0, 0.7, kPi / 2, 2.9, kPi}) {
    const StandPose p = StandForKick(ball, kR, kO, a);
    EXPECT_DOUBLE_EQ(p.heading_rad, a);
    const Eigen::Vector2d b = BallInTorsoFrame(p, ball);
    EXPECT_NEAR(b.x(), kR, 1e-12) << a;  // Radius ahead
    EXPECT_NEAR(b.y(), kO, 1e-12) << a;  // Offset to the left: the left (kicking) foot's side
  }
}

// seed paper Eq. 6 with its goal at -x: kickAngle_paper = ours + π
TEST(PlacementTest, EqualsThePapersEquationSixWithAnglePlusPi) {
  const Eigen::Vector2d ball(7.0, 1.2);
  const double r_prime = std::sqrt(kR * kR + kO * kO);
  const double theta = std::asin(kO / r_prime);
  for (double a = -kPi; a <= kPi; a += 0.25) {
    const double paper = a + kPi;
    const Eigen::Vector2d eq6 =
        ball + r_prime * Eigen::Vector2d(std::cos(paper + theta), std::sin(paper + theta));
    const StandPose p = StandForKick(ball, kR, kO, a);
    EXPECT_NEAR(p.p_W.x(), eq6.x(), 1e-12) << a;
    EXPECT_NEAR(p.p_W.y(), eq6.y(), 1e-12) << a;
  }
  // Offset 0 reduces to Eq. 5
  const StandPose p = StandForKick(ball, kR, 0.0, 0.4);
  EXPECT_NEAR(p.p_W.x(), ball.x() + kR * std::cos(0.4 + kPi), 1e-12);
  EXPECT_NEAR(p.p_W.y(), ball.y() + kR * std::sin(0.4 + kPi), 1e-12);
}

TEST(PlacementTest, RightFootMirrorsTheStand) {
  const Eigen::Vector2d ball(0.5, 0.25);
  for (double a : {-1.0, 0.0, 0.6, 2.0}) {
    const StandPose left = StandForKick(ball, kR, kO, a, true);
    const StandPose right = StandForKick(ball, kR, kO, a, false);
    EXPECT_DOUBLE_EQ(right.heading_rad, a);
    const Eigen::Vector2d b = BallInTorsoFrame(right, ball);
    EXPECT_NEAR(b.x(), kR, 1e-12) << a;
    EXPECT_NEAR(b.y(), -kO, 1e-12) << a;  // ball on the right foot's side
    // the two stands are reflections of each other across the kick line through the ball
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const Eigen::Vector2d l = left.p_W - ball, r = right.p_W - ball;
    EXPECT_NEAR(l.dot(d), r.dot(d), 1e-12) << a;
    const Eigen::Vector2d n(-d.y(), d.x());
    EXPECT_NEAR(l.dot(n), -r.dot(n), 1e-12) << a;
  }
}

TEST(PlacementTest, DefaultPlacementNoiseIsTheBaseCodesTolerance) {
  const PlacementNoise noise;
  EXPECT_DOUBLE_EQ(noise.xy_m, 0.01);
  EXPECT_NEAR(noise.heading_rad, 2.0 * kPi / 180.0, 1e-15);
}

}  // namespace
}  // namespace sim
