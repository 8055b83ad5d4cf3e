#include "core/error.h"

#include <gtest/gtest.h>

#include "core/number_list.h"
#include "core/progress.h"

namespace core {
namespace {

TEST(ErrorTest, WhereWhatNamesFileLineElementAndProblem) {
  EXPECT_EQ(WhereWhat("a.skl", 12, "STEP", "expected a number"), "a.skl:12: STEP: expected a number");
  EXPECT_EQ(WhereWhat("t.json", 0, "field payload.x", "expected a number"),
            "t.json: field payload.x: expected a number");
  EXPECT_EQ(WhereWhat("t.json", -1, "", "not JSON"), "t.json: not JSON");
  try {
    FailAt("f", 3, "e", "p");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f:3: e: p");
  }
}

TEST(NumberListTest, ExactlyCountFiniteNumbers) {
  EXPECT_EQ(ParseNumberList("--ball", "1.5,-2", 2), (std::vector<double>{1.5, -2}));
  for (const char* bad : {"1", "1,2,3", "1,", ",1", "1,nan", "1,inf", "a,b", ""})
    EXPECT_THROW(ParseNumberList("--ball", bad, 2), InputError) << bad;
  try {
    ParseNumberList("--ball", "1", 2);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--ball: '1': expected 2 numbers, got 1");
  }
}

TEST(ProgressTest, EtaIsThePaceSoFar) {
  const Progress p(false);
  EXPECT_EQ(p.EtaSeconds(0, 10), 0.0);
  EXPECT_GE(p.EtaSeconds(5, 10), 0.0);
  EXPECT_EQ(p.EtaSeconds(10, 10), 0.0);
  p.Report("quiet", 1, 2);  // disabled: writes nothing
}

}  // namespace
}  // namespace core
