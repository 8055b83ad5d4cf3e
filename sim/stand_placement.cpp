#include "sim/stand_placement.h"

#include <cmath>

namespace sim {

StandPose StandForKick(const Eigen::Vector2d& ball, double radius_m, double offset_m,
                       double kick_angle_rad, bool kicking_foot_left) {
  const double side = kicking_foot_left ? 1.0 : -1.0;
  const double r_prime = std::hypot(radius_m, offset_m);
  const double theta = std::asin(side * offset_m / r_prime);
  const double a = kick_angle_rad + theta;
  return StandPose{ball - r_prime * Eigen::Vector2d(std::cos(a), std::sin(a)), kick_angle_rad};
}

}  // namespace sim
