#include "learning/q_table.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace learning {

namespace {

void CheckSizes(int num_states, int num_actions) {
  if (num_states < 1 || num_actions < 1) {
    throw core::InputError("q table: states/actions: expected counts >= 1, got " +
                                   std::to_string(num_states) + " x " +
                                   std::to_string(num_actions));
  }
}

}  // namespace

QTable::QTable(int num_states, int num_actions, double initial_value)
    : num_states_(num_states), num_actions_(num_actions) {
  CheckSizes(num_states, num_actions);
  if (!std::isfinite(initial_value)) {
    throw core::InputError("q table: initial value: expected a finite number");
  }
  const std::size_t n = static_cast<std::size_t>(num_states) * num_actions;
  q_.assign(n, initial_value);
  visits_.assign(n, 0);
}

QTable QTable::FromData(int num_states, int num_actions, std::vector<double> values,
                        std::vector<std::uint32_t> visits) {
  CheckSizes(num_states, num_actions);
  const std::size_t n = static_cast<std::size_t>(num_states) * num_actions;
  if (values.size() != n || visits.size() != n) {
    throw core::InputError("q table: values/visits: expected " + std::to_string(n) +
                                   " entries each, got " + std::to_string(values.size()) + " and " +
                                   std::to_string(visits.size()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(values[i])) {
      throw core::InputError("q table: value " + std::to_string(i) +
                                     ": expected a finite number");
    }
  }
  QTable t;
  t.num_states_ = num_states;
  t.num_actions_ = num_actions;
  t.q_ = std::move(values);
  t.visits_ = std::move(visits);
  return t;
}

namespace {

void CheckState(int state, int num_states) {
  if (state < 0 || state >= num_states) {
    throw std::out_of_range("q table: state " + std::to_string(state) + " is not in [0, " +
                            std::to_string(num_states) + ")");
  }
}

}  // namespace

int QTable::GreedyAction(int state) const { return GreedyActionExcept(state, {}); }

int QTable::GreedyActionExcept(int state, const std::vector<int>& excluded) const {
  CheckState(state, num_states_);
  const double* row = &q_[Index(state, 0)];
  // distance from the middle action, rounded down: the straight kick for kNumActions angles, and
  // still for them plus the gap kick after them (kick_actions.h), which then loses every tie
  const int middle = (num_actions_ - 1) / 2;
  auto dist = [middle](int a) { return std::abs(a - middle); };
  auto is_excluded = [&](int a) {
    return std::find(excluded.begin(), excluded.end(), a) != excluded.end();
  };
  int best = -1;
  for (int a = 0; a < num_actions_; ++a) {
    if (is_excluded(a)) continue;
    if (best < 0 || row[a] > row[best] || (row[a] == row[best] && dist(a) < dist(best)))
      best = a;
  }
  return best < 0 ? GreedyActionExcept(state, {}) : best;
}

double QTable::MaxValue(int state) const { return Value(state, GreedyAction(state)); }

std::uint64_t QTable::StateVisits(int state) const {
  CheckState(state, num_states_);
  std::uint64_t sum = 0;
  for (int a = 0; a < num_actions_; ++a) sum += visits_[Index(state, a)];
  return sum;
}

}  // namespace learning
