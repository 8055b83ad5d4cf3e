#include "core/byte_codec.h"

#include <stdexcept>
#include <utility>

namespace core {

ByteReader::ByteReader(std::string_view bytes, std::string record)
    : bytes_(bytes), record_(std::move(record)) {}

std::string ByteReader::GetBytes(std::size_t size) { return std::string(Take(size), size); }

const char* ByteReader::Take(std::size_t size) {
  if (size > Remaining())
    throw std::runtime_error(record_ + " is truncated: " + std::to_string(size) +
                             " bytes wanted at byte " + std::to_string(at_) + " of " +
                             std::to_string(bytes_.size()));
  const char* data = bytes_.data() + at_;
  at_ += size;
  return data;
}

}  // namespace core
