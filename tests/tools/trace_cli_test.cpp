// issue 12's tools, run as a user would: `kicklab kick --placements` (exact placements, per-kick
// detail, same for any --jobs), `kick --trace` and `goalie --trace` in the server's format, and
// `trace compare`; bad input exits 2, names file, line, field and what was expected, and writes
// nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using kicklab_test::CliResult;
using kicklab_test::Slurp;

const std::string kRef = std::string(KICKLAB_TEST_DATA) + "/reference/";

class TraceCli : public kicklab_test::CliTest {
 protected:
  void Write(const std::string& name, const std::string& text) { std::ofstream(P(name)) << text; }
};

TEST_F(TraceCli, PlacementsGiveOneDetailPerKickForAnyJobs) {
  Write("p.csv", "dx_m,dy_m,dyaw_deg\n0.0,0.0,0.0\n0.009598,0.008586,1.2205\n");
  CliResult a = Kicklab("kick --placements " + P("p.csv") + " --json --jobs 1");
  ASSERT_EQ(a.status, 0) << a.err;
  CliResult b = Kicklab("kick --placements " + P("p.csv") + " --json --jobs 2");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j.at("trials"), 2);
  const auto& d = j.at("trials_detail");
  ASSERT_EQ(d.size(), 2u);
  for (const char* f : {"dx_m", "dy_m", "dyaw_deg", "kick_range_m", "kick_offset_m",
                        "max_ball_height_m", "launch_speed_m_s", "launch_elevation_deg",
                        "time_to_contact_s", "terminal"})
    EXPECT_TRUE(d[1].contains(f)) << f;
  EXPECT_EQ(d[1].at("dx_m"), 0.009598);
  EXPECT_EQ(d[1].at("dyaw_deg"), 1.2205);
  const double lo = j.at("kick_range_m").at("min"), hi = j.at("kick_range_m").at("max");
  for (const auto& k : d) {
    EXPECT_GE(k.at("kick_range_m").get<double>(), lo);
    EXPECT_LE(k.at("kick_range_m").get<double>(), hi);
  }
  EXPECT_GT(d[0].at("launch_speed_m_s").get<double>(), 3.0);
  EXPECT_NEAR(d[0].at("time_to_contact_s").get<double>(), 2.62, 0.041);
}

TEST_F(TraceCli, BadPlacementsExitTwoNamingFileLineField) {
  Write("p.csv", "dx_m,dy_m,dyaw_deg\n0.0,abc,0.0\n");
  CliResult r = Kicklab("kick --placements " + P("p.csv") + " --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(P("p.csv") + ":2: field 'dy_m' 'abc': expected a finite number"),
            std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  Write("q.csv", "dx,dy,dyaw\n0,0,0\n");
  r = Kicklab("kick --placements " + P("q.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected 'dx_m,dy_m,dyaw_deg'"), std::string::npos) << r.err;
  r = Kicklab("kick --placements " + P("p.csv") + " --trials 3");
  EXPECT_NE(r.status, 0);  // --placements replaces --trials
}

TEST_F(TraceCli, KickTraceIsInTheServersFormatAndComparesWithIt) {
  CliResult r = Kicklab("kick --no-noise --trials 1 --trace " + P("k.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = Slurp(P("k.csv"));
  EXPECT_NE(text.find("\nt_s,t_rel_s,body,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22,vx,vy,vz,"
                      "fullstate\n"),
            std::string::npos);
  EXPECT_NE(text.find(",-0.20,torso,"), std::string::npos);
  CliResult c = Kicklab("trace compare " + kRef + "simspark_trace_ut_kick_nominal.csv " + P("k.csv") +
                        " --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const auto j = nlohmann::json::parse(c.out);
  ASSERT_EQ(j.at("bodies").size(), 10u);
  EXPECT_TRUE(j.at("only_in_a").empty());
  EXPECT_TRUE(j.at("only_in_b").empty());
  // the same robot placed at the same spot: the feet start within a millimetre
  for (const auto& b : j.at("bodies")) {
    if (b.at("body") == "rfoot") {
      EXPECT_LT(b.at("t0_dp_m")[0].get<double>(), 0.001);
    }
  }
  EXPECT_FALSE(j.at("a").at("launch").is_null());
  EXPECT_FALSE(j.at("b").at("launch").is_null());
  // text output names every body
  CliResult t = Kicklab("trace compare " + P("k.csv") + " " + P("k.csv") + " --threshold 0.001");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("ltoe"), std::string::npos);
}

TEST_F(TraceCli, TraceNeedsOneKickAndWritesNothingOtherwise) {
  CliResult r = Kicklab("kick --trials 2 --trace " + P("k.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--trace: 2 kicks: expected one"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(P("k.csv")));
  r = Kicklab("kick --trials 1 --trace " + P("no/such/folder/k.csv"));
  EXPECT_EQ(r.status, 2);
}

TEST_F(TraceCli, DiveTraceHasEveryBodyOfTheServersDive) {
  CliResult r = Kicklab("goalie --dive left --trace " + P("d.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  CliResult c = Kicklab("trace compare " + kRef + "simspark_trace_dive_nominal.csv " + P("d.csv") +
                        " --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j.at("bodies").size(), 16u);
  EXPECT_TRUE(j.at("only_in_a").empty());
  for (const auto& b : j.at("bodies")) EXPECT_GE(b.at("cycles").get<int>(), 60) << b.at("body");
}

TEST_F(TraceCli, CompareRefusesABadTrace) {
  Write("bad.csv", "t_s,t_rel_s,body\n0,0,torso\n");
  CliResult r = Kicklab("trace compare " + P("bad.csv") + " " + kRef +
                        "simspark_trace_dive_nominal.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(P("bad.csv") + ":1: header"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
