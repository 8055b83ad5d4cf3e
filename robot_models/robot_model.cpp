#include "robot_models/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/data_path.h"
#include "robot_models/mesh_loader.h"
#include "robot_models/urdf_outline.h"

namespace robot_models {

using core::InputError;
namespace {

namespace fs = std::filesystem;

std::string ReadUrdfText(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw InputError(path + ": URDF file not found (expected a readable URDF file)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read the URDF file (expected a readable URDF file)");
  return text.str();
}

// urdfdom reports why it failed through console_bridge; collect that for the InputError. The
// handler is process-global, so load models from one thread at a time.
class UrdfdomLogCapture : public console_bridge::OutputHandler {
 public:
  UrdfdomLogCapture() { console_bridge::useOutputHandler(this); }
  ~UrdfdomLogCapture() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfdomLogCapture(const UrdfdomLogCapture&) = delete;
  UrdfdomLogCapture& operator=(const UrdfdomLogCapture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors_.empty()) errors_ += "; ";
    errors_ += text;
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

Eigen::Vector3d ToEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = ToEigen(pose.position);
  return X;
}

std::string Text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// resolves a URDF mesh filename against the URDF's folder
std::string ResolveMeshPath(const fs::path& urdf_dir, const std::string& filename,
                            const std::string& context) {
  std::string name = filename;
  if (name.rfind("package://", 0) == 0)
    throw InputError(context + ": mesh '" + filename +
                     "' uses package://, which kicklab does not resolve (expected a path "
                     "relative to the URDF's folder)");
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  fs::path p(name);
  if (p.is_relative()) p = urdf_dir / p;
  return fs::absolute(p).lexically_normal().string();
}

class Loader {
 public:
  Loader(const std::string& path, const UrdfOutline& outline, const urdf::ModelInterface& urdf)
      : path_(path),
        urdf_dir_(fs::absolute(fs::path(path)).parent_path()),
        outline_(outline),
        urdf_(urdf) {}

  RobotModel Build() {
    RobotModel model;
    model.name = urdf_.getName();
    model.source_path = path_;

    // bodies parents-first: depth-first from the root, children in joint file order
    std::map<std::string, std::vector<std::string>> children;  // in joint file order
    for (const OutlineJoint& j : outline_.joints) children[j.parent].push_back(j.child);
    std::vector<std::string> order;
    std::vector<std::string> todo = {outline_.links[outline_.root_link].name};
    while (!todo.empty()) {  // depth first, without recursion
      const std::string link = todo.back();
      todo.pop_back();
      order.push_back(link);
      const auto& kids = children[link];
      for (auto k = kids.rbegin(); k != kids.rend(); ++k) todo.push_back(*k);
    }

    std::map<std::string, int> body_index;
    std::map<std::string, Eigen::Isometry3d> X_ML;  // link frames in M at the zero pose
    for (const std::string& name : order) {
      const std::string where = Where(path_, outline_.LinkLine(name)) + ": link '" + name + "'";
      const auto link_ptr = urdf_.getLink(name);
      if (!link_ptr)  // a backstop: the outline's names are checked to be ones urdfdom keeps
        throw InputError(where + ": urdfdom read no link of that name (expected the name as written)");
      const urdf::Link& link = *link_ptr;
      // urdfdom drops an element it cannot read and carries on: refuse instead
      const OutlineLink& outline = OutlineOf(name);
      if (link.collision_array.size() != outline.collision_capsules.size() ||
          link.visual_array.size() != static_cast<std::size_t>(outline.visuals))
        throw InputError(where + ": urdfdom kept " + std::to_string(link.collision_array.size()) +
                         " of " + std::to_string(outline.collision_capsules.size()) + " <collision> and " +
                         std::to_string(link.visual_array.size()) + " of " +
                         std::to_string(outline.visuals) + " <visual> elements (expected every one "
                         "to be readable)");
      if (!link.inertial)
        throw InputError(where +
                         ": has no <inertial> (expected <inertial> with <mass> and "
                         "<inertia>; every SimSpark body has mass)");
      const Eigen::Isometry3d X_LI = ToIsometry(link.inertial->origin);  // inertial frame
      Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();            // B: COM, link axes
      X_LB.translation() = X_LI.translation();
      if (body_index.empty()) {
        // M sits at the root body's centre of mass, with the root link's axes
        X_ML[name] = X_LB.inverse();
      } else {
        const urdf::Joint& joint = *link.parent_joint;
        X_ML[name] =
            X_ML.at(joint.parent_link_name) * ToIsometry(joint.parent_to_joint_origin_transform);
      }
      Body body;
      body.name = name;
      body.mass_kg = link.inertial->mass;
      body.inertia_B = Inertia(*link.inertial, X_LI.linear(), where);
      body.X_MB = X_ML[name] * X_LB;
      body.collisions = Collisions(link, X_LB.inverse(), where);
      body.visuals = Visuals(link, X_LB.inverse(), where);
      body_index[name] = static_cast<int>(model.bodies.size());
      model.bodies.push_back(std::move(body));
    }

    for (const OutlineJoint& oj : outline_.joints) {
      const std::string where = Where(path_, oj.line) + ": joint '" + oj.name + "'";
      const auto joint_ptr = urdf_.getJoint(oj.name);
      if (!joint_ptr)
        throw InputError(where + ": urdfdom read no joint of that name (expected the name as written)");
      const urdf::Joint& uj = *joint_ptr;
      Joint joint;
      joint.name = oj.name;
      joint.parent_body = body_index.at(oj.parent);
      joint.child_body = body_index.at(oj.child);
      const Eigen::Isometry3d& X_MC = X_ML.at(oj.child);  // the joint frame is the child's
      const Eigen::Vector3d axis = ToEigen(uj.axis);
      if (!axis.allFinite() || axis.norm() < 1e-9)
        throw InputError(where + ": <axis xyz> is zero (expected a non-zero direction)");
      joint.axis_M = (X_MC.linear() * axis).normalized();
      joint.anchor_M = X_MC.translation();
      if (!uj.limits)
        throw InputError(where + ": has no <limit> (expected lower, upper, effort, velocity)");
      joint.lower_rad = uj.limits->lower;
      joint.upper_rad = uj.limits->upper;
      joint.max_speed_rad_s = uj.limits->velocity;
      joint.max_torque_nm = uj.limits->effort;
      if (!std::isfinite(joint.lower_rad) || !std::isfinite(joint.upper_rad) ||
          joint.lower_rad > joint.upper_rad)
        throw InputError(where + ": <limit> lower " + Text(joint.lower_rad) + " is above upper " +
                         Text(joint.upper_rad) + " (expected lower <= upper, in rad)");
      if (!(joint.max_speed_rad_s > 0) || !std::isfinite(joint.max_speed_rad_s))
        throw InputError(where + ": <limit> velocity " + Text(joint.max_speed_rad_s) +
                         " (expected a positive speed in rad/s)");
      if (!(joint.max_torque_nm > 0) || !std::isfinite(joint.max_torque_nm))
        throw InputError(where + ": <limit> effort " + Text(joint.max_torque_nm) +
                         " (expected a positive torque in N·m)");
      model.bodies[joint.child_body].parent_joint = static_cast<int>(model.joints.size());
      model.joints.push_back(joint);
    }
    return model;
  }

 private:
  // URDF inertia is about the COM in the inertial frame I; B has the link's axes: I_B = R I_I Rᵀ
  static Eigen::Matrix3d Inertia(const urdf::Inertial& in, const Eigen::Matrix3d& R_LI,
                                 const std::string& where) {
    if (!std::isfinite(in.mass) || in.mass <= 0)
      throw InputError(where + ": <mass value> " + Text(in.mass) +
                       " (expected a positive mass in kg)");
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d I_B = R_LI * I * R_LI.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_B);
    if (!I.allFinite() || eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0))
      throw InputError(where + ": <inertia> is not positive definite (eigenvalues " +
                       Text(eig.eigenvalues()[0]) + ", " + Text(eig.eigenvalues()[1]) + ", " +
                       Text(eig.eigenvalues()[2]) + " kg·m²; expected all > 0)");
    return 0.5 * (I_B + I_B.transpose());
  }

  std::vector<CollisionShape> Collisions(const urdf::Link& link, const Eigen::Isometry3d& X_BL,
                                         const std::string& where) const {
    std::vector<CollisionShape> shapes;
    const OutlineLink& outline = OutlineOf(link.name);
    for (size_t i = 0; i < link.collision_array.size(); ++i) {
      const urdf::Collision& c = *link.collision_array[i];
      const std::string what =
          where + " collision " + std::to_string(i) + (c.name.empty() ? "" : " '" + c.name + "'");
      const std::optional<OutlineCapsule>& capsule = outline.collision_capsules.at(i);
      CollisionShape s;
      s.name = c.name;
      s.X_BS = X_BL * ToIsometry(c.origin);
      const urdf::Geometry* g = c.geometry.get();
      if (!g) throw InputError(what + ": has no <geometry>");
      if (capsule && g->type != urdf::Geometry::CYLINDER)
        throw InputError(what +
                         ": kicklab:capsule needs a <cylinder> geometry beside it "
                         "(expected the cylinder fallback for other URDF tools)");
      switch (g->type) {
        case urdf::Geometry::BOX: {
          s.kind = ShapeKind::kBox;
          s.size = ToEigen(static_cast<const urdf::Box*>(g)->dim);
          break;
        }
        case urdf::Geometry::SPHERE:
          s.kind = ShapeKind::kSphere;
          s.size.x() = static_cast<const urdf::Sphere*>(g)->radius;
          break;
        case urdf::Geometry::CYLINDER: {
          const auto* cyl = static_cast<const urdf::Cylinder*>(g);
          s.kind = ShapeKind::kCylinder;
          s.size = {cyl->radius, cyl->length, 0};
          if (capsule) {
            // the cylinder stands in for the capsule in other tools; they must agree
            if (std::abs(capsule->radius_m - cyl->radius) > 1e-12 ||
                std::abs(capsule->length_m - cyl->length) > 1e-12)
              throw InputError(Where(path_, capsule->line) + ": link '" + link.name +
                               "': kicklab:capsule radius/length " + Text(capsule->radius_m) + "/" +
                               Text(capsule->length_m) + " differ from its cylinder's " +
                               Text(cyl->radius) + "/" + Text(cyl->length) +
                               " (expected the same numbers)");
            s.kind = ShapeKind::kCapsule;
          }
          break;
        }
        default:
          throw InputError(what +
                           ": geometry is not supported for collision (expected <box>, "
                           "<sphere>, <cylinder> or a kicklab:capsule)");
      }
      const int n = s.kind == ShapeKind::kBox ? 3 : s.kind == ShapeKind::kSphere ? 1 : 2;
      for (int k = 0; k < n; ++k)
        if (!std::isfinite(s.size[k]) || s.size[k] <= 0)
          throw InputError(what + ": geometry size " + Text(s.size[k]) +
                           " (expected positive sizes in m)");
      shapes.push_back(s);
    }
    return shapes;
  }

  std::vector<Visual> Visuals(const urdf::Link& link, const Eigen::Isometry3d& X_BL,
                              const std::string& where) {
    std::vector<Visual> visuals;
    for (size_t i = 0; i < link.visual_array.size(); ++i) {
      const urdf::Visual& v = *link.visual_array[i];
      const std::string what = where + " visual " + std::to_string(i);
      const urdf::Geometry* g = v.geometry.get();
      if (!g || g->type != urdf::Geometry::MESH)
        throw InputError(what +
                         ": geometry is not a <mesh> (expected <mesh filename=...>; "
                         "kicklab draws meshes only)");
      const auto* m = static_cast<const urdf::Mesh*>(g);
      Visual visual;
      visual.mesh_path = ResolveMeshPath(urdf_dir_, m->filename, what);
      visual.scale = ToEigen(m->scale);
      if (!visual.scale.allFinite() || !(visual.scale.minCoeff() > 0))
        throw InputError(what + ": mesh scale is not positive (expected three positive factors)");
      visual.X_BV = X_BL * ToIsometry(v.origin);
      if (v.material) {
        const urdf::Color& c = v.material->color;
        visual.rgba = {c.r, c.g, c.b, c.a};
      }
      auto cached = meshes_.find(visual.mesh_path);
      if (cached == meshes_.end())
        cached = meshes_.emplace(visual.mesh_path, LoadTriangleMesh(visual.mesh_path, what)).first;
      visual.mesh = cached->second;
      visuals.push_back(std::move(visual));
    }
    return visuals;
  }

  const OutlineLink& OutlineOf(const std::string& name) const {
    for (const OutlineLink& l : outline_.links)
      if (l.name == name) return l;
    throw std::logic_error("robot_models: link '" + name + "' missing from the outline");
  }

  std::string path_;
  fs::path urdf_dir_;
  const UrdfOutline& outline_;
  const urdf::ModelInterface& urdf_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;  // shared between visuals
};

}  // namespace

double RobotModel::TotalMassKg() const {
  double total = 0;
  for (const Body& b : bodies) total += b.mass_kg;
  return total;
}

int RobotModel::FindBody(const std::string& body_name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == body_name) return static_cast<int>(i);
  return -1;
}

int RobotModel::FindJoint(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

RobotModel LoadRobotModel(const std::string& urdf_path) {
  const std::string text = ReadUrdfText(urdf_path);
  // tinyxml2 first: XML errors with a line number, file order, tree checks, the capsule extension
  const UrdfOutline outline = ReadUrdfOutline(urdf_path, text);
  urdf::ModelInterfaceSharedPtr urdf;
  {
    UrdfdomLogCapture capture;
    urdf = urdf::parseURDF(text);
    if (!urdf)
      throw InputError(urdf_path + ": urdfdom cannot read the robot (expected a valid URDF): " +
                       (capture.errors().empty() ? "no reason given" : capture.errors()));
    // an error logged on success means urdfdom skipped something it could not read
    if (!capture.errors().empty())
      throw InputError(urdf_path + ": urdfdom skipped part of the robot (expected a valid URDF): " +
                       capture.errors());
  }
  return Loader(urdf_path, outline, *urdf).Build();
}

std::string DefaultRobotPath() { return core::DataPath("robot_models/nao_type4.urdf"); }

}  // namespace robot_models
