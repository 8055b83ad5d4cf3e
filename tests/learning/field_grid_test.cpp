#include "learning/field_grid.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.h"

namespace learning {
namespace {

TEST(FieldGridTest, PaperGridSizes) {
  const FieldGrid g;
  EXPECT_EQ(g.Columns(), 60);
  EXPECT_EQ(g.Rows(), 30);
  EXPECT_EQ(g.NumBlocks(), 1800);
  EXPECT_EQ(g.GoalState(), 1800);
  EXPECT_EQ(g.FailState(), 1801);
  EXPECT_EQ(g.NumStates(), 1802);
  EXPECT_TRUE(g.IsTerminal(1800));
  EXPECT_TRUE(g.IsTerminal(1801));
  EXPECT_FALSE(g.IsBlock(1800));
  const BlockBounds b = g.Bounds(0);
  EXPECT_DOUBLE_EQ(b.upper.x() - b.lower.x(), 0.5);
  EXPECT_NEAR(b.upper.y() - b.lower.y(), 20.0 / 30.0, 1e-12);
  EXPECT_EQ(b.lower, Eigen::Vector2d(-15.0, -10.0));
}

TEST(FieldGridTest, RoundTripEveryBlock) {
  const FieldGrid g;
  core::Rng rng(1);
  for (int block = 0; block < g.NumBlocks(); ++block) {
    const BlockRowCol rc = g.RowCol(block);
    ASSERT_EQ(g.BlockAt(rc.row, rc.col), block);
    ASSERT_EQ(block, rc.row * 60 + rc.col);
    const BlockBounds b = g.Bounds(block);
    const Eigen::Vector2d c = g.Centre(block);
    ASSERT_EQ(g.BlockOf(c.x(), c.y()), block);
    // the lower corner is inside, just below the upper corner too
    ASSERT_EQ(g.BlockOf(b.lower.x(), b.lower.y()), block);
    ASSERT_EQ(g.BlockOf(std::nextafter(b.upper.x(), -100.0), std::nextafter(b.upper.y(), -100.0)),
              block);
    // the upper edges belong to the next block, except on the far field edges
    const int expect_col = rc.col + 1 < 60 ? rc.col + 1 : rc.col;
    const int expect_row = rc.row + 1 < 30 ? rc.row + 1 : rc.row;
    ASSERT_EQ(g.BlockOf(b.upper.x(), c.y()), g.BlockAt(rc.row, expect_col));
    ASSERT_EQ(g.BlockOf(c.x(), b.upper.y()), g.BlockAt(expect_row, rc.col));
    for (int k = 0; k < 5; ++k) {
      const Eigen::Vector2d p = g.UniformPointIn(block, rng);
      ASSERT_EQ(g.BlockOf(p.x(), p.y()), block);
    }
  }
}

TEST(FieldGridTest, EdgesAndOffField) {
  const FieldGrid g;
  EXPECT_EQ(g.BlockOf(-15.0, -10.0), 0);
  EXPECT_EQ(g.BlockOf(15.0, 10.0), g.NumBlocks() - 1);
  EXPECT_EQ(g.BlockOf(15.0, -10.0), 59);
  EXPECT_EQ(g.BlockOf(-15.0, 10.0), 29 * 60);
  EXPECT_EQ(g.BlockOf(std::nextafter(15.0, 20.0), 0.0), -1);
  EXPECT_EQ(g.BlockOf(std::nextafter(-15.0, -20.0), 0.0), -1);
  EXPECT_EQ(g.BlockOf(0.0, 10.001), -1);
  EXPECT_EQ(g.BlockOf(0.0, -10.001), -1);
  EXPECT_EQ(g.BlockOf(16.0, 0.5), -1);  // behind the goal line, e.g. in the goal
  EXPECT_EQ(g.BlockOf(std::numeric_limits<double>::quiet_NaN(), 0.0), -1);
  EXPECT_EQ(g.StateOf(20.0, 0.0), g.FailState());
  EXPECT_EQ(g.StateOf(0.0, 0.0), g.BlockOf(0.0, 0.0));
  EXPECT_THROW(g.RowCol(-1), std::out_of_range);
  EXPECT_THROW(g.Bounds(1800), std::out_of_range);
  EXPECT_THROW(g.BlockAt(30, 0), std::out_of_range);
}

TEST(FieldGridTest, BoundaryRuleLargerIndex) {
  const FieldGrid g;
  // x = 0 is the boundary between columns 29 and 30; y = 0 between rows 14 and 15
  EXPECT_EQ(g.RowCol(g.BlockOf(0.0, 0.0)).col, 30);
  EXPECT_EQ(g.RowCol(g.BlockOf(0.0, 0.0)).row, 15);
  EXPECT_EQ(g.RowCol(g.BlockOf(std::nextafter(0.0, -1.0), 0.1)).col, 29);
  // a y boundary that is not a round number: the edge between rows 20 and 21
  const double edge = g.Bounds(g.BlockAt(21, 0)).lower.y();
  EXPECT_EQ(g.Bounds(g.BlockAt(20, 0)).upper.y(), edge);
  EXPECT_EQ(g.RowCol(g.BlockOf(0.1, edge)).row, 21);
  EXPECT_EQ(g.RowCol(g.BlockOf(0.1, std::nextafter(edge, -20.0))).row, 20);
}

TEST(FieldGridTest, TableIIIPointsNameTheContainingBlock) {
  const FieldGrid g;
  for (double x : {10.0, 10.5, 11.0, 11.5, 12.0, 12.5, 13.0}) {
    for (double y : {0.0, 2.0}) {
      const int block = g.BlockContaining(x, y);
      ASSERT_GE(block, 0);
      const BlockBounds b = g.Bounds(block);
      EXPECT_LE(b.lower.x(), x);
      EXPECT_LT(x, b.upper.x());
      EXPECT_LE(b.lower.y(), y);
      EXPECT_LT(y, b.upper.y());
    }
  }
  // x = 10 lies on the column boundary 9.5 | 10.0, so it is the block [10.0, 10.5), centre 10.25
  const int b10 = g.BlockContaining(10.0, 0.0);
  EXPECT_DOUBLE_EQ(g.Centre(b10).x(), 10.25);
  EXPECT_EQ(g.RowCol(b10).col, 50);
}

TEST(FieldGridTest, ParseGridTakesColsByRowsWithinTheBound) {
  const FieldGrid g = ParseGrid("--grid", "120x45");
  EXPECT_EQ(g.Columns(), 120);
  EXPECT_EQ(g.Rows(), 45);
  EXPECT_EQ(g.Length(), 30.0);
  EXPECT_EQ(GridName(g), "120x45");
  EXPECT_EQ(ParseGrid("--grid", "240x160").NumBlocks(), 240 * 160);
  for (const char* bad : {"", "60", "60x", "x30", "0x30", "60x0", "241x30", "60x161", "60X30", "60x30x",
                          "-6x30", "6.5x30", "60 x30", "99999x1", "1e2x30"}) {
    try {
      ParseGrid("--grid", bad);
      FAIL() << bad;
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--grid: '" + std::string(bad) + "': expected COLSxROWS", 0), 0u)
          << e.what();
    }
  }
}

TEST(FieldGridTest, SmallGridAndValidation) {
  const FieldGrid g(4, 2, 4.0, 2.0);
  EXPECT_EQ(g.BlockOf(-1.5, -0.5), 0);
  EXPECT_EQ(g.BlockOf(1.5, 0.5), 7);
  EXPECT_EQ(g.Centre(5), Eigen::Vector2d(-0.5, 0.5));
  using core::InputError;
  EXPECT_THROW(FieldGrid(0, 30), InputError);
  EXPECT_THROW(FieldGrid(60, -1), InputError);
  EXPECT_THROW(FieldGrid(60, 30, 0.0, 20.0), InputError);
  EXPECT_THROW(FieldGrid(60, 30, 30.0, std::nan("")), InputError);
}

}  // namespace
}  // namespace learning
