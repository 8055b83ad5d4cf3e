#pragma once
// The monitor logs of `kicklab kick`, `goalie` and `evaluate`: kicks run again with recording in
// this process, or a recorded dive, written as one SimSpark monitor log that RoboViz plays.
#include <string>
#include <vector>

#include "monitor/episode_log.h"
#include "sim/dive_trial.h"
#include "sim/kick_context.h"

namespace monitor {

// kicks run one after another with recording, each appended to one log; stride as in LogStride.
// Both robots are number 1, as in the server's reference logs: RoboViz finds a robot by its number
// and team.
class KickLog {
 public:
  KickLog(sim::KickContext& ctx, int stride);
  // runs `scenario` recorded and appends it; the outcome tells a chain where its next kick starts
  sim::KickOutcome Run(sim::KickScenario scenario);
  // `path` ending in .gz is gzipped (WriteMonitorLog)
  void Write(const std::string& path) const;

 private:
  sim::KickContext& ctx_;
  EpisodeLog log_;
};

// the scenarios run again with recording and written as one log at `path`. Without the wind-up
// cache this is the same simulation, bit for bit, as a batch's; with it the log shows the exact
// simulation of those kicks.
void LogKicks(sim::KickContext& ctx, const std::vector<sim::KickScenario>& scenarios,
              const std::string& path, int stride);

// a dive recorded in `world` (sim::DiveTrialOptions::record) as a log at `path`
void LogDive(const sim::World& world, const sim::DiveTrialResult& recorded, const std::string& path,
             int stride);

}  // namespace monitor
