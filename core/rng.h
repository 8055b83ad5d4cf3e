#pragma once
// Seeded pseudo-random generator with our own distributions, so a seed gives the same draws on every
// standard library (the std:: distributions are implementation-defined).
// Engine: xoshiro256** 1.0 (Blackman & Vigna, https://prng.di.unimi.it/), state filled from the
// seed with splitmix64 as the authors recommend.
#include <array>
#include <cstdint>

namespace core {

// one splitmix64 step: advances *state and returns the next output
std::uint64_t SplitMix64Next(std::uint64_t* state);
// the splitmix64 output function applied to x (a good 64-bit mixing hash)
std::uint64_t SplitMix64Hash(std::uint64_t x);

class Rng {
 public:
  using StateWords = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed);
  // an independent generator per (seed, stream), e.g. stream = work unit or episode index; depends
  // only on the two numbers, never on how many workers run
  static Rng ForStream(std::uint64_t seed, std::uint64_t stream);

  std::uint64_t NextU64();
  // 53-bit double in [0, 1)
  double Uniform01();
  // double in [a, b) (a < b), or a when a == b
  double Uniform(double a, double b);
  // integer in [0, n), n >= 1, unbiased (rejection of the short top range)
  std::uint64_t UniformInt(std::uint64_t n);
  // normal draw by Marsaglia's polar method; no cached spare, so State() is the whole state
  double Normal(double mean, double sd);
  // true with probability p (p <= 0 never, p >= 1 always)
  bool Bernoulli(double p);

  // the four state words, for checkpoints; SetState rejects the all-zero state (InputError)
  StateWords State() const { return s_; }
  void SetState(const StateWords& s);

 private:
  StateWords s_{};
};

}  // namespace core
