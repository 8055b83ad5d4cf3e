#pragma once
// The UT Austin Villa base code's joint controller (ut-base-kick.md "Controller"; LARG/
// utaustinvilla3d bodymodel/bodymodel.cc): a PD loop on the angle error in degrees whose output is
// sent, unconverted, as the hinge's target velocity in rad/s. Pure logic: no physics here.
#include <vector>

#include "robot_models/robot_model.h"

namespace sim {

// PD gains on the error in degrees; the result is used as rad/s as it stands, as the base code does
constexpr double kUtPGain = 0.15;
constexpr double kUtDGain = 0.01;
// the agent's own clamp, rad/s: SimSpark's motor speed cap (simspark-world.md §6.2)
constexpr double kUtMaxSpeedRadS = 6.1395;

class JointController {
 public:
  explicit JointController(const robot_models::RobotModel& model);

  // err_prev = 0 and every target = 0 (clamped to the joint's limits)
  void Reset();

  // One cycle. All vectors are per model joint, in model order. angles_rad: this cycle's joint
  // sensor readings. targets_rad: new targets, NaN = keep the current one; clamped to the joint's
  // limits. scales: PD gain scale per joint. Returns the target velocities in rad/s:
  //   err = target_deg - angle_deg; v = scale * (0.15 err + 0.01 (err - err_prev)),
  //   clamped to ±6.1395 and to ±max_speed_rad_s. Throws std::invalid_argument on a size mismatch.
  std::vector<double> Command(const std::vector<double>& angles_rad,
                              const std::vector<double>& targets_rad,
                              const std::vector<double>& scales);

  const std::vector<double>& Targets() const { return targets_rad_; }          // rad, clamped
  const std::vector<double>& PreviousErrors() const { return err_prev_deg_; }  // deg
  // restores what Targets() and PreviousErrors() returned (a cached wind-up resumes with it)
  void SetState(const std::vector<double>& targets_rad, const std::vector<double>& err_prev_deg) {
    targets_rad_ = targets_rad;
    err_prev_deg_ = err_prev_deg;
  }

 private:
  std::vector<double> lower_rad_, upper_rad_, max_speed_rad_s_;
  std::vector<double> targets_rad_;
  std::vector<double> err_prev_deg_;
};

// SimSpark 0.7.2+ hinge effector rule: a new velocity command for a joint at or beyond one of its
// stops is ignored, so the previous command persists until the joint is back inside its range.
// Returns the command the motor keeps. The world applies it; it lives here so tests can reach it.
double ApplyStopRule(double angle_rad, double lower_rad, double upper_rad, double previous_cmd,
                     double new_cmd);

}  // namespace sim
