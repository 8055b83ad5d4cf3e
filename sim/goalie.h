#pragma once
// The scripted goalie of the goal at x = +half_length (the one the striker attacks). README.md
// "Goalie" lists every rule and number; they are part of the benchmark.
//   standing: the UT base code's penalty goalie: 0.5 m in front of the goal centre, never dives.
//   diving:   on the goal-centre→ball line 0.5 m in front of the line, facing the ball; it sees the
//             ball 3 cycles late with small noise, predicts where and how high the ball crosses
//             the goal line, and dives (goalie-dive.md, mirrored as needed) when the crossing is
//             inside the mouth and 0.26–1.0 m to one side of its centre; closer, it stays and blocks.
#include <Eigen/Core>
#include <deque>
#include <memory>

#include "learning/rng.h"
#include "sim/agent_link.h"
#include "sim/skill.h"
#include "sim/world.h"

namespace sim {

enum class GoalieMode { kNone, kStanding, kDiving };
GoalieMode ParseGoalieMode(const std::string& text);  // "none", "standing", "diving"
const char* GoalieModeName(GoalieMode mode);

struct GoalieSpec {
  double distance_from_line_m = 0.5;
  int perception_delay_cycles = 3;   // 60 ms: vision every 3 cycles plus decision
  double perception_noise_m = 0.01;  // sd of the perceived ball position per axis
  double near_band_m = 0.26;         // closer than this to its centre: block with the body
  double far_band_m = 1.0;           // farther than this: out of reach, do nothing
  double max_crossing_height_m = 0.8;
  double min_approach_speed_m_s = 0.5;  // slower balls are not dived at
  double max_time_to_line_s = 1.5;      // dive only when the crossing is this close in time
};

// the skills a goalie plays: the pre-stance (first frames of the dive skill, before its `start`
// frame) and the dive itself, with its mirror
struct GoalieSkills {
  std::shared_ptr<const SkillPlayer> dive_left;   // dives to the goalie's +y
  std::shared_ptr<const SkillPlayer> dive_right;  // mirrored
};
GoalieSkills LoadGoalieSkills(const robot_models::RobotModel& model);

class Goalie {
 public:
  Goalie(GoalieMode mode, const GoalieSpec& spec, const GoalieSkills& skills, int robot);

  // before a kick: stand at the positioning point for this ball position (all joints zero, then the
  // idle and pre-stance frames play from cycle 0)
  void Place(World& world, const Eigen::Vector2d& ball, std::uint64_t seed);
  // once per cycle before World::Step(): perceive, decide, command joints
  void Act(World& world);
  bool Dived() const { return dive_started_cycle_ >= 0; }
  int DiveSide() const { return dive_side_; }  // +1 to its own left (+y of its frame), -1 right
  Eigen::Vector2d Position() const { return position_; }
  GoalieMode Mode() const { return mode_; }

 private:
  void Decide(World& world);
  GoalieMode mode_;
  GoalieSpec spec_;
  GoalieSkills skills_;
  int robot_;
  learning::Rng rng_{0};
  struct AgentLinkHolder {
    AgentLinkHolder(const robot_models::RobotModel& m, int r) : link(m, r) {}
    AgentLink link;
  };
  std::unique_ptr<AgentLinkHolder> link_;
  std::deque<Eigen::Vector3d> seen_;  // true ball positions of the last cycles, newest last
  bool settled_ = false;
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  double heading_ = 0;
  int cycle_ = 0;
  int dive_started_cycle_ = -1;
  int dive_side_ = 0;
};

}  // namespace sim
