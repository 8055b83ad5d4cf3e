#include "sim/goalie.h"

#include <cmath>

#include "robot_models/input_error.h"

namespace sim {

GoalieMode ParseGoalieMode(const std::string& text) {
  if (text == "none") return GoalieMode::kNone;
  if (text == "standing") return GoalieMode::kStanding;
  if (text == "diving") return GoalieMode::kDiving;
  throw robot_models::InputError("--goalie: '" + text + "': expected diving, standing or none");
}

const char* GoalieModeName(GoalieMode mode) {
  switch (mode) {
    case GoalieMode::kNone: return "none";
    case GoalieMode::kStanding: return "standing";
    case GoalieMode::kDiving: return "diving";
  }
  return "?";
}

GoalieSkills LoadGoalieSkills(const robot_models::RobotModel& model) {
  const Skill dive = ResolveSkill("goalie_dive", model);
  return GoalieSkills{std::make_shared<const SkillPlayer>(dive),
                      std::make_shared<const SkillPlayer>(Mirror(dive))};
}

Goalie::Goalie(GoalieMode mode, const GoalieSpec& spec, const GoalieSkills& skills, int robot)
    : mode_(mode), spec_(spec), skills_(skills), robot_(robot) {}

void Goalie::Place(World& world, const Eigen::Vector2d& ball, std::uint64_t seed) {
  const double line_x = world.Field().HalfLength();
  const Eigen::Vector2d centre(line_x, 0.0);
  if (mode_ == GoalieMode::kStanding) {
    position_ = centre - Eigen::Vector2d(spec_.distance_from_line_m, 0);
    heading_ = M_PI;  // facing the field
  } else {
    // on the goal-centre→ball line, distance_from_line_m in front of the line, facing the ball
    Eigen::Vector2d to_ball = ball - centre;
    if (to_ball.x() > -1e-6) to_ball = Eigen::Vector2d(-1, 0);
    to_ball.normalize();
    const double s = spec_.distance_from_line_m / std::max(1e-6, -to_ball.x());
    position_ = centre + std::min(s, 1.5) * to_ball;
    heading_ = std::atan2(to_ball.y(), to_ball.x());
  }
  world.PlaceRobot(robot_, position_.x(), position_.y(), heading_, 0.39);
  rng_ = learning::Rng(seed);
  link_ = std::make_unique<AgentLinkHolder>(world.Model(), robot_);
  seen_.clear();
  cycle_ = 0;
  dive_started_cycle_ = -1;
  dive_side_ = 0;
  settled_ = false;
}

void Goalie::Act(World& world) {
  // the true ball position, delayed and with noise, is what the goalie perceives
  seen_.push_back(world.BallPosition());
  while (static_cast<int>(seen_.size()) > spec_.perception_delay_cycles + 3) seen_.pop_front();
  const SkillPlayer& player = dive_side_ >= 0 ? *skills_.dive_left : *skills_.dive_right;
  const int prestance_end = player.StartCycle();
  if (dive_started_cycle_ < 0) {
    if (mode_ == GoalieMode::kDiving && cycle_ >= prestance_end) Decide(world);
  }
  if (dive_started_cycle_ >= 0) {
    const SkillPlayer& dive = dive_side_ > 0 ? *skills_.dive_left : *skills_.dive_right;
    if (!world.RobotEnabled(robot_)) world.SetRobotEnabled(robot_, true);
    link_->link.Drive(world, dive.At(prestance_end + (cycle_ - dive_started_cycle_)));
  } else if (cycle_ < prestance_end) {
    link_->link.Drive(world, player.At(cycle_));
  } else if (!settled_) {
    // holding the pre-stance: once settled the goalie is put to sleep, as a statue holding its
    // pose; a touch of the ball wakes it, a dive wakes it
    link_->link.Drive(world, player.At(prestance_end - 1));
    if (cycle_ >= prestance_end + 10) {
      world.SetRobotEnabled(robot_, false);
      settled_ = true;
    }
  }
  ++cycle_;
}

void Goalie::Decide(World& world) {
  const int delay = spec_.perception_delay_cycles;
  if (static_cast<int>(seen_.size()) < delay + 3) return;
  auto perceive = [&](int age) {
    const Eigen::Vector3d& p = seen_[seen_.size() - 1 - age];
    return Eigen::Vector3d(p.x() + rng_.Normal(0, spec_.perception_noise_m),
                           p.y() + rng_.Normal(0, spec_.perception_noise_m),
                           p.z() + rng_.Normal(0, spec_.perception_noise_m));
  };
  const double dt = world.Physics().step_s;
  const Eigen::Vector3d p1 = perceive(delay);
  const Eigen::Vector3d p0 = perceive(delay + 2);
  const Eigen::Vector3d v = (p1 - p0) / (2 * dt);
  const double line_x = world.Field().HalfLength();
  if (v.x() < spec_.min_approach_speed_m_s) return;
  // ground roll decays as e^(-k t) with SimSpark's drag, k ≈ 1.06 1/s; in the air, ballistic
  const double k = 1.062;
  const double gap = line_x - p1.x();
  if (gap <= 0) return;
  const double reach = v.x() / k;
  if (reach <= gap) return;  // stops before the line
  const double t = -std::log(1.0 - gap / reach) / k + delay * dt;
  if (t > spec_.max_time_to_line_s) return;
  const double scale = (1.0 - std::exp(-k * (t - delay * dt))) / k;
  const double y = p1.y() + v.y() * scale;
  const double z = std::max(world.Ball().radius_m, p1.z() + v.z() * t - 0.5 * 9.81 * t * t);
  const double half_mouth = world.Field().goal_width_m / 2;
  if (std::abs(y) > half_mouth || z > spec_.max_crossing_height_m) return;
  // lateral distance in the goalie's own frame (its +y is to its left)
  const Eigen::Vector2d rel(line_x - position_.x(), y - position_.y());
  const Eigen::Vector2d left(-std::sin(heading_), std::cos(heading_));
  const double lateral = rel.dot(left);
  if (std::abs(lateral) < spec_.near_band_m || std::abs(lateral) > spec_.far_band_m) return;
  dive_side_ = lateral > 0 ? 1 : -1;
  dive_started_cycle_ = cycle_;
}

}  // namespace sim
