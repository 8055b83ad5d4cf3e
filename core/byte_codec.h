#pragma once
// Records as bytes in memory: a kick outcome, a worker's reply, an MPI rank's results. Values are
// copied as they lie in memory (host byte order, exact doubles), so a record is only ever read back
// by the same build on the same kind of machine; never write one to a file.
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace core {

// Appends values and byte strings, back to back with no padding or tags.
class ByteWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "only plain values can be copied as bytes");
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void PutBytes(std::string_view bytes) { bytes_.append(bytes); }

  const std::string& Bytes() const { return bytes_; }
  std::string Release() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Reads, from the front, what a ByteWriter wrote, in the same order and types. Reading past the end
// throws std::runtime_error("<record> is truncated: ..."): a short record is a bug or a broken
// transfer, never bad user input. The bytes must outlive the reader.
class ByteReader {
 public:
  // `record` names what is read, for the error: "kick outcome record"
  ByteReader(std::string_view bytes, std::string record);

  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>, "only plain values can be copied as bytes");
    T value;
    std::memcpy(&value, Take(sizeof value), sizeof value);
    return value;
  }
  std::string GetBytes(std::size_t size);

  std::size_t Consumed() const { return at_; }
  std::size_t Remaining() const { return bytes_.size() - at_; }

 private:
  // the next `size` bytes, or the truncation error
  const char* Take(std::size_t size);

  std::string_view bytes_;
  std::string record_;
  std::size_t at_ = 0;
};

}  // namespace core
