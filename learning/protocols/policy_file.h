#pragma once
// The phase-2 policy file (a kicklab table of kind "policy" with the Q-table in a binary sidecar,
// docs/table-format.md) and the Q-learner's checkpoint file.
#include <string>
#include <vector>

#include "learning/q_learning.h"
#include "learning/table_file.h"
#include "learning/protocols/stand.h"

namespace protocols {

struct Policy {
  learning::TableHeader header;
  learning::FieldGrid grid;  // the grid it was learned on (created_by.config.grid)
  Stand stand;
  std::string goalie;  // the goalie it was learned against
  std::vector<int> start_blocks;
  learning::QTable table;
  learning::AimFrame aim = learning::AimFrame::kField;  // created_by.config.aim (absent: field)
  bool gap_action = false;  // created_by.config.gap_action (absent: false); table has one more action
  nlohmann::json payload;
};

// `evaluated`: the fixed-seed greedy check of learning/protocols/greedy_check.h
// a phase-2 table's grid, created_by.config.grid = [COLS, ROWS]; InputError naming `path` and the
// field unless two integers within learning::kMaxGridColumns x kMaxGridRows
learning::FieldGrid GridOfConfig(const std::string& path, const nlohmann::json& config);

// a phase-2 table's aim frame: created_by.config.aim = "goal", or the field frame when absent;
// InputError naming `path` and the field for any other value
learning::AimFrame AimOfConfig(const std::string& path, const nlohmann::json& config);
// a phase-2 table's created_by.config.gap_action (absent: false), and its number of actions
bool GapActionOfConfig(const std::string& path, const nlohmann::json& config);
int ActionCountOfConfig(const std::string& path, const nlohmann::json& config);

// a block's arrow: the direction of its greedy action (the straight kick if never visited) from the
// block centre, as the policy file records it and the maps draw it
double GreedyAngleAtCentre(const learning::QTable& table, const learning::FieldGrid& grid,
                           const learning::KickActions& actions, int block);

void WritePolicy(const std::string& path, const learning::QLearner& learner,
                 const std::vector<int>& start_blocks, const Stand& stand,
                 const nlohmann::json& evaluated, const learning::TableHeader& header);
Policy ReadPolicy(const std::string& path);

void WriteLearnerCheckpoint(const std::string& path, const learning::QLearner& learner,
                            const learning::TableHeader& header);
// the checkpoint's seed must be `seed` and its config must equal `config` (the episode count
// included); the message names both values of each field that differs. goalie_y: as for QLearner
learning::QLearner ReadLearnerCheckpoint(const std::string& path, const nlohmann::json& config,
                                         std::uint64_t seed, learning::GoalieYFn goalie_y = {});
// the learner settings in `config` and the state in a checkpoint's `payload`, read strictly (every
// field present, integers without fraction and in range, no unknown field); the Q-table is not
// filled in. InputError naming `path` and the field.
learning::QLearnerState ReadLearnerState(const std::string& path, const nlohmann::json& config,
                                         const nlohmann::json& payload);

}  // namespace protocols
