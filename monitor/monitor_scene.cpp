#include "monitor/monitor_scene.h"

#include <cstdio>

#include "core/error.h"

namespace monitor {
namespace {

Eigen::Matrix4d Translation(double x, double y, double z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(x, y, z);
  return m;
}

Eigen::Matrix4d Rotation(const Eigen::Matrix3d& R, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = R;
  m.block<3, 1>(0, 3) = t;
  return m;
}

// the server's meshes are modelled y-up; these exact rotations are what its float matrices round
// (it prints 8.74228e-08 and the like where these have 0)
Eigen::Matrix3d YUpToZUpFacingBack() {  // field, sky, robot torso and head: x -> -x, y -> z, z -> y
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  return R;
}
Eigen::Matrix3d GoalMeshTurn() {  // the goal meshes: x -> y, y -> z, z -> x
  Eigen::Matrix3d R;
  R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return R;
}

SceneNode Transform(const Eigen::Matrix4d& m, std::vector<SceneNode> children = {}) {
  SceneNode n;
  n.fixed = m;
  n.children = std::move(children);
  return n;
}

SceneNode Leaf(NodeKind kind, std::string attributes) {
  SceneNode n;
  n.kind = kind;
  n.attributes = std::move(attributes);
  return n;
}

SceneNode Mesh(const std::string& file, const std::string& scale, const std::string& materials,
               bool transparent = false) {
  return Leaf(NodeKind::kStaticMesh, std::string("(setVisible 1) ") +
                                         (transparent ? "(setTransparent) " : "") + "(load models/" +
                                         file + ") (sSc " + scale + ")(resetMaterials " + materials +
                                         ")");
}

SceneNode Shape(const std::string& load, const std::string& scale, const std::string& material,
                bool visible = true, bool transparent = false) {
  return Leaf(NodeKind::kShape, std::string("(setVisible ") + (visible ? "1" : "0") + ") " +
                                    (transparent ? "(setTransparent) " : "") + "(load " + load +
                                    ") (sSc " + scale + ") (sMat " + material + ")");
}

// goal at x = side·(L/2 + depth/2), z = height/2, the right one turned about z: the net mesh, then
// the transforms of its side walls, back wall, roof and the two post landmarks (no geometry sent)
SceneNode Goal(const sim::FieldSpec& f, double side) {
  const double d = f.goal_depth_m, h = f.goal_height_m, w = f.goal_width_m;
  const double wall = f.post_thickness_m / 2;
  const bool left = side < 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (!left) R.diagonal() << -1, -1, 1;  // a half turn about z
  std::vector<SceneNode> parts;
  parts.push_back(Transform(Rotation(GoalMeshTurn(), {d / 2, 0, -h / 2}),
                            {Mesh(left ? "leftsoccergoal.obj" : "rightsoccergoal.obj", "2.18 0.88 0.68",
                                  left ? "naogoalnet yellow" : "naogoalnet sky-blue", true)}));
  parts.push_back(Transform(Translation(0, -(w / 2 + wall), 0)));
  parts.push_back(Transform(Translation(0, w / 2 + wall, 0)));
  parts.push_back(Transform(Translation(-(d / 2 - wall), 0, 0)));
  parts.push_back(Transform(Translation(0, 0, h / 2 + wall)));
  parts.push_back(Transform(Translation(d / 2, w / 2, h / 2)));
  parts.push_back(Transform(Translation(d / 2, -w / 2, h / 2)));
  return Transform(Rotation(R, {side * (f.HalfLength() + d / 2), 0, h / 2}), std::move(parts));
}

// one body's look on the server's type-4 Nao (nao_hetero.rsg with naolegtoe.rsg), in its order
struct BodyLook {
  const char* body;
  const char* mesh;       // models/<mesh>; nullptr: a primitive shape
  const char* load;       // the primitive, when mesh is nullptr
  const char* scale;
  const char* material;   // the shape's material, or the mesh's materials after the team's
  bool numbered;          // the mesh also carries matNum<n> (RoboViz finds the robot by it)
  bool mesh_frame;        // the mesh sits in a y-up-to-z-up transform
};

const BodyLook kLooks[] = {
    {"torso", "naobody4.obj", nullptr, "0.1 0.1 0.1", "naowhite", true, true},
    {"neck", nullptr, "StdCapsule 0.015 0.08", "1 1 1", "matDarkGrey", false, false},
    {"head", "naohead.obj", nullptr, "0.1 0.1 0.1", "naoblack naogrey naowhite", false, true},
    {"rshoulder", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"rupperarm", "rupperarm4.obj", nullptr, "0.07 0.07 0.07", "naowhite", false, false},
    {"relbow", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"rlowerarm", "rlowerarm.obj", nullptr, "0.05 0.05 0.05", "naowhite", false, false},
    {"lshoulder", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"lupperarm", "lupperarm4.obj", nullptr, "0.07 0.07 0.07", "naowhite", false, false},
    {"lelbow", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"llowerarm", "llowerarm.obj", nullptr, "0.05 0.05 0.05", "naowhite", false, false},
    {"rhip1", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"rhip2", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"rthigh", "rthigh.obj", nullptr, "0.07 0.07 0.07", "naowhite", true, false},
    {"rshank", "rshank4.obj", nullptr, "0.08 0.08 0.08", "naowhite", false, false},
    {"rankle", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matRed", false, false},
    {"rfoot", "rfoot.obj", nullptr, "0.08 0.062241 0.08", "naowhite", false, false},
    {"rtoe", "rfoot.obj", nullptr, "0.08 0.0228259 0.04", "naowhite", false, false},
    {"lhip1", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"lhip2", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matYellow", false, false},
    {"lthigh", "lthigh.obj", nullptr, "0.07 0.07 0.07", "naowhite", false, false},
    {"lshank", "lshank4.obj", nullptr, "0.08 0.08 0.08", "naowhite", false, false},
    {"lankle", nullptr, "StdUnitSphere", "0.01 0.01 0.01", "matRed", false, false},
    {"lfoot", "lfoot.obj", nullptr, "0.08 0.062241 0.08", "naowhite", false, false},
    {"ltoe", "lfoot.obj", nullptr, "0.08 0.0228259 0.04", "naowhite", false, false},
};

SceneNode Robot(const robot_models::RobotModel& model, int robot, const RobotEntry& entry) {
  if (entry.number < 1 || entry.number > 11)
    throw core::InputError("monitor log: robot number " + std::to_string(entry.number) +
                                   ": expected 1..11");
  const std::string team = entry.left_team ? "matLeft" : "matRight";
  const std::string num = "matNum" + std::to_string(entry.number);
  std::vector<SceneNode> bodies;
  for (const BodyLook& look : kLooks) {
    const int b = model.FindBody(look.body);
    if (b < 0)
      throw core::InputError(std::string("monitor log: the robot model has no body '") +
                                     look.body + "' (expected SimSpark's Nao type 4)");
    SceneNode body;
    body.source = {PoseSource::kBody, robot, b};
    SceneNode look_node =
        look.mesh ? Mesh(look.mesh, look.scale,
                         (look.numbered ? num + " " : "") + team + " " + look.material)
                  : Shape(look.load, look.scale, look.material);
    if (look.mesh_frame)
      body.children.push_back(Transform(Rotation(YUpToZUpFacingBack()), {look_node}));
    else
      body.children.push_back(look_node);
    // the torso carries the selection ring a monitor may show, hidden
    if (std::string(look.body) == "torso")
      body.children.push_back(Transform(Eigen::Matrix4d::Identity(),
                                        {Shape("StdUnitCylinder 1 1", "0.2 0.2 0.02", "matSelect",
                                               false, true)}));
    bodies.push_back(std::move(body));
  }
  return Transform(Eigen::Matrix4d::Identity(), std::move(bodies));
}

}  // namespace

const std::vector<std::string>& ServerBodyOrder() {
  static const std::vector<std::string> order = [] {
    std::vector<std::string> o;
    for (const BodyLook& look : kLooks) o.push_back(look.body);
    return o;
  }();
  return order;
}

Eigen::Matrix4d ServerBodyMatrix(const Eigen::Isometry3d& X_WB) {
  // SimSpark's body axes in kicklab's: x_SS = -y_M, y_SS = x_M, z_SS = z_M
  Eigen::Matrix3d R_BS;
  R_BS << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  return Rotation(X_WB.linear() * R_BS, X_WB.translation());
}

Eigen::Isometry3d BodyPoseFromServer(const Eigen::Matrix4d& M) {
  Eigen::Matrix3d R_SB;
  R_SB << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = M.block<3, 3>(0, 0) * R_SB;
  X.translation() = M.block<3, 1>(0, 3);
  return X;
}

std::vector<SceneNode> BuildServerScene(const robot_models::RobotModel& model,
                                        const sim::FieldSpec& f, const sim::BallSpec& ball,
                                        const std::vector<RobotEntry>& robots) {
  std::vector<SceneNode> roots;
  roots.push_back(Transform(Translation(-10, 10, 10),
                            {Leaf(NodeKind::kLight, "(setDiffuse 1 1 1 1) (setAmbient 0.8 0.8 0.8 1) "
                                                    "(setSpecular 0.1 0.1 0.1 1)")}));
  roots.push_back(Transform(Translation(10, -10, 10),
                            {Leaf(NodeKind::kLight, "(setDiffuse 1 1 1 1) (setAmbient 0 0 0 1) "
                                                    "(setSpecular 0.1 0.1 0.1 1)")}));
  roots.push_back(Transform(Rotation(YUpToZUpFacingBack()),
                            {Mesh("naosoccerfield.obj", "2.5 1 2.5", "None_rcs-naofield.png")}));
  roots.push_back(Transform(
      Rotation(YUpToZUpFacingBack()),
      {Mesh("skybox.obj", "10 10 10",
            "Material_skyrender_0001.tif Material_skyrender_0002.tif Material_skyrender_0003.tif "
            "Material_skyrender_0004.tif Material_skyrender_0005.tif Material_skyrender_0006.tif")}));
  roots.push_back(Goal(f, -1));
  roots.push_back(Goal(f, 1));
  // outer walls, as sim/world.cpp builds them: 1 m boxes a third of the length beyond the goal lines
  // and three quarters of the width beyond the touch lines
  const double wx = f.HalfLength() + f.length_m / 3 - 0.01, wy = f.HalfWidth() + 0.75 * f.width_m;
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", static_cast<float>(v));
    return std::string(buf);
  };
  const std::string long_x = "1 " + num(2 * wy + 1) + " 1", long_y = num(2 * wx + 1) + " 1 1";
  roots.push_back(Transform(Translation(-wx, 0, 0), {Shape("StdUnitBox", long_x, "matGrey")}));
  roots.push_back(Transform(Translation(wx, 0, 0), {Shape("StdUnitBox", long_x, "matGrey")}));
  roots.push_back(Transform(Translation(0, wy, 0), {Shape("StdUnitBox", long_y, "matGrey")}));
  roots.push_back(Transform(Translation(0, -wy, 0), {Shape("StdUnitBox", long_y, "matGrey")}));
  // corner flags, then 21 landmark transforms the server keeps at the origin without geometry
  // (the field lines it senses: 11 straight lines and 10 pieces of the centre circle)
  for (const auto& [x, y] : {std::pair{-1, 1}, {-1, -1}, {1, 1}, {1, -1}})
    roots.push_back(Transform(Translation(x * f.HalfLength(), y * f.HalfWidth(), 0)));
  for (int i = 0; i < 21; ++i) roots.push_back(Transform(Eigen::Matrix4d::Identity()));
  const std::string r = num(ball.radius_m);
  SceneNode ball_node = Transform(Eigen::Matrix4d::Identity(),
                                  {Mesh("soccerball.obj", r + " " + r + " " + r,
                                        "soccerball_rcs-soccerball.png")});
  ball_node.source.kind = PoseSource::kBall;
  roots.push_back(std::move(ball_node));
  for (std::size_t i = 0; i < robots.size(); ++i)
    roots.push_back(Robot(model, static_cast<int>(i), robots[i]));
  return roots;
}

}  // namespace monitor
