#include "core/work_pool.h"

#include <poll.h>
#include <signal.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "core/byte_codec.h"
#include "core/error.h"
#include "core/unit_status.h"

namespace core {
namespace {

// a worker's reply: [status u8][length u64][bytes]
constexpr std::size_t kHeaderBytes = sizeof(UnitStatus) + sizeof(std::uint64_t);

UnitRunner& InstalledRunner() {
  static UnitRunner runner;
  return runner;
}

// true while a RunUnits call is in progress in this process; workers inherit it through fork(),
// so a RunUnits call made inside a unit runs sequentially
bool g_running = false;

class RunningScope {
 public:
  RunningScope() : was_running_(g_running) { g_running = true; }
  ~RunningScope() { g_running = was_running_; }
  RunningScope(const RunningScope&) = delete;
  RunningScope& operator=(const RunningScope&) = delete;
  bool WasRunning() const { return was_running_; }

 private:
  bool was_running_;
};

void CheckArguments(int num_units, const UnitWork& work, const PoolOptions& opts) {
  if (num_units < 0) throw std::invalid_argument("RunUnits: num_units must be >= 0, got " +
                                                 std::to_string(num_units));
  if (!work) throw std::invalid_argument("RunUnits: work is empty");
  if (opts.jobs < 0)
    throw core::InputError("jobs: expected >= 0 (0 = all online cores), got " +
                                   std::to_string(opts.jobs));
  if (opts.retries < 0)
    throw core::InputError("PoolOptions.retries: expected >= 0, got " +
                                   std::to_string(opts.retries));
}

std::vector<std::string> RunSequentially(int num_units, const UnitWork& work,
                                         const PoolOptions& opts) {
  std::vector<std::string> results(num_units);
  for (int unit = 0; unit < num_units; ++unit) {
    UnitReply reply = RunUnitGuarded(work, unit);
    if (reply.status != UnitStatus::kOk) ThrowUnitError(reply);
    results[unit] = std::move(reply.bytes);
    if (opts.on_progress) opts.on_progress(unit + 1, num_units);
  }
  return results;
}

std::string ErrnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool SendAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    // MSG_NOSIGNAL: a dead peer gives EPIPE instead of killing us with SIGPIPE
    const ssize_t sent = send(fd, p, size, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

// false on EOF or error
bool RecvAll(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t got = read(fd, p, size);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    size -= static_cast<std::size_t>(got);
  }
  return true;
}

// worker: read a unit index, run it, send [status u8][length u64][bytes]; exit when the parent
// shuts its end. _exit, never exit: no atexit handlers, no second flush of inherited stdio buffers.
[[noreturn]] void WorkerMain(int fd, const UnitWork& work) {
  signal(SIGPIPE, SIG_IGN);
  try {
    for (;;) {
      std::int32_t unit = 0;
      if (!RecvAll(fd, &unit, sizeof unit)) _exit(0);
      const UnitReply reply = RunUnitGuarded(work, unit);
      // whatever the unit printed shows up now, not lost at _exit
      std::fflush(stdout);
      std::fflush(stderr);
      ByteWriter header;
      header.Put(reply.status);
      header.Put(static_cast<std::uint64_t>(reply.bytes.size()));
      if (!SendAll(fd, header.Bytes().data(), header.Bytes().size()) ||
          !SendAll(fd, reply.bytes.data(), reply.bytes.size()))
        _exit(3);
    }
  } catch (...) {
    _exit(4);
  }
}

std::string SignalName(int sig) {
  std::string name = "signal " + std::to_string(sig);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 32))
  if (const char* abbrev = sigabbrev_np(sig)) name += std::string(" (SIG") + abbrev + ")";
#else
  if (const char* text = strsignal(sig)) name += std::string(" (") + text + ")";
#endif
  return name;
}

std::string DescribeStatus(int status) {
  if (WIFSIGNALED(status)) {
    std::string text = "was killed by " + SignalName(WTERMSIG(status));
    if (WCOREDUMP(status)) text += ", core dumped";
    return text;
  }
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

// waits for a worker whose socket reached EOF; one that closed it but keeps running is killed
std::string WaitForExit(pid_t pid) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return DescribeStatus(status);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return "could not be waited for (" + ErrnoText("waitpid") + ")";
    if (Clock::now() > deadline) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return "closed its connection without exiting and was killed";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;         // our end of the socketpair; -1 once the worker is reaped
  int unit = -1;       // unit in progress, -1 when idle
  bool quitting = false;  // told to exit (our write side shut down)
  std::string inbox;   // reply bytes received so far
};

// takes one whole reply off the front of inbox; false while it has only part of one
bool TakeReply(std::string& inbox, UnitReply* reply) {
  ByteReader in(inbox, "worker reply");
  if (in.Remaining() < kHeaderBytes) return false;
  const auto status = in.Get<UnitStatus>();
  const auto size = in.Get<std::uint64_t>();
  if (in.Remaining() < size) return false;
  reply->status = status;
  reply->bytes = in.GetBytes(size);
  inbox.erase(0, in.Consumed());
  return true;
}

// owns the worker processes; whatever is still alive when it goes away (an error) is killed and
// reaped, so no exception leaves children behind
class ProcessPool {
 public:
  explicit ProcessPool(const UnitWork& work) : work_(work) {}
  ~ProcessPool() {
    for (Worker& w : workers_) {
      if (w.fd < 0) continue;
      kill(w.pid, SIGKILL);
      close(w.fd);
      int status = 0;
      while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  std::vector<Worker>& Workers() { return workers_; }

  void Spawn() {
    int sv[2];
    // cloexec: a unit that runs a program does not hand it our sockets
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      throw std::runtime_error("RunUnits: " + ErrnoText("socketpair"));
    const pid_t pid = fork();
    if (pid < 0) {
      const std::string why = ErrnoText("fork");
      close(sv[0]);
      close(sv[1]);
      throw std::runtime_error("RunUnits: " + why);
    }
    if (pid == 0) {
      // drop the other workers' sockets, or they would never see EOF when we shut them down
      close(sv[0]);
      for (const Worker& w : workers_)
        if (w.fd >= 0) close(w.fd);
      WorkerMain(sv[1], work_);
    }
    close(sv[1]);
    Worker w;
    w.pid = pid;
    w.fd = sv[0];
    workers_.push_back(std::move(w));
  }

  // a failed send means the worker is dead; poll() then reports its EOF with the unit charged
  static void Assign(Worker& w, int unit) {
    w.unit = unit;
    const std::int32_t index = unit;
    SendAll(w.fd, &index, sizeof index);
  }

  static void Quit(Worker& w) {
    w.quitting = true;
    shutdown(w.fd, SHUT_WR);
  }

  // after EOF: close, reap, say how it ended
  static std::string Reap(Worker& w) {
    close(w.fd);
    w.fd = -1;
    return WaitForExit(w.pid);
  }

  void DropReaped() {
    workers_.erase(std::remove_if(workers_.begin(), workers_.end(),
                                  [](const Worker& w) { return w.fd < 0; }),
                   workers_.end());
  }

  // normal end: every worker is idle; let each exit on EOF and reap it
  void Finish() {
    for (Worker& w : workers_) {
      if (w.fd < 0) continue;
      if (!w.quitting) Quit(w);
      Reap(w);
    }
    workers_.clear();
  }

 private:
  const UnitWork& work_;
  std::vector<Worker> workers_;
};

std::vector<std::string> RunForked(int num_units, const UnitWork& work, const PoolOptions& opts,
                                   int jobs) {
  // children inherit unflushed stdio buffers; flush so nothing is printed twice
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);

  std::vector<std::string> results(num_units);
  std::vector<int> crashes(num_units, 0);
  int next_unit = 0;
  int done = 0;
  ProcessPool pool(work);
  auto give_next = [&](Worker& w) {
    if (next_unit < num_units)
      ProcessPool::Assign(w, next_unit++);
    else
      ProcessPool::Quit(w);
  };
  for (int i = 0; i < jobs; ++i) pool.Spawn();
  for (Worker& w : pool.Workers()) give_next(w);

  std::vector<pollfd> fds;
  std::vector<int> rerun;  // units whose worker died, to restart in fresh workers
  char buffer[1 << 16];
  while (done < num_units) {
    fds.clear();
    for (const Worker& w : pool.Workers()) fds.push_back({w.fd, POLLIN, 0});
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("RunUnits: " + ErrnoText("poll"));
    }
    rerun.clear();
    int replace_idle = 0;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      Worker& w = pool.Workers()[i];
      const ssize_t got = read(w.fd, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) {
        w.inbox.append(buffer, static_cast<std::size_t>(got));
        UnitReply reply;
        while (TakeReply(w.inbox, &reply)) {
          if (w.unit < 0 || reply.status > UnitStatus::kBadInput)
            throw std::runtime_error("RunUnits: worker process " + std::to_string(w.pid) +
                                     " sent a malformed reply");
          if (reply.status != UnitStatus::kOk) ThrowUnitError(reply);
          results[w.unit] = std::move(reply.bytes);
          w.unit = -1;
          ++done;
          if (opts.on_progress) opts.on_progress(done, num_units);
          give_next(w);
        }
        continue;
      }
      // EOF (or a read error): the worker is gone
      const int unit = w.unit;
      const bool expected = w.quitting && unit < 0;
      const std::string how = ProcessPool::Reap(w);
      if (expected) continue;
      if (unit < 0) {
        // died while idle: replace it if there is work left for it
        ++replace_idle;
        continue;
      }
      if (++crashes[unit] > opts.retries) {
        std::string what = "work unit " + std::to_string(unit) + " failed: its worker process " +
                           std::to_string(w.pid) + " " + how;
        if (!w.inbox.empty()) what += " in the middle of sending its result";
        what += " (attempt " + std::to_string(crashes[unit]) + " of " +
                std::to_string(opts.retries + 1) + ")";
        throw std::runtime_error(what);
      }
      // say so: a unit that keeps killing its worker should not be retried silently
      std::fprintf(stderr, "kicklab: work unit %d: its worker process %d %s; retrying (attempt %d of %d)\n",
                   unit, static_cast<int>(w.pid), how.c_str(), crashes[unit] + 1, opts.retries + 1);
      rerun.push_back(unit);
    }
    pool.DropReaped();
    for (const int unit : rerun) {
      pool.Spawn();
      ProcessPool::Assign(pool.Workers().back(), unit);
    }
    for (; replace_idle > 0 && next_unit < num_units; --replace_idle) {
      pool.Spawn();
      give_next(pool.Workers().back());
    }
    // every unfinished unit is held by a live worker; an empty pool here would poll forever
    if (pool.Workers().empty() && done < num_units)
      throw std::logic_error("RunUnits: no workers left with units unfinished");
  }
  pool.Finish();
  return results;
}

}  // namespace

int OnlineCores() {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n >= 1 ? static_cast<int>(n) : 1;
}

void SetUnitRunner(UnitRunner runner) { InstalledRunner() = std::move(runner); }

std::vector<std::string> RunUnits(int num_units, const UnitWork& work, const PoolOptions& opts) {
  CheckArguments(num_units, work, opts);
  if (InstalledRunner() && !g_running) {
    RunningScope scope;
    return InstalledRunner()(num_units, work, opts);
  }
  return RunUnitsLocally(num_units, work, opts);
}

std::vector<std::string> RunUnitsLocally(int num_units, const UnitWork& work,
                                         const PoolOptions& opts) {
  CheckArguments(num_units, work, opts);
  RunningScope scope;
  const int jobs = std::min(opts.jobs == 0 ? OnlineCores() : opts.jobs, num_units);
  if (scope.WasRunning() || jobs <= 1) return RunSequentially(num_units, work, opts);
  return RunForked(num_units, work, opts, jobs);
}

}  // namespace core
