#include "sim/kick_episode.h"

#include <cmath>
#include <stdexcept>

#include "core/rng.h"
#include "core/error.h"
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

namespace {
// distance from a point to a collision shape's surface (0 inside); spheres and capsules exactly,
// boxes exactly, cylinders as their bounding capsule
double DistanceToShape(const robot_models::CollisionShape& shape, const Eigen::Isometry3d& X_WS,
                       const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = X_WS.inverse() * p_W;
  switch (shape.kind) {
    case robot_models::ShapeKind::kBox: {
      const Eigen::Vector3d h = shape.size / 2;
      return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
    }
    case robot_models::ShapeKind::kSphere:
      return std::max(0.0, p.norm() - shape.size.x());
    case robot_models::ShapeKind::kCapsule:
    case robot_models::ShapeKind::kCylinder: {
      const double half = shape.size.y() / 2;
      const Eigen::Vector3d axis_point(0, 0, std::clamp(p.z(), -half, half));
      return std::max(0.0, (p - axis_point).norm() - shape.size.x());
    }
  }
  return 0.0;
}
}  // namespace

int WindUpCache::ResumeCycle(const Eigen::Vector3d& p_CBall, const robot_models::RobotModel& model,
                             double ball_radius_m) const {
  for (std::size_t k = 0; k < states.size(); ++k) {
    for (std::size_t b = 0; b < states[k].size(); ++b) {
      Eigen::Isometry3d X_CB = Eigen::Isometry3d::Identity();
      X_CB.linear() = states[k][b].q_WB.toRotationMatrix();
      X_CB.translation() = states[k][b].p_W;
      for (const auto& shape : model.bodies[b].collisions)
        if (DistanceToShape(shape, X_CB * shape.X_BS, p_CBall) < ball_radius_m + clearance_m)
          return std::max(0, static_cast<int>(k) - margin_cycles);
    }
  }
  return std::max(0, static_cast<int>(states.size()) - margin_cycles);
}

std::shared_ptr<const WindUpCache> BuildWindUpCache(World& world, const KickSetup& setup,
                                                    double torso_z_m) {
  auto cache = std::make_shared<WindUpCache>();
  world.PlaceBall({0, 6, world.Ball().radius_m});  // far from the striker
  for (int r = 1; r < world.NumRobots(); ++r) {
    world.PlaceRobot(r, 0, -30.0 - 2.0 * r, 0);
    world.SetRobotEnabled(r, false);
  }
  world.TrainerMoveRobot(0, 0, 0, 0, torso_z_m);
  AgentLink link(world.Model(), 0, setup.latency_cycles);
  const SkillPlayer& skill = *setup.skill;
  const std::int64_t freezes = world.SelfCollisionFreezes();
  for (int k = 0; k < kSkillCyclesAtPlacement; ++k) link.Drive(world, skill.At(k));
  for (int c = 0; c < skill.TotalCycles(); ++c) {
    link.Drive(world, skill.At(c + kSkillCyclesAtPlacement));
    if (world.Step() != StepStatus::kOk) break;
    cache->states.push_back(world.RobotBodyStates(0));
    cache->motor_velocity.push_back(world.JointVelocityCommands(0));
    cache->link.push_back(link.State());
  }
  // the cache replays body states only, not the referee's freeze timers
  if (world.SelfCollisionFreezes() != freezes)
    throw core::InputError("wind-up cache: the skill trips SimSpark's self-collision rule "
                                   "(joints frozen during its wind-up), which a cached wind-up "
                                   "cannot replay; run it without the cache (--exact-wind-up; for "
                                   "kicklab kick, without --cached-wind-up)");
  return cache;
}

namespace {
// body states turned by R after a shift by -before, then shifted by +after: p' = R (p - before) +
// after, velocities and orientations turned by R
std::vector<BodyState> Transformed(const std::vector<BodyState>& states, const Eigen::Matrix3d& R,
                                   const Eigen::Vector3d& before, const Eigen::Vector3d& after) {
  const Eigen::Quaterniond q_R(R);
  std::vector<BodyState> out = states;
  for (BodyState& b : out) {
    b.p_W = R * (b.p_W - before) + after;
    b.q_WB = q_R * b.q_WB;
    b.v_W = R * b.v_W;
    b.w_W = R * b.w_W;
  }
  return out;
}

Eigen::Matrix3d TurnAboutZ(double heading) {
  return Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// the canonical state of a cache moved onto the placement X_WC (a turn about z and a shift)
std::vector<BodyState> MoveOnto(const std::vector<BodyState>& states, const Eigen::Vector2d& p,
                                double heading) {
  return Transformed(states, TurnAboutZ(heading), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d(p.x(), p.y(), 0));
}

// the inverse: states at the placement (p, heading) expressed in that placement's frame
std::vector<BodyState> MoveFrom(const std::vector<BodyState>& states, const Eigen::Vector2d& p,
                                double heading) {
  return Transformed(states, TurnAboutZ(heading).transpose(), Eigen::Vector3d(p.x(), p.y(), 0),
                     Eigen::Vector3d::Zero());
}

// a shape's farthest point from its centre
double BoundingRadius(const robot_models::CollisionShape& shape) {
  switch (shape.kind) {
    case robot_models::ShapeKind::kBox: return shape.size.norm() / 2;
    case robot_models::ShapeKind::kSphere: return shape.size.x();
    case robot_models::ShapeKind::kCapsule: return shape.size.x() + shape.size.y() / 2;
    case robot_models::ShapeKind::kCylinder: return std::hypot(shape.size.x(), shape.size.y() / 2);
  }
  return 0.0;
}
}  // namespace

bool GoalieSettleCache::Fits(const Eigen::Vector2d& goalie, const Eigen::Vector2d& ball,
                             const Eigen::Vector2d& striker, int striker_resume,
                             const FieldSpec& field, double ball_radius_m) const {
  // the goal's posts, walls and roof lie behind the goal line, the outer walls farther out
  const double reach = reach_m + clearance_m;
  return striker_resume >= settle_cycles && (ball - goalie).norm() > reach + ball_radius_m &&
         (striker - goalie).norm() > 2 * reach && goalie.x() < field.HalfLength() - reach &&
         goalie.x() > -field.HalfLength() + reach &&
         std::abs(goalie.y()) < field.HalfWidth() - reach;
}

std::shared_ptr<const GoalieSettleCache> BuildGoalieSettleCache(World& world,
                                                                const KickSetup& setup) {
  auto cache = std::make_shared<GoalieSettleCache>();
  const Eigen::Vector2d ball(0, 0);  // any ball in play: the goalie settles before it moves
  world.PlaceBall({ball.x(), ball.y(), world.Ball().radius_m});
  world.PlaceRobot(0, 0, -30.0, 0);  // the striker parked off the field, asleep
  world.SetRobotEnabled(0, false);
  Goalie goalie(setup.goalie_mode, setup.goalie_spec, setup.goalie_skills, 1);
  goalie.Place(world, ball, 1);
  // states are kept in the placement frame, so MoveOnto puts them onto any placement
  const Eigen::Vector2d p = goalie.Position();
  const Eigen::Vector3d t(p.x(), p.y(), 0);
  const auto& model = world.Model();
  auto grow_reach = [&] {
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
      for (const auto& shape : model.bodies[b].collisions) {
        const Eigen::Vector3d c = world.BodyPose(1, static_cast<int>(b)) * shape.X_BS.translation();
        cache->reach_m = std::max(cache->reach_m, (c - t).head<2>().norm() + BoundingRadius(shape));
      }
  };
  grow_reach();
  const std::int64_t freezes = world.SelfCollisionFreezes();
  while (!goalie.Settled()) {
    if (cache->settle_cycles > 1000 || goalie.Dived())
      throw std::logic_error("goalie settle cache: the goalie did not settle");
    goalie.Act(world);
    if (world.Step() != StepStatus::kOk) throw std::logic_error("goalie settle cache: unstable");
    ++cache->settle_cycles;
    grow_reach();
  }
  if (world.SelfCollisionFreezes() != freezes)
    throw std::logic_error("goalie settle cache: the pre-stance tripped the self-collision rule");
  cache->states = MoveFrom(world.RobotBodyStates(1), p, goalie.Heading());
  cache->motor_velocity = world.JointVelocityCommands(1);
  cache->link = goalie.LinkState();
  return cache;
}

KickOutcome RunKickEpisode(World& world, const KickSetup& setup, const KickScenario& sc) {
  KickOutcome out;
  const SkillPlayer& skill = *setup.skill;
  const bool left_foot = skill.GetSkill().kicking_foot == Side::kLeft;
  const int foot_body = world.Model().FindBody(left_foot ? "lfoot" : "rfoot");
  const double dt = world.Physics().step_s;

  // placement error first, then goalie noise: one stream per episode seed
  core::Rng rng(sc.seed);
  const double ex = rng.Uniform(-sc.noise.xy_m, sc.noise.xy_m);
  const double ey = rng.Uniform(-sc.noise.xy_m, sc.noise.xy_m);
  const double eh = rng.Uniform(-sc.noise.heading_rad, sc.noise.heading_rad);
  const std::uint64_t goalie_seed = rng.NextU64();

  const Eigen::Vector3d ball0(sc.ball.x(), sc.ball.y(), world.Ball().radius_m);
  world.PlaceBall(ball0);
  out.stand = StandForKick(sc.ball, sc.radius_m, sc.offset_m, sc.kick_angle_rad, left_foot);
  out.stand.p_W += Eigen::Vector2d(ex, ey) + sc.placement_error_m;
  out.stand.heading_rad += eh + sc.heading_error_rad;
  world.TrainerMoveRobot(0, out.stand.p_W.x(), out.stand.p_W.y(), out.stand.heading_rad,
                         sc.torso_z_m);
  AgentLink striker(world.Model(), 0, setup.latency_cycles);
  // loop cycle c plays skill cycle c + kSkillCyclesAtPlacement; the first ones answer the placement
  for (int k = 0; k < kSkillCyclesAtPlacement; ++k) striker.Drive(world, skill.At(k));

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
  // in loop cycles: the one that computes the first kick frame, from the state after start_cycle
  // steps; the state after loop cycle c's step is at t_rel = (c + 1 - start_cycle)·dt
  const int start_cycle = skill.StartCycle() - kSkillCyclesAtPlacement;
  const int skill_cycles = skill.TotalCycles() - kSkillCyclesAtPlacement;
  const int max_cycles = start_cycle + static_cast<int>(std::lround(sc.max_time_s / dt));
  const int window = static_cast<int>(std::lround(sc.rest_window_s / dt));
  // a cached wind-up: the striker sleeps where it was beamed until the cycle its motion resumes at
  int resume = 0;
  if (setup.wind_up && !sc.record) {
    const Eigen::Matrix2d R_h = Eigen::Rotation2Dd(out.stand.heading_rad).toRotationMatrix();
    const Eigen::Vector2d b = R_h.transpose() * (sc.ball - out.stand.p_W);
    resume = setup.wind_up->ResumeCycle(Eigen::Vector3d(b.x(), b.y(), world.Ball().radius_m),
                                        world.Model(), world.Ball().radius_m);
    if (resume > 0) world.SetRobotEnabled(0, false);
    out.wind_up_resume_cycle = resume;
  }
  if (goalie && setup.goalie_settle && !sc.record &&
      setup.goalie_settle->Fits(goalie->Position(), sc.ball, out.stand.p_W, resume,
                                world.Field(), world.Ball().radius_m)) {
    const GoalieSettleCache& g = *setup.goalie_settle;
    world.SetRobotBodyStates(1, MoveOnto(g.states, goalie->Position(), goalie->Heading()),
                             g.motor_velocity);
    goalie->SetSettled(world, g.link);
    out.goalie_settle_cached = true;
  }
  std::vector<Eigen::Vector3d> recent;  // ball positions, for the rest test
  Eigen::Vector3d ball_before = ball0;  // after the previous step, for the launch velocity
  out.terminal = KickTerminal::kTimeLimit;

  for (int c = 0; c < max_cycles; ++c) {
    if (resume > 0 && c == resume) {
      const WindUpCache& w = *setup.wind_up;
      world.SetRobotBodyStates(0, MoveOnto(w.states[c - 1], out.stand.p_W, out.stand.heading_rad),
                               w.motor_velocity[c - 1]);
      striker.SetState(w.link[c - 1]);
    }
    if (c >= resume && (world.RobotEnabled(0) || c < skill_cycles))
      striker.Drive(world, skill.At(c + kSkillCyclesAtPlacement));
    if (goalie) goalie->Act(world);
    if (world.Step() != StepStatus::kOk) {
      out.terminal = KickTerminal::kInvalid;
      break;
    }
    ++out.cycles;
    const Eigen::Vector3d p = world.BallPosition();
    out.max_ball_height_m = std::max(out.max_ball_height_m, p.z() - world.Ball().radius_m);
    // a touch during the pre-stance does not count (nor end the episode)
    if (c >= start_cycle && world.BallTouchedRobot(0) && !out.touched) {
      out.touched = true;
      out.time_to_contact_s = (c + 1 - start_cycle) * dt;
    }
    if (!out.ball_moved && (p - ball0).head<2>().norm() > 0.001) {
      out.ball_moved = true;
      out.ball_moved_s = (c + 1 - start_cycle) * dt;
      out.launch_velocity_W = (p - ball_before) / dt;
    }
    ball_before = p;
    if (world.TorsoPosition(0).z() < sc.fall_height_m) out.fell = true;
    if (sc.record) {
      out.ball_path.push_back(p);
      out.ball_orientation.push_back(world.BallOrientation());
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
    if (sc.freeze_striker_after_kick && world.RobotEnabled(0) && c >= skill_cycles &&
        (p.head<2>() - world.TorsoPosition(0).head<2>()).norm() > sc.freeze_clearance_m)
      world.SetRobotEnabled(0, false);

    recent.push_back(p);
    if (static_cast<int>(recent.size()) > window + 1) recent.erase(recent.begin());
    const bool skill_over = c >= skill_cycles;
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
