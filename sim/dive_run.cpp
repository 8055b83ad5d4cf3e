#include "sim/dive_run.h"

#include <vector>

#include "sim/goalie.h"
#include "sim/scenarios.h"

namespace sim {

DiveRun RunDefaultDive(const DiveTrialOptions& options) {
  DiveRun run;
  run.world = MakeDefaultWorld(1);
  const GoalieSkills skills = LoadGoalieSkills(run.world->Model());
  run.result = RunDiveTrial(*run.world, 0, skills, options);
  return run;
}

Trace DiveTrace(const DiveRun& run, int cycles_before) {
  const double dt = run.world->Physics().step_s;
  std::vector<TraceFrame> frames;
  // half a cycle of margin: t_rel_s is a multiple of dt up to rounding
  for (const TraceFrame& f : run.result.trace)
    if (f.t_rel_s > -(cycles_before + 0.5) * dt) frames.push_back(f);
  return TraceFromFrames(frames, run.world->Model(), DiveTraceBodies(), dt);
}

nlohmann::ordered_json DiveJson(const DiveTrialResult& r) {
  nlohmann::ordered_json j;
  j["torso_below_0_25_s"] = r.torso_below_s < 0 ? nlohmann::ordered_json(nullptr)
                                                : nlohmann::ordered_json(r.torso_below_s);
  j["reach_m"] = r.reach_m;
  return j;
}

}  // namespace sim
