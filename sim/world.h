#pragma once
// sim::World owns all mutable physics state: one ODE world with SimSpark's field, the ball and
// zero or more Nao robots built from one RobotModel. Static inputs (model, specs) are shared
// read-only. ODE types stay in world.cpp (pimpl).
//
// Cycle semantics (spec §5): effector commands set before Step() act during that step; Step() adds
// drag forces, collides, and runs one dWorldStep of PhysicsSpec::step_s.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "robot_models/robot_model.h"
#include "sim/field_rules.h"
#include "sim/specs.h"

namespace sim {

struct BodyState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();
  bool enabled = true;
};

// everything that determines the future of a world: restoring it replays bit-identically, except
// that ODE's auto-disable idle counters (not reachable through its API) restart on Restore
struct WorldSnapshot {
  std::vector<BodyState> bodies;      // ball, then every robot's bodies in model order
  std::vector<double> motor_velocity; // every robot's hinge targets, rad/s
  std::vector<char> robot_enabled;
  std::vector<std::int64_t> freeze_cycle;  // every robot's joints: self-collision freeze cycle
  double time_s = 0;
  std::int64_t cycle = 0;
};

enum class StepStatus { kOk, kNumericalTrouble };

// summed contact force on a foot or toe box, as SimSpark's force resistance perceptor reports it
struct ContactForce {
  bool touching = false;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // N
};

class World {
 public:
  World(std::shared_ptr<const robot_models::RobotModel> model, const FieldSpec& field,
        const BallSpec& ball, const PhysicsSpec& physics, int num_robots);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const robot_models::RobotModel& Model() const { return *model_; }
  const FieldSpec& Field() const { return field_; }
  const BallSpec& Ball() const { return ball_; }
  const PhysicsSpec& Physics() const { return physics_; }
  int NumRobots() const { return num_robots_; }

  // trainer (ball (pos ..)(vel ..)): teleport, set linear velocity, zero spin, wake
  void PlaceBall(const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W = Eigen::Vector3d::Zero());
  Eigen::Vector3d BallPosition() const;
  Eigen::Quaterniond BallOrientation() const;  // the ball body's rotation (it spins as it rolls)
  Eigen::Vector3d BallVelocity() const;
  Eigen::Vector3d BallAngularVelocity() const;
  BallZone BallZoneNow() const;

  // beam semantics (spec §8): torso centre at (x, y, torso_z), upright, facing `heading_rad`
  // (counter-clockwise from world +x), every joint at zero, all velocities and motor targets zero
  void PlaceRobot(int robot, double x, double y, double heading_rad, double torso_z = 0.4);
  // the trainer's (agent (move ..)) of a robot that init has just dropped, as the server's
  // reference kicks place the striker (issue 12). rcssserver3d's init puts a new robot, legs
  // straight, with its torso at z 0.4 and lets it fall; the move kInitDropSteps steps later
  // carries every body rigidly, keeping its pose relative to the torso, sets the torso upright at
  // (x, y, torso_z) facing `heading_rad`, and zeroes all velocities (soccerbase.cpp
  // MoveAndRotateAgent). The drop's landing leaves the joints slightly sprung, unlike PlaceRobot's
  // exact zero pose, and the kick's outcome depends on it. Motor targets are zero, as after
  // PlaceRobot.
  void TrainerMoveRobot(int robot, double x, double y, double heading_rad, double torso_z);
  // hinge effector: target velocity in rad/s, clamped to the joint's max speed; persists until the
  // next command; a command for a joint at or beyond a stop is ignored (0.7.2+); a joint frozen by
  // the self-collision rule (sim/self_collision.h) takes it as 0; nonzero wakes it
  void SetJointVelocity(int robot, int joint, double velocity_rad_s);
  double JointVelocityCommand(int robot, int joint) const;
  std::vector<double> JointVelocityCommands(int robot) const;  // every joint's, in joint order
  double JointAngle(int robot, int joint) const;  // rad, ODE hinge angle of child vs parent
  std::vector<double> JointAngles(int robot) const;
  Eigen::Isometry3d BodyPose(int robot, int body) const;  // X_WB, B at the body's centre of mass
  std::vector<Eigen::Isometry3d> BodyPoses(int robot) const;
  Eigen::Vector3d TorsoPosition(int robot) const;
  Eigen::Vector3d TorsoUp(int robot) const;  // torso z axis in world
  Eigen::Vector3d GyroDegPerS(int robot) const;      // torso angular velocity in the torso frame
  Eigen::Vector3d AccelerometerMPerS2(int robot) const;  // (v - v_prev)/dt - g, torso frame
  ContactForce FootForce(int robot, int body) const;  // contacts of that body in the last step
  // disable (or re-enable) every body of a robot: a disabled robot still blocks the ball
  void SetRobotEnabled(int robot, bool enabled);
  // one robot's body states and motor targets, for moving a cached motion (no stop rule applied)
  std::vector<BodyState> RobotBodyStates(int robot) const;
  void SetRobotBodyStates(int robot, const std::vector<BodyState>& states,
                          const std::vector<double>& motor_velocity);
  bool RobotEnabled(int robot) const;

  StepStatus Step();
  double TimeS() const { return time_s_; }
  std::int64_t Cycle() const { return cycle_; }

  // contacts of the last step between the ball and a robot, and the number of contact joints
  bool BallTouchedRobot(int robot) const;
  // joints the self-collision rule has frozen since this world was built (restores do not reset
  // it), and whether a joint is frozen now
  std::int64_t SelfCollisionFreezes() const;
  bool JointFrozen(int robot, int joint) const;
  int LastContactCount() const;

  WorldSnapshot Save() const;
  void Restore(const WorldSnapshot& snapshot);
  std::uint64_t StateHash() const;  // FNV-1a over the exact bits of every body state

 private:
  struct Ode;
  std::shared_ptr<const robot_models::RobotModel> model_;
  FieldSpec field_;
  BallSpec ball_;
  PhysicsSpec physics_;
  int num_robots_;
  double time_s_ = 0;
  std::int64_t cycle_ = 0;
  std::unique_ptr<Ode> ode_;
  // each body's state relative to the torso after init's drop (TrainerMoveRobot), made on first use
  std::vector<BodyState> init_drop_shape_;
  const std::vector<BodyState>& InitDropShape();
};

// steps between init dropping a robot and the trainer's move in the server's reference timeline
// (connect, init, 3 more zero-velocity cycles, then the trainer's commands): measured on
// rcssserver3d 0.7.3, where this many reproduces its kicks exactly
constexpr int kInitDropSteps = 4;
// the torso height init drops a robot from (gamestateaspect.cpp: AgentRadius 0.4)
constexpr double kInitTorsoZ = 0.4;

}  // namespace sim
