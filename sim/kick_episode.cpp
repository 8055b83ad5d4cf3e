#include "sim/kick_episode.h"

#include <cmath>

#include "learning/rng.h"
#include "sim/agent_link.h"

namespace sim {

const char* KickTerminalName(KickTerminal t) {
  switch (t) {
    case KickTerminal::kRest: return "rest";
    case KickTerminal::kGoal: return "goal";
    case KickTerminal::kOwnGoal: return "own_goal";
    case KickTerminal::kOut: return "out";
    case KickTerminal::kGoalie: return "goalie";
    case KickTerminal::kTimeLimit: return "time_limit";
    case KickTerminal::kInvalid: return "invalid";
  }
  return "?";
}

KickOutcome RunKickEpisode(World& world, const KickSetup& setup, const KickScenario& sc) {
  KickOutcome out;
  const SkillPlayer& skill = *setup.skill;
  const bool left_foot = skill.GetSkill().kicking_foot == Side::kLeft;
  const int foot_body = world.Model().FindBody(left_foot ? "lfoot" : "rfoot");
  const double dt = world.Physics().step_s;

  // placement error first, then goalie noise: one stream per episode seed
  learning::Rng rng(sc.seed);
  const double ex = rng.Uniform(-sc.noise.xy_m, sc.noise.xy_m);
  const double ey = rng.Uniform(-sc.noise.xy_m, sc.noise.xy_m);
  const double eh = rng.Uniform(-sc.noise.heading_rad, sc.noise.heading_rad);
  const std::uint64_t goalie_seed = rng.NextU64();

  const Eigen::Vector3d ball0(sc.ball.x(), sc.ball.y(), world.Ball().radius_m);
  world.PlaceBall(ball0);
  out.stand = StandForKick(sc.ball, sc.radius_m, sc.offset_m, sc.kick_angle_rad, left_foot);
  out.stand.p_W += Eigen::Vector2d(ex, ey);
  out.stand.heading_rad += eh;
  world.PlaceRobot(0, out.stand.p_W.x(), out.stand.p_W.y(), out.stand.heading_rad, sc.torso_z_m);
  AgentLink striker(world.Model(), 0, setup.latency_cycles);

  std::unique_ptr<Goalie> goalie;
  if (setup.goalie_mode != GoalieMode::kNone) {
    goalie = std::make_unique<Goalie>(setup.goalie_mode, setup.goalie_spec, setup.goalie_skills, 1);
    goalie->Place(world, sc.ball, goalie_seed);
  } else if (world.NumRobots() > 1) {
    for (int r = 1; r < world.NumRobots(); ++r) {
      world.PlaceRobot(r, 0, -30.0 - 2.0 * r, 0);  // parked off the field, asleep
      world.SetRobotEnabled(r, false);
    }
  }

  const Eigen::Vector2d d(std::cos(sc.kick_angle_rad), std::sin(sc.kick_angle_rad));
  const Eigen::Vector2d n(-d.y(), d.x());
  const int start_cycle = skill.StartCycle();
  const int max_cycles = start_cycle + static_cast<int>(std::lround(sc.max_time_s / dt));
  const int window = static_cast<int>(std::lround(sc.rest_window_s / dt));
  std::vector<Eigen::Vector3d> recent;  // ball positions, for the rest test
  out.terminal = KickTerminal::kTimeLimit;

  for (int c = 0; c < max_cycles; ++c) {
    if (world.RobotEnabled(0) || c < skill.TotalCycles()) striker.Drive(world, skill.At(c));
    if (goalie) goalie->Act(world);
    if (world.Step() != StepStatus::kOk) {
      out.terminal = KickTerminal::kInvalid;
      break;
    }
    ++out.cycles;
    const Eigen::Vector3d p = world.BallPosition();
    out.max_ball_height_m = std::max(out.max_ball_height_m, p.z() - world.Ball().radius_m);
    if (world.BallTouchedRobot(0) && !out.touched) {
      out.touched = true;
      out.time_to_contact_s = (c - start_cycle) * dt;
    }
    if (world.TorsoPosition(0).z() < sc.fall_height_m) out.fell = true;
    if (sc.record) {
      out.ball_path.push_back(p);
      out.foot_path.push_back(world.BodyPose(0, foot_body).translation());
      out.striker_poses.push_back(world.BodyPoses(0));
      if (goalie) out.goalie_poses.push_back(world.BodyPoses(1));
    }
    if (goalie && world.BallTouchedRobot(1)) out.goalie_touched = true;

    const BallZone zone = world.BallZoneNow();
    if (zone == BallZone::kGoalRight) { out.terminal = KickTerminal::kGoal; break; }
    if (zone == BallZone::kGoalLeft) { out.terminal = KickTerminal::kOwnGoal; break; }
    if (zone == BallZone::kOut) { out.terminal = KickTerminal::kOut; break; }
    // the paper's "caught": the ball touched the goalie; it can no longer score cleanly, and we
    // end the episode once it is clearly not going in (at rest or moving away from the goal)
    if (out.goalie_touched && (world.BallVelocity().x() <= 0.05 || world.BallVelocity().norm() < 0.1)) {
      out.terminal = KickTerminal::kGoalie;
      break;
    }
    // a cheap roll once the kick is over and the ball is clear
    if (sc.freeze_striker_after_kick && world.RobotEnabled(0) && c >= skill.TotalCycles() &&
        (p.head<2>() - world.TorsoPosition(0).head<2>()).norm() > sc.freeze_clearance_m)
      world.SetRobotEnabled(0, false);

    recent.push_back(p);
    if (static_cast<int>(recent.size()) > window + 1) recent.erase(recent.begin());
    const bool skill_over = c >= skill.TotalCycles();
    if ((out.touched || skill_over) && c > start_cycle &&
        static_cast<int>(recent.size()) == window + 1 &&
        (recent.back() - recent.front()).norm() < sc.rest_distance_m) {
      // at rest; a ball never touched is a miss, decided once the skill has ended
      if (out.touched || skill_over) {
        out.terminal = out.goalie_touched ? KickTerminal::kGoalie : KickTerminal::kRest;
        break;
      }
    }
  }
  out.ball_start = ball0;
  out.ball_final = world.BallPosition();
  const Eigen::Vector2d travel = (out.ball_final - ball0).head<2>();
  out.kick_range_m = travel.dot(d);
  out.kick_offset_m = travel.dot(n);
  if (goalie) out.goalie_dived = goalie->Dived();
  return out;
}

}  // namespace sim
