#pragma once
// One kick episode (DESIGN.md §3 "Episode"): place the ball, place the striker behind it (beam
// semantics, placement error drawn from the scenario's seed), place the goalie, play the kick skill
// cycle by cycle, then let the ball run until it rests (moved < 4 mm over 1.2 s), scores, leaves
// the field, touches the goalie, or the time limit passes.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/agent_link.h"
#include "sim/goalie.h"
#include "sim/skill.h"
#include "sim/stand_placement.h"
#include "sim/world.h"

namespace sim {

struct KickScenario {
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();  // m, ball at rest on the ground
  double radius_m = 0.202;       // torso centre behind the ball along the kick direction
  double offset_m = 0.053;       // torso centre to the right of the ball (ball on the kicking side)
  double kick_angle_rad = 0.0;   // kick direction, CCW from +x
  PlacementNoise noise;          // uniform placement error; zero it for exact placement
  // an exact placement error added to the drawn one (world x/y, heading), as the server's move
  Eigen::Vector2d placement_error_m = Eigen::Vector2d::Zero();
  double heading_error_rad = 0;
  std::uint64_t seed = 1;        // draws the placement error and the goalie's perception noise
  double torso_z_m = 0.39;       // beam height of ut-base-kick.md
  double max_time_s = 15.0;      // from the first kick frame (the base code's optimiser gives up at 15 s)
  // at rest: moved < rest_distance_m over this window (the server measurements' rule, 4 mm in 1.2 s)
  double rest_window_s = 1.2;
  double rest_distance_m = 0.004;
  double fall_height_m = 0.25;   // torso centre below: fallen (SimSpark's "not standing")
  bool record = false;           // keep per-cycle trajectories (render, debugging)
  // a cheap roll: once the skill has ended and the ball is this far from the striker's torso, the
  // striker's bodies are disabled; it still blocks the ball (a contact wakes it)
  bool freeze_striker_after_kick = true;
  double freeze_clearance_m = 0.6;
};

enum class KickTerminal { kRest, kGoal, kOwnGoal, kOut, kGoalie, kTimeLimit, kInvalid };
const char* KickTerminalName(KickTerminal t);

struct KickOutcome {
  KickTerminal terminal = KickTerminal::kRest;
  Eigen::Vector3d ball_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_final = Eigen::Vector3d::Zero();
  double kick_range_m = 0;    // travel along the kick direction
  double kick_offset_m = 0;   // lateral deviation at the end, + to the left of the kick direction
  bool touched = false;       // the striker touched the ball
  bool fell = false;          // the striker's torso went below fall_height_m
  bool goalie_touched = false;
  bool goalie_dived = false;
  // times count from the percept the first kick frame is computed from (the state after
  // StartCycle() steps), as the server measurements do: the state after step c is at c + 1 - start
  double time_to_contact_s = -1;  // first striker-ball contact from the first kick frame on
  double max_ball_height_m = 0;
  // the ball's launch as the server measurements take it: its velocity over the first step in
  // which it moved (xy more than 1 mm from its start), a backward difference of positions
  bool ball_moved = false;
  double ball_moved_s = 0;  // when it first moved (negative: before the first kick frame)
  Eigen::Vector3d launch_velocity_W = Eigen::Vector3d::Zero();
  std::int64_t cycles = 0;
  int wind_up_resume_cycle = 0;  // > 0: cycles before it were replayed from the wind-up cache
  bool goalie_settle_cached = false;  // the goalie slept in its cached settled pose from cycle 0
  StandPose stand;              // where the striker was placed (with the error)
  // with KickScenario::record
  std::vector<Eigen::Vector3d> ball_path;   // per cycle
  std::vector<Eigen::Quaterniond> ball_orientation;  // per cycle (monitor logs show the spin)
  std::vector<Eigen::Vector3d> foot_path;   // kicking foot centre per cycle
  std::vector<std::vector<Eigen::Isometry3d>> striker_poses, goalie_poses;  // per cycle
};

// The striker's wind-up, simulated once in a canonical frame (torso at the origin facing +x, no
// ball near) and moved rigidly onto each placement for the cycles in which no striker body comes
// within `clearance` of that episode's ball. The robot on a flat floor does not care where it stands,
// so this is the same motion up to rounding; outcomes match the full simulation in statistics, not
// bit for bit (tests/sim/wind_up_test.cpp). Never used when recording.
struct WindUpCache {
  std::vector<std::vector<BodyState>> states;       // striker bodies after cycle k
  std::vector<std::vector<double>> motor_velocity;  // after cycle k
  std::vector<AgentLinkState> link;                 // after cycle k
  double clearance_m = 0.03;  // m between any striker collision shape and the ball's surface
  int margin_cycles = 5;       // resume this many cycles before the first cycle that comes closer
  // the cycle to resume simulating at (0 = simulate everything) for a ball at this canonical point
  int ResumeCycle(const Eigen::Vector3d& p_CBall, const robot_models::RobotModel& model,
                  double ball_radius_m) const;
};

// The goalie's pre-stance and settle (until Goalie::Settled() puts it to sleep), simulated once and
// moved rigidly onto each episode's goalie placement, so the goalie sleeps in its settled pose from
// cycle 0 instead of being simulated for its first `settle_cycles`. Used only when nothing could
// have reached it meanwhile: the striker replays its wind-up (asleep, the ball at rest) for at
// least that long, and the ball, the striker and the goal are beyond its reach. Like the wind-up
// cache it is the same motion up to rounding, so outcomes agree in statistics, not bit for bit
// (tests/sim/goalie_settle_test.cpp); kicks and dives stay bit-identical until the ball meets the
// goalie. Never used when recording.
struct GoalieSettleCache {
  std::vector<BodyState> states;       // goalie bodies, asleep, in its placement frame
  std::vector<double> motor_velocity;  // hinge targets it sleeps with
  AgentLinkState link;
  int settle_cycles = 0;  // cycles the full simulation needs to put it to sleep
  double reach_m = 0;     // farthest horizontal reach of a goalie shape from its torso meanwhile
  double clearance_m = 0.1;
  // for a goalie placed at `goalie` (torso xy), the ball at `ball` and the striker's torso at
  // `striker`, asleep for the first `striker_resume` cycles
  bool Fits(const Eigen::Vector2d& goalie, const Eigen::Vector2d& ball,
            const Eigen::Vector2d& striker, int striker_resume, const FieldSpec& field,
            double ball_radius_m) const;
};

// the static parts of an episode, built once
struct KickSetup {
  std::shared_ptr<const WindUpCache> wind_up;  // optional
  std::shared_ptr<const GoalieSettleCache> goalie_settle;  // optional, needs goalie_mode
  std::shared_ptr<const SkillPlayer> skill;
  GoalieMode goalie_mode = GoalieMode::kNone;
  GoalieSpec goalie_spec;
  GoalieSkills goalie_skills;  // needed unless goalie_mode is kNone
  int latency_cycles = 1;
};

// simulates setup.skill once on robot 0 at the canonical pose (the world is left dirty: restore it)
std::shared_ptr<const WindUpCache> BuildWindUpCache(World& world, const KickSetup& setup,
                                                    double torso_z_m = 0.39);

// settles setup's goalie once as robot 1 (the world is left dirty: restore it)
std::shared_ptr<const GoalieSettleCache> BuildGoalieSettleCache(World& world, const KickSetup& setup);

// the world must hold 1 robot (no goalie) or 2 (robot 1 is the goalie)
KickOutcome RunKickEpisode(World& world, const KickSetup& setup, const KickScenario& scenario);

}  // namespace sim
