#pragma once
// The kick-angle action set: kickAngle in the seed paper's interval [-pi/2, pi/2], kNumActions
// equally spaced actions, angle(a) = -pi/2 + a * kActionStep, a in [0, kNumActions).
// Angle 0 (kStraightAction) kicks straight toward +x (the opponent goal), positive angles toward +y.
// NOTE: the paper says "discretized with resolution pi/720", which over [-pi/2, pi/2] is 721
// actions; the project brief fixes 361 actions. 361 actions over the full interval means a step of
// pi/360 (0.5 deg); "a * pi/720 for a in [0, 360]" would only reach angle 0. We keep 361 and the
// full interval; set kNumActions = 721 for the paper's resolution (everything else follows).
#include <functional>
#include <numbers>
#include <string>

#include "learning/baseline.h"

namespace learning {

inline constexpr int kNumActions = 361;
inline constexpr double kActionStep = std::numbers::pi / (kNumActions - 1);  // rad
inline constexpr int kStraightAction = (kNumActions - 1) / 2;               // angle 0

// throws std::out_of_range for a outside [0, kNumActions)
double AngleOfAction(int action);
// nearest action (halfway rounds away from angle 0); angles beyond +-pi/2 map to the end actions;
// NaN throws std::invalid_argument
int ActionOfAngle(double angle);

// What an action's angle is measured from (beyond the paper, phase2 --aim). kField: the field's +x
// axis, the paper's, so a block's one action is one direction wherever the ball lies in it.
// kGoal: the bearing from the ball to the goal centre (goal_x, 0), so one action aims at nearly the
// same point of the goal line from anywhere in the block, as the hand-coded kick does; a kick
// action then says where to shoot or pass relative to the goal, not which way the field lies.
enum class AimFrame { kField, kGoal };

// "field" | "goal"
std::string AimFrameName(AimFrame frame);
// InputError naming `what` unless "field" or "goal"
AimFrame ParseAimFrame(const std::string& what, const std::string& name);
// the kick direction (rad, CCW from +x, wrapped into (-pi, pi]) of `action` for a ball at
// (ball_x, ball_y); kField ignores the ball. goal_x: the opponent goal line, by default the one
// the hand-coded kick aims at. Throws std::out_of_range like AngleOfAction.
double KickAngle(AimFrame frame, int action, double ball_x, double ball_y,
                 double goal_x = BaselineConfig{}.goal_x);

// Beyond the paper (phase2 --gap-action): one more action after the angles, the hand-coded kick
// (baseline.h) aimed from the exact ball position beside the goalie. One angle per block cannot
// aim from the exact position; with this action the hand-coded chain (goal centre, then the gap)
// lies inside the policy class, in the goal frame.
inline constexpr int kGapAction = kNumActions;
// the number of actions of a table with or without the gap kick
constexpr int NumActions(bool gap_action) { return kNumActions + (gap_action ? 1 : 0); }

// where the striker takes the goalie's y to be for a ball at (x, y); the gap kick aims beside it
using GoalieYFn = std::function<double(double x, double y)>;

// the actions of one table: the kNumActions angles in `aim`, plus kGapAction when given a goalie
class KickActions {
 public:
  explicit KickActions(AimFrame aim = AimFrame::kField, GoalieYFn goalie_y = {})
      : aim_(aim), goalie_y_(std::move(goalie_y)) {}
  AimFrame Aim() const { return aim_; }
  bool HasGapKick() const { return static_cast<bool>(goalie_y_); }
  int Count() const { return NumActions(HasGapKick()); }
  // KickAngle for the angles; the gap kick's direction (a ball on or behind the goal line, only at
  // the field's edge, is kicked straight); std::out_of_range outside [0, Count())
  double Angle(int action, double ball_x, double ball_y) const;

 private:
  AimFrame aim_;
  GoalieYFn goalie_y_;
};

}  // namespace learning
