// The dive as `kicklab goalie` runs it: the trace cut from a whole-trial recording is the trace
// recorded from the server's window, and the JSON keeps the contract's order and null.
#include "sim/dive_run.h"

#include <gtest/gtest.h>

namespace {

TEST(DiveRun, TraceCutFromTheWholeTrialIsTheServersWindow) {
  sim::DiveTrialOptions window;
  window.trace_cycles_before = sim::kDiveTraceCyclesBefore;
  sim::DiveTrialOptions whole;
  whole.trace_cycles_before = sim::DiveTrialOptions::kFromPlacement;
  const sim::DiveRun a = sim::RunDefaultDive(window);
  const sim::DiveRun b = sim::RunDefaultDive(whole);
  ASSERT_GT(b.result.trace.size(), a.result.trace.size());
  const sim::Trace ta = sim::DiveTrace(a, sim::kDiveTraceCyclesBefore);
  const sim::Trace tb = sim::DiveTrace(b, sim::kDiveTraceCyclesBefore);
  ASSERT_FALSE(ta.rows.empty());
  EXPECT_NEAR(ta.rows.front().t_rel_s, -sim::kDiveTraceCyclesBefore * a.world->Physics().step_s,
              1e-9);
  EXPECT_EQ(sim::TraceCsv(ta), sim::TraceCsv(tb));
  EXPECT_EQ(a.result.reach_m, b.result.reach_m);
  EXPECT_GT(a.result.torso_below_s, 0);
}

TEST(DiveRun, JsonInTheContractsOrderWithNullForNever) {
  sim::DiveTrialResult r;
  r.reach_m = {0.25, 0.5};
  EXPECT_EQ(sim::DiveJson(r).dump(), R"({"torso_below_0_25_s":null,"reach_m":[0.25,0.5]})");
  r.torso_below_s = 0.42;
  EXPECT_EQ(sim::DiveJson(r).dump(), R"({"torso_below_0_25_s":0.42,"reach_m":[0.25,0.5]})");
}

}  // namespace
