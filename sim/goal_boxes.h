#pragma once
// The goals' solid boxes (spec §2: two side walls, the back wall and, from 0.7.2, the roof), derived
// once from the field so the physics (sim/world.cpp) and the picture (render/scene.cpp) cannot
// drift apart. Plain data, header only: render uses it without linking the simulator.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "sim/specs.h"

namespace sim {

struct GoalBox {
  enum class Part { kSideWall, kBackWall, kRoof };
  Part part;
  Eigen::Vector3d size;    // m, along x, y, z before the tilt
  Eigen::Vector3d centre;  // m, world
  double tilt_y_rad = 0;   // rotation about the world y axis through the centre
};

// both goals' boxes, the goal at -x first
inline std::vector<GoalBox> GoalBoxes(const FieldSpec& field) {
  constexpr double kWall = 0.04;  // back wall and roof thickness (m)
  const double hl = field.HalfLength(), depth = field.goal_depth_m, height = field.goal_height_m;
  const double width = field.goal_width_m, post = field.post_thickness_m;
  std::vector<GoalBox> boxes;
  for (double side : {-1.0, 1.0}) {
    const double cx = side * (hl + depth / 2), wall_y = width / 2 + post / 2;
    for (double sy : {1.0, -1.0})
      boxes.push_back({GoalBox::Part::kSideWall, {depth, post, height}, {cx, sy * wall_y, height / 2}});
    if (field.goal_roof) {
      // 0.7.2+ rectangular goal: upright back wall behind the net, roof on top
      boxes.push_back({GoalBox::Part::kBackWall, {kWall, width, height},
                       {side * (hl + depth - kWall / 2), 0, height / 2}});
      boxes.push_back({GoalBox::Part::kRoof, {depth, width + 2 * post, kWall},
                       {cx, 0, height + kWall / 2}});
    } else {
      // 0.7.0: back wall tilted 30 degrees about y, 0.06 m deeper than the goal centre
      boxes.push_back({GoalBox::Part::kBackWall, {kWall, width, height}, {cx + side * 0.06, 0, height / 2},
                       side * M_PI / 6});
    }
  }
  return boxes;
}

}  // namespace sim
