#include "core/fingerprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace core {
namespace {

TEST(FingerprintTest, Fnv1a64MatchesPublishedVectors) {
  // test vectors from the FNV reference page (http://www.isthe.com/chongo/tech/comp/fnv/)
  EXPECT_EQ(HexU64(Fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(HexU64(Fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(HexU64(Fnv1a64("foobar")), "85944171f73967e8");
  // continuing a hash equals hashing the concatenation
  EXPECT_EQ(Fnv1a64("bar", Fnv1a64("foo")), Fnv1a64("foobar"));
}

FingerprintBuilder Example() {
  FingerprintBuilder b;
  b.Add("world.time_step_s", 0.02);
  b.Add("robot.model", "nao_type4");
  b.Add("grid.rows", 34);
  b.Add("goalie.enabled", true);
  b.Add("ball.offset_m", -0.0);
  return b;
}

TEST(FingerprintTest, PinnedValueForFixedInput) {
  // pinned: computed independently (Python FNV-1a over this text); must never change
  const FingerprintBuilder b = Example();
  EXPECT_EQ(b.Text(),
            "world.time_step_s f 3f947ae147ae147b\n"
            "robot.model s 9 nao_type4\n"
            "grid.rows i 34\n"
            "goalie.enabled i 1\n"
            "ball.offset_m f 8000000000000000\n");
  EXPECT_EQ(b.Hex(), "eaa6d7f711efeaf7");
  EXPECT_EQ(b.Value(), 0xeaa6d7f711efeaf7ull);
}

TEST(FingerprintTest, OneBitChangesTheHash) {
  FingerprintBuilder a, b, c;
  a.Add("x", 0.02);
  b.Add("x", std::nextafter(0.02, 1.0));  // last mantissa bit differs
  c.Add("x", 0.02);
  EXPECT_NE(a.Hex(), b.Hex());
  EXPECT_EQ(a.Hex(), c.Hex());

  FingerprintBuilder zero, negative_zero;
  zero.Add("x", 0.0);
  negative_zero.Add("x", -0.0);
  EXPECT_NE(zero.Hex(), negative_zero.Hex());

  FingerprintBuilder s1, s2;
  s1.Add("name", "nao_type4");
  s2.Add("name", "nao_type5");
  EXPECT_NE(s1.Hex(), s2.Hex());
}

TEST(FingerprintTest, OrderMatters) {
  FingerprintBuilder a, b;
  a.Add("mass_kg", 1.0);
  a.Add("radius_m", 0.042);
  b.Add("radius_m", 0.042);
  b.Add("mass_kg", 1.0);
  EXPECT_NE(a.Hex(), b.Hex());
}

TEST(FingerprintTest, TypesAndBoundariesAreUnambiguous) {
  FingerprintBuilder as_int, as_double;
  as_int.Add("k", 1);
  as_double.Add("k", 1.0);
  EXPECT_NE(as_int.Hex(), as_double.Hex());

  // a string holding what looks like another line does not collide with that line
  FingerprintBuilder one, two;
  one.Add("k", "1\nz i 2");
  two.Add("k", "1");
  two.Add("z", 2);
  EXPECT_NE(one.Hex(), two.Hex());

  // every integer type gives the same line
  FingerprintBuilder i, u, l;
  i.Add("n", 5);
  u.Add("n", 5u);
  l.Add("n", std::int64_t{5});
  EXPECT_EQ(i.Hex(), u.Hex());
  EXPECT_EQ(i.Hex(), l.Hex());
}

TEST(FingerprintTest, RejectsBadKeysAndOversizedIntegers) {
  FingerprintBuilder b;
  EXPECT_THROW(b.Add("", 1.0), std::invalid_argument);
  EXPECT_THROW(b.Add("has space", 1.0), std::invalid_argument);
  EXPECT_THROW(b.Add("new\nline", 1.0), std::invalid_argument);
  EXPECT_THROW(b.Add("big", std::uint64_t{1} << 63), std::out_of_range);
  EXPECT_TRUE(b.Text().empty());
  EXPECT_EQ(b.Hex().size(), 16u);
}

}  // namespace
}  // namespace core
