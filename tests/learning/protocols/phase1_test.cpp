#include "learning/protocols/phase1.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/seed_streams.h"
#include "learning/protocols/stand.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(std::ifstream(path)); }

// scripts/make_golden.sh's phase 1, as a library call: the same table and trace
TEST(Phase1Test, ReproducesTheGoldenTable) {
  sim::KickContext ctx{sim::KickContextOptions{}};
  Phase1Options o;
  o.iterations = 2;
  o.kicks = 2;
  o.final_kicks = 4;
  o.seed = 7;
  o.jobs = 2;
  const Phase1Result r = RunPhase1(ctx, o);
  EXPECT_EQ(r.search.evaluations, 3);
  EXPECT_EQ(r.at_optimum.trials, 4);
  const std::string out = testing::TempDir("phase1") + "/kick_stand.json";
  const nlohmann::json golden = ReadJson(testing::Golden("kick_stand.json"));
  WritePhase1(out, o, r, ctx, golden["created_by"]["command_line"]);
  const nlohmann::json now = ReadJson(out);
  EXPECT_EQ(now["payload"], golden["payload"]);
  EXPECT_EQ(now["created_by"], golden["created_by"]);
  EXPECT_EQ(now["physics_fingerprint"], golden["physics_fingerprint"]);
  std::ifstream a(Phase1TracePath(out)), b(testing::Golden("kick_stand_trace.csv"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
            std::string(std::istreambuf_iterator<char>(b), {}));
  const Stand stand = ReadStand(out);
  EXPECT_EQ(stand.radius_m, r.search.best.x());
  EXPECT_EQ(stand.offset_m, r.search.best.y());
}

TEST(Phase1Test, SameKicksForAnyJobCount) {
  sim::KickContext& ctx = testing::CachedContext();
  Phase1Options o;
  o.iterations = 1;
  o.kicks = 2;
  o.final_kicks = 2;
  o.jobs = 1;
  const Phase1Result one = RunPhase1(ctx, o);
  o.jobs = 2;
  const Phase1Result two = RunPhase1(ctx, o);
  EXPECT_EQ(one.search.best, two.search.best);
  EXPECT_EQ(one.at_optimum.fitness.mean, two.at_optimum.fitness.mean);
}

TEST(Phase1Test, BadAnnealingSettingsFailBeforeAnyKick) {
  Phase1Options o;
  o.initial_temperature = -1;
  EXPECT_THROW(RunPhase1(testing::CachedContext(), o), core::InputError);
}

TEST(Phase1Test, KicksUseTheirStreams) {
  const auto a = Phase1Kicks(0.2, 0.06, 3, 7, core::kPhase1Final);
  const auto b = Phase1Kicks(0.2, 0.06, 3, 7, core::kPhase1Search);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].radius_m, 0.2);
  EXPECT_EQ(a[2].offset_m, 0.06);
  EXPECT_NE(a[0].seed, b[0].seed);
  EXPECT_NE(a[0].seed, a[1].seed);
  EXPECT_EQ(Phase1TracePath("dir/x.json"), "dir/x_trace.csv");
}

}  // namespace
}  // namespace protocols
