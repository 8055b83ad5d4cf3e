// Issue 16's contracts, run as a user would: phase2 --grid / --blocks half / --start-order, the
// policy recording its grid, evaluate --field's report (payload.blocks[] and payload.summary with
// the fields outside checks read), the same report for any --jobs, render field, and bad input
// that exits 2 naming the flag or field and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using kicklab_test::CliResult;
using kicklab_test::Slurp;

const std::string kStand = std::string(KICKLAB_TEST_DATA) + "/golden/kick_stand.json";

class FieldCli : public kicklab_test::CliTest {
 protected:
  nlohmann::json Json(const std::string& name) { return nlohmann::json::parse(Slurp(P(name))); }
  // a small policy on a coarse grid: two start blocks, a few episodes
  void TrainSmall(const std::string& out, const std::string& extra = "") {
    const CliResult r = Kicklab("phase2 --stand " + kStand + " --grid 15x10 --blocks '12,0;9,3' "
                                "--episodes 12 --batch 4 --eval-kicks 2 --goalie diving --seed 3 "
                                "--jobs 2 --quiet " + extra + " --out " + P(out));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string kField = " --field --region 8,15,-3,3 --starts-per-block 2 --max-kicks 3 --seed 4 --quiet";
};

TEST_F(FieldCli, PolicyRecordsItsGridAndEvaluateFieldReadsIt) {
  TrainSmall("p.json");
  const auto policy = Json("p.json");
  EXPECT_EQ(policy.at("created_by").at("config").at("grid"), nlohmann::json({15, 10}));
  const CliResult r = Kicklab("evaluate --policy " + P("p.json") + kField + " --jobs 1 --out " + P("f.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = Json("f.json");
  EXPECT_EQ(report.at("kind"), "report");
  const auto& payload = report.at("payload");
  EXPECT_EQ(payload.at("protocol"), "field");
  EXPECT_EQ(payload.at("grid"), nlohmann::json({15, 10}));
  // 2 m x 2 m blocks: centres x in {8, 10, 12, 14}, y in {-3, -1, 1, 3} within the region
  ASSERT_EQ(payload.at("blocks").size(), 16u);
  int starts = 0;
  for (const auto& b : payload.at("blocks")) {
    for (const char* k : {"x", "y", "starts", "learned_goal_rate", "handcoded_goal_rate",
                          "learned_mean_kicks", "handcoded_mean_kicks"})
      EXPECT_TRUE(b.contains(k)) << k;
    EXPECT_GE(b.at("x").get<double>(), 8.0);
    EXPECT_LE(b.at("y").get<double>(), 3.0);
    EXPECT_EQ(b.at("starts"), 2);
    for (const char* k : {"learned_goal_rate", "handcoded_goal_rate"}) {
      const double rate = b.at(k).get<double>();
      EXPECT_TRUE(rate == 0 || rate == 50 || rate == 100) << k << " " << rate;  // a share of 2 chains
    }
    for (const char* k : {"learned_mean_kicks", "handcoded_mean_kicks"}) {
      const std::string goals = std::string(k).substr(0, std::string(k).find('_')) + "_goals";
      if (b.at(goals) == 0) EXPECT_TRUE(b.at(k).is_null()) << k;  // no chain scored: no mean
      else EXPECT_GE(b.at(k).get<double>(), 1.0) << k;
    }
    starts += b.at("starts").get<int>();
  }
  const auto& s = payload.at("summary");
  EXPECT_EQ(s.at("starts"), starts);
  EXPECT_EQ(s.at("blocks"), 16);
  for (const char* k : {"learned_goal_rate", "handcoded_goal_rate", "learned_mean_kicks",
                        "handcoded_mean_kicks", "blocks_not_worse", "blocks_better"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_LE(s.at("blocks_better").get<int>(), s.at("blocks_not_worse").get<int>());
  // learned chains from the region's far column, kept as ball paths
  ASSERT_FALSE(payload.at("chains").empty());
  EXPECT_EQ(payload.at("chains")[0].at("path").size(), payload.at("chains")[0].at("kicks").get<std::size_t>() + 1);
  EXPECT_NE(Slurp(P("f.md")).find("| goal rate % |"), std::string::npos);

  // the same report, byte for byte but for the command line, with two workers
  ASSERT_EQ(Kicklab("evaluate --policy " + P("p.json") + kField + " --jobs 2 --out " + P("f2.json")).status, 0);
  EXPECT_EQ(Json("f2.json").at("payload"), payload);

  // the map
  const CliResult m = Kicklab("render field --report " + P("f.json") + " --width 640 --height 240 --out " + P("map.png"));
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(fs::file_size(P("map.png")), 1000u);
}

TEST_F(FieldCli, OutwardHalfTrainingIsDeterministicForAnyJobs) {
  for (const std::string aim : {"field", "goal"}) {
    const std::string args = "phase2 --stand " + kStand +
                             " --grid 6x4 --blocks half --start-order outward --episodes 8 --batch 4"
                             " --eval-kicks 1 --goalie none --seed 9 --quiet --aim " + aim + " --out ";
    ASSERT_EQ(Kicklab(args + P("a.json") + " --jobs 1").status, 0);
    ASSERT_EQ(Kicklab(args + P("b.json") + " --jobs 2").status, 0);
    const auto a = Json("a.json"), b = Json("b.json");
    EXPECT_EQ(a.at("payload").at("greedy"), b.at("payload").at("greedy")) << aim;
    EXPECT_EQ(a.at("payload").at("q_table").at("checksum"),
              b.at("payload").at("q_table").at("checksum")) << aim;
    // the attacking half of a 6 x 4 grid: 3 columns x 4 rows
    EXPECT_EQ(a.at("payload").at("start_blocks").size(), 12u);
    EXPECT_EQ(a.at("created_by").at("config").at("start_order"), "outward");
  }
}

TEST_F(FieldCli, AGoalFramePolicyIsReadInItsFrameByEvaluateAndRender) {
  TrainSmall("g.json", "--aim goal");
  const auto policy = Json("g.json");
  EXPECT_EQ(policy.at("created_by").at("config").at("aim"), "goal");
  ASSERT_EQ(Kicklab("evaluate --policy " + P("g.json") + kField + " --out " + P("f.json")).status, 0);
  // the map's angle of a block is the policy's greedy direction from the block centre
  const auto report = Json("f.json");
  int matched = 0;
  for (const auto& g : policy.at("payload").at("greedy"))
    for (const auto& b : report.at("payload").at("blocks"))
      if (b.at("x") == g.at("x") && b.at("y") == g.at("y")) {
        EXPECT_EQ(b.at("learned_angle_rad"), g.at("angle_rad"));
        ++matched;
      }
  EXPECT_GT(matched, 0);
  const CliResult r = Kicklab("render policy --policy " + P("g.json") + " --width 320 --height 240 --out " + P("g.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(P("g.png")), 1000u);
}

TEST_F(FieldCli, ResumeRefusesAnotherGrid) {
  TrainSmall("p.json", "--checkpoint-every 4");
  const CliResult r = Kicklab("phase2 --stand " + kStand + " --grid 30x10 --blocks '12,0;9,3' "
                              "--episodes 12 --batch 4 --eval-kicks 2 --goalie diving --seed 3 --quiet "
                              "--resume --out " + P("p.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("grid: checkpoint [15,10], this run [30,10]"), std::string::npos) << r.err;
}

TEST_F(FieldCli, BadInputExitsTwoNamingTheFlagAndWritesNothing) {
  TrainSmall("p.json");
  const std::string policy = " --policy " + P("p.json");
  const struct {
    std::string args, expected;
  } cases[] = {
      {"phase2 --stand " + kStand + " --grid 60 --out " + P("x.json"), "--grid: '60': expected COLSxROWS"},
      {"phase2 --stand " + kStand + " --grid 0x30 --out " + P("x.json"), "--grid: '0x30'"},
      {"phase2 --stand " + kStand + " --grid 241x30 --out " + P("x.json"), "[1, 240] x [1, 160]"},
      {"phase2 --stand " + kStand + " --start-order inward --out " + P("x.json"), "--start-order: expected random or outward"},
      {"phase2 --stand " + kStand + " --blocks halves --out " + P("x.json"), "blocks: "},
      {"phase2 --stand " + kStand + " --aim ball --out " + P("x.json"), "--aim: expected 'field' or 'goal', got 'ball'"},
      {"evaluate" + policy + " --out " + P("x.json"), "expected one of --table3 and --field"},
      {"evaluate" + policy + " --table3 --field --out " + P("x.json"), "expected one of --table3 and --field"},
      {"evaluate" + policy + " --field --points 12,0 --out " + P("x.json"), "--points: an option of --table3"},
      {"evaluate" + policy + " --table3 --region 0,15,-10,10 --out " + P("x.json"), "--region: an option of --field"},
      {"evaluate" + policy + " --field --region 0,15,-10 --out " + P("x.json"), "--region"},
      {"evaluate" + policy + " --field --region 15,0,-10,10 --out " + P("x.json"), "region: expected X0 <= X1"},
      {"evaluate" + policy + " --field --region 0,nan,-10,10 --out " + P("x.json"), "region"},
      {"evaluate" + policy + " --field --region 14.9,15,9.9,10 --out " + P("x.json"), "region: no block centre"},
      {"evaluate" + policy + " --field --shot-range -1 --out " + P("x.json"), "shot range"},
      {"render field --report " + P("p.json") + " --out " + P("x.png"), "field kind"},
  };
  for (const auto& c : cases) {
    const CliResult r = Kicklab(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(P("x.json")) || fs::exists(P("x.png"))) << c.args;
  }
}

}  // namespace
