// kicklab phase1: simulated annealing of the stand position (Radius, Offset), seed paper §II.A.
#include <cstdio>

#include "learning/protocols/phase1.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct Phase1Flags {
  std::string skill = "ut";
  std::string out = "kick_stand.json";
  bool quiet = false;
  protocols::Phase1Options run;
};

void Run(const Phase1Flags& f) {
  RequireWritableFolder("--out", f.out);
  RequireWritableFolder("--out (its trace)", protocols::Phase1TracePath(f.out));
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = f.skill;
  sim::KickContext ctx(ctx_opts);
  protocols::Phase1Options o = f.run;
  o.progress = !f.quiet;
  const protocols::Phase1Result r = protocols::RunPhase1(ctx, o);
  protocols::WritePhase1(f.out, o, r, ctx, CommandLine());
  const sim::KickStats& stats = r.at_optimum;
  std::printf("phase1: Radius %.4f m, Offset %.4f m; over %d fresh kicks: kickRange %.3f ± %.3f m, "
              "kickOffset %.3f ± %.3f m, fitness %.1f, falls %d, misses %d; %.0f s; wrote %s\n",
              r.search.best.x(), r.search.best.y(), stats.trials, stats.kick_range_m.mean,
              stats.kick_range_m.sd, stats.kick_offset_m.mean, stats.kick_offset_m.sd,
              stats.fitness.mean, stats.falls, stats.misses, r.wall_s, f.out.c_str());
}

}  // namespace

void AddPhase1Command(CLI::App& app) {
  auto f = std::make_shared<Phase1Flags>();
  protocols::Phase1Options& o = f->run;
  auto* cmd = app.add_subcommand("phase1", "simulated annealing of the kick stand (Radius, Offset)");
  cmd->add_option("--skill", f->skill, "ut | fast | FILE.skl (default ut)");
  cmd->add_option("--iterations", o.iterations, "annealing moves (default 40)")->check(CLI::Range(1, 100000));
  cmd->add_option("--kicks", o.kicks, "kicks per state (default 10)")->check(CLI::Range(1, 10000));
  cmd->add_option("--final-kicks", o.final_kicks, "fresh kicks at the optimum (default 100)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o.seed, "seed (default 1)");
  cmd->add_option("--jobs", o.jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--initial-temperature", o.initial_temperature, "in fitness units (default 50)");
  cmd->add_option("--final-temperature", o.final_temperature, "in fitness units (default 0.5)");
  cmd->add_option("--out", f->out, "phase-1 table (default kick_stand.json); trace beside it");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  cmd->callback([f] { Run(*f); });
}

}  // namespace tools
