// Issue 14, crash safety under kill: phase 2 SIGKILLed at pseudo-random moments (so also during
// checkpoint and final writes), then resumed until it finishes, must write the uninterrupted run's
// payload and Q-table byte for byte, and leave no temporary file behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using kicklab_test::Slurp;
using nlohmann::json;

const std::string kGolden = std::string(KICKLAB_TEST_DATA) + "/golden";

class KillResume : public kicklab_test::CliTest {
 protected:
  std::vector<std::string> Args(const std::string& out, bool resume) const {
    std::vector<std::string> a = {KICKLAB_BINARY, "phase2", "--stand", kGolden + "/kick_stand.json",
                                  "--blocks", "12,0", "--episodes", "8", "--batch", "2",
                                  "--goalie", "standing", "--eval-kicks", "2", "--seed", "11",
                                  "--jobs", "2", "--quiet", "--checkpoint-every", "2", "--out", out};
    if (resume) a.push_back("--resume");
    return a;
  }
  // runs kicklab; with kill_after_ms >= 0 sends SIGKILL then. Returns the wait status.
  int Run(const std::vector<std::string>& args, int kill_after_ms) {
    const pid_t pid = fork();
    if (pid == 0) {
      freopen("/dev/null", "w", stdout);
      freopen("/dev/null", "w", stderr);
      std::vector<char*> argv;
      for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    if (kill_after_ms >= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms));
      kill(pid, SIGKILL);  // its workers see their socket close and exit
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
  }
  // what must be identical: the payload (command lines differ by --resume) and the sidecar bytes
  static std::pair<json, std::string> Result(const std::string& json_path) {
    json doc = json::parse(Slurp(json_path));
    const std::string sidecar = doc["payload"]["q_table"]["file"].get<std::string>();
    doc["payload"]["q_table"].erase("file");  // named after the JSON
    return {doc["payload"], Slurp(fs::path(json_path).parent_path() / sidecar)};
  }
};

TEST_F(KillResume, KilledAndResumedRunMatchesTheUninterruptedOne) {
  const std::string straight = P("straight.json");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(Run(Args(straight, false), -1), 0);
  const int run_ms = static_cast<int>(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  const auto expected = Result(straight);

  std::mt19937 rng(14);  // fixed: the test is repeatable, the kill moments spread over the run
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // kill moments are drawn from the timing run's length; when the machine runs faster than it
    // did then and the run ends before the kill, draw again from half the window, in a new file
    int window_ms = run_ms;
    int kills = 0;
    std::string out;
    for (int retry = 0; retry < 6 && kills == 0; ++retry, window_ms /= 2) {
      out = P("killed" + std::to_string(trial) + "_" + std::to_string(retry) + ".json");
      for (int attempt = 0; attempt < 20; ++attempt) {
        const bool resume = fs::exists(out + ".checkpoint.json");
        const int at = std::uniform_int_distribution<int>(window_ms / 10, window_ms * 9 / 10)(rng);
        const int status = Run(Args(out, resume), kills < 2 ? at : -1);
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
        ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
        ++kills;
      }
    }
    EXPECT_GT(kills, 0) << "never killed: every run ended before its kill";
    ASSERT_TRUE(fs::exists(out));
    const auto got = Result(out);
    EXPECT_EQ(got.first, expected.first);
    EXPECT_TRUE(got.second == expected.second) << "Q-table sidecar differs";
  }
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace
