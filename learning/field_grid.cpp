#include "learning/field_grid.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace learning {

namespace {

// index i in [0, n) with edge(i) <= v < edge(i + 1), v already known to be in [edge(0), edge(n)];
// a floor() guess corrected against the exact edges, so BlockOf agrees with Bounds bit for bit
template <typename Edge>
int Locate(double v, int n, double origin, double extent, Edge edge) {
  int i = static_cast<int>(std::floor((v - origin) / extent * n));
  if (i < 0) i = 0;
  if (i > n - 1) i = n - 1;
  while (i > 0 && v < edge(i)) --i;
  while (i < n - 1 && v >= edge(i + 1)) ++i;
  return i;
}

}  // namespace

FieldGrid::FieldGrid(int nx, int ny, double length, double width)
    : nx_(nx), ny_(ny), length_(length), width_(width) {
  if (nx < 1 || ny < 1) {
    throw core::InputError("field grid: columns/rows: expected integers >= 1, got " +
                                   std::to_string(nx) + " x " + std::to_string(ny));
  }
  if (!(std::isfinite(length) && length > 0.0) || !(std::isfinite(width) && width > 0.0)) {
    throw core::InputError("field grid: length/width: expected finite numbers > 0 (m)");
  }
}

FieldGrid ParseGrid(const std::string& what, const std::string& spec) {
  const std::string expected = "expected COLSxROWS, integers in [1, " + std::to_string(kMaxGridColumns) +
                               "] x [1, " + std::to_string(kMaxGridRows) + "] (the paper's 60x30)";
  const std::size_t x = spec.find('x');
  const auto integer = [&](const std::string& text, int max) {
    if (text.empty() || text.size() > 4 || text.find_first_not_of("0123456789") != std::string::npos)
      throw core::InputError(what + ": '" + spec + "': " + expected);
    const int v = std::stoi(text);
    if (v < 1 || v > max) throw core::InputError(what + ": '" + spec + "': " + expected);
    return v;
  };
  if (x == std::string::npos) throw core::InputError(what + ": '" + spec + "': " + expected);
  return FieldGrid(integer(spec.substr(0, x), kMaxGridColumns),
                   integer(spec.substr(x + 1), kMaxGridRows));
}

std::string GridName(const FieldGrid& grid) {
  return std::to_string(grid.Columns()) + "x" + std::to_string(grid.Rows());
}

double FieldGrid::ColumnEdge(int c) const { return -0.5 * length_ + length_ * c / nx_; }
double FieldGrid::RowEdge(int r) const { return -0.5 * width_ + width_ * r / ny_; }

int FieldGrid::BlockOf(double x, double y) const {
  // the comparisons are false for NaN, so NaN is off the field
  if (!(x >= ColumnEdge(0) && x <= ColumnEdge(nx_) && y >= RowEdge(0) && y <= RowEdge(ny_))) {
    return -1;
  }
  const int c = Locate(x, nx_, -0.5 * length_, length_, [this](int i) { return ColumnEdge(i); });
  const int r = Locate(y, ny_, -0.5 * width_, width_, [this](int i) { return RowEdge(i); });
  return r * nx_ + c;
}

int FieldGrid::StateOf(double x, double y) const {
  const int b = BlockOf(x, y);
  return b < 0 ? FailState() : b;
}

void FieldGrid::CheckBlock(int block) const {
  if (!IsBlock(block)) {
    throw std::out_of_range("field grid: block " + std::to_string(block) + " is not in [0, " +
                            std::to_string(NumBlocks()) + ")");
  }
}

BlockRowCol FieldGrid::RowCol(int block) const {
  CheckBlock(block);
  return {block / nx_, block % nx_};
}

int FieldGrid::BlockAt(int row, int col) const {
  if (row < 0 || row >= ny_ || col < 0 || col >= nx_) {
    throw std::out_of_range("field grid: (row " + std::to_string(row) + ", col " +
                            std::to_string(col) + ") is outside the grid");
  }
  return row * nx_ + col;
}

BlockBounds FieldGrid::Bounds(int block) const {
  const BlockRowCol rc = RowCol(block);
  BlockBounds b;
  b.lower = {ColumnEdge(rc.col), RowEdge(rc.row)};
  b.upper = {ColumnEdge(rc.col + 1), RowEdge(rc.row + 1)};
  return b;
}

Eigen::Vector2d FieldGrid::Centre(int block) const {
  const BlockBounds b = Bounds(block);
  return 0.5 * (b.lower + b.upper);
}

Eigen::Vector2d FieldGrid::UniformPointIn(int block, core::Rng& rng) const {
  const BlockBounds b = Bounds(block);
  Eigen::Vector2d p;
  for (int i = 0; i < 2; ++i) {
    p[i] = b.lower[i] + (b.upper[i] - b.lower[i]) * rng.Uniform01();
    // rounding can land on the upper edge, which belongs to the next block
    if (p[i] >= b.upper[i]) p[i] = std::nextafter(b.upper[i], b.lower[i]);
    if (p[i] < b.lower[i]) p[i] = b.lower[i];
  }
  return p;
}

double DistanceFromGoal(const FieldGrid& grid, int block, double goal_x) {
  return (grid.Centre(block) - Eigen::Vector2d(goal_x, 0.0)).norm();
}

std::vector<int> FromTheGoalOutward(const FieldGrid& grid, std::vector<int> blocks, double goal_x) {
  std::stable_sort(blocks.begin(), blocks.end(), [&](int a, int b) {
    return DistanceFromGoal(grid, a, goal_x) < DistanceFromGoal(grid, b, goal_x);
  });
  return blocks;
}

}  // namespace learning
