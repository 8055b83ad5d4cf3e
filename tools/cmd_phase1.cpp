// kicklab phase1: simulated annealing of the stand position (Radius, Offset), seed paper §II.A.
#include <chrono>
#include <cstdio>

#include "learning/annealing.h"
#include "learning/atomic_file.h"
#include "learning/rng.h"
#include "robot_models/input_error.h"
#include "sim/kick_stats.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/table_util.h"

namespace tools {
namespace {

struct Phase1Options {
  std::string skill = "ut";
  int iterations = 40;
  int kicks = 10;
  int final_kicks = 100;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out = "kick_stand.json";
  double t0 = 50.0, t1 = 0.5;
  bool quiet = false;
};

std::vector<sim::KickScenario> Scenarios(const Eigen::Vector2d& x, int count, std::uint64_t seed,
                                         std::uint64_t stream_base) {
  std::vector<sim::KickScenario> s(count);
  for (int k = 0; k < count; ++k) {
    s[k].radius_m = x.x();
    s[k].offset_m = x.y();
    s[k].seed = learning::Rng::ForStream(seed, stream_base + k).NextU64();
  }
  return s;
}

std::string TracePath(const std::string& out) { return out.substr(0, out.rfind(".json")) + "_trace.csv"; }

void Run(const Phase1Options& o) {
  RequireWritableFolder("--out", o.out);
  RequireWritableFolder("--out (its trace)", TracePath(o.out));
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = o.skill;
  sim::KickContext ctx(ctx_opts);
  learning::AnnealConfig cfg;
  cfg.iterations = o.iterations;
  cfg.initial_temperature = o.t0;
  cfg.final_temperature = o.t1;
  learning::ValidateAnnealConfig(cfg);

  // common random numbers: every state is judged on the same K placement errors (streams 0..K-1),
  // so the search compares stands rather than luck; the optimum is then re-measured on fresh ones
  const auto t_start = std::chrono::steady_clock::now();
  auto fitness = [&](const Eigen::Vector2d& x, int) {
    const auto outcomes = sim::RunKicks(ctx, Scenarios(x, o.kicks, o.seed, 0), o.jobs);
    return sim::SummarizeKicks(outcomes).fitness.mean;
  };
  auto progress = [&](const learning::AnnealTraceRow& row) {
    if (o.quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    const double eta = elapsed / (row.iteration + 1) * (o.iterations - row.iteration);
    std::fprintf(stderr,
                 "phase1: iteration %d/%d  T %.2f  current %.1f (R %.3f, O %.3f)  best %.1f "
                 "(R %.3f, O %.3f)  ETA %.0f s\n",
                 row.iteration, o.iterations, row.temperature, row.current_fitness,
                 row.current.x(), row.current.y(), row.best_fitness, row.best.x(), row.best.y(),
                 eta);
  };
  learning::Rng rng = learning::Rng::ForStream(o.seed, 1u << 30);
  const learning::AnnealResult result = learning::Anneal(cfg, fitness, rng, progress);

  const auto final_outcomes =
      sim::RunKicks(ctx, Scenarios(result.best, o.final_kicks, o.seed, 1u << 20), o.jobs);
  const sim::KickStats stats = sim::SummarizeKicks(final_outcomes);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  const std::string trace_path = TracePath(o.out);
  learning::WriteFileAtomically(trace_path, learning::AnnealTraceCsv(result.trace));
  nlohmann::json config = ContextConfig(ctx_opts);
  config["iterations"] = o.iterations;
  config["kicks_per_state"] = o.kicks;
  config["final_kicks"] = o.final_kicks;
  config["initial_temperature"] = o.t0;
  config["final_temperature"] = o.t1;
  config["radius_bounds_m"] = {cfg.lower.x(), cfg.upper.x()};
  config["offset_bounds_m"] = {cfg.lower.y(), cfg.upper.y()};
  config["fitness"] = "100*kickRange - 20*|kickOffset|; 0 on a fall or a miss";
  const nlohmann::json payload = {
      {"radius_m", result.best.x()},
      {"offset_m", result.best.y()},
      {"search_fitness", result.best_fitness},
      {"evaluations", result.evaluations},
      {"trace_csv", trace_path.substr(trace_path.rfind('/') + 1)},
      {"at_optimum", sim::KickStatsJson(stats)}};
  learning::WriteTable(o.out, MakeHeader(learning::TableKind::kPhase1, o.seed, config, ctx), payload);
  std::printf("phase1: Radius %.4f m, Offset %.4f m; over %d fresh kicks: kickRange %.3f ± %.3f m, "
              "kickOffset %.3f ± %.3f m, fitness %.1f, falls %d, misses %d; %.0f s; wrote %s\n",
              result.best.x(), result.best.y(), stats.trials, stats.kick_range_m.mean,
              stats.kick_range_m.sd, stats.kick_offset_m.mean, stats.kick_offset_m.sd,
              stats.fitness.mean, stats.falls, stats.misses, wall, o.out.c_str());
}

}  // namespace

void AddPhase1Command(CLI::App& app) {
  auto o = std::make_shared<Phase1Options>();
  auto* cmd = app.add_subcommand("phase1", "simulated annealing of the kick stand (Radius, Offset)");
  cmd->add_option("--skill", o->skill, "ut | fast | FILE.skl (default ut)");
  cmd->add_option("--iterations", o->iterations, "annealing moves (default 40)")->check(CLI::Range(1, 100000));
  cmd->add_option("--kicks", o->kicks, "kicks per state (default 10)")->check(CLI::Range(1, 10000));
  cmd->add_option("--final-kicks", o->final_kicks, "fresh kicks at the optimum (default 100)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "seed (default 1)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--initial-temperature", o->t0, "in fitness units (default 50)");
  cmd->add_option("--final-temperature", o->t1, "in fitness units (default 0.5)");
  cmd->add_option("--out", o->out, "phase-1 table (default kick_stand.json); trace beside it");
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
