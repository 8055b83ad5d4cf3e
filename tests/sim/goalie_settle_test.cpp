// The goalie's settle replayed from a cache (GoalieSettleCache, kick_episode.h) against simulating it
// in every episode. The cached goalie sleeps in a pose that differs from the simulated one only by
// rounding, and nothing touches either before the ball is kicked, so the ball's flight, what the
// goalie sees and whether and when it dives are the same bits; only a ball that then meets the
// goalie's body may go its own way (contact is knife-edge chaotic), so those agree in statistics.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/rng.h"
#include "sim/kick_context.h"

namespace sim {
namespace {

// Table III-like ball points against the diving goalie, several kick angles each
std::vector<KickScenario> Scenarios() {
  const Eigen::Vector2d balls[] = {{12.0, 0.0}, {11.0, 1.5}, {12.5, -1.0}, {9.0, 2.0}};
  std::vector<KickScenario> s;
  for (int i = 0; i < 24; ++i) {
    KickScenario k;
    k.ball = balls[i % 4];
    k.kick_angle_rad = 0.05 * (i % 7 - 3) - 0.1 * k.ball.y() / 3;
    k.seed = core::Rng::ForStream(23, i).NextU64();
    s.push_back(k);
  }
  return s;
}

KickContextOptions Options(bool settle_cache) {
  KickContextOptions o;
  o.goalie = GoalieMode::kDiving;
  o.wind_up_cache = true;
  o.goalie_settle_cache = settle_cache;
  return o;
}

TEST(GoalieSettleTest, CachedSettleGivesTheSameKicksAndDivesAndAgreesInStatistics) {
  KickContext full(Options(false)), cached(Options(true));
  EXPECT_FALSE(full.Setup().goalie_settle);
  ASSERT_TRUE(cached.Setup().goalie_settle);
  EXPECT_GT(cached.Setup().goalie_settle->settle_cycles, 20);
  const auto scenarios = Scenarios();
  const auto a = RunKicks(full, scenarios, 2);
  const auto b = RunKicks(cached, scenarios, 2);
  int same = 0, touched_a = 0, touched_b = 0, goals_a = 0, goals_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_FALSE(a[i].goalie_settle_cached);
    EXPECT_TRUE(b[i].goalie_settle_cached) << i;
    // the same kick, seen the same way: identical until the ball reaches the goalie
    EXPECT_EQ(b[i].touched, a[i].touched) << i;
    EXPECT_EQ(b[i].time_to_contact_s, a[i].time_to_contact_s) << i;
    EXPECT_EQ(b[i].fell, a[i].fell) << i;
    EXPECT_EQ(b[i].goalie_dived, a[i].goalie_dived) << i;
    if (!a[i].goalie_touched && !b[i].goalie_touched) {
      EXPECT_EQ(b[i].ball_final, a[i].ball_final) << i;
      EXPECT_EQ(b[i].terminal, a[i].terminal) << i;
      EXPECT_EQ(b[i].cycles, a[i].cycles) << i;
    }
    same += b[i].ball_final == a[i].ball_final && b[i].terminal == a[i].terminal;
    touched_a += a[i].goalie_touched;
    touched_b += b[i].goalie_touched;
    goals_a += a[i].terminal == KickTerminal::kGoal;
    goals_b += b[i].terminal == KickTerminal::kGoal;
  }
  std::printf("[ measured ] settle cache: %d of %zu outcomes bit-identical; goalie touches %d / %d, "
              "goals %d / %d (full / cached)\n",
              same, a.size(), touched_a, touched_b, goals_a, goals_b);
  EXPECT_NEAR(touched_b, touched_a, 2);
  EXPECT_NEAR(goals_b, goals_a, 2);
}

TEST(GoalieSettleTest, NotUsedWhenSomethingCouldReachTheSettlingGoalie) {
  KickContext ctx(Options(true));
  const GoalieSettleCache& g = *ctx.Setup().goalie_settle;
  const FieldSpec& f = ctx.GetWorld().Field();
  const double r = ctx.GetWorld().Ball().radius_m;
  const Eigen::Vector2d goalie(f.HalfLength() - 0.5, 0.0);
  EXPECT_GT(g.reach_m, 0.1);
  EXPECT_LT(g.reach_m, 0.45);  // it must fit between the goal line and its placement
  EXPECT_TRUE(g.Fits(goalie, {12, 0}, {11.8, -0.05}, g.settle_cycles, f, r));
  EXPECT_FALSE(g.Fits(goalie, {12, 0}, {11.8, -0.05}, g.settle_cycles - 1, f, r));  // kicked early
  EXPECT_FALSE(g.Fits(goalie, goalie + Eigen::Vector2d(-0.3, 0), {11.8, 0}, 500, f, r));  // ball
  EXPECT_FALSE(g.Fits(goalie, {12, 0}, goalie + Eigen::Vector2d(-0.5, 0), 500, f, r));  // striker
  EXPECT_FALSE(g.Fits({f.HalfLength() - 0.1, 0.0}, {12, 0}, {11.8, 0}, 500, f, r));  // goal
  // the full simulation when the wind-up is not replayed, and when recording
  KickContextOptions no_wind_up = Options(true);
  no_wind_up.wind_up_cache = false;
  KickContext exact(no_wind_up);
  EXPECT_FALSE(exact.Setup().goalie_settle);
  KickScenario s;
  s.ball = {12.0, 0.0};
  s.record = true;
  EXPECT_FALSE(ctx.Run(s).goalie_settle_cached);
}

}  // namespace
}  // namespace sim
