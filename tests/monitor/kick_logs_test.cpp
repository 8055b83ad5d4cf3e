// monitor/kick_logs.h called as the tools call it: the kicks run again with recording and the dive
// are written to a file that parses with the test reader (monitor_log_reader.h), one line per
// logged cycle, each episode opening with a full state.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "monitor/kick_logs.h"
#include "sim/dive_run.h"
#include "sim/kick_context.h"
#include "tests/monitor/monitor_log_reader.h"

namespace {

namespace fs = std::filesystem;

class KickLogs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kicklab_kick_logs_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// the lines a recorded episode of n cycles gives at `stride`: every stride-th cycle and the last
std::size_t LinesOf(std::size_t n, int stride) {
  return (n - 1) / stride + 1 + ((n - 1) % stride != 0 ? 1 : 0);
}

std::vector<int> FullLines(const std::vector<monitor_test::Line>& lines) {
  std::vector<int> full;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].full) full.push_back(static_cast<int>(i));
  return full;
}

TEST_F(KickLogs, LogKicksWritesEveryKickAtTheStride) {
  sim::KickContextOptions o;
  o.skill = "ut";
  sim::KickContext ctx(o);
  std::vector<sim::KickScenario> scenarios(2);
  scenarios[1].ball = {3, 1};
  scenarios[1].seed = 2;
  // the same kicks recorded here, for their lengths
  std::vector<std::size_t> cycles;
  for (sim::KickScenario s : scenarios) {
    s.record = true;
    cycles.push_back(ctx.Run(s).ball_path.size());
  }
  const int stride = 10;
  monitor::LogKicks(ctx, scenarios, P("kicks.log.gz"), stride);
  const auto lines = monitor_test::ParseLog(monitor::ReadMonitorLog(P("kicks.log.gz")));
  const std::size_t first = LinesOf(cycles[0], stride);
  ASSERT_EQ(lines.size(), first + LinesOf(cycles[1], stride));
  EXPECT_EQ(FullLines(lines).front(), 0);
  EXPECT_TRUE(lines[first].full);  // the second kick places the robot anew
  EXPECT_EQ(lines[0].Predicate("team_left"), std::vector<std::string>{"kicklab"});
  EXPECT_TRUE(lines[0].Predicate("team_right").empty());  // no goalie
  EXPECT_EQ(monitor_test::CountNodes(lines[0].nodes), 116);  // the server's count for one robot
}

TEST_F(KickLogs, AKickLogWithAGoalieHasBothTeams) {
  sim::KickContextOptions o;
  o.skill = "ut";
  o.goalie = sim::GoalieMode::kStanding;
  sim::KickContext ctx(o);
  monitor::KickLog log(ctx, 5);
  const sim::KickOutcome out = log.Run(sim::KickScenario{});
  EXPECT_FALSE(out.ball_path.empty());  // Run records the kick it returns
  log.Write(P("one.log"));
  const auto lines = monitor_test::ParseLog(monitor::ReadMonitorLog(P("one.log")));
  EXPECT_EQ(lines.size(), LinesOf(out.ball_path.size(), 5));
  EXPECT_EQ(lines[0].Predicate("team_right"), std::vector<std::string>{"goalie"});
  EXPECT_EQ(monitor_test::CountNodes(lines[0].nodes), 171);  // two robots
}

TEST_F(KickLogs, LogDiveWritesTheRecordedDive) {
  // as `kicklab goalie --log` runs it: the whole trial, from the placement
  sim::DiveTrialOptions opts;
  opts.trace_cycles_before = sim::DiveTrialOptions::kFromPlacement;
  const sim::DiveRun run = sim::RunDefaultDive(opts);
  monitor::LogDive(*run.world, run.result, P("dive.log"), 2);
  const auto lines = monitor_test::ParseLog(monitor::ReadMonitorLog(P("dive.log")));
  ASSERT_EQ(lines.size(), LinesOf(run.result.trace.size(), 2));
  EXPECT_EQ(FullLines(lines).front(), 0);
  EXPECT_EQ(lines[0].Predicate("team_left"), std::vector<std::string>{"goalie"});
  EXPECT_TRUE(lines[0].Predicate("team_right").empty());
}

}  // namespace
