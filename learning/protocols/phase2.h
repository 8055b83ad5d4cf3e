#pragma once
// Phase 2 (seed paper §II.B–F, Table I): tabular Q-learning of the kick angle per block over the
// kick MDP, in rounds of `batch_size` episodes, with checkpoints a run can resume from bit for bit;
// at the end a fixed-seed greedy check per start block (greedy_check.h) for `kicklab regress`.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learning/protocols/confirm.h"
#include "learning/protocols/greedy_check.h"
#include "learning/protocols/kick_mdp.h"
#include "learning/q_learning.h"

namespace protocols {

struct Phase2Options {
  std::string blocks = "table3";  // start blocks: table3 | half | all | X,Y[;X,Y...]
  std::int64_t episodes = 2000;
  learning::QLearnerConfig learner;  // epsilon, gamma, alpha, initial Q, batch, max kicks
  std::uint64_t seed = 1;
  int jobs = 0;
  // > 0: write `checkpoint` every N episodes; resume: continue from it (same seed and settings)
  std::string checkpoint;
  std::int64_t checkpoint_every = 0;
  bool resume = false;
  // chains > 0: after training, confirm the start blocks' greedy choices (confirm.h; beyond the paper)
  ConfirmOptions confirm;
  int eval_kicks = 20;     // greedy check kicks per start block (at most 64, spread evenly)
  bool progress = false;   // a progress line per round on stderr
  std::string command_line;  // recorded in the checkpoint's header
};

// what the policy header records; the checkpoint's is the same without the confirm_* fields (the
// training's settings, which a resumed run must match exactly: a finished run can be confirmed
// later by resuming it with --confirm)
nlohmann::json Phase2Config(const Phase2Options& options, const KickMdp& mdp);
nlohmann::json TrainingConfig(nlohmann::json phase2_config);

struct Phase2Result {
  learning::QLearner learner;
  std::vector<int> start_blocks;
  std::vector<GreedyCheck> evaluated;
  ConfirmSummary confirmed;  // zeros without confirm.chains
  nlohmann::json config;  // Phase2Config
};

// InputError for bad settings or a checkpoint that is not this run's, before any kick
Phase2Result RunPhase2(KickMdp& mdp, const Phase2Options& options);

// the policy table (kind policy, Q-table sidecar beside it)
void WritePhase2Policy(const std::string& path, const Phase2Result& result, const KickMdp& mdp,
                       std::uint64_t seed, const std::string& command_line);

}  // namespace protocols
