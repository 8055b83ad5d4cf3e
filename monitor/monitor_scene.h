#pragma once
// The scene graph rcssserver3d 0.7.3's monitor sends for the soccer field with Nao type-4 robots,
// as its logs show it (tests/data/reference/simspark_monitor_*): two lights, the field and sky
// meshes, both goals, the four outer walls, the landmark transforms, the ball, then each robot as
// one top-level transform holding one transform per body with the server's mesh names and
// materials.
//
// Frames: a robot body's transform is the server's body frame, at the body centre with SimSpark's
// axes (x = the robot's right, y = forward), so X_W_server = X_WB · Rz(−90°) for kicklab's body
// frame B (REP-103 axes, robot_models/README.md "Frames"). The torso and head meshes sit in one more
// fixed transform that turns the mesh's y-up frame to z-up.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot_models/robot_model.h"
#include "sim/specs.h"

namespace monitor {

enum class NodeKind { kTransform, kLight, kStaticMesh, kShape };  // TRF, Light, StaticMesh, SMN

// what moves a transform: nothing, the ball, or one body of one robot
struct PoseSource {
  enum Kind { kFixed, kBall, kBody } kind = kFixed;
  int robot = -1, body = -1;  // kBody: robot index and RobotModel body index
};

struct SceneNode {
  NodeKind kind = NodeKind::kTransform;
  // transform: the local matrix of a fixed one (column-major as printed); others: the attributes a
  // full state prints after the kind, e.g. "(setVisible 1) (load StdUnitBox) (sSc 1 51 1) (sMat matGrey)"
  Eigen::Matrix4d fixed = Eigen::Matrix4d::Identity();
  PoseSource source;
  std::string attributes;
  std::vector<SceneNode> children;
};

struct RobotEntry {
  bool left_team = true;  // matLeft / matRight
  int number = 1;         // matNum<number>
};

// every root node of the scene in the server's order; robots[i] is robot i of the recorded world.
// Throws core::InputError if the model lacks one of the type-4 bodies or a number is not
// in 1..11.
std::vector<SceneNode> BuildServerScene(const robot_models::RobotModel& model,
                                        const sim::FieldSpec& field, const sim::BallSpec& ball,
                                        const std::vector<RobotEntry>& robots);

// the server's body transform for kicklab's body pose X_WB (see Frames above)
Eigen::Matrix4d ServerBodyMatrix(const Eigen::Isometry3d& X_WB);
// and back: kicklab's body pose from a server body matrix
Eigen::Isometry3d BodyPoseFromServer(const Eigen::Matrix4d& M);

// kicklab's names of the type-4 bodies in the order the server lists them under a robot
const std::vector<std::string>& ServerBodyOrder();

}  // namespace monitor
