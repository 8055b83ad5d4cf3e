#include "core/byte_codec.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace core {
namespace {

TEST(ByteCodecTest, RoundTripsValuesAndByteStringsInOrder) {
  ByteWriter out;
  out.Put(std::int32_t{-7});
  out.Put(std::uint8_t{2});
  out.Put(std::numeric_limits<double>::denorm_min());
  out.Put(std::int64_t{1} << 40);
  out.PutBytes(std::string("a\0b", 3));
  out.PutBytes("");
  out.Put('z');

  ByteReader in(out.Bytes(), "test record");
  EXPECT_EQ(in.Get<std::int32_t>(), -7);
  EXPECT_EQ(in.Get<std::uint8_t>(), 2);
  EXPECT_EQ(in.Get<double>(), std::numeric_limits<double>::denorm_min());  // exact, not printed
  EXPECT_EQ(in.Get<std::int64_t>(), std::int64_t{1} << 40);
  EXPECT_EQ(in.GetBytes(3), std::string("a\0b", 3));
  EXPECT_EQ(in.GetBytes(0), "");
  EXPECT_EQ(in.Get<char>(), 'z');
  EXPECT_EQ(in.Remaining(), 0u);
  EXPECT_EQ(in.Consumed(), out.Bytes().size());
}

// the layout the fork pool and the MPI runner rely on: values back to back, as they lie in memory
TEST(ByteCodecTest, ValuesAreBackToBackWithoutPadding) {
  ByteWriter out;
  const std::uint8_t status = 1;
  const std::uint64_t size = 5;
  out.Put(status);
  out.Put(size);
  std::string expected(1 + sizeof size, '\0');
  expected[0] = static_cast<char>(status);
  std::memcpy(expected.data() + 1, &size, sizeof size);
  EXPECT_EQ(out.Bytes(), expected);
  EXPECT_EQ(out.Release(), expected);
}

TEST(ByteCodecTest, TruncatedInputThrowsNamingTheRecord) {
  ByteWriter out;
  out.Put(std::int32_t{1});
  out.Put(2.5);
  const std::string whole = out.Bytes();
  const std::string cut = whole.substr(0, whole.size() - 1);

  ByteReader in(cut, "test record");
  EXPECT_EQ(in.Get<std::int32_t>(), 1);
  try {
    in.Get<double>();
    FAIL() << "read a double from 7 bytes";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "test record is truncated: 8 bytes wanted at byte 4 of 11");
  }

  ByteReader empty("", "test record");
  EXPECT_THROW(empty.Get<char>(), std::runtime_error);
  ByteReader short_bytes(whole, "test record");
  EXPECT_THROW(short_bytes.GetBytes(whole.size() + 1), std::runtime_error);
  EXPECT_EQ(short_bytes.Remaining(), whole.size());  // a failed read consumes nothing
}

}  // namespace
}  // namespace core
