// kicklab's own kick, robot_models/skills/fast.skl: its timing read from the skill data, and a few
// kicks at its stand (design and 100-kick measurements: robot_models/skills/README.md, "fast").
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "sim/kick_context.h"
#include "sim/scenarios.h"
#include "sim/skill.h"

namespace sim {
namespace {

constexpr double kCycleS = 0.02;
// the stand the README's measurements were taken at
constexpr double kRadiusM = 0.192;
constexpr double kOffsetM = 0.060;

TEST(FastKickTest, StrikeStartsSoonAfterTheStartFrame) {
  const Skill skill = ResolveSkill("fast", *DefaultRobotModel());
  EXPECT_EQ(skill.name, "fast");
  EXPECT_EQ(skill.kicking_foot, Side::kLeft);
  // the prefix is ut's: 2 idle cycles and the 50-cycle pre-stance, not counted in the timing
  ASSERT_EQ(skill.first_kick_frame, 2);
  EXPECT_TRUE(skill.frames[0].zero_velocity);
  EXPECT_EQ(skill.StartCycle(), 52);

  const int strike = skill.FindFrame("strike");
  ASSERT_GT(strike, skill.first_kick_frame);
  const double to_strike_s = (skill.FrameStartCycle(strike) - skill.StartCycle()) * kCycleS;
  std::printf("[ measured ] start frame to strike frame: %.2f s\n", to_strike_s);
  // contact comes ~7 cycles into the strike, so this leaves the 1.0 s budget some room
  EXPECT_LE(to_strike_s, 0.7);
  // the strike runs hip, knee and ankle pitch of the kicking leg at high gain, toward full swing
  for (const char* name : {"llj3", "llj4", "llj5"}) {
    const int j = skill.FindJoint(name);
    ASSERT_GE(j, 0) << name;
    EXPECT_GE(skill.frames[strike].scales[j], 5.0) << name;
  }
  EXPECT_NEAR(skill.frames[strike].targets_rad[skill.FindJoint("llj3")],
              skill.upper_rad[skill.FindJoint("llj3")], 1e-12);
  // the wind-up before it folds the knee back
  const int wind_up = skill.FindFrame("wind-up");
  ASSERT_EQ(wind_up, strike - 1);
  EXPECT_LT(skill.frames[wind_up].targets_rad[skill.FindJoint("llj4")], -1.9);  // < -109 deg
  // a right-foot kick is its mirror: every mirrored target must fit the partner joint's limits
  EXPECT_EQ(Mirror(skill).kicking_foot, Side::kRight);
}

TEST(FastKickTest, ThreeKicksAtItsStandAreFastFarAndStanding) {
  KickContextOptions options;
  options.skill = "fast";
  KickContext context(options);
  const int total_cycles = context.Setup().skill->TotalCycles();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    KickScenario sc;  // with the base code's placement noise
    sc.radius_m = kRadiusM;
    sc.offset_m = kOffsetM;
    sc.seed = seed;
    // keep the striker live to the end and run on well after the skill: a late fall must count
    sc.freeze_striker_after_kick = false;
    sc.rest_window_s = 3.5;
    const KickOutcome o = context.Run(sc);
    std::printf("[ measured ] seed %d: range %.3f m, offset %.3f m, contact %.2f s, fell %d, "
                "%lld cycles\n",
                static_cast<int>(seed), o.kick_range_m, o.kick_offset_m, o.time_to_contact_s,
                static_cast<int>(o.fell), static_cast<long long>(o.cycles));
    EXPECT_TRUE(o.touched) << seed;
    EXPECT_GT(o.time_to_contact_s, 0.0) << seed;  // not touched during the prefix
    EXPECT_LE(o.time_to_contact_s, 1.0) << seed;
    EXPECT_FALSE(o.fell) << seed;
    EXPECT_GE(o.kick_range_m, 4.5) << seed;
    EXPECT_EQ(o.terminal, KickTerminal::kRest) << seed;
    // watched for at least 3 s after the last frame
    EXPECT_GE(o.cycles, total_cycles + static_cast<int>(3.0 / kCycleS)) << seed;
  }
}

}  // namespace
}  // namespace sim
