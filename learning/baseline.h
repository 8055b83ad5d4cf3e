#pragma once
// The seed paper's hand-coded comparison kick: "the robot kicks towards the two regions between the
// opponent's goalie and the goalposts". We aim at the middle of the larger of the two gaps
// [-post_y, gy - hw] and [gy + hw, post_y] (gy = the goalie's perceived y, hw = its half-width);
// equal gaps (within 1e-9 m) go to the +y gap. Goal at x = goal_x, post thickness ignored.
// Angle convention: 0 = straight toward +x, positive toward +y.
namespace learning {

struct BaselineConfig {
  double goal_x = 15.0;             // m, the opponent goal line (SimSpark field half-length)
  double post_y = 1.05;             // m, |y| of the posts (SimSpark goal width 2.1 m)
  double goalie_half_width = 0.1;   // m, half of the goalie's blocking width, >= 0
};

struct BaselineKick {
  double target_y = 0.0;  // m, aim point on the goal line
  double angle = 0.0;     // rad, atan2(target_y - ball_y, goal_x - ball_x)
  int action = 0;         // nearest kick action (kick_actions.h)
};

// throws core::InputError for non-finite input, post_y <= 0, goalie_half_width < 0, or a
// ball not in front of the goal line (ball_x >= goal_x)
BaselineKick HandCodedKick(double ball_x, double ball_y, double goalie_y,
                           const BaselineConfig& config = {});

}  // namespace learning
