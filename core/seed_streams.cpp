#include "core/seed_streams.h"

namespace core {
namespace {
// salts that keep phase 2's and the greedy check's streams apart from the trial streams
constexpr std::uint64_t kPhase2Salt = 0x9e3779b97f4a7c15ULL;
constexpr std::uint64_t kGreedyCheckSalt = 0x5eedULL;
}  // namespace

std::uint64_t TrialSeed(std::uint64_t seed, std::uint64_t trial) {
  return Rng::ForStream(seed, trial).NextU64();
}

std::uint64_t Phase2KickSeed(std::uint64_t seed, std::int64_t episode, int kick) {
  return Rng::ForStream(seed ^ kPhase2Salt, static_cast<std::uint64_t>(episode) * 64 + kick).NextU64();
}

Rng EpisodeRng(std::uint64_t seed, std::int64_t episode) {
  return Rng::ForStream(seed, static_cast<std::uint64_t>(episode));
}

Rng GreedyCheckRng(std::uint64_t seed, std::uint64_t block_index, int kick) {
  return Rng::ForStream(seed ^ kGreedyCheckSalt, block_index * 100000 + kick);
}

std::uint64_t ConfirmChainSeed(std::uint64_t seed, int block, int action, int chain) {
  return GridSeed(TrialSeed(seed, kPhase2Confirm), static_cast<std::uint64_t>(block),
                  static_cast<std::uint64_t>(action), static_cast<std::uint64_t>(chain));
}

std::uint64_t GridSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return Rng::ForStream(seed, (a << 40) ^ (b << 20) ^ c).NextU64();
}

}  // namespace core
