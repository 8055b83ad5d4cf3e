// The Nao type-4 model against the numbers of docs/spec/simspark-world.md sections 6-7
// (restated here in SimSpark's frame and converted, so a slip in the URDF shows up as a mismatch).
#include "robot_models/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace robot_models {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kT = 0.035517656;  // ToeLength (spec section 7)

double Deg(double d) { return d * kPi / 180.0; }

// SimSpark model frame (x right, y forward, z up) to ours (x forward, y left, z up)
Eigen::Vector3d SsToM(double x, double y, double z) { return {y, -x, z}; }

class NaoModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new RobotModel(LoadRobotModel(DefaultRobotPath())); }
  static void TearDownTestSuite() { delete model_; }
  static const Body& B(const std::string& name) {
    const int i = model_->FindBody(name);
    EXPECT_GE(i, 0) << name;
    return model_->bodies.at(i);
  }
  static const Joint& J(const std::string& name) {
    const int i = model_->FindJoint(name);
    EXPECT_GE(i, 0) << name;
    return model_->joints.at(i);
  }
  static RobotModel* model_;
};
RobotModel* NaoModelTest::model_ = nullptr;

TEST_F(NaoModelTest, NamesCountsAndOrder) {
  EXPECT_EQ(model_->name, "nao_type4");
  const std::vector<std::string> joints = {"hj1",  "hj2",  "laj1", "laj2", "laj3", "laj4",
                                           "raj1", "raj2", "raj3", "raj4", "llj1", "llj2",
                                           "llj3", "llj4", "llj5", "llj6", "llj7", "rlj1",
                                           "rlj2", "rlj3", "rlj4", "rlj5", "rlj6", "rlj7"};
  ASSERT_EQ(model_->joints.size(), 24u);
  for (size_t i = 0; i < joints.size(); ++i) EXPECT_EQ(model_->joints[i].name, joints[i]);

  const std::set<std::string> bodies = {
      "torso",  "neck",   "head",      "lshoulder", "rshoulder", "lupperarm", "rupperarm",
      "lelbow", "relbow", "llowerarm", "rlowerarm", "lhip1",     "rhip1",     "lhip2",
      "rhip2",  "lthigh", "rthigh",    "lshank",    "rshank",    "lankle",    "rankle",
      "lfoot",  "rfoot",  "ltoe",      "rtoe"};
  ASSERT_EQ(model_->bodies.size(), 25u);
  std::set<std::string> got;
  for (const Body& b : model_->bodies) got.insert(b.name);
  EXPECT_EQ(got, bodies);
  EXPECT_EQ(model_->bodies[0].name, "torso");
  EXPECT_EQ(model_->bodies[0].parent_joint, -1);
  EXPECT_TRUE(model_->bodies[0].X_MB.isApprox(Eigen::Isometry3d::Identity(), 1e-15));

  // parents first, and parent_joint points back at the joint
  for (size_t j = 0; j < model_->joints.size(); ++j) {
    const Joint& joint = model_->joints[j];
    EXPECT_LT(joint.parent_body, joint.child_body) << joint.name;
    EXPECT_EQ(model_->bodies.at(joint.child_body).parent_joint, static_cast<int>(j));
  }
  EXPECT_EQ(model_->bodies[J("rlj7").child_body].name, "rtoe");
  EXPECT_EQ(model_->bodies[J("rlj7").parent_body].name, "rfoot");
  EXPECT_EQ(model_->bodies[J("llj1").parent_body].name, "torso");
  EXPECT_EQ(model_->FindBody("nope"), -1);
  EXPECT_EQ(model_->FindJoint("nope"), -1);
}

TEST_F(NaoModelTest, MassesFromTheSpec) {
  EXPECT_NEAR(model_->TotalMassKg(), 4.6071, 0.0005);
  EXPECT_NEAR(model_->TotalMassKg(), 4.6071, 1e-9);  // the table sums exactly
  EXPECT_DOUBLE_EQ(B("torso").mass_kg, 1.2171);
  EXPECT_DOUBLE_EQ(B("head").mass_kg, 0.35);
  EXPECT_DOUBLE_EQ(B("rthigh").mass_kg, 0.275);
  EXPECT_NEAR(B("rfoot").mass_kg, 0.2 * (1 - kT / 0.32), 1e-12);
  EXPECT_NEAR(B("rfoot").mass_kg, 0.1778015, 1e-7);
  EXPECT_NEAR(B("ltoe").mass_kg, 0.0221985, 1e-7);
  EXPECT_NEAR(B("lfoot").mass_kg + B("ltoe").mass_kg, 0.2, 1e-12);
}

TEST_F(NaoModelTest, BodyCentresFromTheSpec) {
  struct Case {
    const char* body;
    Eigen::Vector3d p_M;
  };
  // right side as spec section 6.1 lists it (left: mirror x_SS)
  const Case cases[] = {
      {"neck", SsToM(0, 0, 0.09)},
      {"head", SsToM(0, 0, 0.155)},
      {"rshoulder", SsToM(0.098, 0, 0.075)},
      {"rupperarm", SsToM(0.108, 0.02, 0.075)},
      {"relbow", SsToM(0.098, 0.09, 0.084)},
      {"rlowerarm", SsToM(0.098, 0.14, 0.084)},
      {"rhip1", SsToM(0.055, -0.01, -0.115)},
      {"rhip2", SsToM(0.055, -0.01, -0.115)},
      {"rthigh", SsToM(0.055, 0, -0.155)},
      {"rshank", SsToM(0.055, 0.005, -0.28)},
      {"rankle", SsToM(0.055, -0.005, -0.335)},
      {"rfoot", SsToM(0.055, -0.005 + 0.012241172, -0.375)},  // type 4 heel part
      {"rtoe", SsToM(0.055, -0.005 + 0.092241172, -0.38)},
      {"lthigh", SsToM(-0.055, 0, -0.155)},
      {"lfoot", SsToM(-0.055, 0.007241172, -0.375)},
      {"llowerarm", SsToM(-0.098, 0.14, 0.084)},
  };
  for (const Case& c : cases) {
    const Body& b = B(c.body);
    EXPECT_LT((b.X_MB.translation() - c.p_M).norm(), 1e-12)
        << c.body << ": " << b.X_MB.translation().transpose() << " vs " << c.p_M.transpose();
    EXPECT_TRUE(b.X_MB.linear().isIdentity(1e-15)) << c.body;  // all SimSpark parts are unrotated
  }
  // right parts sit at y < 0 in M
  EXPECT_LT(B("rthigh").X_MB.translation().y(), 0);
  EXPECT_GT(B("lthigh").X_MB.translation().y(), 0);
}

TEST_F(NaoModelTest, SoleIs0385BelowTheTorsoCentre) {
  for (const char* name : {"lfoot", "rfoot", "ltoe", "rtoe"}) {
    const Body& b = B(name);
    ASSERT_EQ(b.collisions.size(), 1u) << name;
    const CollisionShape& s = b.collisions[0];
    ASSERT_EQ(s.kind, ShapeKind::kBox);
    const double bottom = (b.X_MB * s.X_BS).translation().z() - s.size.z() / 2;
    EXPECT_NEAR(bottom, -0.385, 1e-12) << name;
  }
  // the whole sole spans ankle -0.05 .. +0.11 m forward (section 7)
  const Body& foot = B("rfoot");
  const Body& toe = B("rtoe");
  const double heel =
      (foot.X_MB * foot.collisions[0].X_BS).translation().x() - foot.collisions[0].size.x() / 2;
  const double tip =
      (toe.X_MB * toe.collisions[0].X_BS).translation().x() + toe.collisions[0].size.x() / 2;
  const double ankle_x = B("rankle").X_MB.translation().x();
  EXPECT_NEAR(heel - ankle_x, -0.05, 1e-12);
  EXPECT_NEAR(tip - ankle_x, 0.11, 1e-12);
  EXPECT_NEAR(toe.collisions[0].size.x(), kT, 1e-12);
  EXPECT_NEAR(toe.collisions[0].size.z(), 0.01, 1e-12);
  EXPECT_NEAR(foot.collisions[0].size.x(), 0.16 - kT, 1e-12);
  EXPECT_NEAR(foot.collisions[0].size.y(), 0.08, 1e-12);
}

TEST_F(NaoModelTest, JointLimitsSpeedsAndTorques) {
  for (const Joint& j : model_->joints) {
    EXPECT_DOUBLE_EQ(j.max_speed_rad_s, 6.1395) << j.name;
    EXPECT_DOUBLE_EQ(j.max_torque_nm, 10.0) << j.name;
    EXPECT_NEAR(j.axis_M.norm(), 1.0, 1e-12) << j.name;
  }
  for (const char* toe : {"llj7", "rlj7"}) {
    EXPECT_NEAR(J(toe).lower_rad, Deg(-1), 1e-12);
    EXPECT_NEAR(J(toe).upper_rad, Deg(70), 1e-12);
  }
  struct Case {
    const char* joint;
    double lo, hi;
  };
  const Case cases[] = {{"hj1", -120, 120}, {"hj2", -45, 45},  {"raj2", -95, 1},
                        {"laj2", -1, 95},   {"raj4", -1, 90},  {"laj4", -90, 1},
                        {"rlj1", -90, 1},   {"rlj2", -45, 25}, {"llj2", -25, 45},
                        {"rlj3", -25, 100}, {"llj4", -130, 1}, {"rlj5", -45, 75},
                        {"rlj6", -25, 45},  {"llj6", -45, 25}};
  for (const Case& c : cases) {
    EXPECT_NEAR(J(c.joint).lower_rad, Deg(c.lo), 1e-12) << c.joint;
    EXPECT_NEAR(J(c.joint).upper_rad, Deg(c.hi), 1e-12) << c.joint;
  }
}

TEST_F(NaoModelTest, AxesAndAnchors) {
  const double h = std::sqrt(0.5);
  EXPECT_TRUE(J("rlj1").axis_M.isApprox(Eigen::Vector3d(0, h, h), 1e-12));   // SS (-.7071,0,.7071)
  EXPECT_TRUE(J("llj1").axis_M.isApprox(Eigen::Vector3d(0, h, -h), 1e-12));  // SS (-.7071,0,-.7071)
  EXPECT_TRUE(J("hj1").axis_M.isApprox(SsToM(0, 0, 1), 1e-15));
  for (const char* pitch : {"hj2", "laj1", "raj1", "llj3", "rlj4", "rlj5", "llj7"})
    EXPECT_TRUE(J(pitch).axis_M.isApprox(SsToM(1, 0, 0), 1e-15)) << pitch;
  for (const char* roll : {"raj3", "llj2", "rlj6"})
    EXPECT_TRUE(J(roll).axis_M.isApprox(SsToM(0, 1, 0), 1e-15)) << roll;
  struct Case {
    const char* joint;
    Eigen::Vector3d anchor_M;
  };
  const Case cases[] = {
      {"hj1", SsToM(0, 0, 0.09)},
      {"hj2", SsToM(0, 0, 0.15)},
      {"raj1", SsToM(0.098, 0, 0.075)},
      {"laj3", SsToM(-0.098, 0.09, 0.084)},
      {"rlj1", SsToM(0.055, -0.01, -0.115)},
      {"rlj3", SsToM(0.055, -0.01, -0.115)},
      {"rlj4", SsToM(0.055, -0.005, -0.235)},
      {"llj5", SsToM(-0.055, -0.005, -0.335)},
      {"rlj6", SsToM(0.055, -0.005 - 0.017758828, -0.34)},
      {"rlj7", SsToM(0.055, 0.069482344, -0.385)},  // the toe's rear bottom edge
      {"llj7", SsToM(-0.055, 0.069482344, -0.385)},
  };
  for (const Case& c : cases)
    EXPECT_LT((J(c.joint).anchor_M - c.anchor_M).norm(), 1e-12)
        << c.joint << ": " << J(c.joint).anchor_M.transpose();
}

TEST_F(NaoModelTest, ShapesAndInertias) {
  // the neck is SimSpark's capsule, not the cylinder fallback
  const Body& neck = B("neck");
  ASSERT_EQ(neck.collisions.size(), 1u);
  EXPECT_EQ(neck.collisions[0].kind, ShapeKind::kCapsule);
  EXPECT_DOUBLE_EQ(neck.collisions[0].size.x(), 0.015);
  EXPECT_DOUBLE_EQ(neck.collisions[0].size.y(), 0.08);
  EXPECT_TRUE(neck.collisions[0].X_BS.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  EXPECT_EQ(B("head").collisions.at(0).kind, ShapeKind::kSphere);
  EXPECT_DOUBLE_EQ(B("head").collisions.at(0).size.x(), 0.065);
  // the torso box: 0.10 x 0.10 x 0.18
  EXPECT_TRUE(B("torso").collisions.at(0).size.isApprox(Eigen::Vector3d(0.1, 0.1, 0.18), 1e-15));
  // SimSpark's upper arm 0.07 (x_SS) x 0.08 (y_SS) x 0.06: ours swaps x and y
  EXPECT_TRUE(
      B("rupperarm").collisions.at(0).size.isApprox(Eigen::Vector3d(0.08, 0.07, 0.06), 1e-15));

  // collider-less bodies have neither collision nor visual; the others one of each
  const std::set<std::string> no_collider = {"lshoulder", "rshoulder", "lelbow", "relbow",
                                             "lhip1",     "rhip1",     "lhip2",  "rhip2",
                                             "lankle",    "rankle"};
  for (const Body& b : model_->bodies) {
    const bool none = no_collider.count(b.name) > 0;
    EXPECT_EQ(b.collisions.size(), none ? 0u : 1u) << b.name;
    EXPECT_EQ(b.visuals.size(), none ? 0u : 1u) << b.name;
    for (const Visual& v : b.visuals) {
      ASSERT_TRUE(v.mesh) << b.name;
      EXPECT_FALSE(v.mesh->indices.empty()) << b.name;
      EXPECT_TRUE(v.X_BV.isApprox(b.collisions[0].X_BS, 1e-15)) << b.name;
      if (b.collisions[0].kind == ShapeKind::kBox) {
        EXPECT_TRUE(v.scale.isApprox(b.collisions[0].size, 1e-15)) << b.name;
      }
    }
  }
  // one loaded unit box shared by every box visual
  EXPECT_EQ(B("torso").visuals[0].mesh.get(), B("rfoot").visuals[0].mesh.get());
  EXPECT_EQ(B("lfoot").collisions[0].name, "lf");
  EXPECT_EQ(B("rtoe").collisions[0].name, "rf1");

  // inertia as ODE's dMassSetBoxTotal / SphereTotal / CapsuleTotal (ODE mass.cpp) compute it
  auto box = [](double m, const Eigen::Vector3d& s) {
    return Eigen::Vector3d(m / 12 * (s.y() * s.y() + s.z() * s.z()),
                           m / 12 * (s.x() * s.x() + s.z() * s.z()),
                           m / 12 * (s.x() * s.x() + s.y() * s.y()));
  };
  for (const Body& b : model_->bodies) {
    const Eigen::Matrix3d& I = b.inertia_B;
    EXPECT_TRUE(I.isApprox(Eigen::Matrix3d(I.diagonal().asDiagonal()), 1e-15)) << b.name;
    if (no_collider.count(b.name)) {
      EXPECT_NEAR(I(0, 0), 0.4 * b.mass_kg * 0.01 * 0.01, 1e-15) << b.name;
    } else if (b.collisions[0].kind == ShapeKind::kBox) {
      EXPECT_LT((I.diagonal() - box(b.mass_kg, b.collisions[0].size)).norm(), 1e-15) << b.name;
    }
  }
  const double r = 0.015, l = 0.08;
  const double m1 = kPi * r * r * l, m2 = 4.0 / 3.0 * kPi * r * r * r;  // density 1
  const double ia = m1 * (r * r / 4 + l * l / 12) + m2 * (0.4 * r * r + 0.375 * r * l + l * l / 4);
  const double ib = (m1 / 2 + m2 * 0.4) * r * r;
  const double k = 0.05 / (m1 + m2);
  EXPECT_NEAR(neck.inertia_B(0, 0), ia * k, 1e-15);
  EXPECT_NEAR(neck.inertia_B(1, 1), ia * k, 1e-15);
  EXPECT_NEAR(neck.inertia_B(2, 2), ib * k, 1e-15);
  EXPECT_NEAR(B("head").inertia_B(0, 0), 0.4 * 0.35 * 0.065 * 0.065, 1e-15);
}

TEST_F(NaoModelTest, LeftIsTheMirrorOfRight) {
  for (const Body& b : model_->bodies) {
    if (b.name[0] != 'l') continue;
    std::string right_name = b.name;
    right_name[0] = 'r';
    const Body& right = B(right_name);
    Eigen::Vector3d mirrored = b.X_MB.translation();
    mirrored.y() = -mirrored.y();
    EXPECT_LT((right.X_MB.translation() - mirrored).norm(), 1e-15) << b.name;
    EXPECT_DOUBLE_EQ(right.mass_kg, b.mass_kg) << b.name;
    EXPECT_TRUE(right.inertia_B.isApprox(b.inertia_B, 1e-15)) << b.name;
  }
}

TEST_F(NaoModelTest, VisualTriangleBudget) {
  // the renderer targets >= 100 fps for two robots: keep one robot under 1000 triangles
  size_t triangles = 0;
  for (const Body& b : model_->bodies)
    for (const Visual& v : b.visuals) triangles += v.mesh->indices.size() / 3;
  EXPECT_EQ(triangles, 13u * 12u + 352u + 256u);  // 13 boxes, the head sphere, the neck capsule
  EXPECT_LT(triangles, 1000u);
}

TEST(DefaultRobotPath, PointsAtTheRepositoryModel) {
  const std::string p = DefaultRobotPath();
  EXPECT_NE(p.find("robot_models/nao_type4.urdf"), std::string::npos);
  EXPECT_EQ(p.rfind("robot_models/nao_type4.urdf"), p.size() - 27);
}

}  // namespace
}  // namespace robot_models
