#pragma once
// SimSpark's goal and ball-out rules (spec §2), as pure geometry on the ball's centre.
#include <Eigen/Core>

#include "sim/specs.h"

namespace sim {

enum class BallZone { kInPlay, kGoalLeft, kGoalRight, kOut };

// kGoalLeft: the ball entered the goal at x = -half_length; kGoalRight: the one at x = +half_length.
// Centre rule (SimSpark's code): the ball sphere touches the goal sensor box, whose front face is one
// ball radius behind the line and which is one ball diameter narrower and lower than the mouth; so the
// centre is past the line with |y| < half mouth and z < height + r. Whole-ball rule: the centre is
// r past the line, and the path traced back to the line crosses it inside the mouth.
// Ball out: not on the field while |x| < L/2 + r + 0.001 and |y| < W/2 + r + 0.001.
// Goals are checked before ball-out, as soccerruleaspect.cpp does.
BallZone ClassifyBall(const Eigen::Vector3d& p_WBall, const Eigen::Vector3d& v_WBall,
                      const FieldSpec& field, const BallSpec& ball, GoalRule rule);

const char* BallZoneName(BallZone zone);  // "in_play", "goal_left", "goal_right", "out"

}  // namespace sim
