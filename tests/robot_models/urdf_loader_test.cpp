// The URDF loader on a tiny valid robot (frame and inertia arithmetic) and on broken files, each of
// which must give an InputError naming the file, the element and what was expected.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "robot_models/mesh_loader.h"
#include "robot_models/robot_model.h"

namespace robot_models {

using core::InputError;
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Data(const std::string& name) {
  return std::string(KICKLAB_TEST_DATA) + "/urdf/" + name;
}

TEST(UrdfLoader, TwoLinkFramesAndInertia) {
  const RobotModel m = LoadRobotModel(Data("two_link.urdf"));
  EXPECT_EQ(m.name, "two_link");
  EXPECT_EQ(m.source_path, Data("two_link.urdf"));
  ASSERT_EQ(m.bodies.size(), 2u);
  ASSERT_EQ(m.joints.size(), 1u);
  const Body& base = m.bodies[0];
  const Body& arm = m.bodies[1];
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(arm.name, "arm");
  EXPECT_DOUBLE_EQ(m.TotalMassKg(), 2.5);
  EXPECT_EQ(arm.parent_joint, 0);

  // M sits at the base's COM, 0.05 above the base link origin
  EXPECT_TRUE(base.X_MB.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  // the arm link is at (0,0,0.5) in the base link, turned 90 deg about z; its COM 0.1 along its x
  EXPECT_LT((arm.X_MB.translation() - Eigen::Vector3d(0, 0.1, 0.45)).norm(), 1e-12);
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(arm.X_MB.linear().isApprox(Rz, 1e-12));
  // inertial frame turned 90 deg about z: diag(1, 2, 3) mkg·m² becomes diag(2, 1, 3) in B
  EXPECT_TRUE(arm.inertia_B.isApprox(
      Eigen::Vector3d(0.002, 0.001, 0.003).asDiagonal().toDenseMatrix(), 1e-12))
      << arm.inertia_B;
  EXPECT_TRUE(base.inertia_B.isApprox(
      Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal().toDenseMatrix(), 1e-15));

  const Joint& j = m.joints[0];
  EXPECT_EQ(j.name, "hinge");
  EXPECT_EQ(j.parent_body, 0);
  EXPECT_EQ(j.child_body, 1);
  EXPECT_TRUE(j.axis_M.isApprox(Eigen::Vector3d::UnitY(), 1e-12)) << j.axis_M.transpose();
  EXPECT_LT((j.anchor_M - Eigen::Vector3d(0, 0, 0.45)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(j.lower_rad, -0.5);
  EXPECT_DOUBLE_EQ(j.upper_rad, 1.0);
  EXPECT_DOUBLE_EQ(j.max_speed_rad_s, 4);
  EXPECT_DOUBLE_EQ(j.max_torque_nm, 3);

  // collisions: a box, a kicklab capsule (turned to lie along the arm) and a plain cylinder
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].kind, ShapeKind::kBox);
  EXPECT_EQ(base.collisions[0].name, "base_box");
  EXPECT_TRUE(base.collisions[0].size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  ASSERT_EQ(arm.collisions.size(), 2u);
  const CollisionShape& capsule = arm.collisions[0];
  EXPECT_EQ(capsule.kind, ShapeKind::kCapsule);
  EXPECT_DOUBLE_EQ(capsule.size.x(), 0.02);
  EXPECT_DOUBLE_EQ(capsule.size.y(), 0.2);
  EXPECT_LT(capsule.X_BS.translation().norm(), 1e-12);
  const Eigen::Matrix3d Ry =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(capsule.X_BS.linear().isApprox(Ry, 1e-12));
  EXPECT_EQ(arm.collisions[1].kind, ShapeKind::kCylinder);
  EXPECT_LT((arm.collisions[1].X_BS.translation() - Eigen::Vector3d(0.1, 0, 0)).norm(), 1e-12);

  // visuals: mesh resolved against the URDF folder, loaded once, scale and colour kept
  ASSERT_EQ(base.visuals.size(), 1u);
  ASSERT_EQ(arm.visuals.size(), 1u);
  const Visual& v = base.visuals[0];
  EXPECT_EQ(v.mesh_path.substr(0, 1), "/");
  EXPECT_NE(v.mesh_path.find("urdf/meshes/tetra.obj"), std::string::npos);
  EXPECT_TRUE(v.scale.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(v.rgba.isApprox(Eigen::Vector4f(1, 0, 0, 1)));
  EXPECT_TRUE(v.X_BV.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  EXPECT_TRUE(arm.visuals[0].rgba.isApprox(Visual().rgba));  // no material: the default
  EXPECT_EQ(v.mesh.get(), arm.visuals[0].mesh.get());
  ASSERT_TRUE(v.mesh);
  EXPECT_EQ(v.mesh->indices.size(), 12u);
}

struct BrokenCase {
  const char* file;
  std::vector<std::string> expect;  // substrings of the message besides the file name
};

class BrokenUrdf : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenUrdf, ThrowsInputErrorNamingFileAndElement) {
  const BrokenCase& c = GetParam();
  try {
    LoadRobotModel(Data(c.file));
    FAIL() << c.file << " loaded";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(c.file), std::string::npos) << msg;
    for (const std::string& s : c.expect)
      EXPECT_NE(msg.find(s), std::string::npos) << s << " in: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Loader, BrokenUrdf,
    ::testing::Values(
        BrokenCase{"does_not_exist.urdf", {"not found", "URDF"}},
        BrokenCase{"malformed.urdf", {"malformed XML", "link", ":29:"}},
        BrokenCase{"no_inertial.urdf", {"link 'arm'", "<inertial>"}},
        BrokenCase{"zero_mass.urdf", {"link 'arm'", "mass", "positive"}},
        BrokenCase{"negative_mass.urdf", {"link 'arm'", "-0.5", "positive"}},
        BrokenCase{"inertia_not_pd.urdf", {"link 'arm'", "<inertia>", "positive definite"}},
        BrokenCase{"fixed_joint.urdf", {"joint 'hinge'", "'fixed'", "expected 'revolute'"}},
        BrokenCase{"unknown_joint_type.urdf", {"joint 'hinge'", "'ball'", "expected 'revolute'"}},
        BrokenCase{"limits_reversed.urdf", {"joint 'hinge'", "lower 1 is above upper -0.5"}},
        BrokenCase{"zero_axis.urdf", {"joint 'hinge'", "axis", "zero"}},
        BrokenCase{"no_limit.urdf", {"urdfdom", "hinge", "limits"}},
        BrokenCase{"missing_mesh.urdf", {"link 'arm' visual", "no_such_mesh.obj", "not found"}},
        BrokenCase{"garbage_mesh.urdf", {"link 'arm' visual", "garbage.obj", "no triangles"}},
        BrokenCase{"empty_mesh.urdf", {"link 'arm' visual", "empty.obj", "assimp cannot read"}},
        BrokenCase{"bad_index_mesh.urdf",
                   {"link 'arm' visual", "bad_index.obj", "vertex index out of range"}},
        BrokenCase{"unconnected_link.urdf", {"link 'loose'", "not connected"}},
        BrokenCase{"control_char_name.urdf",
                   {"control character 10", "expected a printable name"}},  // XML reads CR as LF
        BrokenCase{"two_roots.urdf", {"more than one root", "'base'", "'other'"}},
        BrokenCase{"capsule_mismatch.urdf", {"link 'arm'", "kicklab:capsule", "cylinder"}}),
    [](const ::testing::TestParamInfo<BrokenCase>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for (char& ch : name)
        if (ch == '_') ch = 'X';
      return name;
    });

TEST(MeshLoader, RepositoryMeshesAreClosedOutwardAndSmall) {
  const std::string dir = std::string(KICKLAB_SOURCE_DIR) + "/robot_models/meshes/";
  struct Case {
    const char* file;
    size_t triangles;
    Eigen::Vector3f half_extent;
  };
  const Case cases[] = {{"unit_box.obj", 12, {0.5f, 0.5f, 0.5f}},
                        {"unit_sphere.obj", 352, {1, 1, 1}},
                        {"neck_capsule.obj", 256, {0.015f, 0.015f, 0.055f}}};
  for (const Case& c : cases) {
    const auto mesh = LoadTriangleMesh(dir + c.file, "test");
    ASSERT_EQ(mesh->positions.size(), mesh->normals.size());
    EXPECT_EQ(mesh->indices.size(), 3 * c.triangles) << c.file;
    Eigen::Vector3f lo = mesh->positions[0], hi = mesh->positions[0];
    for (const Eigen::Vector3f& p : mesh->positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    EXPECT_TRUE(hi.isApprox(c.half_extent, 1e-5)) << c.file << ": " << hi.transpose();
    EXPECT_TRUE(lo.isApprox(-c.half_extent, 1e-5)) << c.file << ": " << lo.transpose();
    for (const Eigen::Vector3f& n : mesh->normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f) << c.file;
    // every triangle faces away from the centre (all three shapes are convex about the origin)
    for (size_t t = 0; t < mesh->indices.size(); t += 3) {
      const Eigen::Vector3f& a = mesh->positions[mesh->indices[t]];
      const Eigen::Vector3f& b = mesh->positions[mesh->indices[t + 1]];
      const Eigen::Vector3f& d = mesh->positions[mesh->indices[t + 2]];
      const Eigen::Vector3f face = (b - a).cross(d - a);
      EXPECT_GT(face.dot(a + b + d), 0) << c.file << " triangle " << t / 3;
      EXPECT_GT(face.dot(mesh->normals[mesh->indices[t]]), 0) << c.file << " triangle " << t / 3;
    }
  }
  // sphere vertices lie on the unit sphere
  const auto sphere = LoadTriangleMesh(dir + "unit_sphere.obj", "test");
  for (const Eigen::Vector3f& p : sphere->positions) EXPECT_NEAR(p.norm(), 1.0f, 1e-5f);
}

TEST(MeshLoader, GeneratesNormalsWhenTheFileHasNone) {
  const auto mesh = LoadTriangleMesh(Data("meshes/tetra.obj"), "test");
  EXPECT_EQ(mesh->indices.size(), 12u);
  for (const Eigen::Vector3f& n : mesh->normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
}

TEST(MeshLoader, MissingFileNamesContextAndPath) {
  try {
    LoadTriangleMesh(Data("meshes/nothing.obj"), "ctx-here");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ctx-here"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nothing.obj"), std::string::npos);
  }
}

}  // namespace
}  // namespace robot_models
