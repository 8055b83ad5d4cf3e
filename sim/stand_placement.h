#pragma once
// Where the striker stands for a kick (ut-base-kick.md "Placement"; seed paper Eq. 5/6).
//
// kick_angle is the kick direction, counter-clockwise from world +x (0 = straight at the goal at
// x = +15). The torso centre stands Radius behind the ball along the kick direction and Offset to
// the right of it, so the ball lies Offset to the left of the torso: the kicking (left) foot's side.
// With d = (cos a, sin a) and its left normal n = (-sin a, cos a):
//   P = B - Radius·d - Offset·n = B - R'·(cos(a + θ), sin(a + θ)),  R' = √(Radius² + Offset²),
//   θ = asin(Offset / R'),
// which is the paper's Eq. 6 (Eq. 5 when Offset = 0) written for a goal at +x: the paper puts the
// opponent goal at -x, so its kickAngle is ours plus π and its P = B + R'·(cos(kickAngle + θ), …).
// A right-foot skill stands on the other side (Offset to the left of the ball).
#include <Eigen/Core>

namespace sim {

struct StandPose {
  Eigen::Vector2d p_W;  // torso centre on the ground plane
  double heading_rad;   // = kick direction
};

// kicking_foot_left = false mirrors the stand for a right-foot kick
StandPose StandForKick(const Eigen::Vector2d& ball, double radius_m, double offset_m,
                       double kick_angle_rad, bool kicking_foot_left = true);

// the base code's kick-start tolerance: uniform ±xy_m in x and y and ±heading_rad in heading
struct PlacementNoise {
  double xy_m = 0.01;
  double heading_rad = 2.0 * 3.14159265358979323846 / 180.0;
};

}  // namespace sim
