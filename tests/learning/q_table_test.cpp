#include "learning/q_table.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace learning {
namespace {

TEST(QTableTest, ConstructAndAccess) {
  QTable t(3, 361, 1.5);
  EXPECT_EQ(t.NumStates(), 3);
  EXPECT_EQ(t.NumActions(), 361);
  EXPECT_EQ(t.Value(2, 360), 1.5);
  t.SetValue(1, 10, 4.0);
  t.AddVisit(1, 10);
  t.AddVisit(1, 10);
  t.AddVisit(1, 11);
  EXPECT_EQ(t.Value(1, 10), 4.0);
  EXPECT_EQ(t.Visits(1, 10), 2u);
  EXPECT_EQ(t.StateVisits(1), 3u);
  EXPECT_EQ(t.StateVisits(0), 0u);
  EXPECT_EQ(t.GreedyAction(1), 10);
  EXPECT_EQ(t.MaxValue(1), 4.0);
  EXPECT_THROW(t.GreedyAction(3), std::out_of_range);
  EXPECT_THROW(QTable(0, 361, 0.0), core::InputError);
  EXPECT_THROW(QTable(1, 361, std::nan("")), core::InputError);
}

TEST(QTableTest, GreedyTieBreakTowardMiddleThenLower) {
  QTable t(1, 361, 0.0);
  EXPECT_EQ(t.GreedyAction(0), 180);  // all equal: kickAngle 0
  t.SetValue(0, 3, 2.0);
  t.SetValue(0, 300, 2.0);
  EXPECT_EQ(t.GreedyAction(0), 300);  // nearer the middle
  t.SetValue(0, 60, 2.0);             // |60-180| = |300-180|: the lower wins
  EXPECT_EQ(t.GreedyAction(0), 60);
  t.SetValue(0, 0, 2.5);
  EXPECT_EQ(t.GreedyAction(0), 0);  // a strictly larger value beats any tie rule
  QTable even(1, 4, 0.0);          // middle (4 - 1) / 2 = 1, rounded down
  EXPECT_EQ(even.GreedyAction(0), 1);
}

// with the gap kick after the 361 angles the straight kick is still the middle one, the angles'
// ties stay symmetric about it, and the gap kick loses every tie
TEST(QTableTest, TheGapKickAfterTheAnglesKeepsTheTieRule) {
  QTable t(1, 362, 0.0);
  EXPECT_EQ(t.GreedyAction(0), 180);
  t.SetValue(0, 179, 1.0);
  t.SetValue(0, 181, 1.0);
  EXPECT_EQ(t.GreedyAction(0), 179);  // equally far from 180: the lower
  t.SetValue(0, 361, 1.0);
  t.SetValue(0, 0, 1.0);
  EXPECT_EQ(t.GreedyAction(0), 179);
  t.SetValue(0, 361, 1.5);
  EXPECT_EQ(t.GreedyAction(0), 361);
}

TEST(QTableTest, FromData) {
  QTable t(2, 3, 0.0);
  t.SetValue(1, 2, 7.0);
  t.AddVisit(1, 2);
  const QTable u = QTable::FromData(2, 3, t.Values(), t.VisitCounts());
  EXPECT_EQ(u.Values(), t.Values());
  EXPECT_EQ(u.VisitCounts(), t.VisitCounts());
  EXPECT_EQ(u.GreedyAction(1), 2);
  EXPECT_THROW(QTable::FromData(2, 3, {1.0}, t.VisitCounts()), core::InputError);
  std::vector<double> bad = t.Values();
  bad[0] = std::nan("");
  EXPECT_THROW(QTable::FromData(2, 3, bad, t.VisitCounts()), core::InputError);
}

}  // namespace
}  // namespace learning
