#pragma once
// The goalie dive on its own, in the setup of goalie-dive.md (the real-server measurement): placed
// with all joints zero, 2 cycles of zero velocity, the 50-cycle pre-stance, then the dive under the
// UT PD law with SimSpark's one-cycle command latency. t = 0 is the cycle whose joint readings
// compute the first dive command.
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "sim/goalie.h"
#include "sim/server_trace.h"
#include "sim/skill.h"
#include "sim/world.h"

namespace sim {

struct DiveTrialOptions {
  Side side = Side::kLeft;         // kLeft dives to the goalie's +y
  double x_m = -14.5, y_m = 0.0;   // 0.5 m in front of the goal centre at x = -15
  double heading_rad = 0.0;        // facing +x
  double torso_z_m = 0.39;         // the trainer's move: torso upright at z 0.39
  double duration_s = 1.6;         // simulated after t = 0
  int latency_cycles = 1;          // 1: SimSpark, a command acts one cycle late; 0: at once
  double below_height_m = 0.25;    // the "torso down" threshold
  std::vector<double> reach_times_s = {0.2, 0.4, 0.6, 0.8, 1.0};
  // >= 0: keep every body's and the ball's pose from this many cycles before t = 0 (at most from
  // the placement: kFromPlacement keeps the whole trial, as monitor logs show it)
  int trace_cycles_before = -1;
  static constexpr int kFromPlacement = std::numeric_limits<int>::max();
};

struct DiveSample {
  double t_s = 0;
  Eigen::Vector3d torso_W = Eigen::Vector3d::Zero();
  double reach_m = 0;  // largest extent of the collision shapes toward the dive side
};

struct DiveTrialResult {
  double torso_below_s = -1;     // first t with torso centre below below_height_m; -1 if never
  std::vector<double> reach_m;   // at each of options.reach_times_s
  Eigen::Vector3d torso_start_W = Eigen::Vector3d::Zero();  // at t = 0
  Eigen::Vector3d torso_final_W = Eigen::Vector3d::Zero();
  std::vector<DiveSample> samples;  // one per cycle from t = 0
  std::vector<TraceFrame> trace;    // with options.trace_cycles_before, one per cycle
  StepStatus status = StepStatus::kOk;
};

// Runs the dive of `skills` (dive_left or dive_right by options.side) with robot `robot` of
// `world`; the other robots and the ball are left where they are. Throws InputError if a reach
// time lies outside [0, duration_s] or the robot index is out of range.
DiveTrialResult RunDiveTrial(World& world, int robot, const GoalieSkills& skills,
                             const DiveTrialOptions& options = {});

// max over every collision shape of the robot of (p - origin)·dir, p the shape's extreme point
// along dir (box corners, sphere and capsule surface points, cylinder rim); dir is normalised here
double ExtentAlong(const World& world, int robot, const Eigen::Vector2d& origin_W,
                   const Eigen::Vector2d& dir_W);

// per-cycle CSV: header "t_s,torso_x_m,torso_y_m,torso_z_m,reach_m", one row per sample
std::string DiveCsv(const DiveTrialResult& result);

}  // namespace sim
