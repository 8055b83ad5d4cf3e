#include "sim/agent_link.h"

#include <cmath>
#include <numbers>

namespace sim {

double PerceivedJointAngleRad(double angle_rad) {
  const float deg = static_cast<float>(angle_rad * (180.0 / std::numbers::pi));
  return std::round(static_cast<double>(deg) * 100.0) / 100.0 * (std::numbers::pi / 180.0);
}

AgentLink::AgentLink(const robot_models::RobotModel& model, int robot, int latency_cycles)
    : controller_(model), robot_(robot), latency_(latency_cycles) {
  Reset();
}

void AgentLink::Reset() {
  controller_.Reset();
  pending_.clear();
  has_pending_ = false;
}

void AgentLink::Send(World& world, const std::vector<double>& velocities) {
  if (latency_ == 0) {
    for (std::size_t j = 0; j < velocities.size(); ++j)
      world.SetJointVelocity(robot_, static_cast<int>(j), velocities[j]);
    return;
  }
  if (has_pending_) {
    for (std::size_t j = 0; j < pending_.size(); ++j)
      world.SetJointVelocity(robot_, static_cast<int>(j), pending_[j]);
  }
  pending_ = velocities;
  has_pending_ = true;
}

void AgentLink::Drive(World& world, const SkillCycle& cycle) {
  if (cycle.zero_velocity) {
    Send(world, std::vector<double>(world.Model().joints.size(), 0.0));
    return;
  }
  targets_.assign(cycle.targets_rad.begin(), cycle.targets_rad.end());
  scales_.assign(cycle.scales.begin(), cycle.scales.end());
  DriveTargets(world, targets_, scales_);
}

void AgentLink::DriveTargets(World& world, const std::vector<double>& targets_rad,
                             const std::vector<double>& scales) {
  std::vector<double> angles = world.JointAngles(robot_);
  for (double& a : angles) a = PerceivedJointAngleRad(a);
  Send(world, controller_.Command(angles, targets_rad, scales));
}

AgentLinkState AgentLink::State() const {
  return AgentLinkState{controller_.Targets(), controller_.PreviousErrors(), pending_, has_pending_};
}

void AgentLink::SetState(const AgentLinkState& s) {
  controller_.SetState(s.targets_rad, s.err_prev_deg);
  pending_ = s.pending;
  has_pending_ = s.has_pending;
}

}  // namespace sim
