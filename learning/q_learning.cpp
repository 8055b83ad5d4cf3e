#include "learning/q_learning.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "learning/baseline.h"
#include "learning/kick_actions.h"
#include "core/seed_streams.h"
#include "core/error.h"

namespace learning {

namespace {

using core::InputError;

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

bool InUnit(double v) { return v >= 0.0 && v <= 1.0; }  // false for NaN

}  // namespace

void ValidateQLearnerConfig(const QLearnerConfig& c) {
  Require(InUnit(c.epsilon), "q-learning config: field 'epsilon': expected a number in [0, 1]");
  Require(InUnit(c.gamma), "q-learning config: field 'gamma': expected a number in [0, 1]");
  Require(c.alpha > 0.0 && c.alpha <= 1.0,
          "q-learning config: field 'alpha': expected a number in (0, 1]");
  Require(std::isfinite(c.initial_q), "q-learning config: field 'initial_q': expected a finite number");
  Require(std::isfinite(c.start_mouth_q) && c.start_mouth_q >= 0.0,
          "q-learning config: field 'start_mouth_q': expected a finite number >= 0");
  Require(c.max_kicks_per_episode >= 1,
          "q-learning config: field 'max_kicks_per_episode': expected an integer >= 1");
  Require(c.batch_size >= 1, "q-learning config: field 'batch_size': expected an integer >= 1");
  Require(c.start_order != QLearnerConfig::StartOrder::kOutward || c.sweep_episodes >= 1,
          "q-learning config: field 'sweep_episodes': expected an integer >= 1 with the outward "
          "start order");
  ValidateRewardSpec(c.reward);
}

int EpsilonGreedy(const QTable& q, int state, double epsilon, core::Rng& rng,
                  const std::vector<int>& not_greedy) {
  if (!InUnit(epsilon)) throw std::invalid_argument("EpsilonGreedy: epsilon must be in [0, 1]");
  if (rng.Uniform01() < epsilon) {
    return static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(q.NumActions())));
  }
  return q.GreedyActionExcept(state, not_greedy);
}

double QTarget(const QTable& q, const Transition& t, double gamma) {
  return t.terminal ? t.reward : t.reward + gamma * q.MaxValue(t.next_state);
}

double ApplyQUpdate(QTable& q, const Transition& t, double gamma, double alpha) {
  const double target = QTarget(q, t, gamma);
  // alpha = 1 is the paper's rule; written out so the value is exactly the target
  const double v = alpha == 1.0 ? target : (1.0 - alpha) * q.Value(t.state, t.action) + alpha * target;
  q.SetValue(t.state, t.action, v);
  q.AddVisit(t.state, t.action);
  return v;
}

double LearningRate(const QLearnerConfig& c, const QTable& q, int state, int action) {
  if (!c.alpha_by_visits) return c.alpha;
  return 1.0 / (static_cast<double>(q.Visits(state, action)) + 1.0);
}

QLearnerConfig::StartOrder ParseStartOrder(const std::string& what, const std::string& name) {
  if (name == "random") return QLearnerConfig::StartOrder::kRandom;
  if (name == "outward") return QLearnerConfig::StartOrder::kOutward;
  throw core::InputError(what + ": expected random or outward, got '" + name + "'");
}

QLearner::QLearner(const QLearnerConfig& config, const FieldGrid& grid,
                   std::vector<int> start_blocks, std::uint64_t seed, GoalieYFn goalie_y)
    : config_(config),
      actions_(config.aim, config.gap_action ? std::move(goalie_y) : GoalieYFn{}),
      grid_(grid),
      start_blocks_(std::move(start_blocks)),
      seed_(seed) {
  ValidateQLearnerConfig(config_);
  Require(actions_.HasGapKick() == config_.gap_action,
          "q-learning: field 'gap_action': expected the goalie's model for the gap kick");
  Require(!start_blocks_.empty(), "q-learning: start blocks: expected at least one block");
  for (int b : start_blocks_) {
    Require(grid_.IsBlock(b), "q-learning: start block " + std::to_string(b) +
                                  ": expected a block index in [0, " +
                                  std::to_string(grid_.NumBlocks()) + ")");
  }
  const BaselineConfig goal;  // goal line and posts
  outward_blocks_ = FromTheGoalOutward(grid_, start_blocks_, goal.goal_x);
  const int num_actions = actions_.Count();
  q_ = QTable(grid_.NumStates(), num_actions, config_.initial_q);
  if (config_.start_mouth_q > 0.0) {
    for (int b : start_blocks_) {
      const auto c = grid_.Centre(b);
      if (c.x() >= goal.goal_x) continue;
      for (int a = 0; a < num_actions; ++a) {
        const double angle = actions_.Angle(a, c.x(), c.y());
        const double y = c.y() + (goal.goal_x - c.x()) * std::tan(angle);
        if (std::abs(angle) < 0.5 * std::numbers::pi && std::abs(y) < goal.post_y)
          q_.SetValue(b, a, config_.start_mouth_q);
      }
    }
  }
  // terminal states have no future: their Q stays 0 whatever initial_q is
  for (int s : {grid_.GoalState(), grid_.FailState()}) {
    for (int a = 0; a < num_actions; ++a) q_.SetValue(s, a, 0.0);
  }
  slots_.assign(config_.batch_size, QLearnerSlot{});
  slot_rngs_.assign(config_.batch_size, core::Rng(seed_));
}

KickRequest QLearner::RequestOf(int i) const {
  const QLearnerSlot& s = slots_[i];
  KickRequest r;
  r.slot = i;
  r.episode = s.episode;
  r.kick = s.kicks;
  r.state = s.state;
  r.ball_x = s.ball_x;
  r.ball_y = s.ball_y;
  r.action = s.pending_action;
  r.angle = actions_.Angle(s.pending_action, s.ball_x, s.ball_y);
  return r;
}

std::vector<KickRequest> QLearner::ProposeKicks(std::int64_t episode_limit) {
  if (awaiting_outcomes_) {
    throw std::logic_error("QLearner::ProposeKicks: outcomes of the previous round not applied");
  }
  std::vector<KickRequest> requests;
  for (int i = 0; i < config_.batch_size; ++i) {
    QLearnerSlot& s = slots_[i];
    core::Rng& rng = slot_rngs_[i];
    if (!s.active && counts_.next_episode < episode_limit) {
      // everything about an episode comes from its own stream, so the slot it lands in and the
      // number of workers do not matter for its start
      s = QLearnerSlot{};
      s.active = true;
      s.episode = counts_.next_episode++;
      rng = core::EpisodeRng(seed_, s.episode);
      // drawn in either order, so the rest of the episode's stream does not depend on it
      const std::size_t pick = rng.UniformInt(start_blocks_.size());
      s.start_block = start_blocks_[pick];
      if (config_.start_order == QLearnerConfig::StartOrder::kOutward &&
          s.episode < config_.sweep_episodes)
        s.start_block = outward_blocks_[static_cast<std::size_t>(
            s.episode * static_cast<std::int64_t>(outward_blocks_.size()) / config_.sweep_episodes)];
      const Eigen::Vector2d p = grid_.UniformPointIn(s.start_block, rng);
      s.state = s.start_block;
      s.ball_x = p.x();
      s.ball_y = p.y();
    }
    if (!s.active) continue;
    std::vector<int> proposed_here;
    for (const auto& r : requests)
      if (r.state == s.state && q_.Visits(r.state, r.action) == 0) proposed_here.push_back(r.action);
    s.pending_action = EpsilonGreedy(q_, s.state, config_.epsilon, rng, proposed_here);
    requests.push_back(RequestOf(i));
  }
  awaiting_outcomes_ = !requests.empty();
  return requests;
}

std::vector<KickRequest> QLearner::PendingKicks() const {
  std::vector<KickRequest> requests;
  if (!awaiting_outcomes_) return requests;
  for (int i = 0; i < config_.batch_size; ++i) {
    if (slots_[i].active) requests.push_back(RequestOf(i));
  }
  return requests;
}

void QLearner::FinishEpisode(QLearnerSlot& slot, bool scored, bool capped, double reward) {
  ++counts_.episodes_completed;
  if (scored) ++counts_.goals;
  if (capped) ++counts_.capped;
  if (!scored && !capped) ++counts_.fails;
  recent_goals_.push_back(scored ? 1 : 0);
  if (static_cast<int>(recent_goals_.size()) > kRecentWindow) recent_goals_.erase(recent_goals_.begin());
  last_finished_.push_back({slot.episode, slot.start_block, slot.kicks, scored, capped, reward});
  slot.active = false;
}

void QLearner::ApplyOutcomes(const std::vector<KickOutcomeLite>& outcomes) {
  if (!awaiting_outcomes_) {
    throw std::logic_error("QLearner::ApplyOutcomes: no kicks were proposed");
  }
  std::size_t expected = 0;
  for (const auto& s : slots_) expected += s.active ? 1 : 0;
  if (outcomes.size() != expected) {
    throw std::invalid_argument("QLearner::ApplyOutcomes: expected " + std::to_string(expected) +
                                " outcomes, got " + std::to_string(outcomes.size()));
  }
  // check everything first, so a bad outcome leaves the learner untouched
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    const KickOutcomeLite& o = outcomes[k];
    const bool known = o.terminal == KickTerminal::kContinue || o.terminal == KickTerminal::kGoal ||
                       o.terminal == KickTerminal::kFail;
    if (!known) throw std::invalid_argument("QLearner::ApplyOutcomes: unknown terminal kind");
    if (o.terminal == KickTerminal::kGoal && !std::isfinite(o.ball_y_for_reward)) {
      throw std::invalid_argument("QLearner::ApplyOutcomes: outcome " + std::to_string(k) +
                                  ": goal with a non-finite ball y");
    }
    if (o.terminal == KickTerminal::kContinue &&
        !(std::isfinite(o.final_x) && std::isfinite(o.final_y))) {
      throw std::invalid_argument("QLearner::ApplyOutcomes: outcome " + std::to_string(k) +
                                  ": non-finite final ball position");
    }
  }
  last_finished_.clear();
  std::size_t k = 0;
  for (auto& s : slots_) {
    if (!s.active) continue;
    const KickOutcomeLite& o = outcomes[k++];
    Transition t;
    t.state = s.state;
    t.action = s.pending_action;
    s.pending_action = -1;
    ++s.kicks;
    ++counts_.kicks;
    const int next_block =
        o.terminal == KickTerminal::kContinue ? grid_.BlockOf(o.final_x, o.final_y) : -1;
    if (o.terminal == KickTerminal::kGoal) {
      t.reward = GoalReward(o.ball_y_for_reward, config_.reward);
      t.next_state = grid_.GoalState();
      t.terminal = true;
      ApplyQUpdate(q_, t, config_.gamma, LearningRate(config_, q_, t.state, t.action));
      FinishEpisode(s, true, false, t.reward);
    } else if (o.terminal == KickTerminal::kFail || next_block < 0) {
      // a ball at rest off the grid is out of the field: fail
      t.reward = 0.0;
      t.next_state = grid_.FailState();
      t.terminal = true;
      ApplyQUpdate(q_, t, config_.gamma, LearningRate(config_, q_, t.state, t.action));
      FinishEpisode(s, false, false, 0.0);
    } else {
      t.reward = 0.0;
      t.next_state = next_block;
      t.terminal = false;
      ApplyQUpdate(q_, t, config_.gamma, LearningRate(config_, q_, t.state, t.action));
      if (s.kicks >= config_.max_kicks_per_episode) {
        FinishEpisode(s, false, true, 0.0);
      } else {
        s.state = next_block;
        s.ball_x = o.final_x;
        s.ball_y = o.final_y;
      }
    }
  }
  ++counts_.rounds;
  awaiting_outcomes_ = false;
}

void QLearner::Train(const std::function<KickOutcomeLite(const KickRequest&)>& env,
                     std::int64_t episodes) {
  if (!env) throw std::invalid_argument("QLearner::Train: environment function is empty");
  std::vector<KickOutcomeLite> outcomes;
  while (!Done(episodes)) {
    const std::vector<KickRequest> requests =
        awaiting_outcomes_ ? PendingKicks() : ProposeKicks(episodes);
    if (requests.empty()) {
      throw std::logic_error("QLearner::Train: no kicks to run before the episode count is reached");
    }
    outcomes.clear();
    for (const auto& r : requests) outcomes.push_back(env(r));
    ApplyOutcomes(outcomes);
  }
}

void QLearner::SetEstimate(int state, int action, double value, std::uint32_t samples) {
  Require(state >= 0 && state < q_.NumStates() && action >= 0 && action < q_.NumActions(),
          "q-learning: estimate of state " + std::to_string(state) + ", action " + std::to_string(action) +
              ": expected a state in [0, " + std::to_string(q_.NumStates()) + ") and an action in [0, " +
              std::to_string(q_.NumActions()) + ")");
  Require(std::isfinite(value), "q-learning: estimate of state " + std::to_string(state) + ", action " +
                                    std::to_string(action) + ": expected a finite number");
  q_.SetValue(state, action, value);
  q_.SetVisits(state, action, q_.Visits(state, action) + samples);
}

double QLearner::RecentGoalRate() const {
  if (recent_goals_.empty()) return std::numeric_limits<double>::quiet_NaN();
  int n = 0;
  for (auto g : recent_goals_) n += g;
  return static_cast<double>(n) / static_cast<double>(recent_goals_.size());
}

QLearnerState QLearner::State() const {
  QLearnerState st;
  st.config = config_;
  st.seed = seed_;
  st.grid_columns = grid_.Columns();
  st.grid_rows = grid_.Rows();
  st.grid_length = grid_.Length();
  st.grid_width = grid_.Width();
  st.start_blocks = start_blocks_;
  st.num_states = q_.NumStates();
  st.num_actions = q_.NumActions();
  st.q = q_.Values();
  st.visits = q_.VisitCounts();
  st.counts = counts_;
  st.recent_goals = recent_goals_;
  st.slots = slots_;
  for (std::size_t i = 0; i < slots_.size(); ++i) st.slots[i].rng = slot_rngs_[i].State();
  st.awaiting_outcomes = awaiting_outcomes_;
  return st;
}

QLearner QLearner::FromState(const QLearnerState& st, GoalieYFn goalie_y) {
  // the constructor validates config, grid and start blocks
  QLearner l(st.config, FieldGrid(st.grid_columns, st.grid_rows, st.grid_length, st.grid_width),
             st.start_blocks, st.seed, std::move(goalie_y));
  const std::string where = "q-learning state: ";
  const int num_actions = l.actions_.Count();
  Require(st.num_states == l.grid_.NumStates() && st.num_actions == num_actions,
          where + "table size: expected " + std::to_string(l.grid_.NumStates()) + " states x " +
              std::to_string(num_actions) + " actions");
  l.q_ = QTable::FromData(st.num_states, st.num_actions, st.q, st.visits);
  for (int s : {l.grid_.GoalState(), l.grid_.FailState()}) {
    for (int a = 0; a < num_actions; ++a) {
      Require(l.q_.Value(s, a) == 0.0, where + "terminal state " + std::to_string(s) +
                                           ": expected Q values of 0");
    }
  }
  const QLearnerCounts& c = st.counts;
  Require(c.next_episode >= 0 && c.episodes_completed >= 0 && c.goals >= 0 && c.fails >= 0 &&
              c.capped >= 0 && c.kicks >= 0 && c.rounds >= 0,
          where + "counters: expected non-negative values");
  Require(c.goals + c.fails + c.capped == c.episodes_completed,
          where + "counters: expected goals + fails + capped == episodes_completed");
  Require(c.episodes_completed <= c.next_episode,
          where + "counters: expected episodes_completed <= next_episode");
  Require(st.recent_goals.size() <= static_cast<std::size_t>(kRecentWindow) &&
              st.recent_goals.size() <= static_cast<std::size_t>(c.episodes_completed),
          where + "recent_goals: expected at most min(100, episodes_completed) entries");
  for (auto g : st.recent_goals) Require(g <= 1, where + "recent_goals: expected 0/1 entries");
  Require(st.slots.size() == static_cast<std::size_t>(st.config.batch_size),
          where + "slots: expected batch_size entries");
  std::int64_t active = 0;
  for (std::size_t i = 0; i < st.slots.size(); ++i) {
    const QLearnerSlot& s = st.slots[i];
    const std::string slot = where + "slot " + std::to_string(i) + ": ";
    const bool zero_rng = s.rng[0] == 0 && s.rng[1] == 0 && s.rng[2] == 0 && s.rng[3] == 0;
    // a free slot's generator is never drawn from again, but keep it so State() round-trips
    if (!s.active) {
      if (!zero_rng) l.slot_rngs_[i].SetState(s.rng);
      continue;
    }
    ++active;
    Require(s.episode >= 0 && s.episode < c.next_episode, slot + "episode index out of range");
    Require(l.grid_.IsBlock(s.start_block) && l.grid_.IsBlock(s.state), slot + "expected block indices");
    Require(s.kicks >= 0 && s.kicks < st.config.max_kicks_per_episode,
            slot + "kicks: expected [0, max_kicks_per_episode)");
    Require(std::isfinite(s.ball_x) && std::isfinite(s.ball_y) &&
                l.grid_.BlockOf(s.ball_x, s.ball_y) == s.state,
            slot + "ball position: expected a point in the slot's block");
    if (st.awaiting_outcomes) {
      Require(s.pending_action >= 0 && s.pending_action < num_actions,
              slot + "pending_action: expected an action while awaiting outcomes");
    } else {
      Require(s.pending_action == -1, slot + "pending_action: expected -1 between rounds");
    }
    l.slot_rngs_[i].SetState(s.rng);
  }
  Require(c.episodes_completed + active == c.next_episode,
          where + "counters: expected episodes_completed + active slots == next_episode");
  Require(!st.awaiting_outcomes || active > 0, where + "awaiting_outcomes with no active slot");
  l.slots_ = st.slots;
  l.counts_ = st.counts;
  l.recent_goals_ = st.recent_goals;
  l.awaiting_outcomes_ = st.awaiting_outcomes;
  return l;
}

}  // namespace learning
