// Server-format traces: the real server's own trace reads back with its time origin and launch,
// kicklab's frames turn into the server's axes, a trace survives a write and a read, a recorded
// kick becomes a trace over the server's window, the comparison finds a departure at the cycle it
// starts, and bad files are refused naming the file, the line, the field and what was expected.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sim/dive_trial.h"
#include "sim/kick_context.h"
#include "sim/scenarios.h"
#include "sim/kick_trace.h"
#include "sim/server_trace.h"
#include "sim/trace_compare.h"

namespace {

const std::string kRef = std::string(KICKLAB_TEST_DATA) + "/reference/";

std::string ErrorOf(const std::string& text) {
  try {
    sim::ParseTrace(text, "t.csv");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader =
    "t_s,t_rel_s,body,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22,vx,vy,vz,fullstate\n";

TEST(ServerTrace, TheServersNominalKickReadsWithItsContactAndPosture) {
  const sim::Trace t = sim::ReadTrace(kRef + "simspark_trace_ut_kick_nominal.csv");
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(t.rows.size() % 10, 0u);
  EXPECT_EQ(t.rows.front().body, "torso");
  EXPECT_NEAR(t.rows.front().t_rel_s, -0.20, 1e-9);
  const sim::TraceSummary s = sim::SummarizeTrace(t);
  // the file's header: contact (first ball xy move > 1 mm) at t_rel 2.62 s, zmax 0.2869 m
  ASSERT_TRUE(s.launch.moved);
  EXPECT_NEAR(s.launch.t_rel_s, 2.62, 1e-9);
  EXPECT_NEAR(s.max_ball_z_m, 0.2869, 1e-4);
  EXPECT_GT(s.launch.speed_m_s, 5.0);
  ASSERT_TRUE(s.torso.found);
  EXPECT_GT(s.torso.pitch_deg, 3.0);  // leaning forward at the first kick frame
  EXPECT_LT(s.torso.pitch_deg, 9.0);
}

TEST(ServerTrace, KicklabAxesTurnIntoTheServersColumns) {
  const Eigen::Matrix3d R = sim::ToServerAxes(Eigen::Matrix3d::Identity());
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, -1, 0)));  // right
  EXPECT_TRUE(R.col(1).isApprox(Eigen::Vector3d(1, 0, 0)));   // forward
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 0, 1)));   // up
}

TEST(ServerTrace, WrittenTraceReadsBackTheSame) {
  const sim::Trace a = sim::ReadTrace(kRef + "simspark_trace_ut_kick_weak_run8.csv");
  const sim::Trace b = sim::ParseTrace(sim::TraceCsv(a), "round.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const sim::TraceComparison c = sim::CompareTraces(a, b, {});
  for (const auto& d : c.bodies) {
    EXPECT_LT(d.max_position_m, 1e-9) << d.body;
    EXPECT_LT(d.max_angle_deg, 1e-3) << d.body;
    EXPECT_FALSE(d.position_crossed || d.angle_crossed) << d.body;
  }
  EXPECT_EQ(c.a.launch.t_rel_s, c.b.launch.t_rel_s);
}

TEST(ServerTrace, ComparisonFindsTheFirstCycleOverTheThreshold) {
  const sim::Trace a = sim::ReadTrace(kRef + "simspark_trace_ut_kick_nominal.csv");
  sim::Trace b = a;
  for (auto& r : b.rows)
    if (r.body == "lfoot" && r.t_rel_s > 0.995) r.p_W.x() += 0.003 * (r.t_rel_s - 0.98) / 0.02;
  const sim::TraceComparison c = sim::CompareTraces(a, b, {0.005, 1.0});
  for (const auto& d : c.bodies) {
    if (d.body != "lfoot") {
      EXPECT_FALSE(d.position_crossed) << d.body;
      continue;
    }
    ASSERT_TRUE(d.position_crossed);
    EXPECT_NEAR(d.first_position_t_s, 1.02, 1e-9);  // 3, 6 mm: over 5 mm on the second cycle
    EXPECT_FALSE(d.angle_crossed);
  }
}

TEST(ServerTrace, RecordedKickCoversTheServersWindow) {
  sim::KickContext ctx(sim::KickContextOptions{});
  sim::KickScenario s;
  s.noise = {0, 0};
  s.record = true;
  const sim::KickOutcome o = ctx.Run(s);
  ASSERT_TRUE(o.ball_moved);
  const sim::Trace t = sim::KickTrace(o, ctx.GetWorld().Model(), ctx.Setup().skill->StartCycle(),
                                      ctx.GetWorld().Physics().step_s);
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(t.rows.size() % sim::KickTraceBodies().size(), 0u);
  EXPECT_NEAR(t.rows.front().t_rel_s, -0.20, 1e-9);
  EXPECT_NEAR(t.rows.back().t_rel_s, o.ball_moved_s + 60 * 0.02, 1e-9);
  const sim::TraceSummary sum = sim::SummarizeTrace(t);
  ASSERT_TRUE(sum.launch.moved);
  EXPECT_NEAR(sum.launch.t_rel_s, o.ball_moved_s, 1e-9);
  EXPECT_NEAR(sum.launch.speed_m_s, o.launch_velocity_W.norm(), 1e-5);
  // the standing feet lie flat: their up axis (server column 2) is nearly world z at t_rel -0.2
  EXPECT_GT(t.rows[6].R_server(2, 2), 0.99);
  EXPECT_EQ(t.rows[6].body, "rfoot");
  // the ball's row: zero velocity before the kick
  EXPECT_EQ(t.rows[9].body, "ball");
  EXPECT_TRUE(t.rows[9].has_velocity);
  EXPECT_LT(t.rows[9].v_W.norm(), 1e-6);
}

// issue 12: with the placement timing of the server (agent_link.h), kicklab's nominal kick starts
// in the server's posture and its dive follows the server's body by body
TEST(ServerTrace, NominalKickStartsInTheServersPosture) {
  sim::KickContext ctx(sim::KickContextOptions{});
  sim::KickScenario s;
  s.noise = {0, 0};
  s.record = true;
  const sim::KickOutcome o = ctx.Run(s);
  const sim::Trace mine = sim::KickTrace(o, ctx.GetWorld().Model(), ctx.Setup().skill->StartCycle(),
                                         ctx.GetWorld().Physics().step_s);
  const sim::TraceComparison c =
      sim::CompareTraces(sim::ReadTrace(kRef + "simspark_trace_ut_kick_nominal.csv"), mine, {});
  ASSERT_TRUE(c.a.torso.found && c.b.torso.found);
  EXPECT_NEAR(c.b.torso.p_W.x(), c.a.torso.p_W.x(), 0.002);
  EXPECT_NEAR(c.b.torso.p_W.z(), c.a.torso.p_W.z(), 0.002);
  EXPECT_NEAR(c.b.torso.pitch_deg, c.a.torso.pitch_deg, 0.5);
  EXPECT_NEAR(c.b.launch.t_rel_s, c.a.launch.t_rel_s, 1e-9);  // the ball moves on the same cycle
  // issue 12's launch targets, 3 % and 3 deg (measured 6.034 m/s, 18.2 deg against 6.063, 20.9;
  // with asleep bodies' contacts skipped the resting ball lost its ground contact: 25.2 deg)
  EXPECT_NEAR(c.b.launch.speed_m_s, c.a.launch.speed_m_s, 0.03 * c.a.launch.speed_m_s);
  EXPECT_NEAR(c.b.launch.elevation_deg, c.a.launch.elevation_deg, 3.0);
  for (const auto& d : c.bodies) {
    if (d.body == "ball") continue;
    // no body departs by 2 mm before 0.8 s (before the fix: the torso from the first row)
    ASSERT_TRUE(!d.position_crossed || d.first_position_t_s > 0.8) << d.body;
  }
}

TEST(ServerTrace, DiveFollowsTheServersBodyByBody) {
  auto world = sim::MakeDefaultWorld(1);
  sim::DiveTrialOptions opts;
  opts.trace_cycles_before = 5;
  const sim::DiveTrialResult r =
      sim::RunDiveTrial(*world, 0, sim::LoadGoalieSkills(world->Model()), opts);
  const sim::Trace mine =
      sim::TraceFromFrames(r.trace, world->Model(), sim::DiveTraceBodies(), world->Physics().step_s);
  const sim::TraceComparison c =
      sim::CompareTraces(sim::ReadTrace(kRef + "simspark_trace_dive_nominal.csv"), mine, {});
  ASSERT_EQ(c.bodies.size(), sim::DiveTraceBodies().size());
  for (const auto& d : c.bodies) {
    EXPECT_GE(d.cycles, 60) << d.body;
    EXPECT_LT(d.max_position_m, 0.015) << d.body;  // measured: 8 mm at most over 1.2 s
  }
}

TEST(ServerTrace, BadFilesNameFileLineFieldAndExpected) {
  EXPECT_NE(ErrorOf("t_s,x\n1,2\n").find("t.csv:1: header 't_s,x': expected 't_s,t_rel_s,body"),
            std::string::npos);
  const std::string row = "0.1,0.0,torso,abc,0,0,1,0,0,0,1,0,0,0,1,,,,1\n";
  const std::string e = ErrorOf(std::string("# comment\n") + kHeader + row);
  EXPECT_NE(e.find("t.csv:3: field 'x' 'abc': expected a finite number"), std::string::npos) << e;
  const std::string short_row = "0.1,0.0,torso,0,0\n";
  EXPECT_NE(ErrorOf(std::string(kHeader) + short_row).find("t.csv:2: 5 fields: expected 19"),
            std::string::npos);
  EXPECT_NE(ErrorOf("").find("t.csv: no header line"), std::string::npos);
  EXPECT_THROW(sim::ReadTrace(kRef + "no_such_trace.csv"), core::InputError);
}

}  // namespace
