#include "learning/protocols/field_eval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "learning/baseline.h"
#include "learning/kick_actions.h"
#include "learning/protocols/table_header.h"
#include "learning/table_file.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

TEST(FieldEvalTest, HandCodedChainWalksToTheGoalThenKicksBesideTheGoalie) {
  sim::KickContext& ctx = testing::CachedContext(sim::GoalieMode::kStanding);
  const AimFn chain = HandCodedChainAim(ctx, 5.0);
  // far: straight at the goal centre
  EXPECT_DOUBLE_EQ(chain(0.0, 3.0), std::atan2(-3.0, 15.0));
  EXPECT_DOUBLE_EQ(chain(9.9, 0.0), 0.0);
  // within 5 m of (15, 0): the paper's gap kick (the standing goalie at y = 0)
  EXPECT_DOUBLE_EQ(chain(12.0, 2.0), GapKickAim(ctx)(12.0, 2.0));
  EXPECT_DOUBLE_EQ(chain(12.0, 2.0), learning::HandCodedKick(12.0, 2.0, 0.0).angle);
  EXPECT_DOUBLE_EQ(chain(15.0, 0.5), 0.0);  // on the goal line: straight
}

TEST(FieldEvalTest, RegionBlocksAreTheCentresInside) {
  const learning::FieldGrid grid(15, 10);  // 2 m blocks
  EXPECT_EQ(RegionBlocks(grid, {-15, 15, -10, 10}).size(), 150u);
  EXPECT_EQ(RegionBlocks(grid, {10, 15, -2, 2}).size(), 3u * 2);
  EXPECT_THROW(RegionBlocks(grid, {10, 9, -2, 2}), core::InputError);
  EXPECT_THROW(RegionBlocks(grid, {10, 15, -2, NAN}), core::InputError);
  EXPECT_THROW(RegionBlocks(grid, {14.5, 15, 9.5, 10}), core::InputError);
}

TEST(FieldEvalTest, RatesCompareKicksOnlyWhereBothChainsScored) {
  FieldBlockResult a;
  a.starts = 4, a.learned_goals = 3, a.handcoded_goals = 1;
  a.learned_kicks_scored = 12, a.handcoded_kicks_scored = 2;
  a.both_scored = 1, a.learned_kicks_both = 3, a.handcoded_kicks_both = 2;
  FieldBlockResult b;
  b.starts = 4, b.learned_goals = 2, b.handcoded_goals = 2;
  b.learned_kicks_scored = 4, b.handcoded_kicks_scored = 6;
  b.both_scored = 2, b.learned_kicks_both = 4, b.handcoded_kicks_both = 6;
  const FieldRates r = RatesOf({a, b});
  EXPECT_EQ(r.starts, 8);
  EXPECT_DOUBLE_EQ(r.learned_goal_rate, 62.5);
  EXPECT_DOUBLE_EQ(r.learned_mean_kicks, 16.0 / 5);
  EXPECT_DOUBLE_EQ(r.handcoded_mean_kicks, 8.0 / 3);
  EXPECT_EQ(r.both_scored, 3);
  EXPECT_DOUBLE_EQ(r.learned_mean_kicks_both_scored, 7.0 / 3);
  EXPECT_DOUBLE_EQ(r.handcoded_mean_kicks_both_scored, 8.0 / 3);
  EXPECT_TRUE(std::isnan(RatesOf({FieldBlockResult{}}).learned_mean_kicks_both_scored));
}

// a table that plays the gap kick everywhere is the hand-coded chain whose shot range covers the
// field: the same kicks from the same starts and seeds, so the same goals and kicks in every block
TEST(FieldEvalTest, AGapKickTableEverywhereIsTheHandCodedChain) {
  sim::KickContext& ctx = testing::CachedContext();
  KickMdp mdp(ctx, Stand{}, learning::FieldGrid(15, 10));
  learning::QTable table(mdp.Grid().NumStates(), learning::kNumActions + 1, 0.0);
  for (int b = 0; b < mdp.Grid().NumBlocks(); ++b) {
    table.SetValue(b, learning::kGapAction, 1.0);
    table.AddVisit(b, learning::kGapAction);
  }
  FieldEvalOptions o;
  o.region = {11, 13, -1, 1};
  o.starts_per_block = 3;
  o.max_kicks = 2;
  o.shot_range_m = 30;  // from anywhere in the region
  o.seed = 5;
  o.jobs = 2;
  const FieldReport r = RunFieldEval(mdp, table, ActionsFor(learning::AimFrame::kGoal, true, ctx), o);
  ASSERT_EQ(r.blocks.size(), 2u);
  for (const FieldBlockResult& b : r.blocks) {
    EXPECT_TRUE(b.gap_kick);
    EXPECT_EQ(b.learned_goals, b.handcoded_goals);
    EXPECT_EQ(b.learned_kicks_scored, b.handcoded_kicks_scored);
    EXPECT_EQ(b.angle_rad, GapKickAim(ctx)(b.x, b.y));
  }
  EXPECT_EQ(FieldEvalPayload(r).at("blocks")[0].at("learned_gap_kick"), true);
}

TEST(FieldEvalTest, SmallRunIsConsistentDeterministicAndReadsBack) {
  sim::KickContext& ctx = testing::CachedContext();
  KickMdp mdp(ctx, Stand{}, learning::FieldGrid(15, 10));
  learning::QTable table(mdp.Grid().NumStates(), learning::kNumActions, 0.0);
  FieldEvalOptions o;
  o.region = {11, 13, -1, 1};  // two blocks: centres (12, -1), (12, 1)
  o.starts_per_block = 2;
  o.max_kicks = 2;
  o.chains_to_draw = 1;
  o.seed = 3;
  o.jobs = 1;
  const FieldReport one = RunFieldEval(mdp, table, learning::KickActions(learning::AimFrame::kField), o);
  ASSERT_EQ(one.blocks.size(), 2u);
  for (const FieldBlockResult& b : one.blocks) {
    EXPECT_EQ(b.starts, 2);
    EXPECT_LE(b.learned_goals, 2);
    EXPECT_GE(b.learned_kicks_scored, b.learned_goals);
    EXPECT_LE(b.both_scored, std::min(b.learned_goals, b.handcoded_goals));
    EXPECT_GE(b.learned_kicks_both, b.both_scored);
    EXPECT_FALSE(b.visited);
    EXPECT_EQ(b.angle_rad, 0.0);  // never visited: straight
  }
  ASSERT_EQ(one.drawn.size(), 1u);
  EXPECT_EQ(one.drawn[0].path.size(), static_cast<std::size_t>(one.drawn[0].kicks) + 1);
  const FieldRates all = RatesOf(one.blocks);
  EXPECT_EQ(all.starts, 4);
  o.jobs = 2;
  const nlohmann::json payload = FieldEvalPayload(one);
  EXPECT_EQ(FieldEvalPayload(RunFieldEval(mdp, table, learning::KickActions(learning::AimFrame::kField), o)), payload);
  EXPECT_EQ(payload.at("summary").at("starts"), 4);
  const nlohmann::json& summary = payload.at("summary");
  for (const char* k : {"learned_goal_rate", "handcoded_goal_rate"}) {
    const auto ci = summary.at(std::string(k) + "_ci95").get<std::vector<double>>();  // Wilson 95 %
    ASSERT_EQ(ci.size(), 2u) << k;
    EXPECT_LE(ci[0], summary.at(k).get<double>()) << k;
    EXPECT_GE(ci[1], summary.at(k).get<double>()) << k;
  }

  const std::string path = testing::TempDir("field_eval") + "/report.json";
  const nlohmann::json config = FieldEvalConfig(ContextConfig(ctx.Options()), "p.json", "0", one);
  learning::WriteTable(path, MakeHeader(learning::TableKind::kReport, o.seed, config, ctx, "test"), payload);
  const FieldReport back = ReadFieldReport(path);
  EXPECT_EQ(back.grid.Columns(), 15);
  EXPECT_EQ(back.options.max_kicks, 2);
  EXPECT_EQ(FieldEvalPayload(back).at("blocks"), payload.at("blocks"));
  EXPECT_EQ(back.drawn.size(), 1u);
}

}  // namespace
}  // namespace protocols
