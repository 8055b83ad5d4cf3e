#pragma once
// A recorded kick episode (KickScenario::record) as a server-format trace (sim/server_trace.h),
// over the window the server measurements use: from 10 cycles before the percept the first kick
// frame is computed from (t_rel = 0) to 60 cycles after the ball first moved.
#include "sim/kick_context.h"
#include "sim/kick_episode.h"
#include "sim/server_trace.h"

namespace sim {

struct KickTraceWindow {
  int cycles_before = 10;
  int cycles_after_move = 60;
};

// `start_cycle` is the skill's StartCycle(); throws std::logic_error unless `recorded` was recorded
Trace KickTrace(const KickOutcome& recorded, const robot_models::RobotModel& model, int start_cycle,
                double dt, const KickTraceWindow& window = {});

// one kick run with recording in this process (the record does not cross a worker pipe), and its
// trace over the default window
struct RecordedKick {
  KickOutcome outcome;
  Trace trace;
};
RecordedKick RecordKick(KickContext& context, KickScenario scenario);

}  // namespace sim
