#include "core/fingerprint.h"

#include <bit>

namespace core {

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= kFnv1a64Prime;
  }
  return hash;
}

std::string HexU64(std::uint64_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex(16, '0');
  for (int i = 15; i >= 0; --i) {
    hex[static_cast<std::size_t>(i)] = kDigits[value & 0xf];
    value >>= 4;
  }
  return hex;
}

void FingerprintBuilder::AddKey(std::string_view key, char type) {
  if (key.empty()) throw std::invalid_argument("fingerprint: empty key");
  for (char c : key) {
    // printable ASCII without space keeps each line unambiguous
    if (c <= ' ' || c > '~') throw std::invalid_argument("fingerprint: bad key \"" + std::string(key) + "\"");
  }
  text_.append(key);
  text_ += ' ';
  text_ += type;
  text_ += ' ';
}

void FingerprintBuilder::Add(std::string_view key, double value) {
  AddKey(key, 'f');
  // the bit pattern as a number is the same text whatever the machine's byte order
  text_ += HexU64(std::bit_cast<std::uint64_t>(value));
  text_ += '\n';
}

void FingerprintBuilder::Add(std::string_view key, std::string_view value) {
  AddKey(key, 's');
  // length first, so a value may hold any bytes, newlines included
  text_ += std::to_string(value.size());
  text_ += ' ';
  text_.append(value);
  text_ += '\n';
}

void FingerprintBuilder::AddInteger(std::string_view key, std::int64_t value) {
  AddKey(key, 'i');
  text_ += std::to_string(value);
  text_ += '\n';
}

}  // namespace core
