#pragma once
// Beyond the paper (phase2 --confirm N): a Monte Carlo check of each start block's greedy choice
// after Q-learning. Q(s, a) of an action tried a few times is a noisy mean, and the greedy choice
// is the largest of hundreds of them, so a lucky angle wins over one that is better (the winner's
// curse: at (14.75, -1) an angle read 101.7 over 8 kicks while the gap kick, which scores from there
// at once half the time, read 76.1 over 4). This stage kicks N fresh chains for each of the block's
// top candidates (first kick the candidate, then the greedy policy), sets each candidate's Q to the
// mean discounted return of its chains, and repeats with the actions that still read as high as
// the best confirmed mean until the greedy action is a confirmed one. Blocks go from the goal
// outward, so a far block's chains continue through nearer blocks already confirmed.
#include <cstdint>
#include <vector>

#include "learning/protocols/kick_mdp.h"
#include "learning/q_learning.h"

namespace protocols {

struct ConfirmOptions {
  int chains = 0;      // fresh chains per candidate, >= 1
  int top = 8;         // candidates per block: the greedy order's first `top` (plus the gap kick)
  // > 0: only the blocks whose centre lies within this distance (m) of the goal centre, where one
  // shot decides and the choice is closest; 0: every block given
  double within_m = 0;
};

struct ConfirmSummary {
  int blocks = 0;           // start blocks confirmed
  std::int64_t chains = 0;  // chains kicked
  std::int64_t kicks = 0;
  int changed = 0;          // start blocks whose greedy action changed
  int unsettled = 0;        // blocks left with a greedy action not confirmed (confirm.cpp's round cap)
};

// ConfirmOptions' ranges; InputError naming the option
void ValidateConfirmOptions(const ConfirmOptions& options, int num_actions);

// confirms the greedy choice of each of `blocks` (those within within_m) in the learner's table, with
// its gamma, reward and chain limit; `seed`: the run's (its own streams, core/seed_streams.h);
// `jobs` as for KickMdp::Step; throws InputError for bad options
ConfirmSummary ConfirmGreedy(KickMdp& mdp, learning::QLearner& learner, const std::vector<int>& blocks,
                             const ConfirmOptions& options, std::uint64_t seed, int jobs,
                             bool progress = false);

}  // namespace protocols
