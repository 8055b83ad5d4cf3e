#pragma once
// One scenario library shared by tests, tools and benchmarks (STYLE.md, after Box2D's shared/), so
// the numbers in README, in `kicklab bench` and in the tests come from the same setup.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "robot_models/robot_model.h"
#include "sim/world.h"

namespace sim {

// the repository's Nao type-4 model, loaded once per process and shared read-only
std::shared_ptr<const robot_models::RobotModel> DefaultRobotModel();

// a world with SimSpark's default specs and `num_robots` Nao type 4 robots
std::unique_ptr<World> MakeDefaultWorld(int num_robots,
                                        const PhysicsSpec& physics = PhysicsSpec{},
                                        const BallSpec& ball = BallSpec{});

// the ball alone, launched like the trainer's (ball (pos ..)(vel ..)): on the ground, no spin
struct BallRollResult {
  double distance_m = 0;     // straight-line distance from the launch point to the final point
  double time_to_rest_s = 0; // time of the last step before the end
  Eigen::Vector3d final_W = Eigen::Vector3d::Zero();
  BallZone outcome = BallZone::kInPlay;  // kInPlay means it came to rest on the field
  StepStatus status = StepStatus::kOk;
  std::vector<Eigen::Vector3d> positions;   // one per cycle, from t = 0
  std::vector<Eigen::Vector3d> velocities;
};
// runs until the ball's speed < rest_speed, it scores, leaves the field, or max_s passes
BallRollResult RunBallRoll(World& world, const Eigen::Vector2d& p_xy, const Eigen::Vector3d& v,
                           double max_s = 60.0, double rest_speed = 0.01);

// a Nao placed at (x, y) facing +x with every joint commanded 0 (the reference stand trace)
struct StandResult {
  double torso_z_final_m = 0;
  double torso_z_min_m = 0;
  bool fell = false;  // torso centre below 0.25 m (SimSpark's "not standing") at any time
  int cycles = 0;
  std::vector<double> torso_z;  // per cycle
  StepStatus status = StepStatus::kOk;
};
StandResult RunStand(World& world, int robot, double seconds, double x = -1.0, double y = 0.0);

}  // namespace sim
