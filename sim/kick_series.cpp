#include "sim/kick_series.h"

#include <stdexcept>

#include "core/seed_streams.h"
#include "sim/kick_trace.h"

namespace sim {

std::vector<KickScenario> KickSeriesScenarios(const KickScenario& stand, int trials,
                                              std::uint64_t seed,
                                              const std::vector<Placement>& placements) {
  const int kicks = placements.empty() ? trials : static_cast<int>(placements.size());
  std::vector<KickScenario> scenarios;
  for (int t = 0; t < kicks; ++t) {
    KickScenario s = stand;
    s.seed = core::TrialSeed(seed, t);
    if (!placements.empty()) s = WithPlacement(s, placements[t]);
    scenarios.push_back(s);
  }
  return scenarios;
}

KickSeries RunKickSeries(KickContext& context, const std::vector<KickScenario>& scenarios, int jobs,
                         bool record_trace) {
  KickSeries series;
  if (record_trace) {
    if (scenarios.size() != 1) throw std::logic_error("kick series: a trace records one kick");
    RecordedKick r = RecordKick(context, scenarios[0]);
    series.outcomes.push_back(std::move(r.outcome));
    series.trace = std::move(r.trace);
  } else {
    series.outcomes = RunKicks(context, scenarios, jobs);
  }
  series.stats = SummarizeKicks(series.outcomes);
  return series;
}

nlohmann::json KickSeriesJson(const KickSeries& series, const std::vector<Placement>& placements,
                              double ball_radius_m) {
  nlohmann::json j = KickStatsJson(series.stats);
  if (!placements.empty()) {
    nlohmann::json detail = nlohmann::json::array();
    for (std::size_t i = 0; i < series.outcomes.size(); ++i)
      detail.push_back(KickTrialJson(series.outcomes[i], placements[i], ball_radius_m));
    j["trials_detail"] = detail;
  }
  return j;
}

}  // namespace sim
