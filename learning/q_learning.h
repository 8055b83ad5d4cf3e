#pragma once
// Tabular Q-learning of the kick angle per field block (seed paper, Table I), driven in rounds so
// that kicks can be simulated in parallel worker processes:
//   requests = learner.ProposeKicks();            // one kick per active episode slot
//   outcomes[i] = simulate(requests[i]);          // anywhere, any order, any number of workers
//   learner.ApplyOutcomes(outcomes);              // Q updates in slot order
// Everything random is drawn from core::Rng::ForStream(seed, episode index), so the learned table depends
// on (config, grid, start blocks, seed) only, never on how or where the kicks were evaluated.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "learning/field_grid.h"
#include "learning/kick_actions.h"
#include "learning/q_table.h"
#include "learning/reward.h"
#include "core/rng.h"

namespace learning {

struct QLearnerConfig {
  double epsilon = 0.1;  // exploration probability, [0, 1]; paper 0.1
  double gamma = 0.9;    // discount, [0, 1]; paper 0.9
  double alpha = 1.0;    // learning rate, (0, 1]; 1 = the paper's rule Q(s,a) = target
  // alpha = 1 / n(s,a) instead of `alpha`: Q(s,a) is the mean of all its targets so far (the
  // sample average of Sutton & Barto §2.4), so one noisy kick neither makes nor breaks an angle
  bool alpha_by_visits = false;
  double initial_q = 0.0;  // initial Q of every block state (terminal states stay 0), finite
  // > 0: in the start blocks, the angles whose line from the block centre crosses the goal mouth
  // start at this value instead of initial_q. Optimism (above the largest reward, 110.5) makes
  // the greedy choice try each such angle once before it settles; kept to the start blocks so that
  // kicks into unexplored blocks do not look promising through gamma * max Q(s')
  double start_mouth_q = 0.0;
  // where episodes start: uniformly over the start blocks (the paper's), or in a sweep from the
  // goal outward: the start blocks sorted by the distance of their centres from the goal centre,
  // episode e < sweep_episodes in the block at index e * n / sweep_episodes, so the blocks a far
  // chain kicks into are learned before it starts; uniform again after the sweep
  enum class StartOrder { kRandom, kOutward };
  StartOrder start_order = StartOrder::kRandom;
  std::int64_t sweep_episodes = 0;  // with kOutward, >= 1 (phase 2: its episode count)
  AimFrame aim = AimFrame::kField;  // what the actions' angles are measured from (kick_actions.h)
  // one more action, kGapAction: the hand-coded gap kick (kick_actions.h; beyond the paper). The
  // learner then needs the goalie's model (QLearner's goalie_y)
  bool gap_action = false;
  int max_kicks_per_episode = 10;  // >= 1; a chain still running after this many kicks ends unscored
  int batch_size = 16;             // episodes in flight per round, >= 1 (changes the result)
  RewardSpec reward;               // Eq. 4, lambda = 100, phi = 10
};

// "random" | "outward" (e.g. the --start-order flag) → the start order; InputError naming `what`
QLearnerConfig::StartOrder ParseStartOrder(const std::string& what, const std::string& name);

// throws core::InputError naming the field
void ValidateQLearnerConfig(const QLearnerConfig& config);

// one observed step; terminal next states (Goal/Fail) contribute 0 to the target
struct Transition {
  int state = 0;
  int action = 0;
  double reward = 0.0;
  int next_state = 0;
  bool terminal = false;
};

// with probability epsilon a uniform action over all actions, else QTable::GreedyAction; always
// draws one Uniform01 (and one UniformInt when exploring)
// `not_greedy`: actions the greedy branch skips (see QLearner::ProposeKicks)
int EpsilonGreedy(const QTable& q, int state, double epsilon, core::Rng& rng,
                  const std::vector<int>& not_greedy = {});
// r (terminal) or r + gamma * max_a' Q(s', a')
double QTarget(const QTable& q, const Transition& t, double gamma);
// Q(s,a) <- (1 - alpha) Q(s,a) + alpha * target, visit count + 1; returns the new value
double ApplyQUpdate(QTable& q, const Transition& t, double gamma, double alpha);
// the learning rate the config gives the next update of (state, action)
double LearningRate(const QLearnerConfig& config, const QTable& q, int state, int action);

enum class KickTerminal : int { kContinue = 0, kGoal = 1, kFail = 2 };

struct KickRequest {
  int slot = 0;               // episode slot, [0, batch_size)
  std::int64_t episode = 0;   // global episode index (0, 1, 2, ...), e.g. for a simulator seed
  int kick = 0;               // kick number within the episode, from 0
  int state = 0;              // block of the ball
  double ball_x = 0.0;        // m, ball position before the kick
  double ball_y = 0.0;        // m
  int action = 0;             // kick action (kick_actions.h)
  double angle = 0.0;         // rad, the learner's KickActions::Angle(action, ball_x, ball_y)
};

struct KickOutcomeLite {
  KickTerminal terminal = KickTerminal::kFail;
  double final_x = 0.0;            // m, where the ball came to rest (used for kContinue)
  double final_y = 0.0;            // m
  double ball_y_for_reward = 0.0;  // m, the ball's y in the goal (used for kGoal)
};

struct EpisodeRecord {
  std::int64_t episode = 0;
  int start_block = 0;
  int kicks = 0;
  bool scored = false;
  bool capped = false;   // ended by max_kicks_per_episode
  double reward = 0.0;   // reward of the last kick
};

// one episode slot, as saved in a checkpoint
struct QLearnerSlot {
  bool active = false;
  std::int64_t episode = -1;
  int start_block = -1;
  int kicks = 0;              // kicks already taken in this episode
  int state = -1;             // block of the ball (active slots)
  double ball_x = 0.0;        // m
  double ball_y = 0.0;        // m
  int pending_action = -1;    // proposed, waiting for its outcome; else -1
  core::Rng::StateWords rng{};      // the episode's generator
};

// the learner's running counts; goals + fails + capped == episodes_completed
struct QLearnerCounts {
  std::int64_t next_episode = 0;  // episodes started
  std::int64_t episodes_completed = 0;
  std::int64_t goals = 0;
  std::int64_t fails = 0;
  std::int64_t capped = 0;  // ended by the kick limit
  std::int64_t kicks = 0;
  std::int64_t rounds = 0;  // ProposeKicks rounds
  bool operator==(const QLearnerCounts&) const = default;
};

// everything needed to resume bit-identically (a file format is written elsewhere)
struct QLearnerState {
  QLearnerConfig config;
  std::uint64_t seed = 0;
  int grid_columns = 0;
  int grid_rows = 0;
  double grid_length = 0.0;  // m
  double grid_width = 0.0;   // m
  std::vector<int> start_blocks;
  int num_states = 0;
  int num_actions = 0;
  std::vector<double> q;                // row-major by state
  std::vector<std::uint32_t> visits;
  QLearnerCounts counts;
  std::vector<std::uint8_t> recent_goals;  // last <= 100 finished episodes, oldest first, 0/1
  std::vector<QLearnerSlot> slots;         // batch_size entries
  bool awaiting_outcomes = false;
};

class QLearner {
 public:
  static constexpr std::int64_t kNoLimit = std::numeric_limits<std::int64_t>::max();
  static constexpr int kRecentWindow = 100;

  // start_blocks: non-empty, each a block of grid; goalie_y: the goalie's model, required with
  // config.gap_action (and unused without); throws core::InputError
  QLearner(const QLearnerConfig& config, const FieldGrid& grid, std::vector<int> start_blocks,
           std::uint64_t seed, GoalieYFn goalie_y = {});

  // one kick per active slot, in slot order; free slots start new episodes first (episode index
  // < episode_limit). A greedy pick skips the never-tried actions already proposed this round in
  // the same state: their value is only the initial guess, which one outcome replaces, so a
  // sequential learner would not try one twice on it (without this, an optimistic sweep with a
  // batch of 16 in one block tries each action 16 times).
  // Empty when nothing is left to do. Throws std::logic_error if the previous
  // round's outcomes have not been applied.
  std::vector<KickRequest> ProposeKicks(std::int64_t episode_limit = kNoLimit);
  // the requests of the round waiting for outcomes (e.g. after FromState), else empty
  std::vector<KickRequest> PendingKicks() const;
  // outcomes in the order of the requests; throws std::invalid_argument on a count mismatch or a
  // non-finite position it needs
  void ApplyOutcomes(const std::vector<KickOutcomeLite>& outcomes);
  bool Done(std::int64_t total_episodes) const { return counts_.episodes_completed >= total_episodes; }

  // loops ProposeKicks(episodes) / ApplyOutcomes until `episodes` episodes have finished
  void Train(const std::function<KickOutcomeLite(const KickRequest&)>& env, std::int64_t episodes);

  const QTable& Table() const { return q_; }
  // replaces Q(state, action) by an estimate from `samples` more kicks (phase 2's Monte Carlo
  // confirmation, protocols/confirm.h), adding them to its visit count; InputError for a state or action out of range or a
  // value that is not finite
  void SetEstimate(int state, int action, double value, std::uint32_t samples);
  const KickActions& Actions() const { return actions_; }
  const FieldGrid& Grid() const { return grid_; }
  const QLearnerConfig& Config() const { return config_; }
  std::int64_t EpisodesStarted() const { return counts_.next_episode; }
  std::int64_t EpisodesCompleted() const { return counts_.episodes_completed; }
  std::int64_t Goals() const { return counts_.goals; }
  std::int64_t Fails() const { return counts_.fails; }
  std::int64_t Capped() const { return counts_.capped; }
  std::int64_t Kicks() const { return counts_.kicks; }
  std::int64_t Rounds() const { return counts_.rounds; }
  // goal rate over the last <= 100 finished episodes; NaN before the first
  double RecentGoalRate() const;
  // episodes finished by the last ApplyOutcomes, in slot order
  const std::vector<EpisodeRecord>& LastFinished() const { return last_finished_; }

  QLearnerState State() const;
  // throws core::InputError if the state is inconsistent; goalie_y as for the constructor
  static QLearner FromState(const QLearnerState& state, GoalieYFn goalie_y = {});

 private:
  KickRequest RequestOf(int slot_index) const;
  void FinishEpisode(QLearnerSlot& slot, bool scored, bool capped, double reward);

  QLearnerConfig config_;
  KickActions actions_;
  FieldGrid grid_;
  std::vector<int> start_blocks_;
  std::vector<int> outward_blocks_;  // start_blocks_ sorted from the goal outward
  std::uint64_t seed_;
  QTable q_;
  std::vector<QLearnerSlot> slots_;
  std::vector<core::Rng> slot_rngs_;
  QLearnerCounts counts_;
  std::vector<std::uint8_t> recent_goals_;
  bool awaiting_outcomes_ = false;
  std::vector<EpisodeRecord> last_finished_;
};

}  // namespace learning
