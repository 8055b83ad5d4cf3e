#include "core/seed_streams.h"

#include <gtest/gtest.h>

#include <set>

namespace core {
namespace {

// the values are part of every stored result (regress re-derives kicks from them): pin a few
TEST(SeedStreamsTest, StreamsAreTheDocumentedForStreamDraws) {
  EXPECT_EQ(TrialSeed(7, 3), Rng::ForStream(7, 3).NextU64());
  EXPECT_EQ(TrialSeed(7, kPhase1Final + 2), Rng::ForStream(7, (1u << 20) + 2).NextU64());
  EXPECT_EQ(Phase2KickSeed(1, 5, 2), Rng::ForStream(1 ^ 0x9e3779b97f4a7c15ULL, 5 * 64 + 2).NextU64());
  EXPECT_EQ(GreedyCheckRng(9, 1, 4).NextU64(), Rng::ForStream(9 ^ 0x5eedULL, 100004).NextU64());
  EXPECT_EQ(GridSeed(3, 1, 2, 7), Rng::ForStream(3, (1ULL << 40) ^ (2ULL << 20) ^ 7).NextU64());
  EXPECT_EQ(EpisodeRng(4, 11).NextU64(), Rng::ForStream(4, 11).NextU64());
}

TEST(SeedStreamsTest, NeighbouringStreamsDiffer) {
  std::set<std::uint64_t> seen;
  for (int e = 0; e < 20; ++e)
    for (int k = 0; k < 10; ++k) seen.insert(Phase2KickSeed(1, e, k));
  for (int k = 0; k < 200; ++k) seen.insert(TrialSeed(1, k));
  EXPECT_EQ(seen.size(), 400u);
}

}  // namespace
}  // namespace core
