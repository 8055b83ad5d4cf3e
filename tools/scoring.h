#pragma once
// Pieces phase 2, evaluate, render and regress share: the phase-1 stand, the start blocks, the
// Table III points, and the mapping from a physical kick outcome to the paper's MDP.
#include <string>
#include <vector>

#include "learning/field_grid.h"
#include "learning/q_learning.h"
#include "sim/kick_episode.h"

namespace tools {

struct Stand {
  double radius_m = 0.202;
  double offset_m = 0.053;
  std::string skill = "ut";
  std::string fingerprint;
};
Stand ReadStand(const std::string& kick_stand_json);

// the paper's 14 Table III points: X in {10, 10.5, ..., 13}, Y in {0, 2}
struct TablePoint {
  double x, y;
  double paper_success_rate;  // the paper's "success rate of our proposed method" (%)
  double paper_handcoded_rate;
  int paper_successful_sets;
};
const std::vector<TablePoint>& Table3Points();

// "table3" | "all" | "X,Y[;X,Y...]" → blocks containing those points, in the order given
std::vector<int> ParseBlocks(const std::string& spec, const learning::FieldGrid& grid);

// goal → GoalState with the ball's y; the goalie touched it, it left the field, an own goal, the
// striker fell, or the episode was invalid → FailState; at rest (or time limit) on the field → next
// block
learning::KickOutcomeLite ToLite(const sim::KickOutcome& outcome);

sim::KickScenario ScenarioFor(const Stand& stand, double ball_x, double ball_y, double angle,
                              std::uint64_t seed);

}  // namespace tools
