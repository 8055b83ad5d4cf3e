#include "sim/kick_episode.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/kick_context.h"
#include "sim/kick_stats.h"

namespace sim {
namespace {

// one context for the whole file: building it loads the model and the skill
KickContext& Context() {
  static KickContext context{KickContextOptions{}};
  return context;
}

KickScenario Scenario(std::uint64_t seed, double angle = 0.0) {
  KickScenario sc;  // the paper's stand (0.202, 0.053) with the base code's placement noise
  sc.seed = seed;
  sc.kick_angle_rad = angle;
  return sc;
}

TEST(KickEpisodeTest, SameSeedGivesIdenticalOutcomeBytes) {
  const KickScenario sc = Scenario(11, 0.3);
  const std::string first = EncodeOutcome(Context().Run(sc));
  Context().Run(Scenario(12, -0.5));  // another episode in between must not matter
  EXPECT_EQ(EncodeOutcome(Context().Run(sc)), first);
  KickContext fresh{KickContextOptions{}};
  EXPECT_EQ(EncodeOutcome(fresh.Run(sc)), first);
  // a different seed draws a different placement
  EXPECT_NE(EncodeOutcome(Context().Run(Scenario(13, 0.3))), first);
}

TEST(KickEpisodeTest, OutcomeBytesRoundTrip) {
  const KickOutcome o = Context().Run(Scenario(21));
  const std::string bytes = EncodeOutcome(o);
  const KickOutcome d = DecodeOutcome(bytes);
  EXPECT_EQ(EncodeOutcome(d), bytes);
  EXPECT_EQ(d.terminal, o.terminal);
  EXPECT_EQ(d.kick_range_m, o.kick_range_m);
  EXPECT_EQ(d.time_to_contact_s, o.time_to_contact_s);
  EXPECT_EQ(d.cycles, o.cycles);
  EXPECT_THROW(DecodeOutcome(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
}

TEST(KickEpisodeTest, RunKicksGivesTheSameBytesForOneOrTwoJobs) {
  const std::vector<KickScenario> scenarios = {Scenario(31, 0.0), Scenario(32, 0.4),
                                               Scenario(33, -0.8), Scenario(34, 2.5)};
  const auto serial = RunKicks(Context(), scenarios, 1);
  const auto forked = RunKicks(Context(), scenarios, 2);
  ASSERT_EQ(serial.size(), 4u);
  ASSERT_EQ(forked.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(EncodeOutcome(forked[i]), EncodeOutcome(serial[i])) << i;
}

// freeze_striker_after_kick disables the striker once the skill is over and the ball is clear.
// Measured (seeds 41-43): outcomes are bit-identical with and without it. That is expected, since
// ODE steps each island on its own and the rolling ball's island no longer holds the striker, so the
// test holds the shortcut to bit-identity (the brief allowed 1 cm).
TEST(KickEpisodeTest, FreezeShortcutLeavesOutcomesBitIdentical) {
  for (std::uint64_t seed : {41u, 42u, 43u}) {
    KickScenario on = Scenario(seed), off = Scenario(seed);
    on.freeze_striker_after_kick = true;
    off.freeze_striker_after_kick = false;
    const KickOutcome a = Context().Run(on);
    EXPECT_FALSE(Context().GetWorld().RobotEnabled(0)) << "seed " << seed << ": never frozen";
    const KickOutcome b = Context().Run(off);
    EXPECT_TRUE(Context().GetWorld().RobotEnabled(0)) << seed;
    const double d = (a.ball_final - b.ball_final).norm();
    std::printf("[ measured ] seed %d freeze on/off: range %.4f / %.4f m, |final ball diff| %.3g m, "
                "terminal %s / %s, cycles %lld / %lld\n",
                static_cast<int>(seed), a.kick_range_m, b.kick_range_m, d,
                KickTerminalName(a.terminal), KickTerminalName(b.terminal),
                static_cast<long long>(a.cycles), static_cast<long long>(b.cycles));
    EXPECT_EQ(EncodeOutcome(a), EncodeOutcome(b)) << "seed " << seed;
    EXPECT_LT(d, 0.01) << seed;  // the looser bound, reported if bit-identity ever breaks
  }
}

// the UT kick at the paper's stand, against the real server's figures (ut-base-kick.md):
// kickRange 5.87 ± 0.36 m over 10 runs, 0 falls, first contact 2.62 s after the first kick frame
TEST(KickEpisodeTest, UtKickAtThePapersStandMatchesTheServer) {
  std::vector<KickScenario> scenarios;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) scenarios.push_back(Scenario(seed));
  const std::vector<KickOutcome> outcomes = RunKicks(Context(), scenarios, 2);
  const KickStats stats = SummarizeKicks(outcomes);
  for (const KickOutcome& o : outcomes) {
    std::printf("[ measured ] ut kick: range %.3f offset %+.3f contact %.2f s height %.3f %s%s\n",
                o.kick_range_m, o.kick_offset_m, o.time_to_contact_s, o.max_ball_height_m,
                KickTerminalName(o.terminal), o.fell ? " FELL" : "");
    EXPECT_TRUE(o.touched);
    EXPECT_NE(o.terminal, KickTerminal::kInvalid);
  }
  std::printf("[ measured ] ut kick: range %.3f ± %.3f m (%.3f..%.3f), offset %+.3f ± %.3f, "
              "fitness %.1f, falls %d, contact %.3f s\n",
              stats.kick_range_m.mean, stats.kick_range_m.sd, stats.kick_range_m.min,
              stats.kick_range_m.max, stats.kick_offset_m.mean, stats.kick_offset_m.sd,
              stats.fitness.mean, stats.falls, stats.time_to_contact_s.mean);
  EXPECT_EQ(stats.trials, 6);
  EXPECT_EQ(stats.falls, 0);
  EXPECT_EQ(stats.misses, 0);
  EXPECT_NEAR(stats.kick_range_m.mean, 5.87, 0.587);
  EXPECT_NEAR(stats.time_to_contact_s.mean, 2.62, 0.04);
}

}  // namespace
}  // namespace sim
