#include "core/work_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace core {
namespace {

namespace fs = std::filesystem;

// a unit's result: depends only on the unit index; sizes vary, one is larger than a pipe buffer
std::string UnitBytes(int unit) {
  if (unit == 0) return "";
  const std::size_t size = unit == 3 ? 300000 : static_cast<std::size_t>(unit) * 7;
  std::string s(size, '\0');
  for (std::size_t i = 0; i < size; ++i) s[i] = static_cast<char>((unit * 131 + i * 17) & 0xff);
  return s;
}

// no child processes left unreaped
bool NoChildrenLeft() {
  int status = 0;
  return waitpid(-1, &status, WNOHANG) == -1 && errno == ECHILD;
}

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "work_pool_test_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& Path() const { return path_; }

 private:
  fs::path path_;
};

// a file's lines, one per recorded attempt
int CountLines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

void AppendLine(const fs::path& file, const std::string& line) {
  std::ofstream(file, std::ios::app) << line << "\n";
}

TEST(WorkPoolTest, ResultsInUnitOrderForAnyJobCount) {
  const int n = 23;
  std::vector<std::vector<std::string>> runs;
  for (int jobs : {1, 2, 4}) {
    PoolOptions opts;
    opts.jobs = jobs;
    runs.push_back(RunUnits(n, UnitBytes, opts));
  }
  ASSERT_EQ(runs[0].size(), static_cast<std::size_t>(n));
  for (int u = 0; u < n; ++u) EXPECT_EQ(runs[0][u], UnitBytes(u)) << "unit " << u;
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[0], runs[2]);
  EXPECT_TRUE(NoChildrenLeft());
}

TEST(WorkPoolTest, ZeroUnitsAndDefaultJobs) {
  EXPECT_TRUE(RunUnits(0, UnitBytes, {}).empty());
  const std::vector<std::string> r = RunUnits(5, UnitBytes, {});  // jobs 0: all online cores
  ASSERT_EQ(r.size(), 5u);
  for (int u = 0; u < 5; ++u) EXPECT_EQ(r[u], UnitBytes(u));
  EXPECT_GE(OnlineCores(), 1);
}

TEST(WorkPoolTest, WorkersAreSeparateProcessesAndJobsOneIsNot) {
  auto pid_of_unit = [](int) { return std::to_string(getpid()); };
  const std::string me = std::to_string(getpid());
  PoolOptions opts;
  opts.jobs = 2;
  for (const std::string& pid : RunUnits(6, pid_of_unit, opts)) EXPECT_NE(pid, me);
  opts.jobs = 1;
  for (const std::string& pid : RunUnits(6, pid_of_unit, opts)) EXPECT_EQ(pid, me);
}

TEST(WorkPoolTest, WorkersSeeParentMemory) {
  // built in the parent before the call; workers read it copy-on-write
  std::vector<double> table(1 << 20);
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = static_cast<double>(i % 1000);
  const int n = 8;
  const std::size_t slice = table.size() / n;
  auto sum_slice = [&](int unit) {
    double sum = 0;
    for (std::size_t i = unit * slice; i < (unit + 1) * slice; ++i) sum += table[i];
    std::ostringstream out;
    out << sum;
    return out.str();
  };
  PoolOptions opts;
  opts.jobs = 3;
  const std::vector<std::string> forked = RunUnits(n, sum_slice, opts);
  opts.jobs = 1;
  EXPECT_EQ(forked, RunUnits(n, sum_slice, opts));
  EXPECT_NE(forked[0], "0");
}

TEST(WorkPoolTest, WorkerKilledOnceIsRetriedInFreshWorker) {
  TempDir dir;
  const fs::path marker = dir.Path() / "crashed";
  auto work = [&](int unit) {
    if (unit == 3 && !fs::exists(marker)) {
      std::ofstream(marker) << "x";
      raise(SIGKILL);
    }
    return UnitBytes(unit);
  };
  PoolOptions opts;
  opts.jobs = 2;
  const std::vector<std::string> r = RunUnits(10, work, opts);
  EXPECT_TRUE(fs::exists(marker));  // the crash did happen
  ASSERT_EQ(r.size(), 10u);
  for (int u = 0; u < 10; ++u) EXPECT_EQ(r[u], UnitBytes(u)) << "unit " << u;
  EXPECT_TRUE(NoChildrenLeft());
}

TEST(WorkPoolTest, UnitThatAlwaysCrashesNamesUnitAndSignal) {
  TempDir dir;
  const fs::path attempts = dir.Path() / "attempts";
  auto work = [&](int unit) {
    if (unit == 5) {
      AppendLine(attempts, "try");
      raise(SIGTERM);
    }
    // other units are slow so several workers are busy when the crash is reported
    usleep(20000);
    return UnitBytes(unit);
  };
  PoolOptions opts;
  opts.jobs = 3;
  const auto start = std::chrono::steady_clock::now();
  testing::internal::CaptureStderr();
  try {
    RunUnits(12, work, opts);
    testing::internal::GetCapturedStderr();
    FAIL() << "expected a throw";
  } catch (const core::InputError&) {
    testing::internal::GetCapturedStderr();
    FAIL() << "a crash is not bad input";
  } catch (const std::runtime_error& e) {
    // the retry is named on stderr (issue 14)
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("kicklab: work unit 5: its worker process"), std::string::npos) << err;
    EXPECT_NE(err.find("retrying (attempt 2 of 2)"), std::string::npos) << err;
    const std::string what = e.what();
    EXPECT_NE(what.find("work unit 5"), std::string::npos) << what;
    EXPECT_NE(what.find("signal 15"), std::string::npos) << what;
    EXPECT_NE(what.find("SIGTERM"), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_EQ(CountLines(attempts), 2);  // first run + one retry
  EXPECT_TRUE(NoChildrenLeft());
}

TEST(WorkPoolTest, NonZeroExitWithoutRetriesNamesExitCode) {
  TempDir dir;
  const fs::path attempts = dir.Path() / "attempts";
  auto work = [&](int unit) {
    if (unit == 2) {
      AppendLine(attempts, "try");
      _exit(7);
    }
    return UnitBytes(unit);
  };
  PoolOptions opts;
  opts.jobs = 2;
  opts.retries = 0;
  try {
    RunUnits(6, work, opts);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("work unit 2"), std::string::npos) << what;
    EXPECT_NE(what.find("exited with code 7"), std::string::npos) << what;
  }
  EXPECT_EQ(CountLines(attempts), 1);
  EXPECT_TRUE(NoChildrenLeft());
}

TEST(WorkPoolTest, ExceptionInWorkCarriesItsMessage) {
  auto work = [](int unit) -> std::string {
    if (unit == 4) throw std::out_of_range("boom at four");
    return UnitBytes(unit);
  };
  for (int jobs : {1, 3}) {
    PoolOptions opts;
    opts.jobs = jobs;
    try {
      RunUnits(9, work, opts);
      FAIL() << "expected a throw, jobs " << jobs;
    } catch (const core::InputError&) {
      FAIL() << "not an InputError, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "work unit 4 threw: boom at four") << "jobs " << jobs;
    }
    EXPECT_TRUE(NoChildrenLeft());
  }
}

TEST(WorkPoolTest, InputErrorKeepsTypeAndMessage) {
  const std::string message = "phase2.json: field 'episodes': expected a positive integer";
  auto work = [&](int unit) -> std::string {
    if (unit == 1) throw core::InputError(message);
    return UnitBytes(unit);
  };
  for (int jobs : {1, 2}) {
    PoolOptions opts;
    opts.jobs = jobs;
    try {
      RunUnits(5, work, opts);
      FAIL() << "expected a throw, jobs " << jobs;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.what(), message) << "jobs " << jobs;
    }
  }
  EXPECT_TRUE(NoChildrenLeft());
}

TEST(WorkPoolTest, ProgressCountsEveryUnitInTheCaller) {
  for (int jobs : {1, 3}) {
    std::vector<int> seen;
    PoolOptions opts;
    opts.jobs = jobs;
    opts.on_progress = [&](int done, int total) {
      EXPECT_EQ(total, 11);
      seen.push_back(done);
    };
    RunUnits(11, UnitBytes, opts);
    ASSERT_EQ(seen.size(), 11u) << "jobs " << jobs;
    for (int i = 0; i < 11; ++i) EXPECT_EQ(seen[i], i + 1);
  }
}

TEST(WorkPoolTest, StdoutIsNotDuplicatedAndWorkerOutputIsKept) {
  TempDir dir;
  const fs::path file = dir.Path() / "stdout";
  std::fflush(stdout);
  const int saved = dup(STDOUT_FILENO);
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  dup2(fd, STDOUT_FILENO);
  close(fd);
  std::printf("parent-once;");  // still buffered when the workers are forked
  PoolOptions opts;
  opts.jobs = 2;
  RunUnits(4, [](int unit) {
    std::printf("unit-%d;", unit);  // no newline: only the worker's flush gets it out
    return std::string();
  }, opts);
  std::fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto count = [&](const std::string& what) {
    int n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("parent-once;"), 1) << text;
  for (int u = 0; u < 4; ++u) EXPECT_EQ(count("unit-" + std::to_string(u) + ";"), 1) << text;
}

TEST(WorkPoolTest, BadOptionsAreInputErrors) {
  PoolOptions opts;
  opts.jobs = -2;
  try {
    RunUnits(3, UnitBytes, opts);
    FAIL() << "expected a throw";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("jobs: expected >= 0"), std::string::npos) << e.what();
  }
  opts.jobs = 2;
  opts.retries = -1;
  EXPECT_THROW(RunUnits(3, UnitBytes, opts), core::InputError);
}

TEST(WorkPoolTest, InstalledRunnerTakesOverAndNestedCallsStayLocal) {
  int runner_calls = 0;
  SetUnitRunner([&](int num_units, const UnitWork& work, const PoolOptions&) {
    ++runner_calls;
    // a runner may compute units in any order; results are still by unit index
    std::vector<std::string> out(num_units);
    for (int u = num_units - 1; u >= 0; --u) out[u] = work(u);
    return out;
  });
  auto work = [](int unit) {
    // nested: must not re-enter the runner (an MPI runner would deadlock) nor fork
    PoolOptions inner;
    inner.jobs = 4;
    const std::vector<std::string> parts = RunUnits(3, [unit](int k) {
      return std::to_string(unit * 10 + k) + ",";
    }, inner);
    return parts[0] + parts[1] + parts[2] + std::to_string(getpid());
  };
  const std::vector<std::string> r = RunUnits(4, work, {});
  SetUnitRunner({});
  EXPECT_EQ(runner_calls, 1);
  ASSERT_EQ(r.size(), 4u);
  const std::string me = std::to_string(getpid());
  EXPECT_EQ(r[2], "20,21,22," + me);
  // without the runner the local pool is back
  PoolOptions opts;
  opts.jobs = 2;
  EXPECT_NE(RunUnits(2, work, opts)[0], "0,1,2," + me);
  EXPECT_EQ(runner_calls, 1);
}

}  // namespace
}  // namespace core
