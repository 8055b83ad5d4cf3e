#pragma once
// The throughput figures of `kicklab bench`, on the scenarios the tests use: the ball alone and a
// standing Nao (steps per wall second), kick episodes through RunKicks (episodes and simulated
// seconds per wall second, what the wind-up and settle caches saved), their speedup at two workers,
// and the peak memory of one worker. Each measurement is a JSON object of named figures.
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "sim/kick_context.h"

namespace sim {

// {"steps_per_s", "sim_s_per_wall_s"}: the ball rolling alone, restarted whenever it stops
nlohmann::json BenchBall(int steps);
// the same for a standing Nao and the ball, kept awake by tiny alternating joint commands
nlohmann::json BenchStand(int steps);
// {"ball": BenchBall, "nao_and_ball": BenchStand}
nlohmann::json BenchWorld(int steps);

// the fixed scenarios shared with the tests: the paper's stand, ball at (ball_x, 0); with the ball
// in the opponent's half (x > 0) the kick angle steps through -0.08 ... 0.08 rad
std::vector<KickScenario> BenchScenarios(int n, double ball_x);

// n BenchScenarios through RunKicks over `jobs` workers (0: all cores)
nlohmann::json BenchKicks(GoalieMode goalie, double ball_x, int n, int jobs, bool cached);
// the phase-2 episode (ball at (12, 0), diving goalie, cached wind-up) at 1 and 2 workers
nlohmann::json BenchScaling(int n);

// the largest peak RSS of one worker in MB: this process when it ran the episodes itself, else the
// largest of its reaped worker processes, whichever is larger
double PeakRssMb();

// one recorded phase-2 episode, the kick `kicklab bench render` draws
struct BenchEpisode {
  std::unique_ptr<KickContext> context;  // its world holds the model and the field
  KickOutcome outcome;
};
BenchEpisode RecordBenchEpisode();

}  // namespace sim
