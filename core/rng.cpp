#include "core/rng.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace core {

namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

std::uint64_t SplitMix64Hash(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64Next(std::uint64_t* state) {
  *state += kGolden;
  return SplitMix64Hash(*state);
}

Rng::Rng(std::uint64_t seed) {
  std::uint64_t sm = seed;
  // splitmix64's output is a bijection of distinct consecutive states, so at most one word is zero
  for (auto& w : s_) w = SplitMix64Next(&sm);
}

Rng Rng::ForStream(std::uint64_t seed, std::uint64_t stream) {
  // hash each number separately before combining, so nearby (seed, stream) pairs do not collide
  const std::uint64_t a = SplitMix64Hash(seed + kGolden);
  const std::uint64_t b = SplitMix64Hash(Rotl(stream, 32) ^ 0xd1b54a32d192ed03ULL);
  return Rng(SplitMix64Hash(a ^ Rotl(b, 17)) ^ b);
}

std::uint64_t Rng::NextU64() {
  const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = Rotl(s_[3], 45);
  return result;
}

double Rng::Uniform01() {
  // top 53 bits times 2^-53
  return static_cast<double>(NextU64() >> 11) * 0x1.0p-53;
}

double Rng::Uniform(double a, double b) {
  if (!(a <= b)) throw std::invalid_argument("Rng::Uniform: need a <= b");
  const double x = a + (b - a) * Uniform01();
  // rounding can reach b when b - a is tiny relative to a; keep the interval half-open
  return x < b ? x : a;
}

std::uint64_t Rng::UniformInt(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("Rng::UniformInt: n must be >= 1");
  // reject the lowest (2^64 mod n) values so every residue has the same number of preimages
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t r = NextU64();
    if (r >= threshold) return r % n;
  }
}

double Rng::Normal(double mean, double sd) {
  double u, v, s;
  do {
    u = 2.0 * Uniform01() - 1.0;
    v = 2.0 * Uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  return mean + sd * (u * std::sqrt(-2.0 * std::log(s) / s));
}

bool Rng::Bernoulli(double p) {
  if (std::isnan(p)) throw std::invalid_argument("Rng::Bernoulli: p is NaN");
  return Uniform01() < p;
}

void Rng::SetState(const StateWords& s) {
  if (s[0] == 0 && s[1] == 0 && s[2] == 0 && s[3] == 0) {
    throw core::InputError(
        "rng state: all four words are zero; expected a nonzero xoshiro256** state");
  }
  s_ = s;
}

}  // namespace core
