#pragma once
// The progress line of a long run on stderr, ending in the time left at the pace so far: the one
// ETA reporter phase 1, phase 2 and evaluate share.
#include <chrono>
#include <string>

namespace core {

class Progress {
 public:
  // enabled = false: Report writes nothing (--quiet); the clock starts here
  explicit Progress(bool enabled);
  double ElapsedSeconds() const;
  // seconds left when `done` of `total` units took ElapsedSeconds(); 0 before the first unit
  double EtaSeconds(double done, double total) const;
  // "<line>  ETA <s> s\n" on stderr
  void Report(const std::string& line, double done, double total) const;

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace core
