#pragma once
// Stable 64-bit fingerprint of what a learned table depends on (world specs, robot model, skill frames,
// goalie settings, time step). FNV-1a 64 over a canonical text, one line per Add, so the value is the
// same on every compiler, standard library and byte order. The caller decides what goes in.
#include <concepts>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace core {

// FNV-1a 64 (Fowler, Noll, Vo; http://www.isthe.com/chongo/tech/comp/fnv/): offset basis and prime
inline constexpr std::uint64_t kFnv1a64Offset = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;

// continue a hash over more bytes: Fnv1a64(b, Fnv1a64(a)) == Fnv1a64(a + b)
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash = kFnv1a64Offset);

// 16 lower-case hex digits, most significant first
std::string HexU64(std::uint64_t value);

class FingerprintBuilder {
 public:
  // keys: non-empty printable ASCII without spaces (std::invalid_argument otherwise); order matters.
  // a double goes in as its exact IEEE-754 bit pattern, so 0.0 and -0.0 differ.
  void Add(std::string_view key, double value);
  void Add(std::string_view key, std::string_view value);
  void Add(std::string_view key, const char* value) { Add(key, std::string_view(value)); }
  // every integer type (and bool) is one int64 line; unsigned values above INT64_MAX throw
  template <std::integral T>
  void Add(std::string_view key, T value) {
    if constexpr (std::is_unsigned_v<T>) {
      if (static_cast<std::uint64_t>(value) >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        throw std::out_of_range("fingerprint: value of " + std::string(key) + " exceeds int64");
      }
    }
    AddInteger(key, static_cast<std::int64_t>(value));
  }

  std::uint64_t Value() const { return Fnv1a64(text_); }
  std::string Hex() const { return HexU64(Value()); }
  // the canonical text that is hashed: "<key> f <16 hex bits>", "<key> i <decimal>",
  // "<key> s <byte length> <bytes>", each ending in '\n'; diff two of these to see what changed
  const std::string& Text() const { return text_; }

 private:
  void AddInteger(std::string_view key, std::int64_t value);
  void AddKey(std::string_view key, char type);
  std::string text_;
};

}  // namespace core
