#include "core/rng.h"

#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace core {
namespace {

// golden values from an independent Python transcription of the reference xoshiro256** and
// splitmix64 C code (https://prng.di.unimi.it/); splitmix64's first output from state 0 is the
// published 0xe220a8397b1dcdaf
TEST(RngTest, GoldenFirstValues) {
  std::uint64_t sm = 0;
  EXPECT_EQ(SplitMix64Next(&sm), 0xe220a8397b1dcdafULL);

  Rng r0(0);
  EXPECT_EQ(r0.NextU64(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(r0.NextU64(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(r0.NextU64(), 0x1a5f849d4933e6e0ULL);
  EXPECT_EQ(r0.NextU64(), 0x6aa594f1262d2d2cULL);

  Rng r42(42);
  EXPECT_EQ(r42.NextU64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(r42.NextU64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(r42.NextU64(), 0xae17533239e499a1ULL);
  EXPECT_EQ(r42.NextU64(), 0xecb8ad4703b360a1ULL);
}

TEST(RngTest, Uniform01IsTop53Bits) {
  Rng a(42), b(42);
  const double u = a.Uniform01();
  EXPECT_EQ(u, static_cast<double>(b.NextU64() >> 11) / 9007199254740992.0);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(RngTest, RangesAndMoments) {
  Rng r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);

  for (int i = 0; i < 10000; ++i) {
    const double x = r.Uniform(-3.0, 2.0);
    ASSERT_GE(x, -3.0);
    ASSERT_LT(x, 2.0);
  }
  EXPECT_EQ(r.Uniform(1.5, 1.5), 1.5);
  EXPECT_THROW(r.Uniform(2.0, 1.0), std::invalid_argument);
}

TEST(RngTest, NormalMoments) {
  Rng r(11);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(3.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 3.0, 0.03);
  EXPECT_NEAR(var, 4.0, 0.08);
}

TEST(RngTest, UniformIntUnbiasedAndInRange) {
  Rng r(5);
  const int n = 7, draws = 140000;
  std::vector<int> count(n, 0);
  for (int i = 0; i < draws; ++i) {
    const auto k = r.UniformInt(n);
    ASSERT_LT(k, static_cast<std::uint64_t>(n));
    ++count[k];
  }
  // each bin ~ 20000 +- 131 (1 sd)
  for (int c : count) EXPECT_NEAR(c, draws / n, 700);
  EXPECT_EQ(r.UniformInt(1), 0u);
  EXPECT_THROW(r.UniformInt(0), std::invalid_argument);
  // a huge n exercises the rejection path without hanging
  const std::uint64_t big = (1ULL << 63) + 12345;
  for (int i = 0; i < 1000; ++i) ASSERT_LT(r.UniformInt(big), big);
}

TEST(RngTest, Bernoulli) {
  Rng r(3);
  int hits = 0;
  for (int i = 0; i < 100000; ++i) hits += r.Bernoulli(0.3) ? 1 : 0;
  EXPECT_NEAR(hits, 30000, 600);
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(r.Bernoulli(0.0));
    EXPECT_TRUE(r.Bernoulli(1.0));
  }
}

TEST(RngTest, DeterministicForSeedAndStateRestore) {
  Rng a(123), b(123), c(124);
  EXPECT_EQ(a.NextU64(), b.NextU64());
  EXPECT_NE(Rng(123).NextU64(), c.NextU64());

  Rng r(99);
  for (int i = 0; i < 10; ++i) r.Normal(0, 1);
  const Rng::StateWords saved = r.State();
  std::vector<double> first;
  for (int i = 0; i < 20; ++i) first.push_back(r.Normal(0, 1) + r.Uniform01());
  Rng restored(0);
  restored.SetState(saved);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(restored.Normal(0, 1) + restored.Uniform01(), first[i]);

  EXPECT_THROW(restored.SetState({0, 0, 0, 0}), core::InputError);
}

TEST(RngTest, StreamsAreDistinctAndUncorrelated) {
  // first outputs of many (seed, stream) pairs never collide
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (std::uint64_t stream = 0; stream < 50; ++stream) {
      firsts.insert(Rng::ForStream(seed, stream).NextU64());
    }
  }
  EXPECT_EQ(firsts.size(), 1000u);
  // same pair, same generator
  EXPECT_EQ(Rng::ForStream(5, 9).NextU64(), Rng::ForStream(5, 9).NextU64());
  // (seed, stream) is not symmetric
  EXPECT_NE(Rng::ForStream(5, 9).NextU64(), Rng::ForStream(9, 5).NextU64());

  // adjacent streams: sample correlation of uniforms ~ 0 (sd 1/sqrt(n))
  Rng a = Rng::ForStream(1, 0), b = Rng::ForStream(1, 1);
  const int n = 50000;
  double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
  for (int i = 0; i < n; ++i) {
    const double x = a.Uniform01(), y = b.Uniform01();
    sa += x;
    sb += y;
    sab += x * y;
    saa += x * x;
    sbb += y * y;
  }
  const double cov = sab / n - (sa / n) * (sb / n);
  const double corr = cov / std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
  EXPECT_LT(std::fabs(corr), 0.02);
}

}  // namespace
}  // namespace core
