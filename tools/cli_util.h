#pragma once
// Small helpers shared by the subcommands: strict parsing of "X,Y" lists and finite numbers, and
// the flags of one kick that `kick` and `render kick` share.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/number_list.h"

namespace tools {

// "1.5,-2" → {1.5, -2}, strictly (core/number_list.h)
using core::ParseNumberList;
// InputError naming the flag unless v is finite (CLI11 accepts "nan" and "inf" as doubles)
double RequireFinite(const std::string& flag, double v);

// one kick of a skill from a stand: --skill, --radius, --offset, --angle, --ball, --goalie
struct KickFlags {
  std::string skill = "ut";
  double radius = 0.202, offset = 0.053, angle = 0.0;  // the paper's stand (Table II)
  std::string ball = "0,0";
  std::string goalie = "none";
};
void AddKickFlags(CLI::App* cmd, KickFlags& flags);
// InputError naming the flag unless radius, offset, angle and ball are within sim/input_bounds.h;
// returns the ball position
std::vector<double> CheckKickFlags(const KickFlags& flags);

}  // namespace tools

namespace tools {
// InputError naming the flag unless the folder that would hold `path` exists and is writable, so a
// long run does not fail at its very end
void RequireWritableFolder(const std::string& flag, const std::string& path);
}  // namespace tools
