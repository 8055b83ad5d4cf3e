#pragma once
// N kicks of one skill from one stand, as `kicklab kick` runs them: the scenarios (the placement
// noise drawn per trial from one seed, or exact placements), their run (a worker batch, or one
// kick recorded in this process with its trace), the statistics, and the JSON of the result.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "sim/kick_context.h"
#include "sim/kick_placements.h"
#include "sim/kick_stats.h"
#include "sim/server_trace.h"

namespace sim {

// `trials` copies of `stand`, trial t seeded with core::TrialSeed(seed, t); with placements, one
// kick per placement (WithPlacement) and `trials` ignored
std::vector<KickScenario> KickSeriesScenarios(const KickScenario& stand, int trials,
                                              std::uint64_t seed,
                                              const std::vector<Placement>& placements);

struct KickSeries {
  std::vector<KickOutcome> outcomes;  // in scenario order
  KickStats stats;
  std::optional<Trace> trace;  // with record_trace
};
// record_trace: the one scenario recorded in this process (RecordKick), its trace kept; throws
// std::logic_error with record_trace unless there is exactly one scenario
KickSeries RunKickSeries(KickContext& context, const std::vector<KickScenario>& scenarios, int jobs,
                         bool record_trace);

// KickStatsJson; with placements (one per outcome) also "trials_detail", one KickTrialJson per kick
nlohmann::json KickSeriesJson(const KickSeries& series, const std::vector<Placement>& placements,
                              double ball_radius_m);

}  // namespace sim
