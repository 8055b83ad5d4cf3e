// The cached wind-up (kick_episode.h) against the full simulation: it is used, and the kick
// statistics agree within a stated tolerance (5 % of mean kickRange, same falls and misses); single
// kicks may differ, since contact is knife-edge chaotic and the replay differs by rounding.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "sim/kick_context.h"
#include "sim/kick_stats.h"

namespace sim {
namespace {

std::vector<KickScenario> Scenarios(int n) {
  std::vector<KickScenario> s(n);
  for (int i = 0; i < n; ++i) s[i].seed = core::Rng::ForStream(11, i).NextU64();
  return s;
}

TEST(WindUpTest, CachedWindUpMatchesTheFullSimulationInStatistics) {
  KickContextOptions exact_opts, cached_opts;
  cached_opts.wind_up_cache = true;
  KickContext exact(exact_opts), cached(cached_opts);
  const auto a = RunKicks(exact, Scenarios(6), 2);
  const auto b = RunKicks(cached, Scenarios(6), 2);
  for (const auto& o : b) EXPECT_GT(o.wind_up_resume_cycle, 100);  // most of the wind-up replayed
  for (const auto& o : a) EXPECT_EQ(o.wind_up_resume_cycle, 0);
  const KickStats sa = SummarizeKicks(a), sb = SummarizeKicks(b);
  EXPECT_NEAR(sb.kick_range_m.mean, sa.kick_range_m.mean, 0.05 * sa.kick_range_m.mean);
  EXPECT_EQ(sb.falls, sa.falls);
  EXPECT_EQ(sb.misses, sa.misses);
  EXPECT_NEAR(sb.time_to_contact_s.mean, sa.time_to_contact_s.mean, 0.021);
}

TEST(WindUpTest, CachedEpisodesAreDeterministic) {
  KickContextOptions opts;
  opts.wind_up_cache = true;
  opts.goalie = GoalieMode::kDiving;
  KickContext ctx(opts);
  KickScenario s;
  s.ball = {12.0, 0.5};
  s.seed = 5;
  EXPECT_EQ(EncodeOutcome(ctx.Run(s)), EncodeOutcome(ctx.Run(s)));
}

}  // namespace
}  // namespace sim
