#include "sim/scenarios.h"

namespace sim {

std::shared_ptr<const robot_models::RobotModel> DefaultRobotModel() {
  static const std::shared_ptr<const robot_models::RobotModel> model =
      std::make_shared<const robot_models::RobotModel>(
          robot_models::LoadRobotModel(robot_models::DefaultRobotPath()));
  return model;
}

std::unique_ptr<World> MakeDefaultWorld(int num_robots, const PhysicsSpec& physics,
                                        const BallSpec& ball) {
  return std::make_unique<World>(DefaultRobotModel(), FieldSpec{}, ball, physics, num_robots);
}

BallRollResult RunBallRoll(World& world, const Eigen::Vector2d& p_xy, const Eigen::Vector3d& v,
                           double max_s, double rest_speed) {
  BallRollResult r;
  const Eigen::Vector3d start(p_xy.x(), p_xy.y(), world.Ball().radius_m);
  world.PlaceBall(start, v);
  r.positions.push_back(world.BallPosition());
  r.velocities.push_back(world.BallVelocity());
  const int max_cycles = static_cast<int>(max_s / world.Physics().step_s + 0.5);
  for (int c = 0; c < max_cycles; ++c) {
    r.status = world.Step();
    r.positions.push_back(world.BallPosition());
    r.velocities.push_back(world.BallVelocity());
    if (r.status != StepStatus::kOk) break;
    r.outcome = world.BallZoneNow();
    if (r.outcome != BallZone::kInPlay) break;
    if (world.BallVelocity().norm() < rest_speed) break;
  }
  r.final_W = world.BallPosition();
  r.time_to_rest_s = (r.positions.size() - 1) * world.Physics().step_s;
  r.distance_m = (r.final_W - start).head<2>().norm();
  return r;
}

StandResult RunStand(World& world, int robot, double seconds, double x, double y) {
  StandResult r;
  world.PlaceRobot(robot, x, y, 0.0);
  const int joints = static_cast<int>(world.Model().joints.size());
  const int cycles = static_cast<int>(seconds / world.Physics().step_s + 0.5);
  r.torso_z_min_m = world.TorsoPosition(robot).z();
  for (int c = 0; c < cycles; ++c) {
    for (int j = 0; j < joints; ++j) world.SetJointVelocity(robot, j, 0.0);
    r.status = world.Step();
    const double z = world.TorsoPosition(robot).z();
    r.torso_z.push_back(z);
    r.torso_z_min_m = std::min(r.torso_z_min_m, z);
    r.fell = r.fell || z < 0.25;
    ++r.cycles;
    if (r.status != StepStatus::kOk) break;
  }
  r.torso_z_final_m = world.TorsoPosition(robot).z();
  return r;
}

}  // namespace sim
