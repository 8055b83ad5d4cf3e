#pragma once
// The agent's side of SimSpark's cycle (spec §5): each cycle the agent reads its joint sensors,
// runs the UT PD controller and sends target velocities; the server realises them at the start of
// the next cycle, so a command computed from the state after step k-1 acts during step k+1.
// `latency_cycles` = 1 reproduces that; 0 applies commands in the cycle they are computed.
#include <vector>

#include "sim/joint_controller.h"
#include "sim/skill.h"
#include "sim/world.h"

namespace sim {

// The server answers the percept of the cycle a trainer move lands in as if the move had not
// happened yet: on rcssserver3d 0.7.3 the percept the first kick (or dive) frame is computed from
// comes 51 steps after the move for 2 idle + 50 pre-stance cycles (t0 = 1.02 s in the server's
// traces), and only then do kicklab's torso at the first kick frame (0.1 mm, 0.01 deg) and the
// dive (reach within 1 mm) match the server's. So a skill's first cycles are computed at the
// placement, without a step of their own: cycle k from the state after k - this many steps.
constexpr int kSkillCyclesAtPlacement = 1;

// The joint angle an agent reads: rcssserver3d's hinge perceptor sends the angle as a float in
// degrees, and its S-expression writer prints every float with two decimals (sexpparser.cpp).
// The controller's error comes from that number, and a kick's outcome depends on it (issue 12).
double PerceivedJointAngleRad(double angle_rad);

// what an AgentLink carries from one cycle to the next
struct AgentLinkState {
  std::vector<double> targets_rad, err_prev_deg, pending;
  bool has_pending = false;
};

class AgentLink {
 public:
  AgentLink(const robot_models::RobotModel& model, int robot, int latency_cycles = 1);
  // a new episode: controller state and pending commands cleared
  void Reset();
  // one cycle of a skill: sends the previous cycle's commands, computes this cycle's
  void Drive(World& world, const SkillCycle& cycle);
  // one cycle holding explicit targets (rad) with the given scales
  void DriveTargets(World& world, const std::vector<double>& targets_rad,
                    const std::vector<double>& scales);
  int Robot() const { return robot_; }
  AgentLinkState State() const;
  void SetState(const AgentLinkState& state);

 private:
  void Send(World& world, const std::vector<double>& velocities);
  JointController controller_;
  int robot_;
  int latency_;
  std::vector<double> pending_;
  bool has_pending_ = false;
  std::vector<double> targets_, scales_;
};

}  // namespace sim
