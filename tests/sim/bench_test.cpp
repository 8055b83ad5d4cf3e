// `kicklab bench`'s figures: the fixed scenarios, and each figure's JSON with its counts exact
// and its rates consistent (simulated seconds per wall second = steps per second × the step).
#include "sim/bench.h"

#include <gtest/gtest.h>

#include "core/seed_streams.h"

namespace {

TEST(Bench, ScenariosStepTheAngleOnlyInTheOpponentsHalf) {
  const auto far = sim::BenchScenarios(10, 12.0);
  ASSERT_EQ(far.size(), 10u);
  EXPECT_DOUBLE_EQ(far[0].kick_angle_rad, -0.08);
  EXPECT_DOUBLE_EQ(far[4].kick_angle_rad, 0.0);
  EXPECT_DOUBLE_EQ(far[8].kick_angle_rad, 0.08);
  EXPECT_DOUBLE_EQ(far[9].kick_angle_rad, -0.08);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(far[i].ball, Eigen::Vector2d(12.0, 0.0));
    EXPECT_EQ(far[i].seed, core::TrialSeed(1, i));
  }
  for (const auto& s : sim::BenchScenarios(3, 0.0)) EXPECT_EQ(s.kick_angle_rad, 0.0);
}

TEST(Bench, WorldRatesAreStepsTimesTheCycle) {
  const nlohmann::json j = sim::BenchWorld(50);
  for (const char* k : {"ball", "nao_and_ball"}) {
    const double steps = j.at(k).at("steps_per_s");
    EXPECT_GT(steps, 0) << k;
    EXPECT_NEAR(j.at(k).at("sim_s_per_wall_s").get<double>(), steps * 0.02, 1e-9 * steps) << k;
  }
}

TEST(Bench, KicksCountEpisodesWorkersAndTheCache) {
  const nlohmann::json j = sim::BenchKicks(sim::GoalieMode::kNone, 0.0, 2, 1, false);
  EXPECT_EQ(j.at("episodes"), 2);
  EXPECT_EQ(j.at("workers"), 1);
  EXPECT_EQ(j.at("wind_up_cache"), false);
  EXPECT_EQ(j.at("striker_cycles_replayed_per_episode"), 0.0);
  EXPECT_EQ(j.at("goalie_settle_cached_fraction"), 0.0);
  const double mean = j.at("mean_episode_sim_s");
  EXPECT_GT(mean, 1.0);
  // simulated s per wall s = (simulated s per episode) × (episodes per wall s)
  EXPECT_NEAR(j.at("sim_s_per_wall_s").get<double>(),
              mean * j.at("episodes_per_s").get<double>(), 1e-9 * j.at("sim_s_per_wall_s").get<double>());
  EXPECT_GT(j.at("peak_rss_mb").get<double>(), 1.0);
}

TEST(Bench, ScalingIsTheRatioOfTheTwoRates) {
  const nlohmann::json j = sim::BenchScaling(2);
  const double one = j.at("episodes_per_s_1"), two = j.at("episodes_per_s_2");
  EXPECT_GT(one, 0);
  EXPECT_DOUBLE_EQ(j.at("speedup_2").get<double>(), two / one);
  EXPECT_GE(j.at("peak_rss_mb").get<double>(), sim::PeakRssMb() - 1e-9);
}

TEST(Bench, EpisodeIsRecordedWithTheDivingGoalie) {
  const sim::BenchEpisode e = sim::RecordBenchEpisode();
  EXPECT_EQ(e.context->Options().goalie, sim::GoalieMode::kDiving);
  EXPECT_FALSE(e.outcome.striker_poses.empty());
  EXPECT_EQ(e.outcome.ball_path.size(), e.outcome.striker_poses.size());
  EXPECT_TRUE(e.outcome.touched);
}

}  // namespace
