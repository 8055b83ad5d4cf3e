#pragma once
// The seed paper's Eq. 4: a scored kick earns lambda + phi * |ballY| (ballY = the ball's final y in
// the goal, m), anything else 0. Paper values lambda = 100, phi = 10.
namespace learning {

struct RewardSpec {
  double lambda = 100.0;  // base reward of a goal, finite
  double phi = 10.0;      // reward per metre of |ballY|, finite (1/m)
};

// throws core::InputError for a non-finite field
void ValidateRewardSpec(const RewardSpec& spec);

double GoalReward(double ball_y, const RewardSpec& spec = {});
// GoalReward if scored, else 0
double KickReward(bool scored, double ball_y, const RewardSpec& spec = {});

}  // namespace learning
