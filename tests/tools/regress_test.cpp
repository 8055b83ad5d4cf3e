// The golden tables in tests/data/golden/ (made by scripts/make_golden.sh) regressed under the current
// physics, a deliberate physics change caught as drift, and learned payloads identical for any --jobs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

const std::string kBin = KICKLAB_BINARY;
const std::string kGolden = std::string(KICKLAB_TEST_DATA) + "/golden";

int RunKicklab(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = kBin + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) text += buf;
  const int status = pclose(p);
  if (out) *out = text;
  return WEXITSTATUS(status);
}

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("kicklab_" + name + "_" +
                                                             std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(RegressTest, GoldenTablesHaveNotDrifted) {
  std::string out;
  EXPECT_EQ(RunKicklab("regress --json --jobs 2 " + kGolden + "/kick_stand.json " + kGolden + "/policy.json",
                &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(j["tables"].size(), 2u);
  for (const auto& t : j["tables"]) {
    EXPECT_FALSE(t["fingerprint_changed"].get<bool>()) << t["table"];
    for (const auto& item : t["items"]) {
      EXPECT_TRUE(item["within_tolerance"].get<bool>()) << item.dump();
      for (const char* k : {"name", "stored", "now", "delta"}) EXPECT_TRUE(item.contains(k));
    }
  }
}

TEST(RegressTest, DoubledBallDragIsReportedAsDrift) {
  std::string out;
  EXPECT_EQ(RunKicklab("regress --json --jobs 2 --ball-drag 0.02 " + kGolden + "/kick_stand.json", &out), 1);
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["tables"][0]["fingerprint_changed"].get<bool>());
  EXPECT_FALSE(j["tables"][0]["items"][0]["within_tolerance"].get<bool>());
  EXPECT_LT(j["tables"][0]["items"][0]["delta"].get<double>(), -0.5);  // kickRange shrinks
}

TEST(RegressTest, BadTableIsAnInputError) {
  const std::string dir = TempDir("badtable");
  std::ofstream(dir + "/cut.json") << "{\"format\": \"kicklab-table\", \"kind\": \"pha";
  EXPECT_EQ(RunKicklab("regress " + dir + "/cut.json"), 2);
  EXPECT_EQ(RunKicklab("regress " + dir + "/missing.json"), 2);
  std::filesystem::remove_all(dir);
}

nlohmann::json Payload(const std::string& path) {
  std::ifstream f(path);
  nlohmann::json j = nlohmann::json::parse(f);
  j["created_by"].erase("command_line");
  j["payload"]["q_table"].erase("file");  // named after the output file; the checksum stays
  return j;
}

// same seed and config: the same learned numbers whatever the number of worker processes
TEST(DeterminismTest, Phase2PolicyIsByteIdenticalForOneAndTwoWorkers) {
  const std::string dir = TempDir("jobs");
  const std::string common = "phase2 --stand " + kGolden + "/kick_stand.json --blocks 12,0 "
                             "--episodes 6 --batch 3 --goalie diving --eval-kicks 2 --quiet --seed 3 "
                             "--alpha visits --start-mouth-q 110.5";  // the Table III settings
  ASSERT_EQ(RunKicklab(common + " --jobs 1 --out " + dir + "/one.json"), 0);
  ASSERT_EQ(RunKicklab(common + " --jobs 2 --out " + dir + "/two.json"), 0);
  const auto one = Payload(dir + "/one.json"), two = Payload(dir + "/two.json");
  EXPECT_EQ(one["payload"], two["payload"]);  // holds the sidecar's checksum: the Q-table bytes
  EXPECT_EQ(one["physics_fingerprint"], two["physics_fingerprint"]);
  std::filesystem::remove_all(dir);
}

TEST(CliTest, UnknownOptionAndBadNumbersExitWithTwo) {
  EXPECT_EQ(RunKicklab("kick --no-such-flag"), 2);
  EXPECT_EQ(RunKicklab("kick --radius nan --trials 1"), 2);
  EXPECT_EQ(RunKicklab("simulate ball --vel 1,2"), 2);
  EXPECT_EQ(RunKicklab("inspect --urdf /nonexistent.urdf"), 2);
  const std::string dir = TempDir("badphase2");
  const std::string phase2 = "phase2 --stand " + kGolden + "/kick_stand.json --blocks 12,0 "
                             "--episodes 1 --quiet --out " + dir + "/p.json";
  EXPECT_EQ(RunKicklab(phase2 + " --alpha 2"), 2);
  EXPECT_EQ(RunKicklab(phase2 + " --alpha often"), 2);
  EXPECT_EQ(RunKicklab(phase2 + " --start-mouth-q nan"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/p.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
