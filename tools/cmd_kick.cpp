// kicklab kick: N kicks of one skill from one stand, with the placement noise, as statistics.
#include <algorithm>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "monitor/kick_logs.h"
#include "sim/kick_context.h"
#include "sim/kick_placements.h"
#include "sim/kick_series.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/log_flags.h"

namespace tools {
namespace {

struct KickOptions : KickFlags {
  int trials = 10;
  std::uint64_t seed = 1;
  int jobs = 0;
  bool json = false;
  bool no_noise = false;
  bool cached = false;
  LogFlags log;
  int log_trials = 0;  // 0: every trial
  std::string placements;  // CSV dx_m,dy_m,dyaw_deg: exact placements instead of noise and --trials
  std::string trace;       // one kick's server-format trace
};

void Run(const KickOptions& o) {
  const int log_stride = CheckLogFlags(o.log, "--log", sim::PhysicsSpec{}.step_s);
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = o.skill;
  ctx_opts.goalie = sim::ParseGoalieMode(o.goalie, "--goalie");
  ctx_opts.wind_up_cache = o.cached;
  const auto ball = CheckKickFlags(o);
  // all input is checked before anything runs or is written
  std::vector<sim::Placement> placements;
  if (!o.placements.empty()) placements = sim::ReadPlacements(o.placements);
  sim::KickScenario stand;
  stand.ball = {ball[0], ball[1]};
  stand.radius_m = o.radius;
  stand.offset_m = o.offset;
  stand.kick_angle_rad = o.angle;
  if (o.no_noise) stand.noise = {0, 0};
  const std::vector<sim::KickScenario> scenarios =
      sim::KickSeriesScenarios(stand, o.trials, o.seed, placements);
  if (!o.trace.empty()) {
    if (scenarios.size() != 1)
      throw core::InputError("--trace: " + std::to_string(scenarios.size()) +
                                     " kicks: expected one (--trials 1 or one placement row)");
    RequireWritableFolder("--trace", o.trace);
  }
  sim::KickContext ctx(ctx_opts);
  sim::KickSeries series = sim::RunKickSeries(ctx, scenarios, o.jobs, !o.trace.empty());
  if (series.trace) {
    series.trace->comments = {
        "kicklab kick, skill " + o.skill + ": " + CommandLine(),
        "columns and frames as the server's simspark_trace_*.csv; t_s = simulated time since the "
        "placement (state after the step); t_rel_s = 0: the percept the first kick frame is "
        "computed from"};
    core::WriteFileAtomically(o.trace, sim::TraceCsv(*series.trace));
  }
  if (!o.log.path.empty()) {
    const int all = static_cast<int>(scenarios.size());  // --trials, or one per placement
    const int n = o.log_trials > 0 ? std::min(o.log_trials, all) : all;
    monitor::LogKicks(ctx, std::vector<sim::KickScenario>(scenarios.begin(), scenarios.begin() + n),
                      o.log.path, log_stride);
  }
  if (o.json) {
    const nlohmann::json j =
        sim::KickSeriesJson(series, placements, ctx.GetWorld().Ball().radius_m);
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  const sim::KickStats& stats = series.stats;
  std::printf("skill %s, radius %.4f m, offset %.4f m, angle %.4f rad, %d trials\n", o.skill.c_str(),
              o.radius, o.offset, o.angle, stats.trials);
  auto line = [](const char* name, const core::Summary& s) {
    std::printf("  %-18s mean %8.3f  sd %7.3f  min %8.3f  max %8.3f\n", name, s.mean, s.sd, s.min,
                s.max);
  };
  line("kick_range_m", stats.kick_range_m);
  line("kick_offset_m", stats.kick_offset_m);
  line("fitness", stats.fitness);
  line("time_to_contact_s", stats.time_to_contact_s);
  line("max_ball_height_m", stats.max_ball_height_m);
  std::printf("  falls %d, misses %d, goalie touched %d, goalie dived %d\n  ended:", stats.falls,
              stats.misses, stats.goalie_touched, stats.goalie_dived);
  for (const auto& [name, n] : stats.terminals) std::printf(" %s %d", name.c_str(), n);
  std::printf("\n");
}

}  // namespace

void AddKickCommand(CLI::App& app) {
  auto o = std::make_shared<KickOptions>();
  auto* cmd = app.add_subcommand("kick", "run N kicks from a stand position and print statistics");
  AddKickFlags(cmd, *o);
  auto* trials = cmd->add_option("--trials", o->trials, "number of kicks (default 10)")
                     ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "seed of the placement noise (default 1)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--no-noise", o->no_noise, "place exactly, without the kick-start tolerance");
  cmd->add_flag("--cached-wind-up", o->cached, "replay the striker's wind-up from a cache (as phase2 does)");
  cmd->add_option("--placements", o->placements,
                  "CSV dx_m,dy_m,dyaw_deg: one kick per row at exactly that placement error "
                  "(server convention; replaces the noise and --trials); --json adds trials_detail")
      ->excludes(trials);
  cmd->add_option("--trace", o->trace,
                  "write one kick's per-cycle trace in the server's simspark_trace_*.csv format");
  cmd->add_flag("--json", o->json, "print one JSON object");
  AddLogFlags(cmd, o->log, "--log", "write the trials, one after another,");
  cmd->add_option("--log-trials", o->log_trials, "with --log, only the first N trials (default: all)")
      ->check(CLI::Range(1, 1000000));
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
