#include "learning/kick_actions.h"

#include <cmath>
#include <stdexcept>
#include <string>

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

}  // namespace learning
