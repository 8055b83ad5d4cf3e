#pragma once
// Every seed stream kicklab derives, in one table. A run's randomness comes from its --seed only,
// split into independent generators by Rng::ForStream(seed, stream); what a stream number means is
// written here once, so two uses cannot collide by accident and regress can re-derive a run's
// kicks by name.
//
// | who                                   | generator                                          |
// |---------------------------------------|----------------------------------------------------|
// | kick --seed S, trial t                | TrialSeed(S, t)                                    |
// | render kick --seed S                  | TrialSeed(S, 0): the same kick as kick's trial 0   |
// | phase 1, kick k of a state            | TrialSeed(S, kPhase1Search + k) (common numbers)   |
// | phase 1, fresh kick k at the optimum  | TrialSeed(S, kPhase1Final + k) (regress repeats)   |
// | phase 1, the annealer's own moves     | ForStream(S, kPhase1Anneal)                        |
// | phase 2, kick k of episode e          | Phase2KickSeed(S, e, k)                            |
// | Q-learner, episode e's start/explore  | EpisodeRng(S, e)                                   |
// | greedy check, start block i, kick k   | GreedyCheckRng(S, i, k)                            |
// | phase 2 --confirm: chain i of action  | ConfirmChainSeed(S, b, a, i): its start; kick k:   |
// |   a in block b                        |   ChainKickSeed(that, 0, k)                        |
// | Table III / angle bound (a, b, c)     | GridSeed(S, a, b, c)                               |
// | evaluate --field, start t of block b  | GridSeed(S + 1, b, t, 1)                           |
// | kick k of chain i of a chain seed C   | GridSeed(C, i, k, 7) (chains.h ChainKickSeed)      |
// | one kick episode (placement, noise)   | Rng(scenario seed)                                 |
#include <cstdint>

#include "core/rng.h"

namespace core {

inline constexpr std::uint64_t kPhase1Search = 0;
inline constexpr std::uint64_t kPhase1Final = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kPhase1Anneal = std::uint64_t{1} << 30;
inline constexpr std::uint64_t kPhase2Confirm = std::uint64_t{1} << 40;

// the first draw of stream `trial`: one kick's simulator seed
std::uint64_t TrialSeed(std::uint64_t seed, std::uint64_t trial);
// a function of the run seed, the episode and the kick only (never of the batch or the workers)
std::uint64_t Phase2KickSeed(std::uint64_t seed, std::int64_t episode, int kick);
Rng EpisodeRng(std::uint64_t seed, std::int64_t episode);
Rng GreedyCheckRng(std::uint64_t seed, std::uint64_t block_index, int kick);
std::uint64_t ConfirmChainSeed(std::uint64_t seed, int block, int action, int chain);
// three small indices packed as (a << 40) ^ (b << 20) ^ c; the first draw of that stream
std::uint64_t GridSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c);

}  // namespace core
