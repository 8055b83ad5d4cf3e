#pragma once
// The fixed-seed check of a policy that phase 2 stores and `kicklab regress` repeats: for each start
// block, the share of single greedy kicks from random points in the block that score.
#include <nlohmann/json.hpp>
#include <vector>

#include "learning/q_table.h"
#include "sim/kick_batch.h"
#include "tools/scoring.h"

namespace tools {

// [{"block", "x", "y", "kicks", "success_rate"}] with success_rate in percent
nlohmann::json EvaluateGreedy(sim::KickContext& ctx, const learning::QTable& table, const Stand& stand,
                              const std::vector<int>& blocks, int kicks, std::uint64_t seed,
                              int jobs);

}  // namespace tools
