#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace render {
namespace {

using Eigen::Vector3d;

bool HasBox(const Scene& s, const Vector3d& centre, const Vector3d& size) {
  for (const MeshInstance& m : s.meshes)
    if (m.mesh == UnitBoxMesh() && (m.X_WM.translation() - centre).norm() < 1e-9 && (m.scale - size).norm() < 1e-9)
      return true;
  return false;
}

TEST(SceneTest, FieldHasSimSparkGoals) {
  sim::FieldSpec f;
  Scene s;
  AddField(s, f);
  // per goal: two posts, two side walls, crossbar, back wall, roof
  EXPECT_EQ(s.meshes.size(), 14u);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) EXPECT_TRUE(HasBox(s, {sx * 15.3, sy * 1.07, 0.4}, {0.6, 0.04, 0.8}));
  EXPECT_TRUE(HasBox(s, {15.58, 0, 0.4}, {0.04, 2.1, 0.8}));    // back wall (0.7.2+)
  EXPECT_TRUE(HasBox(s, {-15.3, 0, 0.82}, {0.6, 2.18, 0.04}));  // roof
  f.goal_roof = false;
  Scene old;
  AddField(old, f);
  EXPECT_EQ(old.meshes.size(), 12u);
  // the tilted back walls are drawn as the physics tilts them (sim/goal_boxes.h)
  int tilted = 0;
  for (const MeshInstance& m : old.meshes) {
    if (std::abs(std::abs(m.X_WM.translation().x()) - 15.36) > 1e-9) continue;
    const double side = m.X_WM.translation().x() > 0 ? 1 : -1;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(side * M_PI / 6, Vector3d::UnitY()).toRotationMatrix();
    EXPECT_TRUE(m.X_WM.linear().isApprox(R, 1e-12)) << m.X_WM.linear();
    ++tilted;
  }
  EXPECT_EQ(tilted, 2);
  // grass first, so the lines paint over it
  ASSERT_FALSE(s.flats.empty());
  EXPECT_EQ(s.flats.front().rgba, kGrassColour);
  EXPECT_GT(s.flats.size(), 100u);  // lines plus the ring's pieces
}

TEST(SceneTest, TrajectoryHasMarkerEveryTenthSample) {
  std::vector<Vector3d> pts;
  for (int i = 0; i < 25; ++i) pts.push_back({0.1 * i, 0, 0.042});
  Scene s;
  AddTrajectory(s, pts, {1, 0, 0, 1}, 2.0);
  ASSERT_EQ(s.polylines.size(), 1u);
  EXPECT_EQ(s.polylines[0].points_W.size(), 25u);
  ASSERT_EQ(s.markers.size(), 3u);
  EXPECT_EQ(s.markers[1].p_W, pts[10]);
  EXPECT_EQ(s.markers[2].p_W, pts[20]);
  pts[3].x() = NAN;
  EXPECT_THROW(AddTrajectory(s, pts, {1, 0, 0, 1}), core::InputError);
}

TEST(SceneTest, ArrowPointsAlongAngle) {
  Scene s;
  AddArrow(s, {1, 2, 0}, M_PI / 2, 3.0, 0.2, {1, 1, 1, 1});
  ASSERT_EQ(s.flats.size(), 2u);  // shaft and head
  EXPECT_NEAR((s.flats[1].points_W[1] - Vector3d(1, 5, 0)).norm(), 0, 1e-12);  // the tip
  EXPECT_THROW(AddArrow(s, {0, 0, 0}, 0, -1, 0.1, {1, 1, 1, 1}), core::InputError);
}

TEST(SceneTest, RobotVisualsArePosedAndTinted) {
  robot_models::RobotModel m;
  m.name = "bot";
  robot_models::Body b;
  b.name = "torso";
  robot_models::Visual v;
  v.mesh = UnitBoxMesh();
  v.X_BV = Eigen::Translation3d(0, 0, 0.1);
  v.scale = {0.1, 0.2, 0.3};
  v.rgba = {0.5f, 1, 1, 1};
  b.visuals = {v};
  m.bodies = {b};
  Scene s;
  const Eigen::Isometry3d X_WB(Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  AddRobot(s, m, {X_WB}, {1, 0.5f, 0.25f, 1});
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_NEAR((s.meshes[0].X_WM.translation() - Vector3d(1, 2, 3.1)).norm(), 0, 1e-12);
  EXPECT_EQ(s.meshes[0].scale, v.scale);
  EXPECT_EQ(s.meshes[0].rgba, Eigen::Vector4f(0.5f, 0.5f, 0.25f, 1));
}

TEST(SceneTest, UnitMeshesAreConsistent) {
  for (const auto& mesh : {UnitBoxMesh(), UnitSphereMesh()}) {
    EXPECT_EQ(mesh->positions.size(), mesh->normals.size());
    EXPECT_EQ(mesh->indices.size() % 3, 0u);
    for (unsigned i : mesh->indices) EXPECT_LT(i, mesh->positions.size());
    for (const Eigen::Vector3f& p : mesh->positions) EXPECT_LE(p.cwiseAbs().maxCoeff(), 1.0f + 1e-6f);
  }
  EXPECT_EQ(UnitBoxMesh()->indices.size(), 36u);
}

}  // namespace
}  // namespace render
