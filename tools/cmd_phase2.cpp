// kicklab phase2: tabular Q-learning of the kick angle per block (seed paper §II.B–F, Table I).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/number_list.h"
#include "learning/protocols/phase2.h"
#include "learning/protocols/stand.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct Phase2Flags {
  std::string stand = "kick_stand.json";
  std::string goalie = "diving";
  std::string alpha = "1";  // a number in (0, 1], or "visits" for 1/n(s,a)
  std::string out = "policy.json";
  std::string grid = "60x30";
  std::string start_order = "random";
  std::string aim = "field";
  bool exact = false;
  bool quiet = false;
  protocols::Phase2Options run;
};

void Run(const Phase2Flags& f) {
  RequireWritableFolder("--out", f.out);
  const protocols::Stand stand = protocols::ReadStand(f.stand);
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = stand.skill;
  ctx_opts.wind_up_cache = !f.exact;
  ctx_opts.goalie = sim::ParseGoalieMode(f.goalie, "--goalie");
  sim::KickContext ctx(ctx_opts);
  protocols::Phase2Options o = f.run;
  o.learner.aim = learning::ParseAimFrame("--aim", f.aim);
  o.learner.start_order = learning::ParseStartOrder("--start-order", f.start_order);
  if (f.alpha == "visits") {
    o.learner.alpha_by_visits = true;
  } else {
    o.learner.alpha = core::ParseNumberList("--alpha", f.alpha, 1)[0];
    if (!(o.learner.alpha > 0.0 && o.learner.alpha <= 1.0))
      throw core::InputError("--alpha: expected a number in (0, 1] or 'visits', got '" + f.alpha + "'");
  }
  // CLI::Range lets a NaN through
  if (!std::isfinite(o.confirm.within_m))
    throw core::InputError("--confirm-within: expected metres in [0, 100], got " + std::to_string(o.confirm.within_m));
  o.checkpoint = f.out + ".checkpoint.json";
  o.progress = !f.quiet;
  o.command_line = CommandLine();
  protocols::KickMdp mdp(ctx, stand, learning::ParseGrid("--grid", f.grid));
  const protocols::Phase2Result r = protocols::RunPhase2(mdp, o);
  protocols::WritePhase2Policy(f.out, r, mdp, o.seed, CommandLine());
  const learning::QLearner& l = r.learner;
  std::printf("phase2: %lld episodes, %lld kicks, %lld goals (%.1f %%); wrote %s\n",
              static_cast<long long>(l.EpisodesCompleted()), static_cast<long long>(l.Kicks()),
              static_cast<long long>(l.Goals()),
              100.0 * l.Goals() / std::max<std::int64_t>(1, l.EpisodesCompleted()), f.out.c_str());
  if (o.confirm.chains > 0)
    std::printf("phase2: confirmed %d start blocks with %lld chains, %lld kicks; greedy changed in %d, "
                "unconfirmed in %d\n", r.confirmed.blocks, static_cast<long long>(r.confirmed.chains),
                static_cast<long long>(r.confirmed.kicks), r.confirmed.changed, r.confirmed.unsettled);
}

}  // namespace

void AddPhase2Command(CLI::App& app) {
  auto f = std::make_shared<Phase2Flags>();
  protocols::Phase2Options& o = f->run;
  learning::QLearnerConfig& l = o.learner;
  auto* cmd = app.add_subcommand("phase2", "Q-learning of the kick angle per block");
  cmd->add_option("--stand", f->stand, "phase-1 table (default kick_stand.json)");
  cmd->add_option("--blocks", o.blocks, "table3 | half | all | X,Y[;X,Y...] start blocks: the 14 Table III points, every block with centre x >= 0, every block, or the blocks of these points (default table3)");
  cmd->add_option("--grid", f->grid, "COLSxROWS, the MDP's uniform grid over the 30 m x 20 m field (default 60x30, the paper's)");
  cmd->add_option("--aim", f->aim, "field | goal: kick angles measured from the field's +x axis (the paper's) or from the bearing of the goal centre, so one angle per block aims at the same goal-line point from anywhere in it (default field)");
  cmd->add_flag("--gap-action", l.gap_action, "one more action after the angles: the hand-coded kick, aimed from the exact ball position at the larger gap beside the goalie (beyond the paper; with --aim goal the hand-coded chain is then one of the policies)");
  cmd->add_option("--start-order", f->start_order, "random | outward: episodes start uniformly over the start blocks (the paper's), or in one sweep from the goal outward (default random)");
  cmd->add_option("--episodes", o.episodes, "episodes in all (default 2000)")->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  cmd->add_option("--goalie", f->goalie, "diving | standing | none (default diving)");
  cmd->add_option("--alpha", f->alpha, "learning rate in (0, 1], 1 = the paper's rule, or 'visits' = 1/n(s,a), the running mean (default 1)");
  cmd->add_option("--epsilon", l.epsilon, "exploration (default 0.1)");
  cmd->add_option("--gamma", l.gamma, "discount (default 0.9)");
  cmd->add_option("--phi", l.reward.phi, "Eq. 4's phi: a goal earns 100 + phi * |ballY| (default 10, the paper's; 0: every goal earns 100, so Q is the discounted goal probability)");
  cmd->add_option("--initial-q", l.initial_q, "initial Q of block states (default 0)");
  cmd->add_option("--start-mouth-q", l.start_mouth_q, "initial Q of the start blocks' angles aimed into the goal mouth (default 0: off; e.g. 110.5, above every reward)");
  cmd->add_option("--batch", l.batch_size, "episodes in flight per round (default 16; part of the result)")->check(CLI::Range(1, 4096));
  cmd->add_option("--max-kicks", l.max_kicks_per_episode, "kicks per episode before it ends unscored (default 10)")->check(CLI::Range(1, 100));
  cmd->add_option("--seed", o.seed, "seed (default 1)");
  cmd->add_option("--jobs", o.jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", f->out, "policy table (default policy.json; Q-table sidecar beside it)");
  cmd->add_option("--checkpoint-every", o.checkpoint_every, "write OUT.checkpoint.json every N episodes")->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  cmd->add_flag("--resume", o.resume, "continue from OUT.checkpoint.json");
  cmd->add_option("--confirm", o.confirm.chains, "after training, confirm each start block's greedy choice: N fresh chains for each of its first --confirm-top actions in greedy order (and the gap kick), Q set to their mean discounted return, repeated while an unconfirmed action reads as high; a finished run is confirmed by resuming it with --confirm (default 0: off, the paper's; beyond the paper)")->check(CLI::Range(0, 100000));
  cmd->add_option("--confirm-top", o.confirm.top, "candidates per block for --confirm (default 8)")->check(CLI::Range(1, learning::NumActions(true)));
  cmd->add_option("--confirm-within", o.confirm.within_m, "confirm only the start blocks whose centre is within M metres of the goal centre (default 0: every start block)")->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--eval-kicks", o.eval_kicks, "greedy check kicks per start block, stored for regress (default 20)")->check(CLI::Range(1, 100000));
  cmd->add_flag("--exact-wind-up", f->exact, "simulate every kick's wind-up instead of replaying the cached one");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  cmd->callback([f] { Run(*f); });
}

}  // namespace tools
