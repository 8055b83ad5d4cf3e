#include "learning/baseline.h"

#include <algorithm>
#include <cmath>

#include "learning/kick_actions.h"
#include "core/error.h"

namespace learning {

BaselineKick HandCodedKick(double ball_x, double ball_y, double goalie_y,
                           const BaselineConfig& config) {
  using core::InputError;
  if (!std::isfinite(config.goal_x)) throw InputError("baseline: field 'goal_x': expected a finite number (m)");
  if (!(std::isfinite(config.post_y) && config.post_y > 0.0)) {
    throw InputError("baseline: field 'post_y': expected a finite number > 0 (m)");
  }
  if (!(std::isfinite(config.goalie_half_width) && config.goalie_half_width >= 0.0)) {
    throw InputError("baseline: field 'goalie_half_width': expected a finite number >= 0 (m)");
  }
  if (!std::isfinite(ball_x) || !std::isfinite(ball_y) || !std::isfinite(goalie_y)) {
    throw InputError("baseline: ball and goalie positions: expected finite numbers (m)");
  }
  if (!(ball_x < config.goal_x)) {
    throw InputError("baseline: ball x: expected a position in front of the goal line x < goal_x");
  }
  const double post = config.post_y;
  // gaps clipped to the goal mouth; a goalie beyond a post leaves one gap of the whole mouth
  const double low_lo = -post;
  const double low_hi = std::clamp(goalie_y - config.goalie_half_width, -post, post);
  const double up_lo = std::clamp(goalie_y + config.goalie_half_width, -post, post);
  const double up_hi = post;
  const double low_w = low_hi - low_lo;
  const double up_w = up_hi - up_lo;
  constexpr double kTieTolerance = 1e-9;  // m; (-0.1 + 1.05) and (1.05 - 0.1) differ in the last bit
  BaselineKick k;
  k.target_y = (up_w >= low_w - kTieTolerance) ? 0.5 * (up_lo + up_hi) : 0.5 * (low_lo + low_hi);
  k.angle = std::atan2(k.target_y - ball_y, config.goal_x - ball_x);
  k.action = ActionOfAngle(k.angle);
  return k;
}

}  // namespace learning
