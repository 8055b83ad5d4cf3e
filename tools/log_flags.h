#pragma once
// The monitor-log flags of `kick`, `goalie` and `evaluate` (monitor/kick_logs.h): the file to write
// and the time between logged states.
#include <CLI/CLI.hpp>

#include <string>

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

}  // namespace tools
