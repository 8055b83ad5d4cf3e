#pragma once
// The whole-field evaluation (issue 16): from random starts in every block of a region, the
// learned greedy chain and the hand-coded chain (chains.h: at the goal centre until within shot
// range, then the gap kick beside the goalie) from the same starts with the same kick seeds; per
// block and over all, the goal rate within the chain limit and the mean kicks of the chains that
// scored. The result is a struct; its report table payload and Markdown are written from it.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learning/protocols/chains.h"
#include "learning/protocols/kick_mdp.h"
#include "learning/q_table.h"

namespace protocols {

struct FieldEvalOptions {
  // x0, x1, y0, y1 (m): the blocks whose centre lies in [x0, x1] x [y0, y1]
  std::array<double, 4> region{-15, 15, -10, 10};
  int starts_per_block = 4;
  int max_kicks = 10;          // kicks per chain
  double shot_range_m = 5.0;   // the hand-coded chain shoots from this close to the goal centre
  int chains_to_draw = 6;      // learned chains kept as paths, from the starts farthest from goal
  std::uint64_t seed = 1;
  int jobs = 0;
  bool progress = false;       // a progress line per round on stderr
};

struct FieldBlockResult {
  int block = 0;
  double x = 0, y = 0;  // m, the block centre
  int starts = 0;
  int learned_goals = 0, handcoded_goals = 0;
  int learned_kicks_scored = 0, handcoded_kicks_scored = 0;  // kicks of the chains that scored
  // the starts where both chains scored, and their kicks there: the learned chain scores from starts
  // the hand-coded one does not, so only these compare the kicks of the two like for like
  int both_scored = 0, learned_kicks_both = 0, handcoded_kicks_both = 0;
  bool visited = false;   // the policy learned this block (a visit in its Q-table)
  double angle_rad = 0;   // the learned greedy angle (straight when never visited)
  bool gap_kick = false;  // that greedy action is the gap kick (phase2 --gap-action)
};

// a block's or the summary's rates: percent, and mean kicks of the chains that scored (NaN: none),
// and over the starts where both scored
struct FieldRates {
  int starts = 0;
  int learned_goals = 0, handcoded_goals = 0;
  double learned_goal_rate = 0, handcoded_goal_rate = 0;
  double learned_mean_kicks = 0, handcoded_mean_kicks = 0;
  int both_scored = 0;
  double learned_mean_kicks_both_scored = 0, handcoded_mean_kicks_both_scored = 0;
};
FieldRates RatesOf(const std::vector<FieldBlockResult>& blocks);

struct FieldReport {
  FieldEvalOptions options;
  std::string goalie;
  learning::FieldGrid grid;
  std::vector<FieldBlockResult> blocks;
  std::vector<Chain> drawn;  // the learned chains kept as paths
  // blocks whose learned rate is at least the hand-coded rate minus its standard error
  // (sqrt(p (1 - p) / n)), and strictly above it
  int blocks_not_worse = 0, blocks_better = 0;
};

// InputError for a region that is not finite, empty, or holds no block centre
std::vector<int> RegionBlocks(const learning::FieldGrid& grid, const std::array<double, 4>& region);

// the greedy policy `table` on the mdp's grid against the context's goalie
FieldReport RunFieldEval(KickMdp& mdp, const learning::QTable& table, const learning::KickActions& actions,
                         const FieldEvalOptions& options);

// the report's configuration additions: the policy and the protocol's counts
nlohmann::json FieldEvalConfig(nlohmann::json context_config, const std::string& policy_path,
                               const std::string& policy_fingerprint, const FieldReport& report);
// {"protocol": "field", "goalie", "grid", "rates_unit", "blocks": [...], "summary", "chains"}
nlohmann::json FieldEvalPayload(const FieldReport& report);
std::string FieldEvalMarkdown(const FieldReport& report, const std::string& command_line);

// a field report table read back (for its map): the grid, goalie, chain limit, blocks and chains;
// InputError naming the file and the field
FieldReport ReadFieldReport(const std::string& path);

}  // namespace protocols
