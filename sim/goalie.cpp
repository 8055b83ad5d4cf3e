#include "sim/goalie.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace sim {
namespace {

// the goalie commits once its prediction of where the ball meets its lateral line is this good
// (1 sd): fast balls need only a short track, slow ones are watched longer
constexpr double kMaxLateralSdM = 0.04;

}  // namespace

GoalieMode ParseGoalieMode(const std::string& text, const std::string& what) {
  if (text == "none") return GoalieMode::kNone;
  if (text == "standing") return GoalieMode::kStanding;
  if (text == "diving") return GoalieMode::kDiving;
  throw core::InputError(what + ": '" + text + "': expected diving, standing or none");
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

BallModel MakeBallModel(const BallSpec& ball, const PhysicsSpec& physics) {
  BallModel m;
  m.radius_m = ball.radius_m;
  // rolling without slipping: the drag torque acts like an extra force angular_drag / r², and the
  // rolling sphere's effective mass is 1.4 m (I = 0.4 m r²)
  m.k_roll_1_s = (ball.linear_drag + ball.angular_drag / (ball.radius_m * ball.radius_m)) /
                 (1.4 * ball.mass_kg);
  m.k_air_1_s = ball.linear_drag / ball.mass_kg;
  m.gravity_m_s2 = -physics.gravity_z;
  return m;
}

namespace {

// distance travelled after tau seconds at unit initial speed under decay k (tau may be negative)
double Decayed(double tau, double k) { return k > 0 ? (1.0 - std::exp(-k * tau)) / k : tau; }

// least squares of y ≈ a + b u
bool FitLine(const std::vector<double>& u, const std::vector<double>& y, double* a, double* b) {
  const double n = static_cast<double>(u.size());
  double su = 0, sy = 0, suu = 0, suy = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    su += u[i];
    sy += y[i];
    suu += u[i] * u[i];
    suy += u[i] * y[i];
  }
  const double det = n * suu - su * su;
  if (!(det > 1e-12)) return false;
  *b = (n * suy - su * sy) / det;
  *a = (sy - *b * su) / n;
  return true;
}

}  // namespace

BallFit FitBallTrack(const std::vector<BallObservation>& obs, double t_s, const BallModel& model,
                     double max_residual_m) {
  BallFit fit;
  fit.t_s = t_s;
  if (obs.size() < 3 || obs.back().t_s - obs.front().t_s < 0.1 - 1e-9) return fit;
  for (const auto& o : obs)
    fit.airborne = fit.airborne || o.p_W.z() > model.radius_m + model.airborne_above_m;
  const double k = fit.airborne ? model.k_air_1_s : model.k_roll_1_s;
  const double g = model.gravity_m_s2;
  std::vector<double> tau, u, x, y, z;
  for (const auto& o : obs) {
    tau.push_back(o.t_s - t_s);
    u.push_back(Decayed(tau.back(), k));
    x.push_back(o.p_W.x());
    y.push_back(o.p_W.y());
    // ballistic height: z + g tau²/2 is linear in tau
    z.push_back(o.p_W.z() + (fit.airborne ? 0.5 * g * tau.back() * tau.back() : 0.0));
  }
  fit.n = obs.size();
  for (double v : u) fit.u_mean += v / static_cast<double>(u.size());
  for (double v : u) fit.u_ss += (v - fit.u_mean) * (v - fit.u_mean);
  double ax, bx, ay, by, az = 0, bz = 0;
  if (!FitLine(u, x, &ax, &bx) || !FitLine(u, y, &ay, &by)) return fit;
  if (fit.airborne) {
    if (!FitLine(tau, z, &az, &bz)) return fit;
  } else {
    for (double v : z) az += v / static_cast<double>(z.size());
  }
  fit.p_W = Eigen::Vector3d(ax, ay, az);
  fit.v_W = Eigen::Vector3d(bx, by, bz);
  double sq = 0, worst = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const double zi = az + bz * tau[i] - (fit.airborne ? 0.5 * g * tau[i] * tau[i] : 0.0);
    const Eigen::Vector3d r = obs[i].p_W - Eigen::Vector3d(ax + bx * u[i], ay + by * u[i], zi);
    sq += r.squaredNorm();
    worst = std::max(worst, r.cwiseAbs().maxCoeff());
  }
  fit.rms_m = std::sqrt(sq / static_cast<double>(3 * obs.size()));
  fit.max_residual_m = worst;
  fit.ok = worst <= max_residual_m;
  return fit;
}

double BallFit::PredictionSdFactor(double u) const {
  if (n == 0 || !(u_ss > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(1.0 / static_cast<double>(n) + (u - u_mean) * (u - u_mean) / u_ss);
}

BallCrossing PredictCrossing(const BallFit& fit, const Eigen::Vector2d& point,
                             const Eigen::Vector2d& normal, const BallModel& model) {
  BallCrossing c;
  const Eigen::Vector2d n = normal.normalized();
  const Eigen::Vector2d p = fit.p_W.head<2>(), v = fit.v_W.head<2>();
  const double closing = v.dot(n);
  const double gap = (point - p).dot(n);
  if (!fit.ok || closing <= 1e-9 || gap < 0) return c;
  const double k = fit.airborne ? model.k_air_1_s : model.k_roll_1_s;
  const double s = gap / closing;  // distance in units of the current speed
  if (k * s >= 1.0) return c;      // it stops before the line
  c.reaches = true;
  c.track_u = s;
  c.time_s = k > 0 ? -std::log(1.0 - k * s) / k : s;
  const Eigen::Vector2d xy = p + v * s;
  double z = fit.p_W.z();
  if (fit.airborne)
    z += fit.v_W.z() * c.time_s - 0.5 * model.gravity_m_s2 * c.time_s * c.time_s;
  c.p_W = Eigen::Vector3d(xy.x(), xy.y(), std::max(z, model.radius_m));
  return c;
}

Goalie::Goalie(GoalieMode mode, const GoalieSpec& spec, const GoalieSkills& skills, int robot)
    : mode_(mode), spec_(spec), skills_(skills), robot_(robot) {}

Eigen::Vector2d Goalie::PositionFor(const Eigen::Vector2d& ball, double line_x, double distance_m,
                                    double* heading_rad) {
  const Eigen::Vector2d centre(line_x, 0.0);
  Eigen::Vector2d to_ball = ball - centre;
  if (to_ball.x() > -1e-6) to_ball = Eigen::Vector2d(-1, 0);  // level with or behind the line
  to_ball.normalize();
  const double s = distance_m / std::max(1e-6, -to_ball.x());
  if (heading_rad) *heading_rad = std::atan2(to_ball.y(), to_ball.x());
  return centre + std::min(s, 1.5) * to_ball;
}

void Goalie::Place(World& world, const Eigen::Vector2d& ball, std::uint64_t seed) {
  const double line_x = world.Field().HalfLength();
  if (mode_ == GoalieMode::kStanding) {
    position_ = Eigen::Vector2d(line_x - spec_.distance_from_line_m, 0.0);
    heading_ = M_PI;  // facing the field
  } else {
    position_ = PositionFor(ball, line_x, spec_.distance_from_line_m, &heading_);
  }
  // beam semantics, not TrainerMoveRobot: placed so, the dive follows the server's trace within
  // 8 mm for 1.2 s; with init's drop shape, within 29 mm (issue 12, measured; why is open)
  world.PlaceRobot(robot_, position_.x(), position_.y(), heading_, 0.39);
  rng_ = core::Rng(seed);
  link_ = std::make_unique<AgentLink>(world.Model(), robot_);
  truth_.clear();
  observed_.clear();
  estimate_ = GoalieEstimate{};
  // the first pre-stance cycles answer the placement (agent_link.h); cycle_ counts steps
  for (int k = 0; k < kSkillCyclesAtPlacement; ++k) link_->Drive(world, skills_.dive_left->At(k));
  cycle_ = 0;
  dive_started_cycle_ = -1;
  dive_side_ = 0;
  settled_ = false;
}

void Goalie::Act(World& world) {
  const bool saw = mode_ == GoalieMode::kDiving && Perceive(world);
  // both dive skills share the idle and pre-stance frames
  const SkillPlayer& stance = *skills_.dive_left;
  // in steps since the placement; skill cycle = cycle_ + kSkillCyclesAtPlacement
  const int prestance_end = stance.StartCycle() - kSkillCyclesAtPlacement;
  if (saw && dive_started_cycle_ < 0 && cycle_ >= prestance_end) Decide(world);
  if (dive_started_cycle_ >= 0) {
    const SkillPlayer& dive = dive_side_ > 0 ? *skills_.dive_left : *skills_.dive_right;
    if (!world.RobotEnabled(robot_)) world.SetRobotEnabled(robot_, true);
    link_->Drive(world, dive.At(stance.StartCycle() + (cycle_ - dive_started_cycle_)));
  } else if (settled_) {
    // asleep; from cycle 0 when SetSettled() put it there
  } else if (cycle_ < prestance_end) {
    link_->Drive(world, stance.At(cycle_ + kSkillCyclesAtPlacement));
  } else {
    // holding the pre-stance: once settled the goalie is put to sleep, a statue holding its pose
    // (its motors keep their last, near-zero velocities); a touch of the ball or a dive wakes it
    link_->Drive(world, stance.At(stance.StartCycle() - 1));
    if (cycle_ >= prestance_end + 10) {
      world.SetRobotEnabled(robot_, false);
      settled_ = true;
    }
  }
  ++cycle_;
}

void Goalie::SetSettled(World& world, const AgentLinkState& link) {
  link_->SetState(link);
  world.SetRobotEnabled(robot_, false);
  settled_ = true;
}

bool Goalie::Perceive(World& world) {
  const int delay = std::max(0, spec_.perception_delay_cycles);
  const int period = std::max(1, spec_.vision_period_cycles);
  const double dt = world.Physics().step_s;
  truth_.push_back(world.BallPosition());
  while (static_cast<int>(truth_.size()) > delay + 1) truth_.pop_front();
  const bool saw = static_cast<int>(truth_.size()) == delay + 1 && cycle_ % period == 0;
  if (saw) {
    const Eigen::Vector3d& p = truth_.front();
    const double sd = spec_.perception_noise_m;
    observed_.push_back(BallObservation{
        (cycle_ - delay) * dt, Eigen::Vector3d(p.x() + rng_.Normal(0, sd),
                                               p.y() + rng_.Normal(0, sd),
                                               p.z() + rng_.Normal(0, sd))});
  }
  const double oldest = (cycle_ - delay) * dt - spec_.fit_window_s - 1e-9;
  while (!observed_.empty() && observed_.front().t_s < oldest) observed_.erase(observed_.begin());
  return saw;
}

void Goalie::Decide(World& world) {
  const BallModel model = MakeBallModel(world.Ball(), world.Physics());
  const double now = cycle_ * world.Physics().step_s;
  // a residual the noise cannot explain (4 sd) means a kick, bounce or touch inside the window:
  // then the oldest observations are dropped until the rest agree, as long as enough remain
  const double max_residual = 4.0 * spec_.perception_noise_m + 0.002;
  BallFit fit;
  for (std::size_t first = 0; first + 3 <= observed_.size() && !fit.ok; ++first) {
    const std::vector<BallObservation> part(observed_.begin() + first, observed_.end());
    fit = FitBallTrack(part, now, model, max_residual);
  }
  estimate_ = GoalieEstimate{};
  estimate_.fit = fit;
  if (!fit.ok) return;

  const double line_x = world.Field().HalfLength();
  const Eigen::Vector2d forward(std::cos(heading_), std::sin(heading_));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  estimate_.goal_line =
      PredictCrossing(fit, Eigen::Vector2d(line_x, 0), Eigen::Vector2d(1, 0), model);
  // the body lies along its own lateral line, so that is where the ball must be met
  estimate_.dive_line = PredictCrossing(fit, position_, -forward, model);
  const BallCrossing& meet =
      estimate_.dive_line.reaches ? estimate_.dive_line : estimate_.goal_line;
  estimate_.lateral_m = (meet.p_W.head<2>() - position_).dot(left);

  const BallCrossing& goal = estimate_.goal_line;
  if (fit.v_W.x() < spec_.min_approach_speed_m_s || !goal.reaches) return;
  // timed by where the ball meets the body: a slow ball takes long to creep from there to the line
  if (meet.time_s > spec_.max_time_to_line_s) return;
  if (std::abs(goal.p_W.y()) > world.Field().goal_width_m / 2) return;
  if (goal.p_W.z() > spec_.max_crossing_height_m) return;
  estimate_.lateral_sd_m = spec_.perception_noise_m * fit.PredictionSdFactor(meet.track_u);
  if (estimate_.lateral_sd_m > kMaxLateralSdM) return;
  const double lateral = estimate_.lateral_m;
  if (std::abs(lateral) < spec_.near_band_m || std::abs(lateral) > spec_.far_band_m) return;
  dive_side_ = lateral > 0 ? 1 : -1;
  dive_started_cycle_ = cycle_;
}

}  // namespace sim
