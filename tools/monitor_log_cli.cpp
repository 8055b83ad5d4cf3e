#include "tools/monitor_log_cli.h"

#include <filesystem>

#include "learning/protocols/kick_mdp.h"
#include "core/error.h"
#include "monitor/episode_log.h"
#include "tools/cli_util.h"

namespace tools {
namespace {

// RoboViz finds a robot by its number and team materials; both robots are number 1 as in the
// server's reference logs (the goalie's number)
monitor::EpisodeLogOptions KickLogOptions(sim::KickContext& ctx, int stride) {
  monitor::EpisodeLogOptions o;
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

monitor::EpisodeLog MakeKickLog(sim::KickContext& ctx, int stride) {
  sim::World& w = ctx.GetWorld();
  return monitor::EpisodeLog(w.Model(), w.Field(), w.Ball(), KickLogOptions(ctx, stride));
}

}  // namespace

void AddLogFlags(CLI::App* cmd, LogFlags& f, const std::string& flag, const std::string& what) {
  cmd->add_option(flag, f.path, what + " as a SimSpark monitor log (RoboViz plays it; .gz: gzipped)");
  cmd->add_option("--log-step", f.step_s,
                  "seconds between logged states, a multiple of the 0.02 s cycle (default 0.02)");
}

int CheckLogFlags(const LogFlags& f, const std::string& flag, double cycle_s) {
  const int stride = monitor::LogStride("--log-step", f.step_s, cycle_s);
  if (f.path.empty()) return stride;
  std::error_code ec;
  if (std::filesystem::is_directory(f.path, ec))
    throw core::InputError(flag + ": '" + f.path + "': expected a file name, not a folder");
  RequireWritableFolder(flag, f.path);
  return stride;
}

void LogKicks(sim::KickContext& ctx, const std::vector<sim::KickScenario>& scenarios,
              const LogFlags& flags, int stride) {
  monitor::EpisodeLog log = MakeKickLog(ctx, stride);
  for (sim::KickScenario s : scenarios) {
    s.record = true;
    log.AddKick(ctx.Run(s));
  }
  monitor::WriteMonitorLog(flags.path, log.Writer().Text());
}

void LogDive(const sim::World& world, const sim::DiveTrialResult& r, const LogFlags& flags, int stride) {
  monitor::EpisodeLogOptions o;
  o.robots = {{true, 1}};
  o.team_left = "goalie";
  o.cycle_s = world.Physics().step_s;
  o.stride = stride;
  monitor::EpisodeLog log(world.Model(), world.Field(), world.Ball(), o);
  log.AddDive(r);
  monitor::WriteMonitorLog(flags.path, log.Writer().Text());
}

struct ChainLog::Impl {
  monitor::EpisodeLog log;
};

ChainLog::ChainLog(sim::KickContext& ctx, const LogFlags& flags, int stride)
    : ctx_(ctx), flags_(flags), impl_(new Impl{MakeKickLog(ctx, stride)}) {}
ChainLog::~ChainLog() = default;

void ChainLog::AddChain(const protocols::Stand& stand, double x, double y,
                        const std::function<double(double, double)>& aim, int max_kicks,
                        const std::function<std::uint64_t(int)>& seed_of_kick) {
  for (int k = 0; k < max_kicks; ++k) {
    sim::KickScenario s = protocols::ScenarioFor(stand, x, y, aim(x, y), seed_of_kick(k));
    s.record = true;
    const sim::KickOutcome out = ctx_.Run(s);
    impl_->log.AddKick(out);
    const learning::KickOutcomeLite lite = protocols::ToTransition(out);
    x = lite.final_x;
    y = lite.final_y;
    if (lite.terminal != learning::KickTerminal::kContinue) break;
  }
  ++chains_;
}

void ChainLog::Write() const { monitor::WriteMonitorLog(flags_.path, impl_->log.Writer().Text()); }

}  // namespace tools
