#include "sim/field_rules.h"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

// distance from a point to an axis-aligned box given by its min and max corners
double DistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.norm();
}

bool InGoal(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double side, const FieldSpec& f,
            const BallSpec& b, GoalRule rule) {
  const double half_mouth = f.goal_width_m / 2;
  const double x = side * p.x();  // distance along the attacking direction into this goal
  if (rule == GoalRule::kCentreOverLine) {
    // the sensor box: depth and width less one ball diameter, 0..height in z (goal.rsg)
    const double r = b.radius_m;
    const Eigen::Vector3d lo(f.HalfLength() + r, -(half_mouth - r), 0.0);
    const Eigen::Vector3d hi(f.HalfLength() + f.goal_depth_m - r, half_mouth - r, f.goal_height_m);
    return DistanceToBox(Eigen::Vector3d(x, p.y(), p.z()), lo, hi) < r;
  }
  if (x < f.HalfLength() + b.radius_m || x > f.HalfLength() + f.goal_depth_m) return false;
  // trace back along the velocity to the goal line
  const double vx = side * v.x();
  double y = p.y(), z = p.z();
  if (vx > 1e-9) {
    const double t = (x - f.HalfLength()) / vx;
    y -= v.y() * t;
    z -= v.z() * t;
  }
  return std::abs(y) < half_mouth && z < f.goal_height_m;
}

}  // namespace

BallZone ClassifyBall(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const FieldSpec& f,
                      const BallSpec& b, GoalRule rule) {
  if (InGoal(p, v, +1.0, f, b, rule)) return BallZone::kGoalRight;
  if (InGoal(p, v, -1.0, f, b, rule)) return BallZone::kGoalLeft;
  const double margin = b.radius_m + 0.001;
  if (std::abs(p.x()) >= f.HalfLength() + margin || std::abs(p.y()) >= f.HalfWidth() + margin)
    return BallZone::kOut;
  return BallZone::kInPlay;
}

const char* BallZoneName(BallZone zone) {
  switch (zone) {
    case BallZone::kInPlay: return "in_play";
    case BallZone::kGoalLeft: return "goal_left";
    case BallZone::kGoalRight: return "goal_right";
    case BallZone::kOut: return "out";
  }
  return "?";
}

}  // namespace sim
