#include "sim/dive_trial.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "sim/agent_link.h"

namespace sim {
namespace {

// the farthest point of one shape along the unit vector d, as a distance along d from the origin
double ShapeExtent(const robot_models::CollisionShape& shape, const Eigen::Isometry3d& X_WS,
                   const Eigen::Vector3d& d) {
  const Eigen::Vector3d c = X_WS.translation();
  const Eigen::Matrix3d R = X_WS.linear();
  const double centre = c.dot(d);
  switch (shape.kind) {
    case robot_models::ShapeKind::kBox: {
      // the best corner: each half extent counts with the sign that helps
      double e = centre;
      for (int i = 0; i < 3; ++i) e += 0.5 * shape.size[i] * std::abs(R.col(i).dot(d));
      return e;
    }
    case robot_models::ShapeKind::kSphere:
      return centre + shape.size.x();
    case robot_models::ShapeKind::kCapsule:
      return centre + 0.5 * shape.size.y() * std::abs(R.col(2).dot(d)) + shape.size.x();
    case robot_models::ShapeKind::kCylinder: {
      const double a = R.col(2).dot(d);
      return centre + 0.5 * shape.size.y() * std::abs(a) +
             shape.size.x() * std::sqrt(std::max(0.0, 1.0 - a * a));
    }
  }
  return centre;
}

}  // namespace

double ExtentAlong(const World& world, int robot, const Eigen::Vector2d& origin_W,
                   const Eigen::Vector2d& dir_W) {
  const Eigen::Vector2d u = dir_W.normalized();
  const Eigen::Vector3d d(u.x(), u.y(), 0.0);
  const Eigen::Vector3d o(origin_W.x(), origin_W.y(), 0.0);
  const auto& bodies = world.Model().bodies;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Eigen::Isometry3d X_WB = world.BodyPose(robot, static_cast<int>(b));
    for (const auto& shape : bodies[b].collisions)
      best = std::max(best, ShapeExtent(shape, X_WB * shape.X_BS, d) - o.dot(d));
  }
  return best;
}

DiveTrialResult RunDiveTrial(World& world, int robot, const GoalieSkills& skills,
                             const DiveTrialOptions& options) {
  if (robot < 0 || robot >= world.NumRobots())
    throw core::InputError("dive trial: robot " + std::to_string(robot) +
                                   ": expected 0.." + std::to_string(world.NumRobots() - 1));
  for (double t : options.reach_times_s) {
    if (!(t >= 0 && t <= options.duration_s))
      throw core::InputError("dive trial: reach time " + std::to_string(t) +
                                     " s: expected within 0.." +
                                     std::to_string(options.duration_s) + " s");
  }
  const SkillPlayer& dive =
      options.side == Side::kLeft ? *skills.dive_left : *skills.dive_right;
  const double dt = world.Physics().step_s;
  // the loop cycle (steps since the placement) whose state computes the first dive command
  const int start = dive.StartCycle() - kSkillCyclesAtPlacement;
  const int cycles = static_cast<int>(std::lround(options.duration_s / dt));
  const double sign = options.side == Side::kLeft ? 1.0 : -1.0;
  const Eigen::Vector2d origin(options.x_m, options.y_m);
  // the goalie's own +y (its left), times the dive side
  const Eigen::Vector2d toward =
      sign * Eigen::Vector2d(-std::sin(options.heading_rad), std::cos(options.heading_rad));

  DiveTrialResult out;
  // beam semantics, as the goalie's (goalie.cpp: the server's dive trace is followed closer so)
  world.PlaceRobot(robot, options.x_m, options.y_m, options.heading_rad, options.torso_z_m);
  AgentLink link(world.Model(), robot, options.latency_cycles);
  for (int k = 0; k < kSkillCyclesAtPlacement; ++k) link.Drive(world, dive.At(k));
  for (int c = 0;; ++c) {
    if (options.trace_cycles_before >= 0 && start - c <= options.trace_cycles_before) {
      TraceFrame f;
      f.t_s = c * dt;
      f.t_rel_s = (c - start) * dt;
      f.X_WB = world.BodyPoses(robot);
      f.ball_p_W = world.BallPosition();
      f.ball_q_WB = world.BallOrientation();
      out.trace.push_back(f);
    }
    if (c >= start) {
      // the state the agent reads at cycle c, i.e. after c steps
      DiveSample s;
      s.t_s = (c - start) * dt;
      s.torso_W = world.TorsoPosition(robot);
      s.reach_m = ExtentAlong(world, robot, origin, toward);
      if (out.torso_below_s < 0 && s.torso_W.z() < options.below_height_m)
        out.torso_below_s = s.t_s;
      out.samples.push_back(s);
    }
    if (c >= start + cycles) break;
    link.Drive(world, dive.At(c + kSkillCyclesAtPlacement));
    out.status = world.Step();
    if (out.status != StepStatus::kOk) break;
  }
  for (double t : options.reach_times_s) {
    const auto n = static_cast<std::size_t>(std::lround(t / dt));
    out.reach_m.push_back(n < out.samples.size() ? out.samples[n].reach_m
                                                 : std::numeric_limits<double>::quiet_NaN());
  }
  if (!out.samples.empty()) {
    out.torso_start_W = out.samples.front().torso_W;
    out.torso_final_W = out.samples.back().torso_W;
  }
  return out;
}

std::string DiveCsv(const DiveTrialResult& result) {
  std::string csv = "t_s,torso_x_m,torso_y_m,torso_z_m,reach_m\n";
  char line[160];
  for (const DiveSample& s : result.samples) {
    std::snprintf(line, sizeof line, "%.2f,%.6f,%.6f,%.6f,%.6f\n", s.t_s, s.torso_W.x(),
                  s.torso_W.y(), s.torso_W.z(), s.reach_m);
    csv += line;
  }
  return csv;
}

}  // namespace sim
