#include "tools/scoring.h"

#include <sstream>

#include "learning/table_file.h"
#include "robot_models/input_error.h"
#include "sim/input_bounds.h"
#include "tools/cli_util.h"

namespace tools {

Stand ReadStand(const std::string& path) {
  const learning::Table t = learning::ReadTable(path, learning::TableKind::kPhase1);
  learning::StrictObject payload(t.payload, path, "payload");
  learning::StrictObject config(t.header.config, path, "created_by.config");
  Stand s;
  s.radius_m = payload.Number("radius_m");
  s.offset_m = payload.Number("offset_m");
  s.skill = config.String("skill");
  s.fingerprint = t.header.physics_fingerprint;
  sim::CheckRadius(path + ": field payload.radius_m", s.radius_m);
  sim::CheckOffset(path + ": field payload.offset_m", s.offset_m);
  return s;
}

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

std::vector<int> ParseBlocks(const std::string& spec, const learning::FieldGrid& grid) {
  std::vector<int> blocks;
  if (spec == "table3") {
    for (const auto& p : Table3Points()) blocks.push_back(grid.BlockContaining(p.x, p.y));
    return blocks;
  }
  if (spec == "all") {
    for (int b = 0; b < grid.NumBlocks(); ++b) blocks.push_back(b);
    return blocks;
  }
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const auto xy = ParseNumberList("--blocks", item, 2);
    const int b = grid.BlockContaining(xy[0], xy[1]);
    if (b < 0)
      throw robot_models::InputError("--blocks: point " + item + " is off the field (x in [-15, 15], "
                                     "y in [-10, 10])");
    blocks.push_back(b);
  }
  if (blocks.empty())
    throw robot_models::InputError("--blocks: expected table3, all or X,Y[;X,Y...]");
  return blocks;
}

learning::KickOutcomeLite ToLite(const sim::KickOutcome& o) {
  learning::KickOutcomeLite lite;
  lite.final_x = o.ball_final.x();
  lite.final_y = o.ball_final.y();
  lite.ball_y_for_reward = o.ball_final.y();
  if (o.terminal == sim::KickTerminal::kGoal && !o.goalie_touched && !o.fell) {
    lite.terminal = learning::KickTerminal::kGoal;
  } else if (o.terminal == sim::KickTerminal::kRest && !o.fell && !o.goalie_touched) {
    lite.terminal = learning::KickTerminal::kContinue;
  } else if (o.terminal == sim::KickTerminal::kTimeLimit && !o.fell && !o.goalie_touched) {
    lite.terminal = learning::KickTerminal::kContinue;
  } else {
    lite.terminal = learning::KickTerminal::kFail;
  }
  return lite;
}

sim::KickScenario ScenarioFor(const Stand& stand, double ball_x, double ball_y, double angle,
                              std::uint64_t seed) {
  sim::KickScenario s;
  s.ball = {ball_x, ball_y};
  s.radius_m = stand.radius_m;
  s.offset_m = stand.offset_m;
  s.kick_angle_rad = angle;
  s.seed = seed;
  return s;
}

}  // namespace tools
