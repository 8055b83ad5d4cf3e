// kicklab phase2: tabular Q-learning of the kick angle per block (seed paper §II.B–F, Table I).
#include <chrono>
#include <cstdio>

#include "learning/kick_actions.h"
#include "learning/table_file.h"
#include "robot_models/input_error.h"
#include "sim/kick_batch.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/policy_eval.h"
#include "tools/policy_file.h"
#include "tools/scoring.h"
#include "tools/table_util.h"

namespace tools {
namespace {

struct Phase2Options {
  std::string stand = "kick_stand.json";
  std::string blocks = "table3";
  std::int64_t episodes = 2000;
  std::string goalie = "diving";
  std::string alpha = "1";  // a number in (0, 1], or "visits" for 1/n(s,a)
  double epsilon = 0.1, gamma = 0.9, initial_q = 0.0;
  double start_mouth_q = 0.0;
  int batch = 16;
  int max_kicks = 10;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out = "policy.json";
  std::int64_t checkpoint_every = 0;
  bool resume = false;
  int eval_kicks = 20;
  bool exact = false;
  bool quiet = false;
};

// the simulator seed of one kick: a function of the run seed, the episode and the kick only
std::uint64_t KickSeed(std::uint64_t seed, std::int64_t episode, int kick) {
  return learning::Rng::ForStream(seed ^ 0x9e3779b97f4a7c15ULL,
                                  static_cast<std::uint64_t>(episode) * 64 + kick)
      .NextU64();
}

void Run(const Phase2Options& o) {
  RequireWritableFolder("--out", o.out);
  const Stand stand = ReadStand(o.stand);
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = stand.skill;
  ctx_opts.wind_up_cache = !o.exact;
  ctx_opts.goalie = sim::ParseGoalieMode(o.goalie);
  sim::KickContext ctx(ctx_opts);
  const learning::FieldGrid grid;
  learning::QLearnerConfig cfg;
  cfg.epsilon = o.epsilon;
  cfg.gamma = o.gamma;
  if (o.alpha == "visits") {
    cfg.alpha_by_visits = true;
  } else {
    const auto a = ParseNumberList("--alpha", o.alpha, 1);
    cfg.alpha = a[0];
    if (!(cfg.alpha > 0.0 && cfg.alpha <= 1.0))
      throw robot_models::InputError("--alpha: expected a number in (0, 1] or 'visits', got '" + o.alpha + "'");
  }
  cfg.initial_q = o.initial_q;
  cfg.start_mouth_q = o.start_mouth_q;
  cfg.batch_size = o.batch;
  cfg.max_kicks_per_episode = o.max_kicks;
  learning::ValidateQLearnerConfig(cfg);
  const std::vector<int> blocks = ParseBlocks(o.blocks, grid);

  nlohmann::json config = ContextConfig(ctx_opts);
  config["stand"] = {{"radius_m", stand.radius_m}, {"offset_m", stand.offset_m},
                     {"physics_fingerprint", stand.fingerprint}};
  config["blocks"] = o.blocks;
  config["episodes"] = o.episodes;
  config["epsilon"] = o.epsilon;
  config["gamma"] = o.gamma;
  if (cfg.alpha_by_visits) config["alpha"] = "visits";
  else config["alpha"] = cfg.alpha;
  config["initial_q"] = o.initial_q;
  config["start_mouth_q"] = o.start_mouth_q;
  config["batch_size"] = o.batch;
  config["max_kicks_per_episode"] = o.max_kicks;
  config["actions"] = learning::kNumActions;
  config["grid"] = {grid.Columns(), grid.Rows()};
  config["eval_kicks"] = o.eval_kicks;

  const std::string checkpoint = o.out + ".checkpoint.json";
  learning::QLearner learner =
      o.resume ? ReadLearnerCheckpoint(checkpoint, config, o.seed)
               : learning::QLearner(cfg, grid, blocks, o.seed);
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t at_start = learner.EpisodesCompleted();
  std::int64_t next_checkpoint =
      o.checkpoint_every > 0 ? (at_start / o.checkpoint_every + 1) * o.checkpoint_every : -1;
  while (!learner.Done(o.episodes)) {
    const auto requests = learner.ProposeKicks(o.episodes);
    if (requests.empty()) break;
    std::vector<sim::KickScenario> scenarios;
    for (const auto& r : requests)
      scenarios.push_back(
          ScenarioFor(stand, r.ball_x, r.ball_y, r.angle, KickSeed(o.seed, r.episode, r.kick)));
    const auto outcomes = sim::RunKicks(ctx, scenarios, o.jobs);
    std::vector<learning::KickOutcomeLite> lite;
    for (const auto& out : outcomes) lite.push_back(ToLite(out));
    learner.ApplyOutcomes(lite);
    if (next_checkpoint > 0 && learner.EpisodesCompleted() >= next_checkpoint) {
      WriteLearnerCheckpoint(checkpoint, learner, MakeHeader(learning::TableKind::kCheckpoint,
                                                             o.seed, config, ctx));
      next_checkpoint += o.checkpoint_every;
    }
    if (!o.quiet) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double done = static_cast<double>(learner.EpisodesCompleted() - at_start);
      const double eta = done > 0 ? el / done * (o.episodes - learner.EpisodesCompleted()) : 0;
      std::fprintf(stderr, "phase2: episodes %lld/%lld  kicks %lld  goal rate (last 100) %.1f %%  ETA %.0f s\n",
                   static_cast<long long>(learner.EpisodesCompleted()),
                   static_cast<long long>(o.episodes), static_cast<long long>(learner.Kicks()),
                   100.0 * learner.RecentGoalRate(), eta);
    }
  }
  // a fixed-seed greedy check per start block, for `kicklab regress`
  std::vector<int> check_blocks(blocks.begin(), blocks.begin() + std::min<std::size_t>(blocks.size(), 64));
  const nlohmann::json evaluated =
      EvaluateGreedy(ctx, learner.Table(), stand, check_blocks, o.eval_kicks, o.seed, o.jobs);
  WritePolicy(o.out, learner, blocks, stand, evaluated,
              MakeHeader(learning::TableKind::kPolicy, o.seed, config, ctx));
  std::printf("phase2: %lld episodes, %lld kicks, %lld goals (%.1f %%); wrote %s\n",
              static_cast<long long>(learner.EpisodesCompleted()),
              static_cast<long long>(learner.Kicks()), static_cast<long long>(learner.Goals()),
              100.0 * learner.Goals() / std::max<std::int64_t>(1, learner.EpisodesCompleted()),
              o.out.c_str());
}

}  // namespace

void AddPhase2Command(CLI::App& app) {
  auto o = std::make_shared<Phase2Options>();
  auto* cmd = app.add_subcommand("phase2", "Q-learning of the kick angle per block");
  cmd->add_option("--stand", o->stand, "phase-1 table (default kick_stand.json)");
  cmd->add_option("--blocks", o->blocks, "table3 | all | X,Y[;X,Y...] start blocks (default table3)");
  cmd->add_option("--episodes", o->episodes, "episodes in all (default 2000)")->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  cmd->add_option("--goalie", o->goalie, "diving | standing | none (default diving)");
  cmd->add_option("--alpha", o->alpha, "learning rate in (0, 1], 1 = the paper's rule, or 'visits' = 1/n(s,a), the running mean (default 1)");
  cmd->add_option("--epsilon", o->epsilon, "exploration (default 0.1)");
  cmd->add_option("--gamma", o->gamma, "discount (default 0.9)");
  cmd->add_option("--initial-q", o->initial_q, "initial Q of block states (default 0)");
  cmd->add_option("--start-mouth-q", o->start_mouth_q, "initial Q of the start blocks' angles aimed into the goal mouth (default 0: off; e.g. 110.5, above every reward)");
  cmd->add_option("--batch", o->batch, "episodes in flight per round (default 16; part of the result)")->check(CLI::Range(1, 4096));
  cmd->add_option("--max-kicks", o->max_kicks, "kicks per episode before it ends unscored (default 10)")->check(CLI::Range(1, 100));
  cmd->add_option("--seed", o->seed, "seed (default 1)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", o->out, "policy table (default policy.json; Q-table sidecar beside it)");
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "write OUT.checkpoint.json every N episodes")->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  cmd->add_flag("--resume", o->resume, "continue from OUT.checkpoint.json");
  cmd->add_option("--eval-kicks", o->eval_kicks, "greedy check kicks per start block, stored for regress (default 20)")->check(CLI::Range(1, 100000));
  cmd->add_flag("--exact-wind-up", o->exact, "simulate every kick's wind-up instead of replaying the cached one");
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
