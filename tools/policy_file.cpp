#include "tools/policy_file.h"

#include "learning/kick_actions.h"
#include "robot_models/input_error.h"

namespace tools {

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
                      {"angle_rad", learning::AngleOfAction(a)}, {"q", q.Value(b, a)},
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

Policy ReadPolicy(const std::string& path) {
  const learning::FieldGrid grid;
  learning::QTableFile f =
      learning::ReadQTableFile(path, grid.NumStates(), learning::kNumActions);
  Policy p;
  p.header = f.header;
  p.table = std::move(f.table);
  p.payload = f.payload;
  learning::StrictObject payload(p.payload, path, "payload");
  p.stand.radius_m = payload.Number("radius_m");
  p.stand.offset_m = payload.Number("offset_m");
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
          {"next_episode", s.next_episode},
          {"episodes_completed", s.episodes_completed},
          {"goals", s.goals},
          {"fails", s.fails},
          {"capped", s.capped},
          {"kicks", s.kicks},
          {"rounds", s.rounds},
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

learning::QLearner ReadLearnerCheckpoint(const std::string& path, const nlohmann::json& config) {
  const learning::FieldGrid grid;
  const learning::Checkpoint c =
      learning::ReadCheckpoint(path, grid.NumStates(), learning::kNumActions);
  nlohmann::json stored = c.header.config, wanted = config;
  stored.erase("episodes");
  wanted.erase("episodes");
  if (stored != wanted)
    throw robot_models::InputError(path + ": field created_by.config: the checkpoint was made with "
                                   "other settings than this run (" + stored.dump() + ")");
  if (!c.table)
    throw robot_models::InputError(path + ": field payload.q_table: expected the Q-table sidecar");
  learning::QLearnerState s;
  try {
    const nlohmann::json& p = c.payload;
    s.config.epsilon = config.at("epsilon").get<double>();
    s.config.gamma = config.at("gamma").get<double>();
    if (config.at("alpha").is_string()) {
      if (config.at("alpha").get<std::string>() != "visits")
        throw robot_models::InputError(path + ": field created_by.config.alpha: expected a number or \"visits\"");
      s.config.alpha_by_visits = true;
    } else {
      s.config.alpha = config.at("alpha").get<double>();
    }
    s.config.initial_q = config.at("initial_q").get<double>();
    s.config.start_mouth_q = config.at("start_mouth_q").get<double>();
    s.config.batch_size = config.at("batch_size").get<int>();
    s.config.max_kicks_per_episode = config.at("max_kicks_per_episode").get<int>();
    s.seed = p.at("seed").get<std::uint64_t>();
    s.grid_columns = grid.Columns();
    s.grid_rows = grid.Rows();
    s.grid_length = grid.Length();
    s.grid_width = grid.Width();
    s.start_blocks = p.at("start_blocks").get<std::vector<int>>();
    s.num_states = c.table->NumStates();
    s.num_actions = c.table->NumActions();
    s.q = c.table->Values();
    s.visits = c.table->VisitCounts();
    s.next_episode = p.at("next_episode").get<std::int64_t>();
    s.episodes_completed = p.at("episodes_completed").get<std::int64_t>();
    s.goals = p.at("goals").get<std::int64_t>();
    s.fails = p.at("fails").get<std::int64_t>();
    s.capped = p.at("capped").get<std::int64_t>();
    s.kicks = p.at("kicks").get<std::int64_t>();
    s.rounds = p.at("rounds").get<std::int64_t>();
    s.recent_goals = p.at("recent_goals").get<std::vector<std::uint8_t>>();
    for (const auto& j : p.at("slots")) {
      learning::QLearnerSlot sl;
      sl.active = j.at("active").get<bool>();
      sl.episode = j.at("episode").get<std::int64_t>();
      sl.start_block = j.at("start_block").get<int>();
      sl.kicks = j.at("kicks").get<int>();
      sl.state = j.at("state").get<int>();
      sl.ball_x = j.at("ball_x").get<double>();
      sl.ball_y = j.at("ball_y").get<double>();
      sl.pending_action = j.at("pending_action").get<int>();
      const auto rng = j.at("rng").get<std::vector<std::uint64_t>>();
      if (rng.size() != 4) throw std::runtime_error("rng: expected 4 state words");
      for (int i = 0; i < 4; ++i) sl.rng[i] = rng[i];
      s.slots.push_back(sl);
    }
    s.awaiting_outcomes = p.at("awaiting_outcomes").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw robot_models::InputError(path + ": payload: " + e.what());
  } catch (const std::runtime_error& e) {
    throw robot_models::InputError(path + ": payload: " + e.what());
  }
  return learning::QLearner::FromState(s);
}

}  // namespace tools
