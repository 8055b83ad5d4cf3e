#include "learning/protocols/table3.h"

#include <gtest/gtest.h>

#include "learning/kick_actions.h"
#include "learning/protocols/policy_file.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

// one point, few kicks: the struct, its payload and its Markdown agree, and the chains shown are
// the protocol's
TEST(Table3Test, OnePointOfTheGoldenPolicy) {
  const Policy policy = ReadPolicy(testing::Golden("policy.json"));
  KickMdp mdp(testing::CachedContext(sim::GoalieMode::kStanding), policy.stand);
  Table3Options o;
  o.points = SelectTable3Points("12,0", mdp.Grid(), "points");
  o.set_kicks = 1;
  o.test_kicks = 2;
  o.max_kicks = 2;
  o.jobs = 2;
  o.chains_to_show = 1;
  int shown = 0;
  o.show_chain = [&](double x, double y, const AimFn& aim, int max_kicks,
                     const std::function<std::uint64_t(int)>& seed_of_kick) {
    ++shown;
    EXPECT_EQ(mdp.Grid().BlockOf(x, y), mdp.Grid().BlockOf(12, 0));
    EXPECT_EQ(max_kicks, 2);
    EXPECT_TRUE(std::isfinite(aim(x, y)));
    EXPECT_NE(seed_of_kick(0), seed_of_kick(1));
  };
  const Table3Report r = RunTable3(mdp, policy.table, learning::KickActions(policy.aim), o);
  EXPECT_EQ(shown, 1);
  EXPECT_EQ(r.goalie, "standing");
  ASSERT_EQ(r.entries.size(), 1u);
  const Table3Entry& e = r.entries[0];
  EXPECT_EQ(e.block, mdp.Grid().BlockOf(12, 0));
  EXPECT_EQ(e.parameter_set_kicks_total, learning::kNumActions);  // one round of every angle
  EXPECT_GE(e.successful_parameter_sets, 0);
  EXPECT_LE(e.successful_parameter_sets, learning::kNumActions);
  EXPECT_GE(e.learned_kicks_total, 2);
  EXPECT_LE(e.learned_kicks_total, 4);
  EXPECT_LE(e.learned_interval.low, e.learned_success_rate / 100);
  EXPECT_GE(e.learned_interval.high, e.learned_success_rate / 100);
  EXPECT_LT(e.learned_interval.high - e.learned_interval.low, 1.0);
  for (double rate : {e.learned_success_rate, e.handcoded_success_rate})
    EXPECT_TRUE(rate == 0 || rate == 50 || rate == 100) << rate;

  const nlohmann::json payload = Table3Payload(r);
  EXPECT_EQ(payload["goalie"], "standing");
  EXPECT_EQ(payload["points"][0]["successful_parameter_sets"], e.successful_parameter_sets);
  EXPECT_EQ(payload["points"][0]["paper"]["success_rate"], 84.06);
  EXPECT_FALSE(payload["points"][0].contains("best_angle_success_rate"));
  const std::string md = Table3Markdown(r, "kicklab evaluate --table3");
  EXPECT_EQ(md.rfind("# Table III in kicklab (goalie: standing)\n\nMade by `kicklab evaluate --table3`.", 0), 0u);
  EXPECT_NE(md.find("| 12.0 | 0.0 | 69 | "), std::string::npos) << md;

  // the same seeds give the same struct for another job count
  o.jobs = 1;
  o.show_chain = nullptr;
  const Table3Report again = RunTable3(mdp, policy.table, learning::KickActions(policy.aim), o);
  EXPECT_EQ(Table3Payload(again), payload);
}

}  // namespace
}  // namespace protocols
