#include "learning/protocols/table3_points.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/protocols/table3.h"

namespace protocols {
namespace {

TEST(Table3PointsTest, FourteenPointsInDistinctBlocks) {
  const learning::FieldGrid grid;
  const auto blocks = ParseBlocks("table3", grid, "--blocks");
  ASSERT_EQ(blocks.size(), 14u);
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (std::size_t j = i + 1; j < blocks.size(); ++j) EXPECT_NE(blocks[i], blocks[j]);
  EXPECT_EQ(ParseBlocks("all", grid, "--blocks").size(), static_cast<std::size_t>(grid.NumBlocks()));
}

TEST(Table3PointsTest, HalfIsEveryBlockWithCentreXAtLeastZero) {
  const learning::FieldGrid paper;
  const auto half = ParseBlocks("half", paper, "--blocks");
  EXPECT_EQ(half.size(), 900u);
  for (int b : half) EXPECT_GE(paper.Centre(b).x(), 0.25);
  const learning::FieldGrid odd(5, 2);  // the middle column's centre is x = 0
  EXPECT_EQ(ParseBlocks("half", odd, "--blocks").size(), 6u);
}

TEST(Table3PointsTest, Table3OnAFinerGridCoversThePaperBlocks) {
  const learning::FieldGrid paper, fine(120, 90);
  const auto blocks = ParseBlocks("table3", fine, "--blocks");
  ASSERT_EQ(blocks.size(), 14u * 6);  // 2 columns x 3 rows of fine blocks in each paper block
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto c = fine.Centre(blocks[i]);
    const TablePoint& p = Table3Points()[i / 6];
    EXPECT_EQ(paper.BlockOf(c.x(), c.y()), paper.BlockContaining(p.x, p.y)) << i;
  }
  // coarser: the block that contains each point
  const learning::FieldGrid coarse(15, 10);
  const auto few = ParseBlocks("table3", coarse, "--blocks");
  ASSERT_EQ(few.size(), 14u);
  EXPECT_EQ(few[0], coarse.BlockContaining(10, 0));
}

TEST(Table3PointsTest, PointListsInTheOrderGiven) {
  const learning::FieldGrid grid;
  EXPECT_EQ(ParseBlocks("12,2;12,0", grid, "--blocks"),
            (std::vector<int>{grid.BlockOf(12, 2), grid.BlockOf(12, 0)}));
}

TEST(Table3PointsTest, BadSpecsNameTheFlag) {
  const learning::FieldGrid grid;
  try {
    ParseBlocks("40,0", grid, "--blocks");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--blocks: point 40,0 is off the field"), std::string::npos);
  }
  for (const char* word : {"halfx", "12", "12,0;half"}) {
    try {
      ParseBlocks(word, grid, "--blocks");
      FAIL() << word;
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--blocks: '") + word +
                                           "': expected table3, half, all or X,Y[;X,Y...]");
    }
  }
  EXPECT_THROW(ParseBlocks("", grid, "--blocks"), core::InputError);
  try {
    ParseBlocks("x", grid, "payload.blocks");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("payload.blocks: ", 0), 0u) << e.what();
  }
}

TEST(Table3PointsTest, SelectsOnlyTable3Points) {
  const learning::FieldGrid grid;
  EXPECT_EQ(SelectTable3Points("", grid, "points").size(), 14u);
  const auto two = SelectTable3Points("13,2;10,0", grid, "points");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].paper_successful_sets, 135);
  EXPECT_EQ(two[1].paper_successful_sets, 44);
  try {
    SelectTable3Points("0,0", grid, "points");
    ADD_FAILURE() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points: "), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--blocks"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace protocols
