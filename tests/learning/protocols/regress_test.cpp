#include "learning/protocols/regress.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

TEST(RegressProtocolTest, GoldenTablesReproduceExactly) {
  RegressOptions o;
  o.jobs = 2;
  for (const char* name : {"kick_stand.json", "policy.json"}) {
    const RegressedTable t = RegressTable(testing::Golden(name), o);
    EXPECT_EQ(t.stored_fingerprint, t.current_fingerprint) << name;
    ASSERT_FALSE(t.items.empty()) << name;
    for (const RegressItem& it : t.items) {
      // same physics, same seeds: the same numbers, not merely close ones
      EXPECT_EQ(it.now, it.stored) << name << " " << it.name;
      EXPECT_TRUE(WithinTolerance(it, 0.0)) << it.name;
    }
  }
  EXPECT_EQ(RegressTable(testing::Golden("kick_stand.json"), o).kind, "phase1");
}

TEST(RegressProtocolTest, ADragOverrideMovesThePhase1Result) {
  RegressOptions o;
  o.ball_drag = 2.0;
  o.kicks = 2;
  const RegressedTable t = RegressTable(testing::Golden("kick_stand.json"), o);
  EXPECT_NE(t.stored_fingerprint, t.current_fingerprint);
  EXPECT_NE(t.items[0].now, t.items[0].stored);
}

TEST(RegressProtocolTest, ToleranceIsRelativeWithAFloor) {
  EXPECT_TRUE(WithinTolerance({"a", 10, 10.4, 1}, 0.05));
  EXPECT_FALSE(WithinTolerance({"a", 10, 10.6, 1}, 0.05));
  EXPECT_TRUE(WithinTolerance({"a", 0, 4, 100}, 0.05));
}

TEST(RegressProtocolTest, OtherTableKindsAreBadInput) {
  const std::string path = testing::TempDir("regress_kind") + "/report.json";
  std::ofstream(path) << R"({"format": "kicklab-table", "format_version": 1, "kind": "report"})";
  try {
    RegressTable(path, {});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("regress takes phase1 and policy tables"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace protocols
