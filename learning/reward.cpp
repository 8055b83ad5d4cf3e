#include "learning/reward.h"

#include <cmath>

#include "core/error.h"

namespace learning {

void ValidateRewardSpec(const RewardSpec& spec) {
  if (!std::isfinite(spec.lambda)) {
    throw core::InputError("reward spec: field 'lambda': expected a finite number");
  }
  if (!std::isfinite(spec.phi)) {
    throw core::InputError("reward spec: field 'phi': expected a finite number");
  }
}

double GoalReward(double ball_y, const RewardSpec& spec) {
  return spec.lambda + spec.phi * std::fabs(ball_y);
}

double KickReward(bool scored, double ball_y, const RewardSpec& spec) {
  return scored ? GoalReward(ball_y, spec) : 0.0;
}

}  // namespace learning
