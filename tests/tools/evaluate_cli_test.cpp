// `kicklab evaluate --table3`, run as a user would, on the golden policy: the report's JSON contract
// (the fields outside checks read), report.md beside it, the optional best-fixed-angle ceiling, the
// same payload for any --jobs, and bad input that exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;

const std::string kPolicy = std::string(KICKLAB_TEST_DATA) + "/golden/policy.json";
// one Table III point, one test kick per parameter set and a handful of chains: seconds, not minutes
const std::string kSmall = "evaluate --table3 --policy " + kPolicy +
                           " --points 12,0 --set-kicks 1 --test-kicks 4 --max-kicks 2 --seed 5 --quiet";

using kicklab_test::CliResult;
using kicklab_test::Slurp;

class EvaluateCli : public kicklab_test::CliTest {
 protected:
  nlohmann::json Payload(const std::string& name) {
    return nlohmann::json::parse(Slurp(P(name))).at("payload");
  }
};

TEST_F(EvaluateCli, ReportHoldsTheTable3ContractAndItsMarkdown) {
  CliResult r = Kicklab(kSmall + " --jobs 2 --out " + P("report.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("fingerprint"), std::string::npos) << r.err;  // the physics it was learned in
  const auto payload = Payload("report.json");
  EXPECT_EQ(payload.at("goalie"), "standing");  // the policy's goalie by default
  ASSERT_EQ(payload.at("points").size(), 1u);
  const auto& e = payload.at("points")[0];
  EXPECT_EQ(e.at("x").get<double>(), 12.0);
  EXPECT_EQ(e.at("y").get<double>(), 0.0);
  EXPECT_EQ(e.at("kicks").get<int>(), 4);
  const int sets = e.at("successful_parameter_sets").get<int>();
  EXPECT_GE(sets, 0);
  EXPECT_LE(sets, 361);
  for (const char* k : {"learned_success_rate", "handcoded_success_rate"}) {
    const double rate = e.at(k).get<double>();
    EXPECT_GE(rate, 0) << k;
    EXPECT_LE(rate, 100) << k;
    EXPECT_DOUBLE_EQ(rate / 25, std::round(rate / 25)) << k;  // a share of 4 chains
    const auto ci = e.at(std::string(k) + "_ci95").get<std::vector<double>>();  // Wilson 95 %
    ASSERT_EQ(ci.size(), 2u) << k;
    EXPECT_LE(ci[0], rate) << k;
    EXPECT_GE(ci[1], rate) << k;
    EXPECT_LT(ci[1] - ci[0], 100) << k;
  }
  EXPECT_FALSE(e.contains("best_angle_success_rate"));  // off unless asked for
  const std::string md = Slurp(P("report.md"));
  EXPECT_NE(md.find("| X | Y | sets (paper) | sets (kicklab) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 12.0 | 0.0 | 69 |"), std::string::npos) << md;  // the paper's 69 sets
  EXPECT_EQ(md.find("best fixed angle"), std::string::npos);
  // against another goalie than the one it learned with: evaluated, with a note saying so
  r = Kicklab(kSmall + " --goalie diving --out " + P("diving.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("physics fingerprint"), std::string::npos) << r.err;
  EXPECT_EQ(Payload("diving.json").at("goalie"), "diving");
}

TEST_F(EvaluateCli, AngleBoundReportsTheBestFixedAngleAndIsTheSameForAnyJobs) {
  const std::string args = kSmall + " --angle-bound 2 --bound-stride 8";
  CliResult r = Kicklab(args + " --jobs 2 --out " + P("two.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = Kicklab(args + " --jobs 1 --out " + P("one.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto two = Payload("two.json");
  EXPECT_EQ(two, Payload("one.json"));

  const auto& e = two.at("points")[0];
  // from the block centre (12.25, 0.33), 2.75 m out: rays meeting the goal line within 2.05 m of
  // its centre lie between atan(-2.38/2.75) and atan(1.72/2.75), 4 degrees apart
  const int candidates = e.at("best_angle_candidates").get<int>();
  EXPECT_GE(candidates, 17);
  EXPECT_LE(candidates, 19);
  EXPECT_EQ(e.at("best_angle_kicks_total").get<int>(), 2 * candidates + 2);  // + 2 fresh kicks
  const double angle = e.at("best_angle_rad").get<double>();
  EXPECT_GE(angle, std::atan(-2.38 / 2.75) - 0.01);
  EXPECT_LE(angle, std::atan(1.72 / 2.75) + 0.01);
  // against the standing goalie from 2.75 m some angle scores at least once in two kicks
  const double rate = e.at("best_angle_success_rate").get<double>();
  EXPECT_TRUE(rate == 50 || rate == 100) << rate;
  const double fresh = e.at("best_angle_fresh_success_rate").get<double>();
  EXPECT_TRUE(fresh == 0 || fresh == 50 || fresh == 100) << fresh;
  EXPECT_NE(Slurp(P("two.md")).find("best fixed angle % (kicklab) | fresh % (kicklab) |"),
            std::string::npos);
}

TEST_F(EvaluateCli, BadInputExitsTwoAndWritesNothing) {
  const std::string out = " --out " + P("bad.json");
  EXPECT_EQ(Kicklab(kSmall + " --angle-bound -1" + out).status, 2);
  EXPECT_EQ(Kicklab(kSmall + " --angle-bound 2 --bound-stride 0" + out).status, 2);
  EXPECT_EQ(Kicklab(kSmall + " --goalie keeper" + out).status, 2);
  CliResult r = Kicklab("evaluate --table3 --policy " + kPolicy + " --points 5,5 --quiet" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--points"), std::string::npos) << r.err;
  r = Kicklab("evaluate --policy " + kPolicy + " --quiet" + out);  // no protocol
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--table3"), std::string::npos) << r.err;

  const std::string text = Slurp(kPolicy);
  std::ofstream(P("truncated.json")) << text.substr(0, text.size() / 2);
  r = Kicklab("evaluate --table3 --policy " + P("truncated.json") + " --quiet" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("truncated.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(P("bad.json")));
  EXPECT_FALSE(fs::exists(P("bad.md")));
}

}  // namespace
