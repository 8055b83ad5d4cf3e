#include "learning/protocols/phase2.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "core/progress.h"
#include "learning/kick_actions.h"
#include "learning/protocols/chains.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/table3_points.h"
#include "learning/protocols/table_header.h"
#include "core/seed_streams.h"

namespace protocols {

nlohmann::json Phase2Config(const Phase2Options& o, const KickMdp& mdp) {
  const Stand& stand = mdp.GetStand();
  const learning::QLearnerConfig& cfg = o.learner;
  nlohmann::json config = ContextConfig(mdp.Context().Options());
  config["stand"] = {{"radius_m", stand.radius_m}, {"offset_m", stand.offset_m},
                     {"physics_fingerprint", stand.fingerprint}};
  config["blocks"] = o.blocks;
  config["episodes"] = o.episodes;
  config["epsilon"] = cfg.epsilon;
  config["gamma"] = cfg.gamma;
  if (cfg.alpha_by_visits) config["alpha"] = "visits";
  else config["alpha"] = cfg.alpha;
  // written only when not the paper's uniform starts, so older tables keep their meaning
  if (cfg.start_order == learning::QLearnerConfig::StartOrder::kOutward)
    config["start_order"] = "outward";
  if (cfg.aim != learning::AimFrame::kField) config["aim"] = learning::AimFrameName(cfg.aim);
  if (cfg.gap_action) config["gap_action"] = true;
  if (cfg.reward.phi != learning::RewardSpec{}.phi) config["reward_phi"] = cfg.reward.phi;
  config["initial_q"] = cfg.initial_q;
  config["start_mouth_q"] = cfg.start_mouth_q;
  config["batch_size"] = cfg.batch_size;
  config["max_kicks_per_episode"] = cfg.max_kicks_per_episode;
  config["actions"] = learning::NumActions(cfg.gap_action);
  config["grid"] = {mdp.Grid().Columns(), mdp.Grid().Rows()};
  config["eval_kicks"] = o.eval_kicks;
  if (o.confirm.chains > 0) {
    config["confirm_chains"] = o.confirm.chains;
    config["confirm_top"] = o.confirm.top;
    if (o.confirm.within_m > 0) config["confirm_within_m"] = o.confirm.within_m;
  }
  return config;
}

nlohmann::json TrainingConfig(nlohmann::json config) {
  for (const char* key : {"confirm_chains", "confirm_top", "confirm_within_m"}) config.erase(key);
  return config;
}

Phase2Result RunPhase2(KickMdp& mdp, const Phase2Options& options) {
  Phase2Options o = options;
  o.learner.sweep_episodes = o.episodes;  // an outward sweep spans the whole run
  learning::ValidateQLearnerConfig(o.learner);
  const std::vector<int> blocks = ParseBlocks(o.blocks, mdp.Grid(), "blocks");
  if (o.confirm.chains != 0) ValidateConfirmOptions(o.confirm, learning::NumActions(o.learner.gap_action));
  const nlohmann::json config = Phase2Config(o, mdp), training = TrainingConfig(config);
  sim::KickContext& ctx = mdp.Context();
  // the gap kick aims beside the goalie trained against
  learning::GoalieYFn goalie_y = StrikersGoalieY(ctx);
  learning::QLearner learner =
      o.resume ? ReadLearnerCheckpoint(o.checkpoint, training, o.seed, std::move(goalie_y))
               : learning::QLearner(o.learner, mdp.Grid(), blocks, o.seed, std::move(goalie_y));
  const core::Progress progress(o.progress);
  const std::int64_t at_start = learner.EpisodesCompleted();
  std::int64_t next_checkpoint =
      o.checkpoint_every > 0 ? (at_start / o.checkpoint_every + 1) * o.checkpoint_every : -1;
  while (!learner.Done(o.episodes)) {
    const auto requests = learner.ProposeKicks(o.episodes);
    if (requests.empty()) break;
    std::vector<MdpKick> kicks;
    for (const auto& r : requests)
      kicks.push_back({r.ball_x, r.ball_y, r.angle, core::Phase2KickSeed(o.seed, r.episode, r.kick)});
    learner.ApplyOutcomes(mdp.Transitions(kicks, o.jobs));
    if (next_checkpoint > 0 && learner.EpisodesCompleted() >= next_checkpoint) {
      WriteLearnerCheckpoint(o.checkpoint, learner, MakeHeader(learning::TableKind::kCheckpoint,
                                                               o.seed, training, ctx, o.command_line));
      next_checkpoint += o.checkpoint_every;
    }
    char line[200];
    std::snprintf(line, sizeof line,
                  "phase2: episodes %lld/%lld  kicks %lld  goal rate (last 100) %.1f %%",
                  static_cast<long long>(learner.EpisodesCompleted()),
                  static_cast<long long>(o.episodes), static_cast<long long>(learner.Kicks()),
                  100.0 * learner.RecentGoalRate());
    progress.Report(line, static_cast<double>(learner.EpisodesCompleted() - at_start),
                    static_cast<double>(o.episodes - at_start));
  }
  ConfirmSummary confirmed;
  if (o.confirm.chains != 0)
    confirmed = ConfirmGreedy(mdp, learner, blocks, o.confirm, o.seed, o.jobs, o.progress);
  // a fixed-seed greedy check per start block, for `kicklab regress`: at most 64, spread evenly
  // over the start blocks (the first 64 of a half or the whole field are one far side line)
  std::vector<int> check_blocks;
  const std::size_t checks = std::min<std::size_t>(blocks.size(), 64);
  for (std::size_t i = 0; i < checks; ++i) check_blocks.push_back(blocks[i * blocks.size() / checks]);
  std::vector<GreedyCheck> evaluated =
      CheckGreedy(mdp, learner.Table(), learner.Actions(), check_blocks, o.eval_kicks, o.seed, o.jobs);
  return Phase2Result{std::move(learner), blocks, std::move(evaluated), confirmed, config};
}

void WritePhase2Policy(const std::string& path, const Phase2Result& r, const KickMdp& mdp,
                       std::uint64_t seed, const std::string& command_line) {
  WritePolicy(path, r.learner, r.start_blocks, mdp.GetStand(), GreedyChecksJson(r.evaluated),
              MakeHeader(learning::TableKind::kPolicy, seed, r.config,
                         mdp.Context(), command_line));
}

}  // namespace protocols
