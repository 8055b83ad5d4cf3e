#pragma once
// The scripted goalie of the goal at x = +half_length (the one the striker attacks). README.md
// "Goalie" lists every rule and number; they are part of the benchmark.
//   standing: the UT base code's penalty goalie: 0.5 m in front of the goal centre, never dives.
//   diving:   on the goal-centre→ball line 0.5 m in front of the line, facing the ball. It sees
//             the ball every 3 cycles (SimSpark's vision period), 3 cycles late, with small noise;
//             fits the ball's track (rolling: exponential decay; airborne: ballistic) over the
//             last 0.3 s; predicts where and how high it crosses the goal line and where it
//             crosses the goalie's own lateral line; and dives (goalie-dive.md, mirrored as
//             needed) when the goal-line crossing is inside the mouth, low enough and close
//             enough in time, and the lateral crossing is 0.26–1.0 m to one side of its centre;
//             closer, it stays and blocks.
#include <Eigen/Core>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "sim/agent_link.h"
#include "sim/skill.h"
#include "sim/world.h"

namespace sim {

enum class GoalieMode { kNone, kStanding, kDiving };
// "none", "standing", "diving"; InputError naming `what` (the flag or field the text came from)
GoalieMode ParseGoalieMode(const std::string& text, const std::string& what);
const char* GoalieModeName(GoalieMode mode);

struct GoalieSpec {
  double distance_from_line_m = 0.5;
  int perception_delay_cycles = 3;   // 60 ms from the ball being seen to the decision
  int vision_period_cycles = 3;      // SimSpark's RestrictedVisionPerceptor: every 3 cycles
  double perception_noise_m = 0.01;  // sd of the perceived ball position per axis
  double fit_window_s = 0.3;         // observations the track fit uses
  double near_band_m = 0.26;         // closer than this to its centre: block with the body
  double far_band_m = 1.0;           // farther than this: out of reach, do nothing
  double max_crossing_height_m = 0.8;
  double min_approach_speed_m_s = 0.5;  // slower balls are not dived at
  double max_time_to_line_s = 1.5;      // dive only when the ball is this close in time to the
                                        // goalie's lateral line (or the goal line once past it)
};

// the skills a goalie plays: the pre-stance (first frames of the dive skill, before its `start`
// frame) and the dive itself, with its mirror
struct GoalieSkills {
  std::shared_ptr<const SkillPlayer> dive_left;   // dives to the goalie's +y
  std::shared_ptr<const SkillPlayer> dive_right;  // mirrored
};
GoalieSkills LoadGoalieSkills(const robot_models::RobotModel& model);

// --- the goalie's ball predictor (pure logic, no physics) ---

struct BallObservation {
  double t_s = 0;  // time the observed position belongs to
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
};

// the ball's motion model: SimSpark's drag on a rolling ball gives v(t) = v0 e^(-k t) with
// k = (linear_drag + angular_drag / r²) / (1.4 m) (../reference/README.md, "Ball roll"); in the
// air only the linear drag acts, k = linear_drag / m, plus gravity
struct BallModel {
  double radius_m = 0.042;
  double k_roll_1_s = 1.053;
  double k_air_1_s = 0.385;
  double gravity_m_s2 = 9.81;
  double airborne_above_m = 0.03;  // any observation this far above the resting height: airborne
};
BallModel MakeBallModel(const BallSpec& ball, const PhysicsSpec& physics);

struct BallFit {
  bool ok = false;        // enough observations and a consistent track
  bool airborne = false;
  double t_s = 0;         // the time p_W and v_W refer to
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  double rms_m = 0;           // residual per axis
  double max_residual_m = 0;  // largest residual on any axis
  // least-squares statistics of the horizontal fit x = p + v u(t), u = (1 - e^(-k (t - t_s))) / k
  std::size_t n = 0;
  double u_mean = 0, u_ss = 0;
  // sd of a horizontal position predicted at track coordinate u, in units of the observation noise
  double PredictionSdFactor(double u) const;
};
// least-squares fit of the track through the observations (oldest first), extrapolated to t_s.
// Needs >= 3 observations spanning >= 0.1 s; ok = false when a residual exceeds max_residual_m
// (the observations straddle a kick, a bounce or a touch).
BallFit FitBallTrack(const std::vector<BallObservation>& observations, double t_s,
                     const BallModel& model, double max_residual_m);

struct BallCrossing {
  bool reaches = false;  // the ball gets to the line (moving toward it and not stopping short)
  double time_s = 0;     // from the fit's time
  double track_u = 0;    // the fit's track coordinate u there (m per m/s of the fitted speed)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // where; z never below the ball radius
};
// where the fitted ball crosses the vertical plane through `point` with horizontal normal `normal`,
// crossing it in the direction of `normal`
BallCrossing PredictCrossing(const BallFit& fit, const Eigen::Vector2d& point,
                             const Eigen::Vector2d& normal, const BallModel& model);

// what the goalie concluded from its last fit (for tests and tools)
struct GoalieEstimate {
  BallFit fit;
  BallCrossing goal_line;   // crossing of x = +half_length
  BallCrossing dive_line;   // crossing of the goalie's own lateral line
  double lateral_m = 0;     // dive-line crossing in the goalie's frame, + = its left
  double lateral_sd_m = 0;  // its uncertainty from the observation noise (1 sd)
};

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
  int DiveStartCycle() const { return dive_started_cycle_; }  // Act() count at the dive; -1 none
  Eigen::Vector2d Position() const { return position_; }
  double Heading() const { return heading_; }
  GoalieMode Mode() const { return mode_; }
  const GoalieEstimate& LastEstimate() const { return estimate_; }
  // asleep after its pre-stance; LinkState() is then what a settle cache keeps (kick_episode.h)
  bool Settled() const { return settled_; }
  AgentLinkState LinkState() const { return link_->State(); }
  // after Place(): the caller has written a settled goalie's bodies (asleep) at Position() and
  // Heading(), so the pre-stance is skipped; `link` is the AgentLink state it settled with
  void SetSettled(World& world, const AgentLinkState& link);

  // the positioning point for a ball at `ball`: on the goal-centre→ball line, distance_m in front
  // of the goal line (at most 1.5 m from the goal centre), and the heading that faces the ball
  static Eigen::Vector2d PositionFor(const Eigen::Vector2d& ball, double line_x, double distance_m,
                                     double* heading_rad);

 private:
  bool Perceive(World& world);  // true when a new observation arrived this cycle
  void Decide(World& world);
  GoalieMode mode_;
  GoalieSpec spec_;
  GoalieSkills skills_;
  int robot_;
  core::Rng rng_{0};
  std::unique_ptr<AgentLink> link_;
  std::deque<Eigen::Vector3d> truth_;        // true ball positions of the last cycles, newest last
  std::vector<BallObservation> observed_;    // what it saw (delayed, noisy), oldest first
  GoalieEstimate estimate_;
  bool settled_ = false;
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  double heading_ = 0;
  int cycle_ = 0;
  int dive_started_cycle_ = -1;
  int dive_side_ = 0;
};

}  // namespace sim
