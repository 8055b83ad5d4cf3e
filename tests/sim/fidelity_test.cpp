// `kicklab fidelity`'s figures: each row met when kicklab matches the server and not when it is
// off by more than the row's target; kick traces without targets print "-"; the report stops with
// an InputError at a missing reference file before any section.
#include "sim/fidelity.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace {

const std::string kRef = std::string(KICKLAB_TEST_DATA) + "/reference";

std::vector<sim::ServerKick> Kicks() {
  std::vector<sim::ServerKick> k(10);
  for (int i = 0; i < 10; ++i) {
    k[i].kick_range_m = 3.5 + 0.3 * i;  // 3.5 ... 4.4 m: four below kWeakBelowM
    k[i].max_ball_z_m = 0.3 + 0.01 * i;
    k[i].launch_speed_m_s = 5 + 0.1 * i;
    k[i].has_elevation = true;
    k[i].launch_elevation_deg = 20 + i;
    k[i].contact_s = 2.62;
  }
  return k;
}

const sim::FidelityRow& RowNamed(const std::vector<sim::FidelityRow>& rows, const std::string& n) {
  for (const auto& r : rows)
    if (r.figure == n) return r;
  throw std::runtime_error("no row " + n);
}

TEST(Fidelity, UtRowsMetWhenEqualAndNotWhenTheRangeIsOff) {
  const auto same = sim::UtKickRows(Kicks(), Kicks());
  ASSERT_EQ(same.size(), 13u);
  for (const auto& r : same) EXPECT_TRUE(r.met) << r.figure;
  EXPECT_EQ(RowNamed(same, "kicks below 4.5 m").server, 4);
  EXPECT_DOUBLE_EQ(RowNamed(same, "range correlation, kick by kick").kicklab, 1.0);
  auto longer = Kicks();
  for (auto& k : longer) k.kick_range_m += 0.2;
  const auto off = sim::UtKickRows(Kicks(), longer);
  EXPECT_FALSE(RowNamed(off, "mean kickRange (m)").met);
  EXPECT_EQ(RowNamed(off, "mean kickRange (m)").target, "within 0.1");
  EXPECT_TRUE(RowNamed(off, "range correlation, kick by kick").met);
  EXPECT_NEAR(RowNamed(off, "paired range difference mean (m)").kicklab, 0.2, 1e-12);
}

TEST(Fidelity, BestRowsCatchASlowLaunch) {
  for (const auto& r : sim::BestKickRows(Kicks(), Kicks())) EXPECT_TRUE(r.met) << r.figure;
  auto slow = Kicks();
  for (auto& k : slow) k.launch_speed_m_s *= 0.95;
  const auto rows = sim::BestKickRows(Kicks(), slow);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_FALSE(RowNamed(rows, "mean launch speed (m/s)").met);
  EXPECT_TRUE(RowNamed(rows, "paired range difference (m)").met);
}

TEST(Fidelity, KickTraceRowsWithAndWithoutTargets) {
  const sim::Trace server = sim::ReadTrace(kRef + "/simspark_trace_ut_kick_nominal.csv");
  const auto same = sim::KickTraceRows(sim::CompareTraces(server, server, {}), true);
  ASSERT_EQ(same.size(), 7u);
  for (const auto& r : same) EXPECT_TRUE(r.met) << r.figure;
  EXPECT_EQ(RowNamed(same, "torso x at t_rel 0 (m)").target, "within 0.002");
  sim::Trace moved = server;
  for (auto& row : moved.rows)
    if (row.body == "torso") row.p_W.x() += 0.01;
  const auto off = sim::KickTraceRows(sim::CompareTraces(server, moved, {}), false);
  EXPECT_FALSE(RowNamed(off, "torso x at t_rel 0 (m)").met);
  EXPECT_TRUE(RowNamed(off, "torso z at t_rel 0 (m)").met);
  for (const auto& r : off) EXPECT_EQ(r.target, "-") << r.figure;
}

TEST(Fidelity, DiveRowsAgainstTheServersTrace) {
  const sim::DiveTrialOptions d = sim::FidelityDiveOptions();
  sim::DiveTrialResult r;
  r.torso_below_s = 0.43;
  r.reach_m = {0.266, 0.556, 0.885, 0.970};
  const auto rows = sim::DiveRows(r, d);
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& row : rows) EXPECT_TRUE(row.met) << row.figure;
  EXPECT_EQ(rows[4].figure, "reach at 0.8 s (m)");
  r.torso_below_s = -1;  // never down
  r.reach_m[1] = 0.5;
  const auto off = sim::DiveRows(r, d);
  EXPECT_FALSE(off[0].met);
  EXPECT_FALSE(off[2].met);
  EXPECT_TRUE(off[3].met);
}

TEST(Fidelity, ReplayKeepsThePlacementsInOrder) {
  auto server = sim::ReadServerUtKicks(kRef + "/simspark_ut_kicks100.csv");
  server.resize(2);
  const auto mine = sim::ReplayServerKicks("ut", 0.202, 0.053, server, 1);
  ASSERT_EQ(mine.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(mine[i].placement.dx_m, server[i].placement.dx_m);
    EXPECT_EQ(mine[i].placement.dyaw_deg, server[i].placement.dyaw_deg);
    EXPECT_NEAR(mine[i].kick_range_m, server[i].kick_range_m, 1.5);
  }
}

struct Recorder : sim::FidelityReport {
  std::vector<std::string> sections;
  void Section(const std::string& t) override { sections.push_back(t); }
  void Row(const sim::FidelityRow&) override {}
  void WeakKicks(const sim::PairedFigures&) override {}
  void Departures(const sim::TraceComparison&) override {}
};

TEST(Fidelity, MissingReferenceIsAnInputErrorBeforeAnySection) {
  Recorder r;
  EXPECT_THROW(sim::RunFidelity("/nonexistent", 1, r), core::InputError);
  EXPECT_TRUE(r.sections.empty());
}

// issue 12's fix, live: the `ut` kick at the server's 100 placements meets every target
// (init's drop shape and two-decimal joint angles; before them the mean, sd, weak count and
// correlation were all off)
TEST(Fidelity, UtAtTheServersPlacementsMeetsEveryTarget) {
  const auto server = sim::ReadServerUtKicks(kRef + "/simspark_ut_kicks100.csv");
  ASSERT_EQ(server.size(), 100u);
  const auto mine = sim::ReplayServerKicks("ut", 0.202, 0.053, server, 2);
  for (const auto& r : sim::UtKickRows(server, mine))
    EXPECT_TRUE(r.met) << r.figure << ": server " << r.server << ", kicklab " << r.kicklab;
}

TEST(Fidelity, OtherStandRowIsMetWithinTenPercentOfTheServersMeanRange) {
  sim::ServerStandKicks stand{0.19, 0.07, {}};
  std::vector<sim::ServerKick> mine;
  for (int i = 0; i < 4; ++i) {
    sim::ServerKick k;
    k.kick_range_m = 4.0 + i;  // mean 5.5
    stand.kicks.push_back(k);
    k.kick_range_m *= 1.09;
    mine.push_back(k);
  }
  const sim::FidelityRow row = sim::OtherStandRow(stand, mine);
  EXPECT_EQ(row.figure, "mean kickRange at (0.190, 0.070) (m)");
  EXPECT_DOUBLE_EQ(row.server, 5.5);
  EXPECT_TRUE(row.met);
  for (auto& k : mine) k.kick_range_m *= 1.02;  // 11.2 % over
  EXPECT_FALSE(sim::OtherStandRow(stand, mine).met);
}

// the server's kicks at three stands the other files do not have: grouped by stand in file order,
// and kicklab's mean range at each within 10 % of the server's (issue 12's target), live
TEST(Fidelity, UtAtThreeOtherStandsIsWithinTenPercentOfTheServer) {
  const auto stands = sim::ReadServerStandKicks(kRef + "/oracle_ut_other_stands.csv");
  ASSERT_EQ(stands.size(), 3u);
  EXPECT_DOUBLE_EQ(stands[0].radius_m, 0.19);
  EXPECT_DOUBLE_EQ(stands[2].offset_m, 0.09);
  for (const auto& stand : stands) {
    ASSERT_EQ(stand.kicks.size(), 15u);
    const auto mine = sim::ReplayServerKicks("ut", stand.radius_m, stand.offset_m, stand.kicks, 2);
    const sim::FidelityRow row = sim::OtherStandRow(stand, mine);
    EXPECT_TRUE(row.met) << row.figure << ": server " << row.server << ", kicklab " << row.kicklab;
  }
}

}  // namespace
