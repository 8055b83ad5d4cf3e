#include "sim/joint_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sim {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

JointController::JointController(const robot_models::RobotModel& model) {
  for (const auto& joint : model.joints) {
    lower_rad_.push_back(joint.lower_rad);
    upper_rad_.push_back(joint.upper_rad);
    max_speed_rad_s_.push_back(joint.max_speed_rad_s);
  }
  Reset();
}

void JointController::Reset() {
  const size_t n = lower_rad_.size();
  targets_rad_.assign(n, 0.0);
  for (size_t j = 0; j < n; ++j) targets_rad_[j] = std::clamp(0.0, lower_rad_[j], upper_rad_[j]);
  err_prev_deg_.assign(n, 0.0);
}

std::vector<double> JointController::Command(const std::vector<double>& angles_rad,
                                             const std::vector<double>& targets_rad,
                                             const std::vector<double>& scales) {
  const size_t n = lower_rad_.size();
  if (angles_rad.size() != n || targets_rad.size() != n || scales.size() != n) {
    throw std::invalid_argument("JointController::Command: expected " + std::to_string(n) +
                                " angles, targets and scales");
  }
  std::vector<double> velocity(n);
  for (size_t j = 0; j < n; ++j) {
    if (!std::isnan(targets_rad[j])) {
      targets_rad_[j] = std::clamp(targets_rad[j], lower_rad_[j], upper_rad_[j]);
    }
    const double err = targets_rad_[j] * kDegPerRad - angles_rad[j] * kDegPerRad;
    double v = scales[j] * (kUtPGain * err + kUtDGain * (err - err_prev_deg_[j]));
    err_prev_deg_[j] = err;
    const double cap = std::min(kUtMaxSpeedRadS, max_speed_rad_s_[j]);
    velocity[j] = std::clamp(v, -cap, cap);
  }
  return velocity;
}

double ApplyStopRule(double angle_rad, double lower_rad, double upper_rad, double previous_cmd,
                     double new_cmd) {
  if (angle_rad <= lower_rad || angle_rad >= upper_rad) return previous_cmd;
  return new_cmd;
}

}  // namespace sim
