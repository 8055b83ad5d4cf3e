// kicklab evaluate --table3: the seed paper's Table III protocol in physics, beside the paper.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "learning/atomic_file.h"
#include "learning/baseline.h"
#include "learning/kick_actions.h"
#include "robot_models/input_error.h"
#include "sim/kick_batch.h"
#include "sim/physics_fingerprint.h"
#include "tools/angle_bound.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/monitor_log_cli.h"
#include "tools/policy_file.h"
#include "tools/table_util.h"

namespace tools {
namespace {

struct EvaluateOptions {
  std::string policy = "policy.json";
  bool table3 = false;
  std::string points;  // optional subset "X,Y;X,Y" of the Table III points
  std::string goalie;  // default: the goalie the policy was learned against
  int set_kicks = 10;
  int test_kicks = 100;
  int max_kicks = 10;
  int angle_bound_kicks = 0;  // > 0: also the best fixed angle's single-kick rate (angle_bound.h)
  int bound_stride = 4;       // every 4th action: 2° apart
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out = "report.json";
  bool exact = false;
  bool quiet = false;
  LogFlags log;                // --log-chains: a monitor log of a few learned chains
  int log_chains_per_point = 1;
};

std::uint64_t Seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return learning::Rng::ForStream(seed, (a << 40) ^ (b << 20) ^ c).NextU64();
}

// many kick chains at once, one kick of every live chain per round; a chain ends on a goal, a
// failure, or after max_kicks kicks
struct Chain {
  double x, y;
  int kicks = 0;
  bool done = false, scored = false;
};
using AimFn = std::function<double(double x, double y)>;

void RunChains(sim::KickContext& ctx, const Stand& stand, std::vector<Chain>& chains,
               const AimFn& aim, int max_kicks, std::uint64_t seed, int jobs) {
  for (int round = 0; round < max_kicks; ++round) {
    std::vector<int> live;
    std::vector<sim::KickScenario> scenarios;
    for (int i = 0; i < static_cast<int>(chains.size()); ++i) {
      if (chains[i].done) continue;
      live.push_back(i);
      scenarios.push_back(ScenarioFor(stand, chains[i].x, chains[i].y, aim(chains[i].x, chains[i].y),
                                      Seed(seed, i, round, 7)));
    }
    if (live.empty()) return;
    const auto outcomes = sim::RunKicks(ctx, scenarios, jobs);
    for (std::size_t k = 0; k < live.size(); ++k) {
      Chain& c = chains[live[k]];
      const learning::KickOutcomeLite lite = ToLite(outcomes[k]);
      ++c.kicks;
      c.x = lite.final_x;
      c.y = lite.final_y;
      if (lite.terminal == learning::KickTerminal::kGoal) c.done = c.scored = true;
      if (lite.terminal == learning::KickTerminal::kFail) c.done = true;
    }
  }
}

// the goalie's y as the hand-coded striker perceives it at kick time: its positioning point
double GoalieY(sim::KickContext& ctx, double bx, double by) {
  if (ctx.Setup().goalie_mode != sim::GoalieMode::kDiving) return 0.0;
  return sim::Goalie::PositionFor({bx, by}, ctx.GetWorld().Field().HalfLength(),
                                  ctx.Setup().goalie_spec.distance_from_line_m, nullptr)
      .y();
}

void Run(const EvaluateOptions& o) {
  if (!o.table3) throw robot_models::InputError("evaluate: expected --table3 (the only protocol)");
  RequireWritableFolder("--out", o.out);
  const int log_stride = CheckLogFlags(o.log, "--log-chains", sim::PhysicsSpec{}.step_s);
  const Policy policy = ReadPolicy(o.policy);
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = policy.stand.skill;
  ctx_opts.wind_up_cache = !o.exact;
  ctx_opts.goalie = sim::ParseGoalieMode(o.goalie.empty() ? policy.goalie : o.goalie);
  sim::KickContext ctx(ctx_opts);
  std::unique_ptr<ChainLog> chain_log;
  if (!o.log.path.empty()) chain_log = std::make_unique<ChainLog>(ctx, o.log, log_stride);
  const std::string fingerprint = sim::PhysicsFingerprint(ctx);
  if (fingerprint != policy.header.physics_fingerprint)
    std::fprintf(stderr, "evaluate: note: %s was learned under physics fingerprint %s, this run is "
                 "%s (another goalie, cache setting or physics; `kicklab regress` shows the "
                 "drift)\n", o.policy.c_str(), policy.header.physics_fingerprint.c_str(),
                 fingerprint.c_str());
  const learning::FieldGrid grid;

  std::vector<TablePoint> points;
  if (o.points.empty()) {
    points = Table3Points();
  } else {
    for (int b : ParseBlocks(o.points, grid)) {
      bool found = false;
      for (const auto& p : Table3Points())
        if (grid.BlockContaining(p.x, p.y) == b) points.push_back(p), found = true;
      if (!found) throw robot_models::InputError("--points: expected Table III points (X in 10..13, Y in {0, 2})");
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json entries = nlohmann::json::array();
  for (std::size_t pi = 0; pi < points.size(); ++pi) {
    const TablePoint& p = points[pi];
    const int block = grid.BlockContaining(p.x, p.y);
    // successful parameter sets: angles that score in every one of set_kicks test kicks (an angle
    // is dropped at its first miss, so most cost one kick)
    std::vector<char> alive(learning::kNumActions, 1);
    int set_kick_count = 0;
    for (int k = 0; k < o.set_kicks; ++k) {
      std::vector<int> angles;
      std::vector<sim::KickScenario> scenarios;
      for (int a = 0; a < learning::kNumActions; ++a) {
        if (!alive[a]) continue;
        learning::Rng rng(Seed(o.seed, pi, a, k));
        const auto ball = grid.UniformPointIn(block, rng);
        angles.push_back(a);
        scenarios.push_back(ScenarioFor(policy.stand, ball.x(), ball.y(),
                                        learning::AngleOfAction(a), rng.NextU64()));
      }
      const auto outcomes = sim::RunKicks(ctx, scenarios, o.jobs);
      set_kick_count += static_cast<int>(outcomes.size());
      for (std::size_t i = 0; i < outcomes.size(); ++i)
        if (ToLite(outcomes[i]).terminal != learning::KickTerminal::kGoal) alive[angles[i]] = 0;
    }
    int successful = 0;
    for (char a : alive) successful += a;

    // the learned greedy policy and the hand-coded kick from the same random starts
    std::vector<Chain> starts;
    for (int t = 0; t < o.test_kicks; ++t) {
      learning::Rng rng(Seed(o.seed + 1, pi, t, 0));
      const auto ball = grid.UniformPointIn(block, rng);
      starts.push_back(Chain{ball.x(), ball.y()});
    }
    std::vector<Chain> learned = starts, handcoded = starts;
    const AimFn learned_aim = [&](double x, double y) {
      const int b = grid.BlockOf(x, y);
      return learning::AngleOfAction(b < 0 ? learning::kStraightAction : policy.table.GreedyAction(b));
    };
    const std::uint64_t chain_seed = Seed(o.seed + 2, pi, 0, 0);
    RunChains(ctx, policy.stand, learned, learned_aim, o.max_kicks, chain_seed, o.jobs);
    // the first chains again, recorded (RunChains's seeds; without the cache the same kicks)
    for (int i = 0; chain_log && i < std::min<int>(o.log_chains_per_point, starts.size()); ++i)
      chain_log->AddChain(policy.stand, starts[i].x, starts[i].y, learned_aim, o.max_kicks,
                          [&](int kick) { return Seed(chain_seed, i, kick, 7); });
    RunChains(ctx, policy.stand, handcoded, [&](double x, double y) {
      return learning::HandCodedKick(x, y, GoalieY(ctx, x, y)).angle;
    }, o.max_kicks, Seed(o.seed + 2, pi, 0, 0), o.jobs);
    auto rate = [](const std::vector<Chain>& cs) {
      int s = 0;
      for (const auto& c : cs) s += c.scored ? 1 : 0;
      return cs.empty() ? 0.0 : 100.0 * s / cs.size();
    };
    int test_kicks = 0;
    for (const auto& c : learned) test_kicks += c.kicks;
    const auto centre = grid.Centre(block);
    nlohmann::json entry = {{"x", p.x}, {"y", p.y}, {"block", block},
                            {"block_centre", {centre.x(), centre.y()}},
                            {"successful_parameter_sets", successful},
                            {"learned_success_rate", rate(learned)},
                            {"handcoded_success_rate", rate(handcoded)},
                            {"kicks", o.test_kicks},
                            {"learned_kicks_total", test_kicks},
                            {"parameter_set_kicks_total", set_kick_count},
                            {"paper", {{"successful_parameter_sets", p.paper_successful_sets},
                                       {"success_rate", p.paper_success_rate},
                                       {"handcoded_success_rate", p.paper_handcoded_rate}}}};
    if (o.angle_bound_kicks > 0) {
      const AngleBound bound = BestFixedAngle(ctx, policy.stand, grid, block, o.angle_bound_kicks,
                                              o.bound_stride, Seed(o.seed + 3, pi, 0, 0), o.jobs);
      entry["best_angle_success_rate"] = bound.best_rate;
      entry["best_angle_rad"] = bound.best_angle_rad;
      entry["best_angle_fresh_success_rate"] = bound.fresh_rate;
      entry["best_angle_candidates"] = bound.angles;
      entry["best_angle_kicks_total"] = bound.kicks_total;
    }
    entries.push_back(entry);
    if (!o.quiet) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "evaluate: point %zu/%zu (%.1f, %.0f): sets %d, learned %.1f %%, "
                   "hand-coded %.1f %%  ETA %.0f s\n", pi + 1, points.size(), p.x, p.y, successful,
                   rate(learned), rate(handcoded), el / (pi + 1) * (points.size() - pi - 1));
    }
  }
  nlohmann::json config = ContextConfig(ctx_opts);
  config["policy"] = o.policy;
  config["policy_fingerprint"] = policy.header.physics_fingerprint;
  config["set_kicks"] = o.set_kicks;
  config["test_kicks"] = o.test_kicks;
  config["max_kicks"] = o.max_kicks;
  config["angle_bound_kicks"] = o.angle_bound_kicks;
  config["bound_stride"] = o.bound_stride;
  const nlohmann::json payload = {{"goalie", sim::GoalieModeName(ctx_opts.goalie)},
                                  {"rates_unit", "percent"},
                                  {"points", entries}};
  learning::WriteTable(o.out, MakeHeader(learning::TableKind::kReport, o.seed, config, ctx), payload);

  std::ostringstream md;
  md << "# Table III in kicklab (goalie: " << sim::GoalieModeName(ctx_opts.goalie) << ")\n\n"
     << "Made by `" << CommandLine() << "`. Rates in percent; kicklab's learned and hand-coded rates "
     << "over " << o.test_kicks << " kicks from random ball positions in the block.";
  const bool bound = o.angle_bound_kicks > 0;
  if (bound)
    md << " Best fixed angle: the best single-kick rate of any one angle (angles "
       << o.bound_stride * learning::kActionStep * 180 / M_PI << "° apart, aimed within 1 m of the "
       << "mouth, " << o.angle_bound_kicks << " kicks each), the ceiling on a block's first kick; "
       << "fresh: that angle over as many new kicks (the best of many noisy rates reads high).";
  md << "\n\n| X | Y | sets (paper) | sets (kicklab) | learned % (paper) | learned % (kicklab) | "
        "hand-coded % (paper) | hand-coded % (kicklab) |"
     << (bound ? " best fixed angle % (kicklab) | fresh % (kicklab) |\n" : "\n")
     << "|---|---|---|---|---|---|---|---|" << (bound ? "---|---|\n" : "\n");
  md.setf(std::ios::fixed);
  md.precision(1);
  for (const auto& e : entries) {
    md << "| " << e["x"].get<double>() << " | " << e["y"].get<double>() << " | "
       << e["paper"]["successful_parameter_sets"].get<int>() << " | "
       << e["successful_parameter_sets"].get<int>() << " | "
       << e["paper"]["success_rate"].get<double>() << " | " << e["learned_success_rate"].get<double>()
       << " | " << e["paper"]["handcoded_success_rate"].get<double>() << " | "
       << e["handcoded_success_rate"].get<double>() << " |";
    if (bound)
      md << " " << e["best_angle_success_rate"].get<double>() << " | "
         << e["best_angle_fresh_success_rate"].get<double>() << " |";
    md << "\n";
  }
  if (chain_log) chain_log->Write();
  const std::string md_path = o.out.substr(0, o.out.rfind(".json")) + ".md";
  learning::WriteFileAtomically(md_path, md.str());
  std::printf("%s", md.str().c_str());
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  auto* cmd = app.add_subcommand("evaluate", "evaluate a policy as the seed paper's Table III");
  cmd->add_option("--policy", o->policy, "phase-2 policy (default policy.json)");
  cmd->add_flag("--table3", o->table3, "the Table III protocol (required)");
  cmd->add_option("--points", o->points, "a subset of the Table III points, X,Y[;X,Y...]");
  cmd->add_option("--goalie", o->goalie, "diving | standing | none (default: the policy's)");
  cmd->add_option("--set-kicks", o->set_kicks, "test kicks per parameter set (default 10)")->check(CLI::Range(1, 1000));
  cmd->add_option("--test-kicks", o->test_kicks, "kicks for the success rates (default 100)")->check(CLI::Range(1, 100000));
  cmd->add_option("--max-kicks", o->max_kicks, "kicks per chain (default 10)")->check(CLI::Range(1, 100));
  cmd->add_option("--angle-bound", o->angle_bound_kicks,
                  "also kick every candidate angle K times and report the best fixed angle's rate "
                  "(default 0: off)")->check(CLI::Range(0, 10000));
  cmd->add_option("--bound-stride", o->bound_stride,
                  "with --angle-bound, every S-th action (default 4: 2 degrees apart)")->check(CLI::Range(1, 90));
  cmd->add_option("--seed", o->seed, "seed (default 1)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", o->out, "report table (default report.json; report.md beside it)");
  cmd->add_flag("--exact-wind-up", o->exact, "simulate every kick's wind-up instead of replaying the cached one");
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  AddLogFlags(cmd, o->log, "--log-chains", "write the first learned chains of every point");
  cmd->add_option("--log-chains-per-point", o->log_chains_per_point,
                  "with --log-chains, chains per point (default 1)")->check(CLI::Range(1, 100000));
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
