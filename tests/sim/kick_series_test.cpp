// `kicklab kick`'s series: one scenario per trial seeded from the one seed (or one per exact
// placement), a recorded kick with its trace only for a single scenario, and the JSON contract
// with trials_detail only for placements.
#include "sim/kick_series.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/seed_streams.h"

namespace {

sim::KickScenario Stand() {
  sim::KickScenario s;
  s.ball = {12.0, 1.0};
  s.radius_m = 0.19;
  s.offset_m = 0.04;
  s.kick_angle_rad = 0.1;
  return s;
}

TEST(KickSeries, OneScenarioPerTrialSeededFromTheOneSeed) {
  const auto s = sim::KickSeriesScenarios(Stand(), 3, 7, {});
  ASSERT_EQ(s.size(), 3u);
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(s[t].seed, core::TrialSeed(7, t));
    EXPECT_EQ(s[t].ball, Stand().ball);
    EXPECT_EQ(s[t].radius_m, 0.19);
    EXPECT_EQ(s[t].offset_m, 0.04);
    EXPECT_EQ(s[t].kick_angle_rad, 0.1);
    EXPECT_EQ(s[t].noise.xy_m, Stand().noise.xy_m);
  }
}

TEST(KickSeries, PlacementsReplaceTrialsAndNoise) {
  const std::vector<sim::Placement> p = {{0.01, -0.02, 3}, {0, 0.005, -1}};
  const auto s = sim::KickSeriesScenarios(Stand(), 10, 7, p);
  ASSERT_EQ(s.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(s[t].seed, core::TrialSeed(7, t));
    EXPECT_EQ(s[t].noise.xy_m, 0);
    EXPECT_EQ(s[t].placement_error_m.x(), p[t].dx_m);
    EXPECT_EQ(s[t].placement_error_m.y(), p[t].dy_m);
    EXPECT_NEAR(s[t].heading_error_rad, p[t].dyaw_deg * 3.14159265358979323846 / 180, 1e-15);
  }
}

TEST(KickSeries, RecordsOneKickWithItsTraceAndTheSameOutcome) {
  sim::KickContext ctx(sim::KickContextOptions{});
  const auto scenarios = sim::KickSeriesScenarios(sim::KickScenario{}, 1, 1, {});
  const sim::KickSeries batch = sim::RunKickSeries(ctx, scenarios, 1, false);
  const sim::KickSeries recorded = sim::RunKickSeries(ctx, scenarios, 1, true);
  EXPECT_FALSE(batch.trace.has_value());
  ASSERT_TRUE(recorded.trace.has_value());
  EXPECT_FALSE(recorded.trace->rows.empty());
  ASSERT_EQ(recorded.outcomes.size(), 1u);
  EXPECT_EQ(recorded.outcomes[0].kick_range_m, batch.outcomes[0].kick_range_m);
  EXPECT_EQ(recorded.stats.trials, 1);
  EXPECT_EQ(recorded.stats.kick_range_m.mean, batch.outcomes[0].kick_range_m);
  EXPECT_THROW(sim::RunKickSeries(ctx, sim::KickSeriesScenarios(sim::KickScenario{}, 2, 1, {}), 1, true),
               std::logic_error);
}

TEST(KickSeries, JsonHasTrialsDetailOnlyForPlacements) {
  sim::KickSeries series;
  series.outcomes.resize(2);
  series.outcomes[0].kick_range_m = 4;
  series.outcomes[1].kick_range_m = 6;
  series.stats = sim::SummarizeKicks(series.outcomes);
  const nlohmann::json plain = sim::KickSeriesJson(series, {}, 0.042);
  EXPECT_EQ(plain, sim::KickStatsJson(series.stats));
  EXPECT_EQ(plain.at("trials"), 2);
  EXPECT_EQ(plain.at("kick_range_m").at("mean"), 5.0);
  const nlohmann::json detailed = sim::KickSeriesJson(series, {{0.01, 0, 0}, {0, 0.02, 0}}, 0.042);
  ASSERT_EQ(detailed.at("trials_detail").size(), 2u);
  EXPECT_EQ(detailed.at("trials_detail")[1].at("dy_m"), 0.02);
  EXPECT_EQ(detailed.at("trials_detail")[1].at("kick_range_m"), 6.0);
  EXPECT_EQ(detailed.at("trials_detail")[0].at("max_ball_centre_z_m"), 0.042);
}

}  // namespace
