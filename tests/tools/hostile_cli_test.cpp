// Issue 14, through the CLI as a user would meet it: every input that crashed, hung or passed
// silently now exits 2 with a message naming the flag or file, the field, the value and what was
// expected, quickly, and changes no output file. (Loader-level cases are in the library tests:
// urdf_hostile_test, skill_test SkillBounds, table_file_test, atomic_file_test.)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using kicklab_test::CliResult;
using kicklab_test::Slurp;
using nlohmann::json;

const std::string kGolden = std::string(KICKLAB_TEST_DATA) + "/golden";

class HostileCli : public kicklab_test::CliTest {
 protected:
  // kicklab ARGS must exit 2 within `seconds`, with every one of `expect` on stderr
  CliResult Refused(const std::string& args, const std::vector<std::string>& expect, double seconds = 10) {
    const auto t0 = std::chrono::steady_clock::now();
    CliResult r = Kicklab(args);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err << r.out;
    for (const std::string& e : expect) EXPECT_NE(r.err.find(e), std::string::npos) << args << ": '" << e << "' in: " << r.err;
    EXPECT_LT(s, seconds) << args;
    return r;
  }
  // the golden policy (JSON + sidecar) copied here, its JSON edited by `edit`
  std::string Policy(const std::function<void(json&)>& edit) {
    for (const auto& e : fs::directory_iterator(kGolden))
      if (e.path().extension() == ".qtab") fs::copy_file(e.path(), dir_ / e.path().filename(), fs::copy_options::overwrite_existing);
    json doc = json::parse(Slurp(kGolden + "/policy.json"));
    edit(doc);
    std::ofstream(P("policy.json")) << doc.dump(2);
    return P("policy.json");
  }
  std::string Stand(const std::function<void(json&)>& edit) {
    json doc = json::parse(Slurp(kGolden + "/kick_stand.json"));
    edit(doc);
    std::ofstream(P("stand.json")) << doc.dump(2);
    return P("stand.json");
  }
};

// finding 1: 150,000 levels of nesting overflowed the stack in every table reader
TEST_F(HostileCli, DeeplyNestedTableIsRefusedByEveryReader) {
  const std::string deep = std::string(150000, '[') + std::string(150000, ']');
  std::string text = Slurp(kGolden + "/policy.json");
  text.replace(text.find("\"episodes\": 8"), 13, "\"episodes\": " + deep);
  for (const auto& e : fs::directory_iterator(kGolden))
    if (e.path().extension() == ".qtab") fs::copy_file(e.path(), dir_ / e.path().filename());
  std::ofstream(P("policy.json")) << text;
  std::string stand = Slurp(kGolden + "/kick_stand.json");
  stand.replace(stand.find("\"falls\": 0"), 10, "\"falls\": " + deep);
  std::ofstream(P("stand.json")) << stand;
  const std::vector<std::string> msg = {"nested deeper than 64 levels"};
  Refused("evaluate --policy " + P("policy.json") + " --table3 --out " + P("r.json"), msg);
  Refused("regress " + P("policy.json"), msg);
  Refused("regress " + P("stand.json"), msg);
  Refused("phase2 --stand " + P("stand.json") + " --episodes 1 --out " + P("p.json"), msg);
  Refused("render policy --policy " + P("policy.json") + " --out " + P("x.png"), msg);
  EXPECT_FALSE(fs::exists(P("r.json")) || fs::exists(P("p.json")) || fs::exists(P("x.png")));
}

// finding 2: ODE's assertion aborted the process (asin(0/0) in the stand formula, a 1e308 launch)
TEST_F(HostileCli, DegenerateGeometryNeverReachesOde) {
  Refused("kick --radius 0 --offset 0 --trials 1 --jobs 1", {"--radius: 0: expected a number in [0.05, 1] m"});
  Refused("render kick --radius 0 --offset 0 --out " + P("k.png"), {"--radius: 0:"});
  Refused("simulate ball --vel 1e308,0,0", {"--vel: 1e+308,0,0: expected a speed of at most 50 m/s"});
  const std::string stand = Stand([](json& d) { d["payload"]["radius_m"] = 0.0; d["payload"]["offset_m"] = 0.0; });
  Refused("regress " + stand, {stand + ": field payload.radius_m: 0: expected a number in [0.05, 1] m"});
  Refused("phase2 --stand " + stand + " --episodes 1 --out " + P("p.json"), {"field payload.radius_m: 0:"});
  const std::string policy = Policy([](json& d) { d["payload"]["radius_m"] = 0.0; d["payload"]["offset_m"] = 0.0; });
  Refused("regress " + policy, {policy + ": field payload.radius_m: 0:"});
  Refused("evaluate --policy " + policy + " --table3 --out " + P("r.json"), {"field payload.radius_m: 0:"});
  EXPECT_FALSE(fs::exists(P("k.png")) || fs::exists(P("p.json")) || fs::exists(P("r.json")));
}

// finding 3: printf directives in a URDF reached urdfdom's logger (abort, SIGSEGV, stack words)
TEST_F(HostileCli, PrintfDirectivesInAUrdfAreRefused) {
  std::string urdf = Slurp(std::string(KICKLAB_SOURCE_DIR) + "/robot_models/nao_type4.urdf");
  const std::size_t at = urdf.find("rpy=\"");
  ASSERT_NE(at, std::string::npos);
  for (const std::string bad : {"0 0 %n", "%s%s%s%s", "%08x.%08x.%08x"}) {
    std::string text = urdf;
    text.replace(at, text.find('"', at + 5) - at + 1, "rpy=\"" + bad + "\"");
    std::ofstream(P("r.urdf")) << text;
    const CliResult r = Refused("inspect --urdf " + P("r.urdf"), {P("r.urdf") + ":", "<origin> attribute 'rpy' holds '%'"});
    EXPECT_EQ(r.out, "");
  }
}

// finding 5: a skill overflowed int and kicked nothing; a gain scale of 1e300 was taken
TEST_F(HostileCli, OverlongSkillAndHugeGainAreRefused) {
  std::string ut = Slurp(std::string(KICKLAB_SOURCE_DIR) + "/robot_models/skills/ut.skl");
  std::string pre = ut;
  const std::size_t f = pre.find("frame pre-stance ");
  ASSERT_NE(f, std::string::npos);
  const std::size_t num = f + 17, end = pre.find_first_of(" \n", num);
  pre.replace(num, end - num, "1000000");  // a 10^6-cycle pre-stance hung kick and phase1
  std::ofstream(P("long.skl")) << pre;
  Refused("kick --skill " + P("long.skl") + " --trials 1 --jobs 1", {P("long.skl") + ":", "expected at most 1500 cycles"});
  Refused("phase1 --skill " + P("long.skl") + " --iterations 1 --kicks 1 --final-kicks 1 --out " + P("s.json"),
          {"expected at most 1500 cycles"});
  std::string gain = ut;
  gain.replace(gain.find("scale llj3 12.80"), 16, "scale llj3 1e300");
  std::ofstream(P("gain.skl")) << gain;
  Refused("kick --skill " + P("gain.skl") + " --trials 1 --jobs 1", {"gain scale 1e300 for llj3 is too large; expected a factor in (0, 100]"});
  // messages: a folder given as --skill read as "empty skill file"
  Refused("kick --skill " + dir_.string() + "/ --trials 1 --jobs 1", {"not a regular file; expected a readable .skl file"});
  EXPECT_FALSE(fs::exists(P("s.json")));
}

// finding 7: kick geometry was only checked for being finite; simulate ball bounds
TEST_F(HostileCli, KickGeometryAndBallRollAreBounded) {
  for (const std::string flags : {"--radius -0.2", "--radius 1e308", "--offset 1e308", "--offset -0.6",
                                   "--ball 100,100", "--ball 1e308,0", "--angle 1e308"}) {
    const std::string flag = flags.substr(0, flags.find(' '));
    Refused("kick " + flags + " --trials 1 --jobs 1", {flag + ": ", "expected "});
  }
  Refused("simulate ball --vel 1,0,0 --max-s 1e308", {"--max-s: 1e+308: expected a number in (0, 600] s"});
  Refused("simulate ball --vel 1,0,0 --max-s -1", {"--max-s: -1: expected a number in (0, 600] s"});
  Refused("simulate ball --vel 1,0,0 --rest-speed -1", {"--rest-speed: -1: expected a number in (0, 1] m/s"});
  // hang: --rest-speed -1 --max-s 1e7 grew to 1 GB
  Refused("simulate ball --vel 1,0,0 --rest-speed -1 --max-s 1e7", {"--max-s"}, 2.0);
  Refused("simulate ball --pos 1e308,0 --vel 1,0,0", {"--pos: 1e+308,0: expected a ball on the field"});
  // a ball still rolling when --max-s runs out is not at rest
  const CliResult r = Kicklab("simulate ball --vel 3,0,0 --max-s 0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["outcome"], "time_limit") << r.out;
  const CliResult rest = Kicklab("simulate ball --vel 1,0,0");
  ASSERT_EQ(rest.status, 0) << rest.err;
  EXPECT_EQ(json::parse(rest.out)["outcome"], "rest") << rest.out;
}

// regress: bad input is exit 2, drift alone is exit 1
TEST_F(HostileCli, RegressTellsBadInputFromDrift) {
  const std::string block = Policy([](json& d) { d["payload"]["evaluated"][0]["block"] = 5000; });
  Refused("regress " + block, {"field payload.evaluated[0].block: expected an integer in [0, 1799], got 5000"});
  const std::string empty = Policy([](json& d) { d["payload"]["evaluated"] = json::array(); });
  Refused("regress " + empty, {"field payload.evaluated: expected at least one evaluated block"});
  const std::string rate = Policy([](json& d) { d["payload"]["evaluated"][0]["success_rate"] = 1e308; });
  Refused("regress " + rate, {"field payload.evaluated[0].success_rate: expected a percentage in [0, 100]"});
  const std::string radius = Policy([](json& d) { d["payload"]["radius_m"] = 1e308; });
  Refused("regress " + radius, {"field payload.radius_m: 1e+308: expected a number in [0.05, 1] m"});
  const std::string trials = Stand([](json& d) { d["payload"]["at_optimum"]["trials"] = -3; });
  Refused("regress " + trials, {"field payload.at_optimum.trials: expected an integer in [1, 100000], got -3"});
  Refused("regress --tolerance nan " + kGolden + "/kick_stand.json", {"--tolerance: nan: expected a relative tolerance"});
}

// finding 6: --resume with another --episodes or --seed than the checkpoint; finding 8: the
// checkpoint reader was lax (3.7 read as 3, -1.9 as -1, a word beyond 2^64 was UB)
TEST_F(HostileCli, ResumeRefusesAnotherRunAndReadsTheCheckpointStrictly) {
  const std::string base = "phase2 --stand " + kGolden + "/kick_stand.json --blocks 12,0 --batch 2 --goalie standing "
                           "--eval-kicks 1 --jobs 1 --quiet --checkpoint-every 2 --out " + P("p.json");
  const CliResult first = Kicklab(base + " --episodes 2 --seed 5");
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string checkpoint = P("p.json.checkpoint.json");
  ASSERT_TRUE(fs::exists(checkpoint));
  const std::string policy_before = Slurp(P("p.json"));
  Refused(base + " --episodes 4 --seed 5 --resume", {checkpoint, "episodes: checkpoint 2, this run 4"});
  Refused(base + " --episodes 2 --seed 6 --resume",
          {checkpoint, "field created_by.seed: the checkpoint was made with seed 5, this run has --seed 6"});
  Refused(base + " --episodes 2 --seed 5 --confirm -1", {"--confirm: Value -1 not in range 0 to 100000"});
  Refused(base + " --episodes 2 --seed 5 --confirm 1 --confirm-top 0", {"--confirm-top: Value 0 not in range 1 to 362"});
  Refused(base + " --episodes 2 --seed 5 --confirm 1 --confirm-within nan", {"--confirm-within: expected metres in [0, 100], got nan"});
  EXPECT_EQ(Slurp(P("p.json")), policy_before);

  const json good = json::parse(Slurp(checkpoint));
  auto resume_with = [&](const std::function<void(json&)>& edit, const std::vector<std::string>& expect) {
    json doc = good;
    edit(doc);
    std::ofstream(checkpoint) << doc.dump(2);
    Refused(base + " --episodes 2 --seed 5 --resume", expect);
    EXPECT_EQ(Slurp(P("p.json")), policy_before);
  };
  resume_with([](json& d) { d["payload"]["seed"] = 3.7; }, {"field payload.seed: expected a non-negative integer, got number 3.7"});
  resume_with([](json& d) { d["payload"]["slots"][0]["pending_action"] = -1.9; },
              {"field payload.slots[0].pending_action: expected an integer, got number -1.9"});
  resume_with([](json& d) { d["payload"]["slots"][0]["rng"][0] = 18446744073709551616.0; },
              {"field payload.slots[0].rng[0]: expected an integer in [0, 2^64 - 1]"});
  resume_with([](json& d) { d["payload"]["slots"][0]["extra"] = 1; }, {"field payload.slots[0].extra: unknown field"});
}

// files: a failed phase1 overwrote the trace first; /proc and /sys passed the writability check
TEST_F(HostileCli, OutputsThatCannotBeWrittenAreRefusedBeforeTheRun) {
  fs::create_directory(P("x.json"));
  std::ofstream(P("x_trace.csv")) << "old trace\n";
  Refused("phase1 --iterations 1 --kicks 1 --final-kicks 1 --jobs 1 --quiet --out " + P("x.json"),
          {"--out: '" + P("x.json") + "': is a folder or a device"});
  EXPECT_EQ(Slurp(P("x_trace.csv")), "old trace\n");
  fs::create_directory(P("y_trace.csv"));
  Refused("phase1 --iterations 1 --kicks 1 --final-kicks 1 --jobs 1 --quiet --out " + P("y.json"),
          {"--out (its trace): '" + P("y_trace.csv") + "': is a folder or a device"});
  EXPECT_FALSE(fs::exists(P("y.json")));
  for (const std::string out : {"/proc/kicklab_stand.json", "/sys/kicklab_stand.json"})
    Refused("phase1 --iterations 1 --kicks 1 --final-kicks 1 --jobs 1 --quiet --out " + out,
            {"--out: '" + out + "': cannot create a file in"}, 2.0);
  Refused("phase2 --stand " + kGolden + "/kick_stand.json --episodes 1 --out /proc/p.json", {"--out: '/proc/p.json'"}, 2.0);
}

}  // namespace
