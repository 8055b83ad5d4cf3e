// The one place a work unit's exception becomes a status and a message, and back: what the local
// pool and the MPI runner both rely on to throw alike.
#include "core/unit_status.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.h"

namespace core {
namespace {

TEST(UnitStatusTest, AResultIsOk) {
  const UnitReply r = RunUnitGuarded([](int unit) { return std::to_string(unit); }, 7);
  EXPECT_EQ(r.status, UnitStatus::kOk);
  EXPECT_EQ(r.bytes, "7");
}

TEST(UnitStatusTest, InputErrorKeepsItsMessage) {
  const UnitReply r =
      RunUnitGuarded([](int) -> std::string { throw InputError("bad.json: x"); }, 3);
  EXPECT_EQ(r.status, UnitStatus::kBadInput);
  EXPECT_EQ(r.bytes, "bad.json: x");
  try {
    ThrowUnitError(r);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.json: x");
  }
}

TEST(UnitStatusTest, OtherExceptionsNameTheUnit) {
  const UnitReply r =
      RunUnitGuarded([](int) -> std::string { throw std::logic_error("oops"); }, 4);
  EXPECT_EQ(r.status, UnitStatus::kFailed);
  EXPECT_EQ(r.bytes, "work unit 4 threw: oops");
  const UnitReply odd = RunUnitGuarded([](int) -> std::string { throw 42; }, 5);
  EXPECT_EQ(odd.status, UnitStatus::kFailed);
  EXPECT_EQ(odd.bytes, "work unit 5 threw: an exception not derived from std::exception");
  try {
    ThrowUnitError(r);
    FAIL() << "no throw";
  } catch (const InputError&) {
    FAIL() << "a failure must not pass for bad input";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "work unit 4 threw: oops");
  }
}

TEST(UnitStatusTest, StatusIsOneByteWithFixedValues) {
  static_assert(sizeof(UnitStatus) == 1);
  EXPECT_EQ(static_cast<int>(UnitStatus::kOk), 0);
  EXPECT_EQ(static_cast<int>(UnitStatus::kFailed), 1);
  EXPECT_EQ(static_cast<int>(UnitStatus::kBadInput), 2);
}

}  // namespace
}  // namespace core
