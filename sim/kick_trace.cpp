#include "sim/kick_trace.h"

#include <cmath>
#include <stdexcept>

#include "sim/agent_link.h"

namespace sim {

Trace KickTrace(const KickOutcome& o, const robot_models::RobotModel& model, int start_cycle,
                double dt, const KickTraceWindow& window) {
  const std::size_t n = o.striker_poses.size();
  if (n == 0 || o.ball_path.size() != n || o.ball_orientation.size() != n)
    throw std::logic_error("kick trace: the episode was not recorded");
  // recorded entry i is the state after step i + 1; the first kick frame is computed from the
  // state after start_cycle - kSkillCyclesAtPlacement steps (t_rel = 0)
  start_cycle -= kSkillCyclesAtPlacement;
  const long first = std::max(0L, static_cast<long>(start_cycle) - 1 - window.cycles_before);
  long last = static_cast<long>(n) - 1;
  if (o.ball_moved) {
    const long moved = std::lround(o.ball_moved_s / dt) + start_cycle - 1;
    last = std::min(last, moved + window.cycles_after_move);
  }
  std::vector<TraceFrame> frames;
  // one frame before the window, so the first row's ball velocity is a real difference
  for (long i = std::max(0L, first - 1); i <= last; ++i) {
    TraceFrame f;
    f.t_s = (i + 1) * dt;
    f.t_rel_s = (i + 1 - start_cycle) * dt;
    f.X_WB = o.striker_poses[i];
    f.ball_p_W = o.ball_path[i];
    f.ball_q_WB = o.ball_orientation[i];
    frames.push_back(f);
  }
  Trace t = TraceFromFrames(frames, model, KickTraceBodies(), dt);
  if (first > 0) {
    const std::size_t per = KickTraceBodies().size();
    t.rows.erase(t.rows.begin(), t.rows.begin() + static_cast<long>(per));
  }
  return t;
}

RecordedKick RecordKick(KickContext& context, KickScenario scenario) {
  scenario.record = true;
  RecordedKick r;
  r.outcome = context.Run(scenario);
  const World& w = context.GetWorld();
  r.trace = KickTrace(r.outcome, w.Model(), context.Setup().skill->StartCycle(), w.Physics().step_s);
  return r;
}

}  // namespace sim
