#pragma once
// The fixed-seed check of a policy that phase 2 stores and `kicklab regress` repeats: for each start
// block, the share of single greedy kicks from random points in the block that score.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "learning/kick_actions.h"
#include "learning/q_table.h"
#include "learning/protocols/kick_mdp.h"

namespace protocols {

struct GreedyCheck {
  int block = 0;
  double x = 0, y = 0;  // the block's centre
  int kicks = 0;
  double success_rate = 0;  // percent
};

std::vector<GreedyCheck> CheckGreedy(KickMdp& mdp, const learning::QTable& table,
                                     const learning::KickActions& actions, const std::vector<int>& blocks,
                                     int kicks, std::uint64_t seed, int jobs);
// [{"block", "x", "y", "kicks", "success_rate"}], as policy files store it
nlohmann::json GreedyChecksJson(const std::vector<GreedyCheck>& checks);

}  // namespace protocols
