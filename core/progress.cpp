#include "core/progress.h"

#include <cstdio>

namespace core {

Progress::Progress(bool enabled) : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

double Progress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Progress::EtaSeconds(double done, double total) const {
  return done > 0 ? ElapsedSeconds() / done * (total - done) : 0.0;
}

void Progress::Report(const std::string& line, double done, double total) const {
  if (!enabled_) return;
  std::fprintf(stderr, "%s  ETA %.0f s\n", line.c_str(), EtaSeconds(done, total));
}

}  // namespace core
