#include "learning/protocols/table3_points.h"

#include <sstream>

#include "core/error.h"
#include "core/number_list.h"

namespace protocols {

const std::vector<TablePoint>& Table3Points() {
  // seed paper, Table III
  static const std::vector<TablePoint> points = {
      {10, 0, 75, 40, 44},        {10.5, 0, 88.9, 33.33, 45}, {11, 0, 72, 43.33, 50},
      {11.5, 0, 88.24, 53.33, 68}, {12, 0, 84.06, 50, 69},    {12.5, 0, 70.83, 56.67, 96},
      {13, 0, 77.71, 73.33, 157}, {10, 2, 75, 16.66, 40},     {10.5, 2, 75.61, 20, 41},
      {11, 2, 90, 13.33, 60},     {11.5, 2, 93.75, 23.33, 80}, {12, 2, 89.11, 30, 101},
      {12.5, 2, 99.19, 36.66, 124}, {13, 2, 97.04, 43.33, 135}};
  return points;
}

std::vector<int> ParseBlocks(const std::string& spec, const learning::FieldGrid& grid,
                             const std::string& what) {
  std::vector<int> blocks;
  if (spec == "table3") {
    // Table III's blocks are the paper's 60 x 30 blocks: on another grid, its blocks whose centre
    // lies in one (a finer grid trains all of the area the protocol starts from), else the block
    // containing the point
    const learning::FieldGrid paper;
    for (const auto& p : Table3Points()) {
      const learning::BlockBounds area = paper.Bounds(paper.BlockContaining(p.x, p.y));
      const std::size_t before = blocks.size();
      for (int b = 0; b < grid.NumBlocks(); ++b) {
        const auto c = grid.Centre(b);
        if (c.x() >= area.lower.x() && c.x() < area.upper.x() && c.y() >= area.lower.y() && c.y() < area.upper.y())
          blocks.push_back(b);
      }
      if (blocks.size() == before) blocks.push_back(grid.BlockContaining(p.x, p.y));
    }
    return blocks;
  }
  if (spec == "all") {
    for (int b = 0; b < grid.NumBlocks(); ++b) blocks.push_back(b);
    return blocks;
  }
  if (spec == "half") {  // the attacking half: blocks whose centre has x >= 0
    for (int b = 0; b < grid.NumBlocks(); ++b)
      if (grid.Centre(b).x() >= 0.0) blocks.push_back(b);
    return blocks;
  }
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ';')) {
    if (item.find(',') == std::string::npos)  // e.g. a misspelt "half": name the choices
      throw core::InputError(what + ": '" + spec + "': expected table3, half, all or X,Y[;X,Y...]");
    const auto xy = core::ParseNumberList(what, item, 2);
    const int b = grid.BlockContaining(xy[0], xy[1]);
    if (b < 0)
      throw core::InputError(what + ": point " + item + " is off the field (x in [-15, 15], "
                             "y in [-10, 10])");
    blocks.push_back(b);
  }
  if (blocks.empty())
    throw core::InputError(what + ": '" + spec + "': expected table3, half, all or X,Y[;X,Y...]");
  return blocks;
}

}  // namespace protocols
