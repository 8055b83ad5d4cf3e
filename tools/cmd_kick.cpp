// kicklab kick: N kicks of one skill from one stand, with the placement noise, as statistics.
#include <cstdio>

#include "learning/rng.h"
#include "robot_models/input_error.h"
#include "sim/kick_batch.h"
#include "sim/kick_stats.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct KickOptions : KickFlags {
  int trials = 10;
  std::uint64_t seed = 1;
  int jobs = 0;
  bool json = false;
  bool no_noise = false;
  bool cached = false;
};

void Run(const KickOptions& o) {
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = o.skill;
  ctx_opts.goalie = sim::ParseGoalieMode(o.goalie);
  ctx_opts.wind_up_cache = o.cached;
  sim::KickContext ctx(ctx_opts);
  const auto ball = CheckKickFlags(o);
  std::vector<sim::KickScenario> scenarios;
  for (int t = 0; t < o.trials; ++t) {
    sim::KickScenario s;
    s.ball = {ball[0], ball[1]};
    s.radius_m = RequireFinite("--radius", o.radius);
    s.offset_m = RequireFinite("--offset", o.offset);
    s.kick_angle_rad = RequireFinite("--angle", o.angle);
    if (o.no_noise) s.noise = {0, 0};
    s.seed = learning::Rng::ForStream(o.seed, t).NextU64();
    scenarios.push_back(s);
  }
  const auto outcomes = sim::RunKicks(ctx, scenarios, o.jobs);
  const sim::KickStats stats = sim::SummarizeKicks(outcomes);
  if (o.json) {
    std::printf("%s\n", sim::KickStatsJson(stats).dump().c_str());
    return;
  }
  std::printf("skill %s, radius %.4f m, offset %.4f m, angle %.4f rad, %d trials\n", o.skill.c_str(),
              o.radius, o.offset, o.angle, stats.trials);
  auto line = [](const char* name, const learning::Summary& s) {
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
  cmd->add_option("--trials", o->trials, "number of kicks (default 10)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "seed of the placement noise (default 1)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--no-noise", o->no_noise, "place exactly, without the kick-start tolerance");
  cmd->add_flag("--cached-wind-up", o->cached, "replay the striker's wind-up from a cache (as phase2 does)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
