#pragma once
// The monitor-log options of `kick`, `goalie` and `evaluate` (monitor/episode_log.h): which
// episodes to record again and write as a SimSpark monitor log that RoboViz plays.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/dive_trial.h"
#include "sim/kick_context.h"
#include "learning/protocols/stand.h"

namespace tools {

struct LogFlags {
  std::string path;     // empty: no log
  double step_s = 0.02;  // a whole number of 0.02 s cycles
};
// adds `flag` FILE and --log-step
void AddLogFlags(CLI::App* cmd, LogFlags& flags, const std::string& flag, const std::string& what);
// before any simulation: InputError (exit 2) naming the flag, the value and the expectation unless
// the file's folder is writable and the step a positive multiple of the cycle; returns the stride
int CheckLogFlags(const LogFlags& flags, const std::string& flag, double cycle_s);

// re-runs the scenarios with recording, in this process, and writes them as one log, one kick after
// another. Without the wind-up cache this is the same simulation, bit for bit, as the batch's; with
// it the log shows the exact simulation of those kicks.
void LogKicks(sim::KickContext& ctx, const std::vector<sim::KickScenario>& scenarios,
              const LogFlags& flags, int stride);

void LogDive(const sim::World& world, const sim::DiveTrialResult& recorded, const LogFlags& flags,
             int stride);

// chains of kicks replayed with recording: each kick from where the last one left the ball, aimed
// by `aim`, until a goal, a failure or max_kicks
class ChainLog {
 public:
  ChainLog(sim::KickContext& ctx, const LogFlags& flags, int stride);
  ~ChainLog();
  void AddChain(const protocols::Stand& stand, double x, double y,
                const std::function<double(double, double)>& aim, int max_kicks,
                const std::function<std::uint64_t(int kick)>& seed_of_kick);
  int Chains() const { return chains_; }
  void Write() const;

 private:
  struct Impl;
  sim::KickContext& ctx_;
  LogFlags flags_;
  std::unique_ptr<Impl> impl_;
  int chains_ = 0;
};

}  // namespace tools
