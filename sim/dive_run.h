#pragma once
// The goalie dive alone as `kicklab goalie` and `kicklab fidelity` run it: one Nao in a default
// world diving with the goalie's skills (sim/dive_trial.h), its trace cut to the server's window,
// and the JSON of its figures.
#include <memory>
#include <nlohmann/json.hpp>

#include "sim/dive_trial.h"
#include "sim/server_trace.h"
#include "sim/world.h"

namespace sim {

// cycles before t = 0 in the server's simspark_trace_dive_nominal.csv
constexpr int kDiveTraceCyclesBefore = 5;

struct DiveRun {
  std::unique_ptr<World> world;  // as the dive left it (a monitor log replays from it)
  DiveTrialResult result;
};
// robot 0 of MakeDefaultWorld(1), with LoadGoalieSkills of its model
DiveRun RunDefaultDive(const DiveTrialOptions& options);

// the recorded frames from `cycles_before` cycles before t = 0 on, as a trace of DiveTraceBodies();
// the run needs options.trace_cycles_before >= cycles_before
Trace DiveTrace(const DiveRun& run, int cycles_before);

// {"torso_below_0_25_s": s or null if never, "reach_m": [...]} in this order: the
// `kicklab goalie --json` contract
nlohmann::ordered_json DiveJson(const DiveTrialResult& result);

}  // namespace sim
