#pragma once
// Kick statistics and the paper's phase-1 fitness (Eq. 1, α = 100, β = 20).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/stats.h"
#include "sim/kick_episode.h"
#include "sim/kick_placements.h"

namespace sim {

struct FitnessWeights {
  double alpha = 100.0;  // per m of kickRange
  double beta = 20.0;    // per m of |kickOffset|
};

// a fall or a miss (ball never touched) scores 0
double KickFitness(const KickOutcome& outcome, const FitnessWeights& w = {});

struct KickStats {
  int trials = 0;
  core::Summary kick_range_m, kick_offset_m, fitness, time_to_contact_s, max_ball_height_m;
  int falls = 0;
  int misses = 0;
  std::map<std::string, int> terminals;  // KickTerminalName -> count (how each kick ended)
  int goalie_touched = 0;
  int goalie_dived = 0;
};
KickStats SummarizeKicks(const std::vector<KickOutcome>& outcomes, const FitnessWeights& w = {});
// {"trials", "kick_range_m": {"mean","sd","min","max"}, "kick_offset_m", "fitness", "falls",
//  "misses", "time_to_contact_s", "max_ball_height_m", "terminals": {"goal": n, ...},
//  "goalie_touched", "goalie_dived"}: the `kicklab kick --json` contract
nlohmann::json KickStatsJson(const KickStats& stats);

// one kick of `kicklab kick --placements`, in the server measurements' terms: its placement, the
// outcome, the highest ball point both as kicklab's height of the ball's bottom and as the
// server's ball-centre z, and the launch (velocity over the first step the ball moved)
nlohmann::json KickTrialJson(const KickOutcome& outcome, const Placement& placement,
                                     double ball_radius_m);

}  // namespace sim
