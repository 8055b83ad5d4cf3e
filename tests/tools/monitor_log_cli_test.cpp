// `kicklab kick|goalie|evaluate` with a monitor log, run as a user would: the log has the server's
// kinds of line (tests/monitor/monitor_log_reader.h), bad flags exit 2 naming flag, value and
// expectation, and leave no file behind.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "monitor/monitor_log.h"
#include "tests/monitor/monitor_log_reader.h"
#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using kicklab_test::CliResult;

class MonitorLogCli : public kicklab_test::CliTest {
 protected:
  std::vector<monitor_test::Line> Log(const std::string& name) {
    return monitor_test::ParseLog(monitor::ReadMonitorLog(P(name)));
  }
  // nothing but the test's own files in the folder: no log, no temporary file
  void ExpectNoFiles() {
    for (const auto& e : fs::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << e.path();
  }
};

int Nodes(const monitor_test::Line& l) { return monitor_test::CountNodes(l.nodes); }

TEST_F(MonitorLogCli, KickWithDivingGoalieWritesTheServersKindsOfLine) {
  // the command, with two trials instead of ten
  CliResult r = Kicklab("kick --ball 12,0 --goalie diving --trials 2 --jobs 1 --log " + P("kick.log.gz"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = Log("kick.log.gz");
  ASSERT_GT(lines.size(), 20u);
  // the first line: a full state with the field predicates, both teams, PlayOn, 171 nodes (the
  // server's count for two type-4 robots)
  ASSERT_TRUE(lines[0].full);
  EXPECT_EQ(lines[0].Predicate("FieldLength"), std::vector<std::string>{"30"});
  EXPECT_EQ(lines[0].Predicate("play_modes").size(), 21u);
  EXPECT_EQ(lines[0].Predicate("team_left"), std::vector<std::string>{"kicklab"});
  EXPECT_EQ(lines[0].Predicate("team_right"), std::vector<std::string>{"goalie"});
  EXPECT_EQ(lines[0].Predicate("play_mode"), std::vector<std::string>{"3"});
  int full = 0;
  for (const auto& l : lines) {
    EXPECT_EQ(Nodes(l), 171);
    full += l.full ? 1 : 0;
    if (!l.full) {
      EXPECT_TRUE(l.Predicate("FieldLength").empty());
      EXPECT_EQ(l.predicates[0].items[0].atom, "time");
    }
  }
  EXPECT_GE(full, 2);  // each trial opens with one
}

TEST_F(MonitorLogCli, KickLogsTheFirstNTrialsAtTheChosenStep) {
  CliResult r = Kicklab("kick --trials 3 --jobs 1 --log-trials 1 --log-step 0.2 --log " + P("k.log"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = Log("k.log");
  int full = 0;
  for (const auto& l : lines) full += l.full ? 1 : 0;
  EXPECT_EQ(full, static_cast<int>((lines.size() - 1) / 16 + 1));  // one trial: every 3.2 s
  EXPECT_EQ(Nodes(lines[0]), 116);  // no goalie: the server's count for one robot
  const double t1 = std::stod(lines[1].Predicate("time")[0]);
  const double t0 = std::stod(lines[0].Predicate("time")[0]);
  EXPECT_NEAR(t1 - t0, 0.2, 1e-5);
}

TEST_F(MonitorLogCli, GoalieDiveLog) {
  CliResult r = Kicklab("goalie --dive left --json --log " + P("dive.log"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = Log("dive.log");
  ASSERT_GT(lines.size(), 80u);  // the pre-stance and 1.6 s of dive, every cycle
  EXPECT_EQ(Nodes(lines[0]), 116);
  EXPECT_EQ(lines[0].Predicate("team_left"), std::vector<std::string>{"goalie"});
  EXPECT_TRUE(lines[0].Predicate("team_right").empty());
}

TEST_F(MonitorLogCli, EvaluateLogsLearnedChains) {
  const std::string policy = std::string(KICKLAB_TEST_DATA) + "/golden/policy.json";
  const std::string run = "evaluate --table3 --policy " + policy +
                          " --points 12,0 --set-kicks 1 --test-kicks 2 --max-kicks 2 --seed 5 --quiet"
                          " --jobs 1 --out ";
  CliResult r = Kicklab(run + P("report.json") + " --log-chains " + P("chains.log.gz") +
                        " --log-chains-per-point 2 --log-step 0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  // logging changes nothing in the evaluation
  CliResult plain = Kicklab(run + P("plain.json"));
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(kicklab_test::Slurp(P("report.json"))).at("payload"),
            nlohmann::json::parse(kicklab_test::Slurp(P("plain.json"))).at("payload"));
  const auto lines = Log("chains.log.gz");
  ASSERT_GT(lines.size(), 10u);
  int full = 0;
  for (const auto& l : lines) full += l.full ? 1 : 0;
  EXPECT_GE(full, 2);  // two chains, each kick opens with a full state
}

TEST_F(MonitorLogCli, BadLogFlagsExit2AndWriteNothing) {
  struct Case {
    std::string args, expect;
  };
  const std::string missing = P("no_such_folder") + "/kick.log";
  for (const Case& c : {Case{"kick --trials 1 --log " + P("a.log") + " --log-step 0.03", "'0.03'"},
                        Case{"kick --trials 1 --log " + P("a.log") + " --log-step 0", "'0'"},
                        Case{"kick --trials 1 --log " + missing, missing},
                        Case{"goalie --dive left --log " + P("a.log") + " --log-step -0.02", "'-0.02'"},
                        Case{"goalie --dive left --log " + missing, missing},
                        Case{"goalie --dive left --log " + dir_.string(), dir_.string()}}) {
    CliResult r = Kicklab(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    const bool step = c.expect != missing && c.expect != dir_.string();
    EXPECT_NE(r.err.find(step ? "--log-step" : "--log"), std::string::npos) << r.err;
    const std::string expectation = step ? "multiple of the 0.02 s cycle"
                                    : c.expect == missing ? "writable folder" : "not a folder";
    EXPECT_NE(r.err.find(expectation), std::string::npos) << r.err;
    ExpectNoFiles();
  }
}

}  // namespace
