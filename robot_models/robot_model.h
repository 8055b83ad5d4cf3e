#pragma once
// RobotModel: the static, validated description of a robot, read once from a URDF file and shared
// read-only. It holds no ODE (or urdfdom, assimp) types; sim::World builds bodies from it.
//
// Frames: M is the model frame (x forward, y left, z up, REP-103), at the root body's centre of mass
// with all joints at zero. Every body frame B sits at that body's centre of mass; X_MB is its pose in M
// at the zero pose. Hinge axes and anchors are expressed in M at the zero pose.
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace robot_models {

enum class ShapeKind { kBox, kSphere, kCapsule, kCylinder };

struct CollisionShape {
  std::string name;  // URDF collision name; feet and toes use SimSpark's FRP names lf rf lf1 rf1
  ShapeKind kind = ShapeKind::kBox;
  // box: full extents (x, y, z) in m; sphere: radius in x; capsule and cylinder: radius in x and
  // length in y (along the shape's local z; a capsule's length excludes its end caps).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  // shape pose in the body frame
};

// a triangle mesh as read by assimp: positions in the mesh's own frame, one normal per vertex
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<unsigned> indices;  // three per triangle
};

struct Visual {
  std::string mesh_path;  // absolute path of the mesh file
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Isometry3d X_BV = Eigen::Isometry3d::Identity();  // visual pose in the body frame
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
  std::shared_ptr<const TriangleMesh> mesh;  // loaded and checked at model load time
};

struct Body {
  std::string name;
  double mass_kg = 0;
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Zero();  // about the centre of mass, kg·m², in B
  Eigen::Isometry3d X_MB = Eigen::Isometry3d::Identity();
  std::vector<CollisionShape> collisions;  // empty for SimSpark's collider-less bodies
  std::vector<Visual> visuals;
  int parent_joint = -1;  // index into RobotModel::joints; -1 for the root
};

struct Joint {
  std::string name;  // SimSpark perceptor name, e.g. "llj4"
  int parent_body = -1;
  int child_body = -1;
  Eigen::Vector3d axis_M = Eigen::Vector3d::UnitX();    // unit vector
  Eigen::Vector3d anchor_M = Eigen::Vector3d::Zero();   // m
  double lower_rad = 0, upper_rad = 0;                  // lower <= upper
  double max_speed_rad_s = 0;                           // > 0
  double max_torque_nm = 0;                             // > 0
};

struct RobotModel {
  std::string name;
  std::string source_path;
  std::vector<Body> bodies;  // bodies[0] is the root (the torso); parents come before children
  std::vector<Joint> joints; // URDF order; every non-root body has exactly one parent joint

  double TotalMassKg() const;
  int FindBody(const std::string& name) const;   // -1 if absent
  int FindJoint(const std::string& name) const;  // -1 if absent
};

// Reads, checks and resolves a URDF file (hinge = "revolute"; "fixed" is not merged and is rejected,
// since SimSpark has none). Throws InputError naming the file and the element on: a missing file,
// malformed XML, a link without inertial, non-positive mass, an inertia that is not positive
// definite, an unsupported joint type, lower limit above upper, a missing mesh file, a mesh assimp
// cannot read. Mesh paths resolve relative to the URDF's folder.
RobotModel LoadRobotModel(const std::string& urdf_path);

// the repository's Nao type-4 model (robot_models/nao_type4.urdf)
std::string DefaultRobotPath();

}  // namespace robot_models
