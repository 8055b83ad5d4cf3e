#pragma once
// The seed paper's MDP grid over the field: "M and N were 60 and 30" on SimSpark's 30 m x 20 m field
// (x in [-15, 15] toward the opponent goal at +x, y in [-10, 10]).
// Layout (our choice; the paper does not say which of M, N runs along x):
//   column c in [0, nx) along x, row r in [0, ny) along y, block index = r * nx + c;
//   default 60 columns of 0.5 m and 30 rows of 2/3 m.
// Boundary rule: block c covers [x_c, x_{c+1}) (half-open), so a point on a boundary between two
// blocks belongs to the one with the larger index; points on the far edges (x = +15 or y = +10)
// belong to the last column / row. Off-field points have no block (-1).
// States: blocks 0..NumBlocks()-1, then GoalState() = NumBlocks(), FailState() = NumBlocks() + 1.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/rng.h"

namespace learning {

struct BlockRowCol {
  int row = 0;  // along y
  int col = 0;  // along x
};

struct BlockBounds {
  Eigen::Vector2d lower{0.0, 0.0};  // (x, y) m, inclusive
  Eigen::Vector2d upper{0.0, 0.0};  // (x, y) m, exclusive except on the field's far edge
};

// the largest grid a table may ask for: 240 x 160 blocks of 12.5 cm (a Q-table of 166 MB)
inline constexpr int kMaxGridColumns = 240;
inline constexpr int kMaxGridRows = 160;

class FieldGrid {
 public:
  // nx, ny >= 1 blocks; length (x extent) and width (y extent) in m, > 0; throws InputError
  explicit FieldGrid(int nx = 60, int ny = 30, double length = 30.0, double width = 20.0);

  int Columns() const { return nx_; }
  int Rows() const { return ny_; }
  double Length() const { return length_; }
  double Width() const { return width_; }
  int NumBlocks() const { return nx_ * ny_; }
  int GoalState() const { return NumBlocks(); }
  int FailState() const { return NumBlocks() + 1; }
  int NumStates() const { return NumBlocks() + 2; }
  bool IsBlock(int state) const { return state >= 0 && state < NumBlocks(); }
  bool IsTerminal(int state) const { return state == GoalState() || state == FailState(); }

  // block index containing (x, y), or -1 off the field (or NaN)
  int BlockOf(double x, double y) const;
  // a paper Table III point ("centre coordinates of the block") names the block that contains it
  int BlockContaining(double x, double y) const { return BlockOf(x, y); }
  // BlockOf, or FailState() off the field
  int StateOf(double x, double y) const;

  // the following throw std::out_of_range for an index that is not a block
  BlockRowCol RowCol(int block) const;
  int BlockAt(int row, int col) const;
  Eigen::Vector2d Centre(int block) const;
  BlockBounds Bounds(int block) const;
  // uniform point in [lower, upper) of the block, so BlockOf() of it is the block
  Eigen::Vector2d UniformPointIn(int block, core::Rng& rng) const;

 private:
  // lower edge of column c (c = nx gives the far edge exactly)
  double ColumnEdge(int c) const;
  double RowEdge(int r) const;
  void CheckBlock(int block) const;

  int nx_;
  int ny_;
  double length_;
  double width_;
};

// "COLSxROWS" (e.g. "60x30") → a uniform grid over the field; InputError naming `what` (the flag
// or field) unless two integers in [1, kMaxGridColumns] x [1, kMaxGridRows]
FieldGrid ParseGrid(const std::string& what, const std::string& spec);
// "COLSxROWS" of a grid
std::string GridName(const FieldGrid& grid);

// the distance (m) of a block's centre from the goal centre (goal_x, 0)
double DistanceFromGoal(const FieldGrid& grid, int block, double goal_x);
// `blocks` sorted from the goal outward by DistanceFromGoal; equal distances keep their order
std::vector<int> FromTheGoalOutward(const FieldGrid& grid, std::vector<int> blocks, double goal_x);

}  // namespace learning
