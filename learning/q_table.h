#pragma once
// Dense Q-table indexed by (state, action), with a visit count per entry. A dense array instead of a
// string-keyed map (STYLE.md: OpenSpiel's weakness): smaller, faster, deterministic to iterate.
#include <cstdint>
#include <vector>

namespace learning {

class QTable {
 public:
  QTable() = default;
  // num_states, num_actions >= 1, finite initial_value; throws core::InputError
  QTable(int num_states, int num_actions, double initial_value);
  // rebuild from stored data (checkpoints, table files), row-major by state; sizes must match
  // num_states * num_actions (throws core::InputError)
  static QTable FromData(int num_states, int num_actions, std::vector<double> values,
                         std::vector<std::uint32_t> visits);

  int NumStates() const { return num_states_; }
  int NumActions() const { return num_actions_; }
  double Value(int state, int action) const { return q_[Index(state, action)]; }
  void SetValue(int state, int action, double v) { q_[Index(state, action)] = v; }
  std::uint32_t Visits(int state, int action) const { return visits_[Index(state, action)]; }
  void AddVisit(int state, int action) { ++visits_[Index(state, action)]; }
  void SetVisits(int state, int action, std::uint32_t n) { visits_[Index(state, action)] = n; }
  // greedy action; ties go to the action nearest the middle one, (NumActions() - 1) / 2 rounded
  // down (kickAngle 0), then lower
  int GreedyAction(int state) const;
  // the same among the actions not in `excluded`; GreedyAction(state) if that leaves none
  int GreedyActionExcept(int state, const std::vector<int>& excluded) const;
  double MaxValue(int state) const;
  std::uint64_t StateVisits(int state) const;

  const std::vector<double>& Values() const { return q_; }
  const std::vector<std::uint32_t>& VisitCounts() const { return visits_; }

 private:
  std::size_t Index(int state, int action) const {
    return static_cast<std::size_t>(state) * num_actions_ + action;
  }
  int num_states_ = 0;
  int num_actions_ = 0;
  std::vector<double> q_;
  std::vector<std::uint32_t> visits_;
};

}  // namespace learning
