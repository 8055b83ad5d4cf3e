#include "learning/kick_actions.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace learning {

double AngleOfAction(int action) {
  if (action < 0 || action >= kNumActions) {
    throw std::out_of_range("kick action " + std::to_string(action) + " is not in [0, " +
                            std::to_string(kNumActions) + ")");
  }
  // measured from the middle, so angle 0 is exact and the set is symmetric
  return (action - kStraightAction) * kActionStep;
}

int ActionOfAngle(double angle) {
  if (std::isnan(angle)) throw std::invalid_argument("ActionOfAngle: angle is NaN");
  // steps from angle 0, rounded half away from zero, so the rule is symmetric about action 180
  const double steps = std::round(angle / kActionStep);
  const double a = kStraightAction + steps;
  if (a <= 0.0) return 0;
  if (a >= kNumActions - 1) return kNumActions - 1;
  return static_cast<int>(a);
}

std::string AimFrameName(AimFrame frame) { return frame == AimFrame::kGoal ? "goal" : "field"; }

AimFrame ParseAimFrame(const std::string& what, const std::string& name) {
  if (name == "field") return AimFrame::kField;
  if (name == "goal") return AimFrame::kGoal;
  throw core::InputError(what + ": expected 'field' or 'goal', got '" + name + "'");
}

double KickAngle(AimFrame frame, int action, double ball_x, double ball_y, double goal_x) {
  const double relative = AngleOfAction(action);
  if (frame == AimFrame::kField) return relative;
  const double angle = std::atan2(-ball_y, goal_x - ball_x) + relative;
  // a bearing of up to pi (a ball behind the goal line) plus up to pi/2: one turn at most
  if (angle > std::numbers::pi) return angle - 2.0 * std::numbers::pi;
  if (angle <= -std::numbers::pi) return angle + 2.0 * std::numbers::pi;
  return angle;
}

double KickActions::Angle(int action, double ball_x, double ball_y) const {
  if (action != kGapAction || !HasGapKick()) return KickAngle(aim_, action, ball_x, ball_y);
  const BaselineConfig goal;
  if (ball_x >= goal.goal_x) return 0.0;
  return HandCodedKick(ball_x, ball_y, goalie_y_(ball_x, ball_y), goal).angle;
}

}  // namespace learning
