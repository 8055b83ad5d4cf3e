#include "sim/self_collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/error.h"
#include "sim/dive_trial.h"
#include "sim/goalie.h"
#include "sim/kick_context.h"
#include "sim/scenarios.h"

namespace sim {
namespace {

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, double angle, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

const Eigen::Vector3d kHalf(0.05, 0.05, 0.05);
const Eigen::Isometry3d kTilted = Pose(Eigen::Vector3d::Zero(), 0.7, {1, 2, 3});

TEST(ServerBoxesCollideTest, DeepOverlapInGeneralOrientationCollides) {
  EXPECT_TRUE(ServerBoxesCollide(Eigen::Isometry3d::Identity(), kHalf, kTilted, kHalf, 0.04));
  // moved apart along x: the overlap shrinks below the tolerance, then the boxes part
  Eigen::Isometry3d apart = kTilted;
  apart.translation() = Eigen::Vector3d(0.2, 0, 0);
  EXPECT_FALSE(ServerBoxesCollide(Eigen::Isometry3d::Identity(), kHalf, apart, kHalf, 0.0));
  // on x the boxes overlap by 0.02 m: too little for the tolerance, whatever the other axes say
  double radii_x = kHalf.x();
  for (int i = 0; i < 3; ++i) radii_x += kHalf[i] * std::abs(kTilted.linear()(0, i));
  apart.translation() = Eigen::Vector3d(radii_x - 0.02, 0, 0);
  EXPECT_FALSE(ServerBoxesCollide(Eigen::Isometry3d::Identity(), kHalf, apart, kHalf, 0.04));
  apart.translation() = Eigen::Vector3d(0.01, 0, 0);
  EXPECT_TRUE(ServerBoxesCollide(Eigen::Isometry3d::Identity(), kHalf, apart, kHalf, 0.04));
}

TEST(ServerBoxesCollideTest, BoxesSharingAnAxisDirectionNeverCollideWithATolerance) {
  // the server does not normalise the cross-product axes: a zero cross product plus the tolerance
  // reads as a separating axis, so two boxes turned only about a common z never collide
  const Eigen::Isometry3d turned = Pose(Eigen::Vector3d::Zero(), 0.5, {0, 0, 1});
  EXPECT_FALSE(ServerBoxesCollide(Eigen::Isometry3d::Identity(), kHalf, turned, kHalf, 0.04));
  EXPECT_TRUE(ServerBoxesCollide(Eigen::Isometry3d::Identity(), kHalf, turned, kHalf, 0.0));
}

TEST(SelfCollisionRuleTest, NaoBoxesPairsAndFreezeLists) {
  const auto& model = *DefaultRobotModel();
  const SelfCollisionRule rule(model, SelfCollisionSpec{});
  // torso, 2 upper arms, 2 lower arms, 2 thighs, 2 shanks, 2 feet, 2 toes
  ASSERT_EQ(rule.Boxes().size(), 13u);
  auto name = [&](int box) { return model.bodies[rule.Boxes()[box].body].name; };
  std::set<std::string> pairs;
  for (const auto& [i, j] : rule.Pairs()) pairs.insert(name(i) + "-" + name(j));
  // 78 pairs less the 8 leg pairs the server excludes and the 4 arm pairs next to each other
  EXPECT_EQ(rule.Pairs().size(), 66u);
  for (const char* excluded : {"torso-lthigh", "lthigh-lshank", "lshank-lfoot", "lfoot-ltoe",
                               "torso-rthigh", "rthigh-rshank", "rshank-rfoot", "rfoot-rtoe"})
    EXPECT_EQ(pairs.count(excluded), 0u) << excluded;
  for (const char* tested : {"lthigh-lfoot", "lshank-rshank", "torso-lshank", "llowerarm-lthigh"})
    EXPECT_EQ(pairs.count(tested), 1u) << tested;
  for (const auto& box : rule.Boxes()) {
    const std::string& body = model.bodies[box.body].name;
    const bool leg = body.find("thigh") != std::string::npos || body.find("shank") != std::string::npos ||
                     body.find("foot") != std::string::npos || body.find("toe") != std::string::npos;
    ASSERT_EQ(box.freeze_joints.size(), leg ? 7u : 0u) << body;
    for (int j : box.freeze_joints)
      EXPECT_EQ(model.joints[j].name.substr(0, 3), body.substr(0, 1) + "lj") << body;
  }
}

TEST(SelfCollisionRuleTest, FreezesBothLegsForOneSecondThenTwoSecondsImmune) {
  const auto& model = *DefaultRobotModel();
  const SelfCollisionRule rule(model, SelfCollisionSpec{});
  const int lthigh = model.FindBody("lthigh"), rshank = model.FindBody("rshank");
  // every body far apart, then the left thigh's box run through the right shank's, tilted
  std::vector<Eigen::Isometry3d> X(model.bodies.size());
  for (std::size_t b = 0; b < X.size(); ++b)
    X[b] = Pose(Eigen::Vector3d(static_cast<double>(b), 0, 0), 0, {0, 0, 1});
  X[lthigh] = Pose(Eigen::Vector3d(50, 0, 0), 0, {0, 0, 1});
  X[rshank] = Pose(Eigen::Vector3d(50, 0, 0), 0.9, {1, 2, 3});
  std::vector<std::int64_t> freeze(model.joints.size(), SelfCollisionRule::kNever);
  EXPECT_EQ(rule.Apply(X, 100, freeze), 14);  // llj1..7 and rlj1..7
  EXPECT_EQ(freeze[model.FindJoint("llj4")], 100);
  EXPECT_EQ(freeze[model.FindJoint("rlj7")], 100);
  EXPECT_EQ(freeze[model.FindJoint("laj1")], SelfCollisionRule::kNever);
  EXPECT_TRUE(rule.Frozen(freeze[model.FindJoint("llj4")], 149));
  EXPECT_FALSE(rule.Frozen(freeze[model.FindJoint("llj4")], 150));  // 50 cycles = 1 s
  EXPECT_EQ(rule.Apply(X, 120, freeze), 0);  // still frozen
  EXPECT_EQ(rule.Apply(X, 250, freeze), 0);  // thawed but immune: 150 cycles must pass, strictly
  EXPECT_EQ(rule.Apply(X, 251, freeze), 14);
  // off, as FoulOnSelfCollisions false
  SelfCollisionSpec off;
  off.enabled = false;
  std::vector<std::int64_t> none(model.joints.size(), SelfCollisionRule::kNever);
  EXPECT_EQ(SelfCollisionRule(model, off).Apply(X, 100, none), 0);
}

TEST(SelfCollisionRuleTest, AWorldFreezesCrossedLegsAndTheirCommandsReadZero) {
  // in the air, the legs driven hard into a crossed, twisted pose (found by a random search):
  // thigh and shank boxes of the two legs run through each other in general orientation
  auto world = MakeDefaultWorld(1);
  const auto& m = world->Model();
  world->PlaceRobot(0, 0, 0, 0, 2.0);
  const std::vector<std::pair<const char*, double>> targets = {
      {"llj1", -89}, {"llj2", -19}, {"llj3", 29}, {"llj4", -53}, {"llj5", 58}, {"llj6", -2},
      {"rlj1", -42}, {"rlj2", 14},  {"rlj3", 68}, {"rlj4", -87}, {"rlj5", -16}, {"rlj6", 21}};
  int cycles = 0;
  while (world->SelfCollisionFreezes() == 0 && cycles < 30) {
    for (const auto& [name, deg] : targets) {
      const int j = m.FindJoint(name);
      world->SetJointVelocity(0, j, 50 * (deg * M_PI / 180 - world->JointAngle(0, j)));
    }
    world->Step();
    ++cycles;
  }
  ASSERT_GT(world->SelfCollisionFreezes(), 0) << "the crossed legs no longer trip the rule";
  int frozen_leg = -1;
  for (const auto& [name, deg] : targets)
    if (world->JointFrozen(0, m.FindJoint(name))) frozen_leg = m.FindJoint(name);
  ASSERT_GE(frozen_leg, 0);
  EXPECT_FALSE(world->JointFrozen(0, m.FindJoint("laj1")));  // arm boxes list no joints
  // a frozen joint inside its range takes any command as 0; an arm joint does not
  const int arm = m.FindJoint("laj1");
  world->SetJointVelocity(0, arm, 1.0);
  EXPECT_EQ(world->JointVelocityCommand(0, arm), 1.0);
  const auto& joint = m.joints[frozen_leg];
  const double angle = world->JointAngle(0, frozen_leg);
  if (angle > joint.lower_rad && angle < joint.upper_rad) {
    world->SetJointVelocity(0, frozen_leg, 3.0);
    EXPECT_EQ(world->JointVelocityCommand(0, frozen_leg), 0.0);
  }
  // the freeze is part of the world's state: a snapshot carries it into another world
  const WorldSnapshot snap = world->Save();
  auto other = MakeDefaultWorld(1);
  other->Restore(snap);
  EXPECT_TRUE(other->JointFrozen(0, frozen_leg));
  // 50 cycles (1 s) after the freeze it is lifted; a placement lifts it at once
  for (int c = 0; c < 50; ++c) world->Step();
  EXPECT_FALSE(world->JointFrozen(0, frozen_leg));
  other->PlaceRobot(0, 0, 0, 0);
  EXPECT_FALSE(other->JointFrozen(0, frozen_leg));
}

TEST(SelfCollisionRuleTest, TheWindUpCacheRefusesASkillThatTripsIt) {
  KickContextOptions o;
  o.skill = std::string(KICKLAB_TEST_DATA) + "/skills/crossed_legs.skl";
  o.wind_up_cache = true;
  try {
    KickContext ctx{o};
    FAIL() << "expected the cache to refuse the skill";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("self-collision"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--exact-wind-up"), std::string::npos) << e.what();
  }
  o.wind_up_cache = false;  // simulated in full, the same skill runs (and freezes its legs)
  KickContext ctx{o};
  KickScenario sc;
  ctx.Run(sc);
  EXPECT_GT(ctx.GetWorld().SelfCollisionFreezes(), 0);
}

TEST(SelfCollisionRuleTest, TheUtKickAndTheDiveNeverTripIt) {
  // measured: the closest pair in both motions overlaps < 0.03 m on some axis, so the wind-up and
  // goalie-settle caches never have freeze timers to replay (they throw if they would)
  KickContext ctx{KickContextOptions{}};
  for (std::uint64_t seed : {1, 2}) {
    KickScenario sc;
    sc.seed = seed;
    ctx.Run(sc);
  }
  EXPECT_EQ(ctx.GetWorld().SelfCollisionFreezes(), 0);
  auto world = MakeDefaultWorld(1);
  RunDiveTrial(*world, 0, LoadGoalieSkills(world->Model()));
  EXPECT_EQ(world->SelfCollisionFreezes(), 0);
}

}  // namespace
}  // namespace sim
