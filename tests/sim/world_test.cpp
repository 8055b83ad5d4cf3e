#include "sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/scenarios.h"

namespace sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// ODE's semi-implicit Euler on a lone ball: v += dt·(F/m) with F = m·g − k·v (drag from the velocity
// before the step), then z += dt·v. The recursion below is the exact discrete law.
void CheckFreeFall(double step_s) {
  PhysicsSpec physics;
  physics.step_s = step_s;
  auto world = MakeDefaultWorld(0, physics);
  const double z0 = 2.0;
  world->PlaceBall(Eigen::Vector3d(0, 0, z0));
  const double g = -physics.gravity_z;
  const double c = world->Ball().linear_drag / world->Ball().mass_kg;  // 1/s
  const int steps = static_cast<int>(std::lround(0.5 / step_s));      // ends well above the ground
  double z = z0, v = 0;
  for (int n = 1; n <= steps; ++n) {
    ASSERT_EQ(world->Step(), StepStatus::kOk);
    v += step_s * (-g - c * v);
    z += step_s * v;
    const Eigen::Vector3d p = world->BallPosition();
    ASSERT_NEAR(p.z(), z, 1e-9) << "step " << n << " dt " << step_s;
    ASSERT_NEAR(world->BallVelocity().z(), v, 1e-9) << "step " << n;
    ASSERT_EQ(p.x(), 0.0);
    ASSERT_EQ(p.y(), 0.0);
  }
  EXPECT_EQ(world->LastContactCount(), 0);  // still in the air
  // continuous solution with linear drag: z(t) = z0 − (g/c)·t + (g/c²)·(1 − e^(−c·t))
  const double t = steps * step_s;
  const double z_exact = z0 - g / c * t + g / (c * c) * (1 - std::exp(-c * t));
  // semi-implicit Euler falls ahead of the exact solution by g·dt·t/2 (exact without drag:
  // z_n = z0 − g·dt²·n(n+1)/2); drag changes that by well under 10 % over 0.5 s
  const double lead = g * step_s * t / 2;
  const double err = z_exact - world->BallPosition().z();
  EXPECT_NEAR(err, lead, 0.1 * lead) << "dt " << step_s << " z " << world->BallPosition().z()
                                     << " exact " << z_exact;
}

// without drag the discrete law has a closed form: z_n = z0 − g·dt²·n(n+1)/2
TEST(WorldTest, FreeFallWithoutDragMatchesTheDiscreteClosedForm) {
  for (double dt : {0.02, 0.01}) {
    PhysicsSpec physics;
    physics.step_s = dt;
    BallSpec ball;
    ball.linear_drag = 0;
    auto world = MakeDefaultWorld(0, physics, ball);
    world->PlaceBall(Eigen::Vector3d(0, 0, 2.0));
    const double g = -physics.gravity_z;
    const int steps = static_cast<int>(std::lround(0.5 / dt));
    for (int n = 1; n <= steps; ++n) {
      ASSERT_EQ(world->Step(), StepStatus::kOk);
      ASSERT_NEAR(world->BallPosition().z(), 2.0 - g * dt * dt * n * (n + 1) / 2, 1e-9)
          << "dt " << dt << " step " << n;
    }
  }
}

TEST(WorldTest, FreeFallMatchesSemiImplicitEulerAtTwentyMilliseconds) { CheckFreeFall(0.02); }
TEST(WorldTest, FreeFallMatchesSemiImplicitEulerAtTenMilliseconds) { CheckFreeFall(0.01); }

// the trainer's move of a robot init has just dropped: the torso upright where asked, every other
// body where the drop left it relative to the torso, nothing moving; the drop's landing bends the
// joints a little, so the shape is not PlaceRobot's zero pose
TEST(WorldTest, TrainerMoveCarriesTheShapeInitsDropLeaves) {
  auto dropped = MakeDefaultWorld(1);
  dropped->PlaceRobot(0, 3, -2, 0.7, kInitTorsoZ);
  for (int k = 0; k < kInitDropSteps; ++k) ASSERT_EQ(dropped->Step(), StepStatus::kOk);
  const std::vector<BodyState> drop = dropped->RobotBodyStates(0);

  auto world = MakeDefaultWorld(1);
  const double heading = -1.1;
  world->TrainerMoveRobot(0, -0.2, -0.05, heading, 0.39);
  const std::vector<BodyState> moved = world->RobotBodyStates(0);
  ASSERT_EQ(moved.size(), drop.size());
  const Eigen::Quaterniond q_WT(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR((moved[0].p_W - Eigen::Vector3d(-0.2, -0.05, 0.39)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(moved[0].q_WB.angularDistance(q_WT), 0.0, 1e-12);
  double largest_bend_m = 0;
  auto zero = MakeDefaultWorld(1);
  zero->PlaceRobot(0, -0.2, -0.05, heading, 0.39);
  const std::vector<BodyState> straight = zero->RobotBodyStates(0);
  for (std::size_t b = 0; b < moved.size(); ++b) {
    // relative to the torso, as the drop left it
    const Eigen::Vector3d rel_moved = q_WT.conjugate() * (moved[b].p_W - moved[0].p_W);
    const Eigen::Vector3d rel_drop = drop[0].q_WB.conjugate() * (drop[b].p_W - drop[0].p_W);
    EXPECT_NEAR((rel_moved - rel_drop).norm(), 0.0, 1e-12) << "body " << b;
    const Eigen::Quaterniond r_moved = q_WT.conjugate() * moved[b].q_WB;
    const Eigen::Quaterniond r_drop = drop[0].q_WB.conjugate() * drop[b].q_WB;
    EXPECT_NEAR(r_moved.angularDistance(r_drop), 0.0, 1e-12) << "body " << b;
    EXPECT_EQ(moved[b].v_W, Eigen::Vector3d::Zero()) << "body " << b;
    EXPECT_EQ(moved[b].w_W, Eigen::Vector3d::Zero()) << "body " << b;
    largest_bend_m = std::max(largest_bend_m, (moved[b].p_W - straight[b].p_W).norm());
  }
  EXPECT_GT(largest_bend_m, 1e-6);  // measured: the landing moves the feet by some 0.1 mm
  for (int j = 0; j < static_cast<int>(world->Model().joints.size()); ++j)
    EXPECT_EQ(world->JointVelocityCommand(0, j), 0.0);
}

TEST(WorldTest, RobotModelMassJointsAndToeLimits) {
  auto world = MakeDefaultWorld(1);
  const auto& model = world->Model();
  EXPECT_NEAR(model.TotalMassKg(), 4.6071, 0.0005);  // spec §6.1 total for every type
  EXPECT_EQ(model.joints.size(), 24u);                // 22 hinges + 2 toes for type 4
  EXPECT_EQ(world->JointAngles(0).size(), 24u);
  for (const char* toe : {"llj7", "rlj7"}) {
    const int j = model.FindJoint(toe);
    ASSERT_GE(j, 0) << toe;
    EXPECT_NEAR(model.joints[j].lower_rad, -1 * kDeg, 1e-9) << toe;
    EXPECT_NEAR(model.joints[j].upper_rad, 70 * kDeg, 1e-9) << toe;
  }
}

// the toe hinge in the world really stops at its limits. Driven against a stop the joint chatters
// by ±v·dt/2 from cycle to cycle (SimSpark's stop bounce is 1.0), so compare the mean angle.
void CheckToeStop(double velocity, double limit_deg) {
  auto world = MakeDefaultWorld(1);
  const int toe = world->Model().FindJoint("rlj7");
  ASSERT_GE(toe, 0);
  world->PlaceRobot(0, -1, 0, 0);
  double sum = 0, lo = 1e9, hi = -1e9;
  for (int c = 0; c < 60; ++c) {
    world->SetJointVelocity(0, toe, velocity);  // persists against the stop (0.7.2+ rule)
    ASSERT_EQ(world->Step(), StepStatus::kOk);
    if (c < 40) continue;
    const double a = world->JointAngle(0, toe) / kDeg;
    sum += a;
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  const double mean = sum / 20;
  std::printf("[ measured ] toe against its %g deg stop at %g rad/s: mean %.3f deg, %.3f..%.3f\n",
              limit_deg, velocity, mean, lo, hi);
  EXPECT_NEAR(mean, limit_deg, 1.0);
  EXPECT_NEAR(lo, limit_deg, 3.0);
  EXPECT_NEAR(hi, limit_deg, 3.0);
}

TEST(WorldTest, ToeHingeStopsAtItsUpperLimit) { CheckToeStop(3.0, 70.0); }
TEST(WorldTest, ToeHingeStopsAtItsLowerLimit) { CheckToeStop(-3.0, -1.0); }

// a stand episode: fresh world, beam, every joint commanded 0 each cycle
std::uint64_t StandHash(double seconds) {
  auto world = MakeDefaultWorld(1);
  const StandResult r = RunStand(*world, 0, seconds);
  EXPECT_EQ(r.status, StepStatus::kOk);
  return world->StateHash();
}

void HoldStill(World& world, int cycles) {
  const int joints = static_cast<int>(world.Model().joints.size());
  for (int c = 0; c < cycles; ++c) {
    for (int j = 0; j < joints; ++j) world.SetJointVelocity(0, j, 0.0);
    ASSERT_EQ(world.Step(), StepStatus::kOk);
  }
}

TEST(WorldTest, StandEpisodeIsBitReproducibleInFreshWorlds) {
  EXPECT_EQ(StandHash(10.0), StandHash(10.0));
}

// a snapshot mid-landing: bodies moving, contacts active, the ball rolling
WorldSnapshot MidLandingSnapshot(World& world) {
  RunStand(world, 0, 0.3);
  world.PlaceBall(Eigen::Vector3d(-0.5, 0.3, 0.042), Eigen::Vector3d(-1, 0, 0));
  return world.Save();
}

TEST(WorldTest, RestoreReproducesTheSavedStateBits) {
  auto world = MakeDefaultWorld(1);
  const WorldSnapshot snap = MidLandingSnapshot(*world);
  const std::uint64_t at_save = world->StateHash();
  HoldStill(*world, 10);
  world->Restore(snap);
  EXPECT_EQ(world->Cycle(), snap.cycle);
  EXPECT_EQ(world->TimeS(), snap.time_s);
  EXPECT_EQ(world->StateHash(), at_save);
  const WorldSnapshot again = world->Save();
  ASSERT_EQ(again.bodies.size(), snap.bodies.size());
  for (std::size_t i = 0; i < snap.bodies.size(); ++i) {
    EXPECT_EQ(again.bodies[i].p_W, snap.bodies[i].p_W) << "body " << i;
    EXPECT_EQ(again.bodies[i].q_WB.coeffs(), snap.bodies[i].q_WB.coeffs()) << "body " << i;
    EXPECT_EQ(again.bodies[i].v_W, snap.bodies[i].v_W) << "body " << i;
    EXPECT_EQ(again.bodies[i].w_W, snap.bodies[i].w_W) << "body " << i;
  }
  EXPECT_EQ(again.motor_velocity, snap.motor_velocity);
}

// ODE keeps its auto-disable idle counters out of reach of its API, and Restore restarts them, so
// the exact replay promise holds with auto-disable off (world.h)
TEST(WorldTest, SaveRestoreReplaysBitIdentically) {
  PhysicsSpec physics;
  physics.auto_disable = false;
  auto world = MakeDefaultWorld(1, physics);
  const WorldSnapshot snap = MidLandingSnapshot(*world);
  HoldStill(*world, 100);  // the robot settles and falls asleep on the way
  const std::uint64_t after = world->StateHash();
  world->Restore(snap);
  HoldStill(*world, 100);
  EXPECT_EQ(world->StateHash(), after);

  // a world with another history continues the snapshot the same way (what RunKicks relies on)
  auto other = MakeDefaultWorld(1, physics);
  RunBallRoll(*other, Eigen::Vector2d(3, 3), Eigen::Vector3d(2, 1, 0), 1.0);
  RunStand(*other, 0, 1.0, 2.0, -3.0);
  other->Restore(snap);
  HoldStill(*other, 100);
  EXPECT_EQ(other->StateHash(), after);
}

// an absurd ball velocity must end as numerical trouble or a ball off the field, never a crash
TEST(WorldTest, AbsurdBallVelocityIsReportedNotFatal) {
  auto world = MakeDefaultWorld(0);
  world->PlaceBall(Eigen::Vector3d(0, 0, 0.042), Eigen::Vector3d(1e6, 0, 0));
  bool reported = false;
  for (int c = 0; c < 50 && !reported; ++c) {
    reported = world->Step() == StepStatus::kNumericalTrouble ||
               world->BallZoneNow() != BallZone::kInPlay;
  }
  EXPECT_TRUE(reported);

  const BallRollResult r =
      RunBallRoll(*world, Eigen::Vector2d(0, 0), Eigen::Vector3d(1e6, 3e5, 0), 5.0);
  EXPECT_TRUE(r.status == StepStatus::kNumericalTrouble || r.outcome != BallZone::kInPlay);
}

TEST(WorldTest, AbsurdBallVelocityIntoARobotIsReportedNotFatal) {
  auto world = MakeDefaultWorld(1);
  RunStand(*world, 0, 0.5);
  // the ball overlaps the right shank and moves at 1e6 m/s: a huge contact impulse on the robot
  const Eigen::Vector3d shank = world->BodyPose(0, world->Model().FindBody("rshank")).translation();
  world->PlaceBall(shank + Eigen::Vector3d(-0.06, 0, 0), Eigen::Vector3d(1e6, 0, 0));
  StepStatus status = StepStatus::kOk;
  BallZone zone = BallZone::kInPlay;
  for (int c = 0; c < 100 && status == StepStatus::kOk && zone == BallZone::kInPlay; ++c) {
    status = world->Step();
    zone = world->BallZoneNow();
  }
  std::printf("[ measured ] 1e6 m/s ball into a shank: %s, zone %s, cycle %lld\n",
              status == StepStatus::kOk ? "ok" : "numerical trouble", BallZoneName(zone),
              static_cast<long long>(world->Cycle()));
  EXPECT_TRUE(status == StepStatus::kNumericalTrouble || zone != BallZone::kInPlay);
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

// issue 14: ODE's default handlers abort the process on a fault (here its assertion
// !bSafeNormalize4Fault on a NaN orientation, what `kick --radius 0 --offset 0` once reached); the
// world installs handlers that turn it into an exception naming ODE
TEST(WorldTest, AnOdeFaultIsAnExceptionNotAnAbort) {
  auto world = MakeDefaultWorld(1);
  try {
    world->PlaceRobot(0, 0.0, 0.0, std::nan(""));
    ADD_FAILURE() << "ODE accepted a NaN orientation";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ODE "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("numerical fault in the simulation"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sim
