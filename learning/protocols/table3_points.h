#pragma once
// The seed paper's Table III points and the start-block lists phase 2 and evaluate take.
#include <string>
#include <vector>

#include "learning/field_grid.h"

namespace protocols {

// the paper's 14 Table III points: X in {10, 10.5, ..., 13}, Y in {0, 2}
struct TablePoint {
  double x, y;
  double paper_success_rate;  // the paper's "success rate of our proposed method" (%)
  double paper_handcoded_rate;
  int paper_successful_sets;
};
const std::vector<TablePoint>& Table3Points();

// "table3" | "half" (centre x >= 0, the attacking half) | "all" | "X,Y[;X,Y...]" → blocks
// containing those points, in the order given (half and all: by block index; table3 on a grid
// other than the paper's: the blocks whose centre lies in a point's paper block);
// InputError naming `what` (the flag or field the spec came from)
std::vector<int> ParseBlocks(const std::string& spec, const learning::FieldGrid& grid,
                             const std::string& what);

}  // namespace protocols
