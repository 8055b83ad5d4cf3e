#include "sim/self_collision.h"

#include <cctype>
#include <cmath>
#include <string>

namespace sim {

bool ServerBoxesCollide(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& half_a,
                        const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_b,
                        double tolerance_m) {
  const Eigen::Matrix3d& A = X_WA.linear();
  const Eigen::Matrix3d& B = X_WB.linear();
  const Eigen::Vector3d d = X_WB.translation() - X_WA.translation();
  auto separates = [&](const Eigen::Vector3d& L) {
    double radii = 0;
    for (int i = 0; i < 3; ++i)
      radii += std::abs(half_a[i] * A.col(i).dot(L)) + std::abs(half_b[i] * B.col(i).dot(L));
    return std::abs(d.dot(L)) + tolerance_m > radii;
  };
  for (int i = 0; i < 3; ++i)
    if (separates(A.col(i)) || separates(B.col(i))) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separates(A.col(i).cross(B.col(j)))) return false;
  return true;
}

namespace {

int ParentBody(const robot_models::RobotModel& m, int body) {
  const int j = m.bodies[body].parent_joint;
  return j < 0 ? -1 : m.joints[j].parent_body;
}

bool HasBox(const robot_models::Body& b) {
  for (const auto& c : b.collisions)
    if (c.kind == robot_models::ShapeKind::kBox) return true;
  return false;
}

// a leg is the chain under a hip joint named "<side>lj1"; its joints are "<side>lj<digit>"
std::vector<int> LegJointsOf(const robot_models::RobotModel& m, int body) {
  int below_root = -1;
  for (int b = body; b >= 0 && m.bodies[b].parent_joint >= 0; b = ParentBody(m, b))
    below_root = m.bodies[b].parent_joint;
  std::vector<int> joints;
  if (below_root < 0) return joints;
  const std::string& hip = m.joints[below_root].name;
  if (hip.size() != 4 || hip.compare(1, 3, "lj1") != 0) return joints;
  const std::string prefix = hip.substr(0, 3);
  for (int j = 0; j < static_cast<int>(m.joints.size()); ++j) {
    const std::string& n = m.joints[j].name;
    if (n.size() == 4 && n.compare(0, 3, prefix) == 0 && std::isdigit(static_cast<unsigned char>(n[3])))
      joints.push_back(j);
  }
  return joints;
}

}  // namespace

SelfCollisionRule::SelfCollisionRule(const robot_models::RobotModel& model,
                                     const SelfCollisionSpec& spec)
    : spec_(spec) {
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b)
    for (const auto& c : model.bodies[b].collisions)
      if (c.kind == robot_models::ShapeKind::kBox)
        boxes_.push_back({b, c.X_BS, c.size / 2, LegJointsOf(model, b)});
  auto nearest_boxed_ancestor = [&](int body) {
    int a = ParentBody(model, body);
    while (a >= 0 && !HasBox(model.bodies[a])) a = ParentBody(model, a);
    return a;
  };
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(boxes_.size()); ++j) {
      const int bi = boxes_[i].body, bj = boxes_[j].body;
      if (bi == bj || nearest_boxed_ancestor(bi) == bj || nearest_boxed_ancestor(bj) == bi) continue;
      pairs_.emplace_back(i, j);
    }
}

bool SelfCollisionRule::Frozen(std::int64_t freeze_cycle, std::int64_t cycle) const {
  return cycle - freeze_cycle < spec_.frozen_cycles;
}

int SelfCollisionRule::Apply(const std::vector<Eigen::Isometry3d>& X_WB, std::int64_t cycle,
                             std::vector<std::int64_t>& freeze_cycle) const {
  if (!spec_.enabled) return 0;
  int frozen = 0;
  for (const auto& [i, j] : pairs_) {
    const Box& a = boxes_[i];
    const Box& b = boxes_[j];
    if (a.freeze_joints.empty() && b.freeze_joints.empty()) continue;  // nothing to freeze
    if (!ServerBoxesCollide(X_WB[a.body] * a.X_BS, a.half, X_WB[b.body] * b.X_BS, b.half,
                            spec_.tolerance_m))
      continue;
    for (const Box* box : {&a, &b})
      for (int joint : box->freeze_joints) {
        std::int64_t& last = freeze_cycle[joint];
        // never frozen, or past its frozen and immune time (strict, as the server compares)
        if (last == kNever || cycle - last > spec_.frozen_cycles + spec_.thaw_cycles) {
          last = cycle;
          ++frozen;
        }
      }
  }
  return frozen;
}

}  // namespace sim
