#include "learning/protocols/phase1.h"

#include <cstdio>

#include "core/progress.h"
#include "core/atomic_file.h"
#include "learning/protocols/table_header.h"
#include "core/seed_streams.h"

namespace protocols {

std::vector<sim::KickScenario> Phase1Kicks(double radius_m, double offset_m, int count,
                                           std::uint64_t seed, std::uint64_t stream_base) {
  std::vector<sim::KickScenario> s(count);
  for (int k = 0; k < count; ++k) {
    s[k].radius_m = radius_m;
    s[k].offset_m = offset_m;
    s[k].seed = core::TrialSeed(seed, stream_base + k);
  }
  return s;
}

Phase1Result RunPhase1(sim::KickContext& ctx, const Phase1Options& o) {
  Phase1Result r;
  r.config.iterations = o.iterations;
  r.config.initial_temperature = o.initial_temperature;
  r.config.final_temperature = o.final_temperature;
  learning::ValidateAnnealConfig(r.config);

  const core::Progress progress(o.progress);
  auto fitness = [&](const Eigen::Vector2d& x, int) {
    const auto kicks = Phase1Kicks(x.x(), x.y(), o.kicks, o.seed, core::kPhase1Search);
    return sim::SummarizeKicks(sim::RunKicks(ctx, kicks, o.jobs)).fitness.mean;
  };
  auto on_row = [&](const learning::AnnealTraceRow& row) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "phase1: iteration %d/%d  T %.2f  current %.1f (R %.3f, O %.3f)  best %.1f "
                  "(R %.3f, O %.3f)",
                  row.iteration, o.iterations, row.temperature, row.current_fitness,
                  row.current.x(), row.current.y(), row.best_fitness, row.best.x(), row.best.y());
    progress.Report(line, row.iteration + 1, o.iterations + 1);
  };
  core::Rng rng = core::Rng::ForStream(o.seed, core::kPhase1Anneal);
  r.search = learning::Anneal(r.config, fitness, rng, on_row);

  const auto final_kicks =
      Phase1Kicks(r.search.best.x(), r.search.best.y(), o.final_kicks, o.seed, core::kPhase1Final);
  r.at_optimum = sim::SummarizeKicks(sim::RunKicks(ctx, final_kicks, o.jobs));
  r.wall_s = progress.ElapsedSeconds();
  return r;
}

std::string Phase1TracePath(const std::string& out) {
  return out.substr(0, out.rfind(".json")) + "_trace.csv";
}

void WritePhase1(const std::string& out, const Phase1Options& o, const Phase1Result& r,
                 const sim::KickContext& ctx, const std::string& command_line) {
  const std::string trace_path = Phase1TracePath(out);
  core::WriteFileAtomically(trace_path, learning::AnnealTraceCsv(r.search.trace));
  nlohmann::json config = ContextConfig(ctx.Options());
  config["iterations"] = o.iterations;
  config["kicks_per_state"] = o.kicks;
  config["final_kicks"] = o.final_kicks;
  config["initial_temperature"] = o.initial_temperature;
  config["final_temperature"] = o.final_temperature;
  config["radius_bounds_m"] = {r.config.lower.x(), r.config.upper.x()};
  config["offset_bounds_m"] = {r.config.lower.y(), r.config.upper.y()};
  config["fitness"] = "100*kickRange - 20*|kickOffset|; 0 on a fall or a miss";
  const nlohmann::json payload = {
      {"radius_m", r.search.best.x()},
      {"offset_m", r.search.best.y()},
      {"search_fitness", r.search.best_fitness},
      {"evaluations", r.search.evaluations},
      {"trace_csv", trace_path.substr(trace_path.rfind('/') + 1)},
      {"at_optimum", sim::KickStatsJson(r.at_optimum)}};
  learning::WriteTable(out, MakeHeader(learning::TableKind::kPhase1, o.seed, config, ctx, command_line),
                       payload);
}

}  // namespace protocols
