#include "monitor/kick_logs.h"

namespace monitor {
namespace {

EpisodeLogOptions KickLogOptions(sim::KickContext& ctx, int stride) {
  EpisodeLogOptions o;
  o.robots = {{true, 1}};
  o.team_left = "kicklab";
  if (ctx.Setup().goalie_mode != sim::GoalieMode::kNone) {
    o.robots.push_back({false, 1});
    o.team_right = "goalie";
  }
  o.cycle_s = ctx.GetWorld().Physics().step_s;
  o.stride = stride;
  return o;
}

EpisodeLog MakeKickLog(sim::KickContext& ctx, int stride) {
  sim::World& w = ctx.GetWorld();
  return EpisodeLog(w.Model(), w.Field(), w.Ball(), KickLogOptions(ctx, stride));
}

}  // namespace

KickLog::KickLog(sim::KickContext& ctx, int stride) : ctx_(ctx), log_(MakeKickLog(ctx, stride)) {}

sim::KickOutcome KickLog::Run(sim::KickScenario scenario) {
  scenario.record = true;
  sim::KickOutcome out = ctx_.Run(scenario);
  log_.AddKick(out);
  return out;
}

void KickLog::Write(const std::string& path) const { WriteMonitorLog(path, log_.Writer().Text()); }

void LogKicks(sim::KickContext& ctx, const std::vector<sim::KickScenario>& scenarios,
              const std::string& path, int stride) {
  KickLog log(ctx, stride);
  for (const sim::KickScenario& s : scenarios) log.Run(s);
  log.Write(path);
}

void LogDive(const sim::World& world, const sim::DiveTrialResult& recorded, const std::string& path,
             int stride) {
  EpisodeLogOptions o;
  o.robots = {{true, 1}};
  o.team_left = "goalie";
  o.cycle_s = world.Physics().step_s;
  o.stride = stride;
  EpisodeLog log(world.Model(), world.Field(), world.Ball(), o);
  log.AddDive(recorded);
  WriteMonitorLog(path, log.Writer().Text());
}

}  // namespace monitor
