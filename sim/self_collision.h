#pragma once
// SimSpark 0.7.2+'s self-collision rule (simspark-world.md §9; rcssserver3d soccerruleaspect.cpp
// AnalyseSelfCollisionFouls and BoxCollider's separating-axis test, naosoccersim.rb
// SelfCollisionsTolerance 0.04, SelfCollisionJointFrozenTime 1.0, SelfCollisionJointThawTime 2.0):
// every cycle each pair of one robot's box colliders is tested; a pair that overlaps by the
// tolerance on every axis freezes the joints both boxes list (a leg box lists its leg's joints)
// for 1 s, after which those joints are immune for 2 s. A frozen joint's velocity commands are
// replaced by 0. Spheres and capsules are never tested, as on the server.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "robot_models/robot_model.h"
#include "sim/specs.h"

namespace sim {

// The server's test for two boxes (pose of the box centre, half extents): on each of the 15 axes
// (each box's 3 axes and their 9 cross products, which the server does not normalise) the boxes
// are separated if |d·L| + tolerance > the sum of both boxes' projected half extents; they collide
// if no axis separates them. Unnormalised cross products make nearly parallel boxes read as apart.
bool ServerBoxesCollide(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& half_a,
                        const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_b,
                        double tolerance_m);

// the box pairs of one robot model and the joints each box freezes
class SelfCollisionRule {
 public:
  struct Box {
    int body = -1;
    Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  // box pose in its body frame
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    std::vector<int> freeze_joints;  // a leg box: every joint of its leg; other boxes: none
  };

  SelfCollisionRule(const robot_models::RobotModel& model, const SelfCollisionSpec& spec);

  const std::vector<Box>& Boxes() const { return boxes_; }
  // pairs (i, j), i < j, into Boxes(): every pair except a box and the box of the nearest
  // ancestor body that has one (thigh-torso, shank-thigh, foot-shank, toe-foot, as the server's
  // addNotCollideWithColliderName lists for the legs)
  const std::vector<std::pair<int, int>>& Pairs() const { return pairs_; }

  // a joint frozen at freeze_cycle is frozen while cycle - freeze_cycle < frozen_cycles
  static constexpr std::int64_t kNever = INT64_MIN / 2;
  bool Frozen(std::int64_t freeze_cycle, std::int64_t cycle) const;
  // tests every pair at these body poses and freezes the listed joints that are not frozen or
  // immune; freeze_cycle holds one entry per joint. Returns the number of joints newly frozen.
  int Apply(const std::vector<Eigen::Isometry3d>& X_WB, std::int64_t cycle,
            std::vector<std::int64_t>& freeze_cycle) const;

 private:
  SelfCollisionSpec spec_;
  std::vector<Box> boxes_;
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace sim
