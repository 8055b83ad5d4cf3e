#include "sim/goalie.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "sim/dive_trial.h"
#include "sim/scenarios.h"

namespace sim {
namespace {

// The dive on the real server (rcssserver3d 0.7.3), goalie-dive.md "What it did" and its trace
// (tests/data/reference/simspark_trace_dive_nominal.csv): torso centre below 0.25 m at 0.42 s;
// reach (largest lateral extent of any collision box corner) 0.266 / 0.556 / 0.885 / 0.970 m at
// 0.2 / 0.4 / 0.6 / 0.8 s, 0.97 at 1.0 s; final torso centre (-14.60, 0.70, 0.135). Issue 12's
// targets: the torso time within 0.02 s, the reaches within 0.03 m. Until the placement timing was
// fixed (agent_link.h kSkillCyclesAtPlacement: the dive started one step later than the server's)
// kicklab reached about 6 cm short from 0.4 s on (0.494 / 0.828 / 0.907) and went down at 0.44 s.
constexpr double kServerBelowS = 0.42;
constexpr double kServerBelowTolS = 0.02 + 1e-9;
constexpr double kServerReachM[] = {0.266, 0.556, 0.885, 0.970, 0.97};  // at 0.2 ... 1.0 s
constexpr double kServerReachTolM = 0.03;
constexpr double kKnownDeviationTolM = kServerReachTolM;

const GoalieSkills& Skills() {
  static const GoalieSkills skills = LoadGoalieSkills(*DefaultRobotModel());
  return skills;
}

DiveTrialResult Dive(Side side) {
  auto world = MakeDefaultWorld(1);
  DiveTrialOptions o;
  o.side = side;
  return RunDiveTrial(*world, 0, Skills(), o);
}

void ExpectLikeTheServer(const DiveTrialResult& r, const char* side) {
  SCOPED_TRACE(side);
  ASSERT_EQ(r.status, StepStatus::kOk);
  // the pre-stance leaves the torso centre at 0.341 on the server
  EXPECT_NEAR(r.torso_start_W.z(), 0.341, 0.005);
  EXPECT_NEAR(r.torso_below_s, kServerBelowS, kServerBelowTolS);
  ASSERT_EQ(r.reach_m.size(), 5u);
  EXPECT_NEAR(r.reach_m[0], kServerReachM[0], kServerReachTolM);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(r.reach_m[i], kServerReachM[i], kKnownDeviationTolM) << i;
  // 0.3 s and 0.5 s: 0.36 and 0.73 on the server
  EXPECT_NEAR(r.samples.at(15).reach_m, 0.36, kServerReachTolM);
  EXPECT_NEAR(r.samples.at(25).reach_m, 0.73, kKnownDeviationTolM);
  // lying on its side, torso centre at the height of the server's, to the dive side
  EXPECT_NEAR(r.torso_final_W.z(), 0.135, 0.01);
  EXPECT_NEAR(std::abs(r.torso_final_W.y()), 0.70, 0.1);
  EXPECT_NEAR(r.torso_final_W.x(), -14.60, 0.25);
  // reach grows, then holds
  EXPECT_LT(r.reach_m[0], r.reach_m[1]);
  EXPECT_LT(r.reach_m[1], r.reach_m[2]);
  EXPECT_NEAR(r.reach_m[3], r.reach_m[4], 0.03);
}

TEST(DiveTrialTest, LeftDiveMovesLikeTheServer) {
  const DiveTrialResult r = Dive(Side::kLeft);
  ExpectLikeTheServer(r, "left");
  EXPECT_GT(r.torso_final_W.y(), 0.4);
  std::printf("  left dive: below 0.25 m at %.2f s; reach %.3f %.3f %.3f %.3f %.3f; final torso "
              "(%.3f, %.3f, %.3f)\n", r.torso_below_s, r.reach_m[0], r.reach_m[1], r.reach_m[2],
              r.reach_m[3], r.reach_m[4], r.torso_final_W.x(), r.torso_final_W.y(),
              r.torso_final_W.z());
}

TEST(DiveTrialTest, RightDiveIsTheMirrorImage) {
  const DiveTrialResult left = Dive(Side::kLeft);
  const DiveTrialResult right = Dive(Side::kRight);
  ExpectLikeTheServer(right, "right");
  EXPECT_LT(right.torso_final_W.y(), -0.4);
  EXPECT_NEAR(right.torso_below_s, left.torso_below_s, 0.021);
  for (std::size_t i = 0; i < left.reach_m.size(); ++i)
    EXPECT_NEAR(right.reach_m[i], left.reach_m[i], 0.01) << i;
  EXPECT_NEAR(right.torso_final_W.x(), left.torso_final_W.x(), 0.01);
  EXPECT_NEAR(right.torso_final_W.y(), -left.torso_final_W.y(), 0.01);
}

TEST(DiveTrialTest, CsvHasOneRowPerCycle) {
  const DiveTrialResult r = Dive(Side::kLeft);
  const std::string csv = DiveCsv(r);
  EXPECT_EQ(csv.rfind("t_s,torso_x_m,torso_y_m,torso_z_m,reach_m\n", 0), 0u);
  std::size_t rows = 0;
  for (char c : csv) rows += c == '\n';
  EXPECT_EQ(rows, r.samples.size() + 1);
  EXPECT_EQ(r.samples.size(), 81u);  // 0 ... 1.6 s
}

TEST(DiveTrialTest, RejectsABadRobotOrReachTime) {
  auto world = MakeDefaultWorld(1);
  EXPECT_THROW(RunDiveTrial(*world, 1, Skills()), core::InputError);
  DiveTrialOptions o;
  o.reach_times_s = {0.2, 2.0};
  EXPECT_THROW(RunDiveTrial(*world, 0, Skills(), o), core::InputError);
}

// an independent check of ExtentAlong: every corner of every box enumerated, the head sphere's
// and neck capsule's farthest points from their centres
TEST(DiveTrialTest, ExtentAlongIsTheFarthestShapePoint) {
  auto world = MakeDefaultWorld(1);
  world->PlaceRobot(0, 1.0, 2.0, 0.4, 0.39);
  const auto& model = world->Model();
  const Eigen::Vector3d origin(1, 2, 0);
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(0, 1), Eigen::Vector2d(1, -1)}) {
    const Eigen::Vector3d d = Eigen::Vector3d(dir.x(), dir.y(), 0).normalized();
    double best = -1e9;
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      for (const auto& s : model.bodies[b].collisions) {
        const Eigen::Isometry3d X = world->BodyPose(0, static_cast<int>(b)) * s.X_BS;
        if (s.kind == robot_models::ShapeKind::kBox) {
          for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d local(((corner & 1) ? 0.5 : -0.5) * s.size.x(),
                                        ((corner & 2) ? 0.5 : -0.5) * s.size.y(),
                                        ((corner & 4) ? 0.5 : -0.5) * s.size.z());
            best = std::max(best, (X * local - origin).dot(d));
          }
        } else {
          const double half = s.kind == robot_models::ShapeKind::kCapsule ? 0.5 * s.size.y() : 0;
          for (double end : {-half, half}) {
            const Eigen::Vector3d c = X * Eigen::Vector3d(0, 0, end);
            best = std::max(best, (c - origin).dot(d) + s.size.x());
          }
        }
      }
    }
    EXPECT_NEAR(ExtentAlong(*world, 0, origin.head<2>(), dir), best, 1e-12);
  }
  // zero pose, facing +x: sideways the upper arm box sticks out farthest (centre 0.108 + 0.035)
  world->PlaceRobot(0, 0, 0, 0, 0.39);
  EXPECT_NEAR(ExtentAlong(*world, 0, Eigen::Vector2d::Zero(), Eigen::Vector2d(0, 1)), 0.143, 1e-9);
  EXPECT_NEAR(ExtentAlong(*world, 0, Eigen::Vector2d::Zero(), Eigen::Vector2d(0, -1)), 0.143, 1e-9);
}

// --- the ball predictor ---

BallModel Model() { return MakeBallModel(BallSpec{}, PhysicsSpec{}); }

TEST(BallPredictorTest, RollingDecayMatchesTheServerMeasurement) {
  // ../reference/README.md: v(t) ≈ 0.7185 v0 e^(-1.062 t) with SimSpark's ball drag
  EXPECT_NEAR(Model().k_roll_1_s, 1.062, 0.012);
  EXPECT_NEAR(Model().k_air_1_s, 0.01 / 0.026, 1e-12);
}

TEST(BallPredictorTest, FitsARollingTrackAndPredictsItsCrossing) {
  const BallModel m = Model();
  const double k = m.k_roll_1_s;
  const Eigen::Vector2d p0(12, 0), v0(3.0, 0.5);  // at t = 0
  std::vector<BallObservation> obs;
  for (int i = 0; i <= 5; ++i) {
    const double t = 0.06 * i;
    const Eigen::Vector2d p = p0 + v0 * (1 - std::exp(-k * t)) / k;
    obs.push_back({t, Eigen::Vector3d(p.x(), p.y(), m.radius_m)});
  }
  const double now = 0.36;
  const BallFit fit = FitBallTrack(obs, now, m, 0.01);
  ASSERT_TRUE(fit.ok);
  EXPECT_FALSE(fit.airborne);
  EXPECT_NEAR(fit.v_W.x(), v0.x() * std::exp(-k * now), 1e-9);
  EXPECT_NEAR(fit.v_W.y(), v0.y() * std::exp(-k * now), 1e-9);
  const BallCrossing c = PredictCrossing(fit, Eigen::Vector2d(14, 0), Eigen::Vector2d(1, 0), m);
  ASSERT_TRUE(c.reaches);
  // analytic: 2 m along x takes t with (1 - e^(-k t)) v0x / k = 2
  const double t_cross = -std::log(1 - 2 * k / v0.x()) / k;
  EXPECT_NEAR(c.time_s, t_cross - now, 1e-9);
  EXPECT_NEAR(c.p_W.y(), 2 * v0.y() / v0.x(), 1e-9);
  // a line beyond the rest point is never reached; a line behind the ball neither
  EXPECT_FALSE(PredictCrossing(fit, Eigen::Vector2d(15, 0), Eigen::Vector2d(1, 0), m).reaches);
  EXPECT_FALSE(PredictCrossing(fit, Eigen::Vector2d(12, 0), Eigen::Vector2d(1, 0), m).reaches);
  // the prediction gets less certain the farther ahead it looks
  EXPECT_GT(fit.PredictionSdFactor(c.track_u), fit.PredictionSdFactor(0.0));
}

TEST(BallPredictorTest, FitsABallisticTrack) {
  const BallModel m = Model();
  std::vector<BallObservation> obs;
  const double k = m.k_air_1_s, g = m.gravity_m_s2;
  for (int i = 0; i <= 4; ++i) {
    const double t = 0.06 * i;
    obs.push_back({t, Eigen::Vector3d(10 + 5 * (1 - std::exp(-k * t)) / k, 0.2,
                                      0.3 + 3 * t - 0.5 * g * t * t)});
  }
  const BallFit fit = FitBallTrack(obs, 0.24, m, 0.01);
  ASSERT_TRUE(fit.ok);
  EXPECT_TRUE(fit.airborne);
  EXPECT_NEAR(fit.v_W.z(), 3 - g * 0.24, 1e-9);
  const BallCrossing c = PredictCrossing(fit, Eigen::Vector2d(11.5, 0), Eigen::Vector2d(1, 0), m);
  ASSERT_TRUE(c.reaches);
  const double t = -std::log(1 - 1.5 * k / 5) / k;
  EXPECT_NEAR(c.time_s, t - 0.24, 1e-9);
  EXPECT_NEAR(c.p_W.z(), std::max(m.radius_m, 0.3 + 3 * t - 0.5 * g * t * t), 1e-9);
}

TEST(BallPredictorTest, RejectsATrackThatStraddlesAKick) {
  const BallModel m = Model();
  std::vector<BallObservation> obs;
  for (int i = 0; i <= 5; ++i) {
    const double t = 0.06 * i, moving = std::max(0.0, t - 0.13);
    obs.push_back({t, Eigen::Vector3d(12 + 4 * moving, 0, m.radius_m)});
  }
  EXPECT_FALSE(FitBallTrack(obs, 0.3, m, 0.042).ok);
  obs.resize(2);
  EXPECT_FALSE(FitBallTrack(obs, 0.3, m, 0.042).ok);  // too few
}

// --- the goalie in a world: robot 0 (the striker) parked far away and disabled ---

struct Shot {
  bool goal = false;
  bool touched = false;
  bool dived = false;
  int side = 0;
  double dive_after_s = -1;  // from the launch
};

Shot RollAtGoal(GoalieMode mode, double aim_y, double speed, std::uint64_t seed = 7) {
  auto world = MakeDefaultWorld(2);
  world->PlaceRobot(0, 0, -30, 0);
  world->SetRobotEnabled(0, false);
  const Eigen::Vector2d ball(12, 0);
  world->PlaceBall(Eigen::Vector3d(ball.x(), ball.y(), world->Ball().radius_m));
  Goalie goalie(mode, GoalieSpec{}, Skills(), 1);
  goalie.Place(*world, ball, seed);
  const int settle = 70;  // idle, pre-stance and settling
  for (int c = 0; c < settle; ++c) {
    goalie.Act(*world);
    world->Step();
  }
  const Eigen::Vector2d d = (Eigen::Vector2d(15, aim_y) - ball).normalized() * speed;
  world->PlaceBall(Eigen::Vector3d(ball.x(), ball.y(), world->Ball().radius_m),
                   Eigen::Vector3d(d.x(), d.y(), 0));
  Shot shot;
  for (int c = 0; c < 200; ++c) {
    goalie.Act(*world);
    EXPECT_EQ(world->Step(), StepStatus::kOk);
    shot.touched = shot.touched || world->BallTouchedRobot(1);
    const BallZone zone = world->BallZoneNow();
    if (zone == BallZone::kGoalRight) shot.goal = true;
    if (zone != BallZone::kInPlay) break;
  }
  shot.dived = goalie.Dived();
  shot.side = goalie.DiveSide();
  if (shot.dived) shot.dive_after_s = (goalie.DiveStartCycle() - settle) * world->Physics().step_s;
  return shot;
}

TEST(GoalieTest, PositioningPointIsOnTheCentreBallLineHalfAMetreOut) {
  double heading = 0;
  Eigen::Vector2d p = Goalie::PositionFor(Eigen::Vector2d(12, 0), 15, 0.5, &heading);
  EXPECT_NEAR(p.x(), 14.5, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(heading, M_PI, 1e-12);
  p = Goalie::PositionFor(Eigen::Vector2d(12, 3), 15, 0.5, &heading);
  EXPECT_NEAR(p.x(), 14.5, 1e-12);
  EXPECT_NEAR(p.y(), 0.5, 1e-12);  // on the line from (15, 0) to (12, 3)
  EXPECT_NEAR(heading, 0.75 * M_PI, 1e-12);  // facing the ball
  // a ball almost level with the line: at most 1.5 m from the goal centre
  p = Goalie::PositionFor(Eigen::Vector2d(14.9, -5), 15, 0.5, &heading);
  EXPECT_NEAR((p - Eigen::Vector2d(15, 0)).norm(), 1.5, 1e-12);
  EXPECT_LT(p.y(), 0);

  // Place puts the robot there; the standing goalie always stands at the centre
  auto world = MakeDefaultWorld(2);
  Goalie diving(GoalieMode::kDiving, GoalieSpec{}, Skills(), 1);
  diving.Place(*world, Eigen::Vector2d(12, 3), 1);
  EXPECT_NEAR((world->TorsoPosition(1).head<2>() - Eigen::Vector2d(14.5, 0.5)).norm(), 0, 1e-9);
  Goalie standing(GoalieMode::kStanding, GoalieSpec{}, Skills(), 1);
  standing.Place(*world, Eigen::Vector2d(12, 3), 1);
  EXPECT_NEAR((world->TorsoPosition(1).head<2>() - Eigen::Vector2d(14.5, 0)).norm(), 0, 1e-9);
}

TEST(GoalieTest, StopsABallRolledIntoItsDiveLane) {
  // 6 m/s from (12, 0) to y = 0.6 on the line: it meets the goalie's line 0.5 m to its right
  const Shot shot = RollAtGoal(GoalieMode::kDiving, 0.6, 6.0);
  EXPECT_TRUE(shot.dived);
  EXPECT_EQ(shot.side, -1);  // facing -x, world +y is its right
  EXPECT_TRUE(shot.touched);
  EXPECT_FALSE(shot.goal);
  EXPECT_LT(shot.dive_after_s, 0.5);
  // and the mirror image
  const Shot other = RollAtGoal(GoalieMode::kDiving, -0.6, 6.0);
  EXPECT_EQ(other.side, 1);
  EXPECT_TRUE(other.touched);
  EXPECT_FALSE(other.goal);
}

TEST(GoalieTest, MissesAFastBallIntoTheFarCorner) {
  const Shot shot = RollAtGoal(GoalieMode::kDiving, 1.0, 12.0);
  EXPECT_TRUE(shot.dived);  // too late to matter
  EXPECT_FALSE(shot.touched);
  EXPECT_TRUE(shot.goal);
}

TEST(GoalieTest, StaysForABallAtItsBody) {
  const Shot shot = RollAtGoal(GoalieMode::kDiving, 0.0, 6.0);
  EXPECT_FALSE(shot.dived);
  EXPECT_TRUE(shot.touched);
  EXPECT_FALSE(shot.goal);
}

TEST(GoalieTest, StandingGoalieNeverDives) {
  const Shot shot = RollAtGoal(GoalieMode::kStanding, 0.6, 6.0);
  EXPECT_FALSE(shot.dived);
  EXPECT_TRUE(shot.goal);  // the ball rolls past it
}

TEST(GoalieTest, SameSeedSameDecision) {
  const Shot a = RollAtGoal(GoalieMode::kDiving, 0.8, 6.0, 3);
  const Shot b = RollAtGoal(GoalieMode::kDiving, 0.8, 6.0, 3);
  EXPECT_EQ(a.dive_after_s, b.dive_after_s);
  EXPECT_EQ(a.side, b.side);
  EXPECT_EQ(a.goal, b.goal);
}

TEST(GoalieTest, ParsesModes) {
  EXPECT_EQ(ParseGoalieMode("diving", "goalie"), GoalieMode::kDiving);
  EXPECT_EQ(ParseGoalieMode("standing", "goalie"), GoalieMode::kStanding);
  EXPECT_EQ(ParseGoalieMode("none", "goalie"), GoalieMode::kNone);
  EXPECT_THROW(ParseGoalieMode("Diving", "goalie"), core::InputError);
  EXPECT_STREQ(GoalieModeName(GoalieMode::kDiving), "diving");
}

}  // namespace
}  // namespace sim
