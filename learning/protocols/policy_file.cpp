#include "learning/protocols/policy_file.h"

#include "learning/kick_actions.h"
#include "core/error.h"
#include "sim/input_bounds.h"

namespace protocols {

double GreedyAngleAtCentre(const learning::QTable& table, const learning::FieldGrid& grid,
                           const learning::KickActions& actions, int block) {
  const int action = table.StateVisits(block) > 0 ? table.GreedyAction(block) : learning::kStraightAction;
  const auto c = grid.Centre(block);
  return actions.Angle(action, c.x(), c.y());
}

void WritePolicy(const std::string& path, const learning::QLearner& learner,
                 const std::vector<int>& start_blocks, const Stand& stand,
                 const nlohmann::json& evaluated, const learning::TableHeader& header) {
  const learning::QTable& q = learner.Table();
  const learning::FieldGrid& grid = learner.Grid();
  // the greedy action of every visited block, readable without the sidecar
  nlohmann::json greedy = nlohmann::json::array();
  for (int b = 0; b < grid.NumBlocks(); ++b) {
    if (q.StateVisits(b) == 0) continue;
    const int a = q.GreedyAction(b);
    const auto c = grid.Centre(b);
    greedy.push_back({{"block", b}, {"x", c.x()}, {"y", c.y()}, {"action", a},
                      {"angle_rad", GreedyAngleAtCentre(q, grid, learner.Actions(), b)},
                      {"q", q.Value(b, a)},
                      {"visits", q.StateVisits(b)}});
  }
  const nlohmann::json payload = {
      {"radius_m", stand.radius_m},
      {"offset_m", stand.offset_m},
      {"skill", stand.skill},
      {"start_blocks", start_blocks},
      {"episodes", learner.EpisodesCompleted()},
      {"goals", learner.Goals()},
      {"kicks", learner.Kicks()},
      {"greedy", greedy},
      {"evaluated", evaluated}};
  learning::WriteQTableFile(path, header, payload, q);
}

learning::AimFrame AimOfConfig(const std::string& path, const nlohmann::json& config) {
  learning::StrictObject c(config, path, "created_by.config");
  if (!c.Has("aim")) return learning::AimFrame::kField;
  const std::string name = c.String("aim");
  if (name != "goal")
    c.Fail("aim", "expected \"goal\" or no field (the field frame), got \"" + name + "\"");
  return learning::AimFrame::kGoal;
}

bool GapActionOfConfig(const std::string& path, const nlohmann::json& config) {
  learning::StrictObject c(config, path, "created_by.config");
  if (!c.Has("gap_action")) return false;
  if (!c.Bool("gap_action")) c.Fail("gap_action", "expected true or no field (no gap kick action)");
  return true;
}

int ActionCountOfConfig(const std::string& path, const nlohmann::json& config) {
  return learning::NumActions(GapActionOfConfig(path, config));
}

learning::FieldGrid GridOfConfig(const std::string& path, const nlohmann::json& config) {
  learning::StrictObject c(config, path, "created_by.config");
  const nlohmann::json& grid = c.Any("grid");
  const auto integer = [&](std::size_t i, int max) {
    // an integer: unsigned as read from a file, signed as built in memory
    if (!grid.is_array() || grid.size() != 2 || !grid[i].is_number_integer() ||
        grid[i].get<std::int64_t>() < 1 || grid[i].get<std::int64_t>() > max)
      c.Fail("grid", "expected [COLS, ROWS], integers in [1, " + std::to_string(learning::kMaxGridColumns) +
                         "] x [1, " + std::to_string(learning::kMaxGridRows) + "], got " + grid.dump());
    return static_cast<int>(grid[i].get<std::int64_t>());
  };
  return learning::FieldGrid(integer(0, learning::kMaxGridColumns), integer(1, learning::kMaxGridRows));
}

Policy ReadPolicy(const std::string& path) {
  const nlohmann::json header_config = learning::ReadTable(path, learning::TableKind::kPolicy).header.config;
  const learning::FieldGrid grid = GridOfConfig(path, header_config);
  learning::QTableFile f =
      learning::ReadQTableFile(path, grid.NumStates(), ActionCountOfConfig(path, header_config));
  Policy p;
  p.grid = grid;
  p.header = f.header;
  p.table = std::move(f.table);
  p.payload = f.payload;
  learning::StrictObject payload(p.payload, path, "payload");
  p.stand.radius_m = payload.Number("radius_m");
  p.stand.offset_m = payload.Number("offset_m");
  sim::CheckRadius(path + ": field payload.radius_m", p.stand.radius_m);
  sim::CheckOffset(path + ": field payload.offset_m", p.stand.offset_m);
  p.stand.skill = payload.String("skill");
  for (double b : payload.Numbers("start_blocks")) {
    if (b < 0 || b >= grid.NumBlocks() || b != static_cast<int>(b))
      payload.Fail("start_blocks", "expected block indices in [0, " +
                                       std::to_string(grid.NumBlocks()) + ")");
    p.start_blocks.push_back(static_cast<int>(b));
  }
  payload.Integer("episodes");
  payload.Integer("goals");
  payload.Integer("kicks");
  payload.Any("greedy");
  payload.Any("evaluated");
  payload.RejectUnknownFields();
  learning::StrictObject config(p.header.config, path, "created_by.config");
  p.goalie = config.String("goalie");
  p.aim = AimOfConfig(path, p.header.config);
  p.gap_action = GapActionOfConfig(path, p.header.config);
  return p;
}

namespace {

nlohmann::json StateJson(const learning::QLearnerState& s) {
  nlohmann::json slots = nlohmann::json::array();
  for (const auto& sl : s.slots)
    slots.push_back({{"active", sl.active}, {"episode", sl.episode}, {"start_block", sl.start_block},
                     {"kicks", sl.kicks}, {"state", sl.state}, {"ball_x", sl.ball_x},
                     {"ball_y", sl.ball_y}, {"pending_action", sl.pending_action},
                     {"rng", {sl.rng[0], sl.rng[1], sl.rng[2], sl.rng[3]}}});
  return {{"seed", s.seed},
          {"start_blocks", s.start_blocks},
          {"next_episode", s.counts.next_episode},
          {"episodes_completed", s.counts.episodes_completed},
          {"goals", s.counts.goals},
          {"fails", s.counts.fails},
          {"capped", s.counts.capped},
          {"kicks", s.counts.kicks},
          {"rounds", s.counts.rounds},
          {"recent_goals", s.recent_goals},
          {"slots", slots},
          {"awaiting_outcomes", s.awaiting_outcomes}};
}

}  // namespace

void WriteLearnerCheckpoint(const std::string& path, const learning::QLearner& learner,
                            const learning::TableHeader& header) {
  const learning::QLearnerState s = learner.State();
  learning::WriteCheckpoint(path, header, StateJson(s), &learner.Table());
}

namespace {
// an int field read strictly (no fraction, no exponent, in range)
int IntField(learning::StrictObject& o, std::string_view key, std::int64_t lo, std::int64_t hi) {
  return static_cast<int>(o.Integer(key, lo, hi));
}
}  // namespace

learning::QLearner ReadLearnerCheckpoint(const std::string& path, const nlohmann::json& config,
                                         std::uint64_t seed, learning::GoalieYFn goalie_y) {
  // a resumed run must be the run that made the checkpoint: its seed and every setting, the
  // episode count and grid included (its table would match no fresh run otherwise); compared
  // before the sidecar is read, whose size follows from the grid
  learning::Checkpoint c{learning::ReadTable(path, learning::TableKind::kCheckpoint).header, {}, {}};
  if (c.header.seed != seed)
    throw core::InputError(path + ": field created_by.seed: the checkpoint was made with seed " +
                                   std::to_string(c.header.seed) + ", this run has --seed " +
                                   std::to_string(seed) + " (expected the same seed to resume)");
  if (c.header.config != config) {
    std::string diff;
    for (const auto& [key, value] : config.items()) {
      const bool same = c.header.config.contains(key) && c.header.config.at(key) == value;
      if (!same)
        diff += (diff.empty() ? "" : "; ") + key + ": checkpoint " +
                (c.header.config.contains(key) ? c.header.config.at(key).dump() : "(none)") +
                ", this run " + value.dump();
    }
    for (const auto& [key, value] : c.header.config.items())
      if (!config.contains(key)) diff += (diff.empty() ? "" : "; ") + key + ": checkpoint " + value.dump() + ", this run (none)";
    throw core::InputError(path + ": field created_by.config: the checkpoint was made with "
                                   "other settings than this run (" + diff + "); expected the same "
                                   "settings to resume");
  }
  const learning::FieldGrid grid = GridOfConfig(path, config);
  c = learning::ReadCheckpoint(path, grid.NumStates(), ActionCountOfConfig(path, config));
  if (!c.table)
    throw core::InputError(path + ": field payload.q_table: expected the Q-table sidecar");
  learning::QLearnerState s = ReadLearnerState(path, config, c.payload);
  s.num_states = c.table->NumStates();
  s.num_actions = c.table->NumActions();
  s.q = c.table->Values();
  s.visits = c.table->VisitCounts();
  try {
    return learning::QLearner::FromState(s, std::move(goalie_y));
  } catch (const core::InputError& e) {
    throw core::InputError(path + ": payload: " + e.what());
  }
}

learning::QLearnerState ReadLearnerState(const std::string& path, const nlohmann::json& config,
                                         const nlohmann::json& payload) {
  const learning::FieldGrid grid = GridOfConfig(path, config);
  learning::QLearnerState s;
  learning::StrictObject cfg(config, path, "created_by.config");
  s.config.epsilon = cfg.Number("epsilon");
  s.config.gamma = cfg.Number("gamma");
  if (cfg.Has("alpha") && config.at("alpha").is_string()) {
    if (cfg.String("alpha") != "visits") cfg.Fail("alpha", "expected a number or \"visits\"");
    s.config.alpha_by_visits = true;
  } else {
    s.config.alpha = cfg.Number("alpha");
  }
  if (cfg.Has("start_order")) {  // absent: the paper's uniform starts (phase2.cpp)
    if (cfg.String("start_order") != "outward") cfg.Fail("start_order", "expected \"outward\" or no field");
    s.config.start_order = learning::QLearnerConfig::StartOrder::kOutward;
    s.config.sweep_episodes = cfg.Integer("episodes", 1, std::int64_t{1} << 40);
  }
  s.config.aim = AimOfConfig(path, config);  // absent: the paper's field frame (phase2.cpp)
  s.config.gap_action = GapActionOfConfig(path, config);  // absent: no gap kick action
  if (cfg.Has("reward_phi")) s.config.reward.phi = cfg.Number("reward_phi");  // absent: the paper's
  s.config.initial_q = cfg.Number("initial_q");
  s.config.start_mouth_q = cfg.Number("start_mouth_q");
  s.config.batch_size = IntField(cfg, "batch_size", 1, 4096);
  s.config.max_kicks_per_episode = IntField(cfg, "max_kicks_per_episode", 1, 100);

  learning::StrictObject p(payload, path, "payload");
  s.seed = p.Unsigned("seed");
  s.grid_columns = grid.Columns();
  s.grid_rows = grid.Rows();
  s.grid_length = grid.Length();
  s.grid_width = grid.Width();
  for (double b : p.Numbers("start_blocks")) {
    if (!(b >= 0 && b < grid.NumBlocks() && b == static_cast<int>(b)))
      p.Fail("start_blocks", "expected block indices in [0, " + std::to_string(grid.NumBlocks()) + ")");
    s.start_blocks.push_back(static_cast<int>(b));
  }
  constexpr std::int64_t kMaxCount = std::int64_t{1} << 62;
  s.counts.next_episode = p.Integer("next_episode", 0, kMaxCount);
  s.counts.episodes_completed = p.Integer("episodes_completed", 0, kMaxCount);
  s.counts.goals = p.Integer("goals", 0, kMaxCount);
  s.counts.fails = p.Integer("fails", 0, kMaxCount);
  s.counts.capped = p.Integer("capped", 0, kMaxCount);
  s.counts.kicks = p.Integer("kicks", 0, kMaxCount);
  s.counts.rounds = p.Integer("rounds", 0, kMaxCount);
  for (double g : p.Numbers("recent_goals")) {
    if (g != 0 && g != 1) p.Fail("recent_goals", "expected entries 0 or 1");
    s.recent_goals.push_back(static_cast<std::uint8_t>(g));
  }
  const int num_actions = ActionCountOfConfig(path, config);
  for (learning::StrictObject& j : p.Objects("slots")) {
    learning::QLearnerSlot sl;
    sl.active = j.Bool("active");
    sl.episode = j.Integer("episode", -1, kMaxCount);
    sl.start_block = IntField(j, "start_block", -1, grid.NumStates() - 1);
    sl.kicks = IntField(j, "kicks", 0, 100);
    sl.state = IntField(j, "state", -1, grid.NumStates() - 1);
    sl.ball_x = j.Number("ball_x");
    sl.ball_y = j.Number("ball_y");
    sl.pending_action = IntField(j, "pending_action", -1, num_actions - 1);
    const nlohmann::json& rng = j.Any("rng");  // four unsigned 64-bit words
    if (!rng.is_array() || rng.size() != 4)
      j.Fail("rng", "expected 4 generator state words");
    for (int i = 0; i < 4; ++i) {
      if (!rng[i].is_number_unsigned())
        j.Fail("rng[" + std::to_string(i) + "]", "expected an integer in [0, 2^64 - 1], got " + rng[i].dump());
      sl.rng[i] = rng[i].get<std::uint64_t>();
    }
    j.RejectUnknownFields();
    s.slots.push_back(sl);
  }
  s.awaiting_outcomes = p.Bool("awaiting_outcomes");
  p.RejectUnknownFields();
  return s;
}

}  // namespace protocols
