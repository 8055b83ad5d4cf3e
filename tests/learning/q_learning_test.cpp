#include "learning/q_learning.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "learning/kick_actions.h"
#include "core/error.h"

namespace learning {
namespace {

// actions above 45 deg
const int kSteepAction = ActionOfAngle(std::numbers::pi / 4);

// 1-D corridor of 4 blocks along x; actions above 45 deg move one block toward +x (the last block
// scores with ballY = 0), all others move one block back (the first block fails)
struct Corridor {
  FieldGrid grid{4, 1, 4.0, 1.0};
  KickOutcomeLite operator()(const KickRequest& r) const {
    const int col = grid.RowCol(r.state).col;
    KickOutcomeLite o;
    if (r.action > kSteepAction) {
      if (col == 3) {
        o.terminal = KickTerminal::kGoal;
        o.ball_y_for_reward = 0.0;
        return o;
      }
      o.terminal = KickTerminal::kContinue;
      const Eigen::Vector2d c = grid.Centre(r.state + 1);
      o.final_x = c.x();
      o.final_y = c.y();
      return o;
    }
    if (col == 0) {
      o.terminal = KickTerminal::kFail;
      return o;
    }
    o.terminal = KickTerminal::kContinue;
    const Eigen::Vector2d c = grid.Centre(r.state - 1);
    o.final_x = c.x();
    o.final_y = c.y();
    return o;
  }
};

// two blocks; only the straight kick (action 180) is any good. From block 0 it reaches block 1 with probability 0.8
// (else the ball stays in block 0); from block 1 it scores with ballY uniform in [-1, 1], so the
// expected reward is 105. The draw depends only on the request, like a seeded simulator.
struct Noisy {
  FieldGrid grid{2, 1, 2.0, 1.0};
  KickOutcomeLite operator()(const KickRequest& r) const {
    core::Rng rng = core::Rng::ForStream(777, static_cast<std::uint64_t>(r.episode) * 64 + r.kick);
    KickOutcomeLite o;
    if (r.action != kStraightAction) {
      o.terminal = KickTerminal::kFail;
      return o;
    }
    if (r.state == 1) {
      o.terminal = KickTerminal::kGoal;
      o.ball_y_for_reward = rng.Uniform(-1.0, 1.0);
      return o;
    }
    o.terminal = KickTerminal::kContinue;
    const Eigen::Vector2d c = grid.Centre(rng.Bernoulli(0.8) ? 1 : 0);
    o.final_x = c.x();
    o.final_y = c.y();
    return o;
  }
};

void ExpectSameState(const QLearnerState& a, const QLearnerState& b) {
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.visits, b.visits);
  EXPECT_TRUE(a.counts == b.counts);
  EXPECT_EQ(a.recent_goals, b.recent_goals);
  ASSERT_EQ(a.slots.size(), b.slots.size());
  for (std::size_t i = 0; i < a.slots.size(); ++i) {
    EXPECT_EQ(a.slots[i].active, b.slots[i].active);
    EXPECT_EQ(a.slots[i].episode, b.slots[i].episode);
    EXPECT_EQ(a.slots[i].kicks, b.slots[i].kicks);
    EXPECT_EQ(a.slots[i].state, b.slots[i].state);
    EXPECT_EQ(a.slots[i].ball_x, b.slots[i].ball_x);
    EXPECT_EQ(a.slots[i].ball_y, b.slots[i].ball_y);
    EXPECT_EQ(a.slots[i].pending_action, b.slots[i].pending_action);
    EXPECT_EQ(a.slots[i].rng, b.slots[i].rng);
  }
  EXPECT_EQ(a.awaiting_outcomes, b.awaiting_outcomes);
}

TEST(QUpdateTest, PaperRuleAndLearningRate) {
  QTable q(3, kNumActions, 0.0);
  q.SetValue(1, 5, 50.0);
  // alpha = 1: Q(s,a) = r + gamma * max Q(s')
  EXPECT_DOUBLE_EQ(ApplyQUpdate(q, {0, 7, 2.0, 1, false}, 0.9, 1.0), 2.0 + 0.9 * 50.0);
  EXPECT_EQ(q.Visits(0, 7), 1u);
  // terminal next state: the target is the reward alone, whatever Q(s') holds
  q.SetValue(2, 0, 1000.0);
  EXPECT_DOUBLE_EQ(ApplyQUpdate(q, {0, 8, 105.0, 2, true}, 0.9, 1.0), 105.0);
  // alpha = 0.25 blends
  q.SetValue(0, 9, 40.0);
  EXPECT_DOUBLE_EQ(ApplyQUpdate(q, {0, 9, 100.0, 2, true}, 0.9, 0.25), 0.75 * 40.0 + 0.25 * 100.0);
  EXPECT_DOUBLE_EQ(QTarget(q, {0, 9, 1.0, 1, false}, 0.5), 1.0 + 0.5 * 50.0);
}

TEST(QUpdateTest, AlphaByVisitsIsTheRunningMean) {
  QLearnerConfig c;
  c.alpha_by_visits = true;
  QTable q(3, kNumActions, 200.0);  // an optimistic start is replaced by the first target
  const std::vector<double> rewards = {100.0, 0.0, 0.0, 110.0, 0.0};
  double sum = 0.0;
  for (std::size_t i = 0; i < rewards.size(); ++i) {
    sum += rewards[i];
    const double v = ApplyQUpdate(q, {0, 3, rewards[i], 2, true}, 0.9, LearningRate(c, q, 0, 3));
    EXPECT_NEAR(v, sum / static_cast<double>(i + 1), 1e-12) << "after " << i + 1 << " updates";
  }
  EXPECT_EQ(q.Visits(0, 3), rewards.size());
  c.alpha_by_visits = false;
  c.alpha = 0.3;
  EXPECT_EQ(LearningRate(c, q, 0, 3), 0.3);
}

TEST(QLearnerTest, StartMouthQIsOptimisticOnlyInsideTheMouthOfStartBlocks) {
  QLearnerConfig c;
  c.initial_q = 1.0;
  c.start_mouth_q = 110.5;
  const FieldGrid grid;
  const int block = grid.BlockOf(12.1, 0.1);  // centre (12.25, 0.333), 2.75 m from the line
  const int beside = grid.BlockOf(14.9, 5.0);  // level with the goal line: no kick into the mouth
  const QLearner learner(c, grid, {block, beside}, 1);
  const QTable& q = learner.Table();
  const double y = grid.Centre(block).y(), dx = 15.0 - grid.Centre(block).x();
  int optimistic = 0;
  for (int a = 0; a < kNumActions; ++a) {
    const double at_line = y + dx * std::tan(AngleOfAction(a));
    const double want = std::abs(at_line) < 1.05 ? 110.5 : 1.0;
    EXPECT_EQ(q.Value(block, a), want) << "action " << a;
    optimistic += q.Value(block, a) > 1.0 ? 1 : 0;
  }
  // the mouth spans atan(0.717 / 2.75) + atan(1.383 / 2.75) = 0.721 rad ~ 83 actions at pi/360
  EXPECT_NEAR(optimistic, 83, 1);
  EXPECT_EQ(q.Value(block, kStraightAction), 110.5);
  for (int a = 0; a < kNumActions; a += 30) EXPECT_EQ(q.Value(beside, a), 1.0);
  // blocks that are not start blocks keep initial_q; terminal states stay 0
  EXPECT_EQ(q.Value(grid.BlockOf(12.6, 0.1), kStraightAction), 1.0);
  EXPECT_EQ(q.Value(grid.GoalState(), kStraightAction), 0.0);
  QLearnerConfig bad = c;
  bad.start_mouth_q = std::nan("");
  EXPECT_THROW(ValidateQLearnerConfig(bad), core::InputError);
}

TEST(QLearnerTest, GoalFrameAimsEachKickFromItsBallAndMarksTheMouthInThatFrame) {
  QLearnerConfig c;
  c.aim = AimFrame::kGoal;
  c.start_mouth_q = 110.5;
  c.epsilon = 0.0;
  c.batch_size = 4;
  const FieldGrid grid;
  const int block = grid.BlockOf(12.1, 3.1);  // centre (12.25, 3.333): straight misses the mouth
  QLearner learner(c, grid, {block}, 5);
  const QTable& q = learner.Table();
  // straight at the goal centre is inside the mouth in this frame (outside in the field frame)
  EXPECT_EQ(q.Value(block, kStraightAction), 110.5);
  const auto centre = grid.Centre(block);
  int optimistic = 0;
  for (int a = 0; a < kNumActions; ++a) {
    const double angle = KickAngle(AimFrame::kGoal, a, centre.x(), centre.y());
    const double at_line = centre.y() + (15.0 - centre.x()) * std::tan(angle);
    EXPECT_EQ(q.Value(block, a), std::abs(at_line) < 1.05 ? 110.5 : 0.0) << "action " << a;
    optimistic += q.Value(block, a) > 0.0 ? 1 : 0;
  }
  EXPECT_GT(optimistic, 20);
  for (const KickRequest& r : learner.ProposeKicks())
    EXPECT_EQ(r.angle, KickAngle(AimFrame::kGoal, r.action, r.ball_x, r.ball_y)) << "slot " << r.slot;
  // the frame survives a checkpoint
  EXPECT_EQ(QLearner::FromState(learner.State()).Config().aim, AimFrame::kGoal);
}

// the gap kick: one more action, optimistic like the angles into the mouth, kicked from each ball's
// own position beside the modelled goalie, kept across a checkpoint; it needs the goalie's model
TEST(QLearnerTest, TheGapActionIsOneMoreActionAimedBesideTheModelledGoalie) {
  QLearnerConfig c;
  c.aim = AimFrame::kGoal;
  c.gap_action = true;
  c.start_mouth_q = 110.5;
  c.epsilon = 0.0;
  c.batch_size = 4;
  const FieldGrid grid;
  const int block = grid.BlockOf(12.1, 3.1);
  EXPECT_THROW(QLearner(c, grid, {block}, 5), core::InputError);  // no goalie model
  const GoalieYFn goalie_y = [](double, double y) { return 0.2 * y; };
  const QLearner learner(c, grid, {block}, 5, goalie_y);
  EXPECT_EQ(learner.Table().NumActions(), kNumActions + 1);
  EXPECT_EQ(learner.Table().Value(block, kGapAction), 110.5);  // it aims into the mouth
  EXPECT_EQ(learner.Table().Value(grid.GoalState(), kGapAction), 0.0);
  // make the gap kick the greedy action: the first slot kicks it from its own ball (the others try
  // other untried actions, as for any action in one round)
  QLearnerState st = learner.State();
  st.q[static_cast<std::size_t>(block) * st.num_actions + kGapAction] = 200.0;
  QLearner greedy_gap = QLearner::FromState(st, goalie_y);
  const auto requests = greedy_gap.ProposeKicks();
  ASSERT_EQ(requests.size(), 4u);
  const KickRequest& r = requests[0];
  EXPECT_EQ(r.action, kGapAction);
  EXPECT_EQ(r.angle, HandCodedKick(r.ball_x, r.ball_y, 0.2 * r.ball_y).angle);
  for (const KickRequest& other : requests)
    EXPECT_EQ(other.angle, greedy_gap.Actions().Angle(other.action, other.ball_x, other.ball_y));
  EXPECT_TRUE(QLearner::FromState(greedy_gap.State(), goalie_y).Config().gap_action);
  EXPECT_THROW(QLearner::FromState(greedy_gap.State()), core::InputError);
  // a table of the angles only does not load as a gap table
  QLearnerState angles_only = learner.State();
  angles_only.config.gap_action = false;
  EXPECT_THROW(QLearner::FromState(angles_only), core::InputError);
}

TEST(QLearnerTest, OneRoundNeverProposesTheSameGreedyActionTwiceInAState) {
  QLearnerConfig c;
  c.epsilon = 0.0;
  c.initial_q = 110.5;
  c.batch_size = 16;
  const FieldGrid grid;
  const int block = grid.BlockOf(12.1, 0.1);
  QLearner learner(c, grid, {block}, 3);
  const auto requests = learner.ProposeKicks();
  ASSERT_EQ(requests.size(), 16u);
  std::set<int> actions;
  for (const auto& r : requests) actions.insert(r.action);
  EXPECT_EQ(actions.size(), 16u);
  // all ties: straight first, then outward in the table's tie order
  EXPECT_EQ(requests[0].action, kStraightAction);
  EXPECT_EQ(requests[1].action, kStraightAction - 1);
  EXPECT_EQ(requests[2].action, kStraightAction + 1);
}

TEST(QTableTest, GreedyActionExceptSkipsAndFallsBack) {
  QTable q(1, kNumActions, 0.0);
  q.SetValue(0, 10, 5.0);
  q.SetValue(0, 20, 4.0);
  EXPECT_EQ(q.GreedyActionExcept(0, {}), 10);
  EXPECT_EQ(q.GreedyActionExcept(0, {10}), 20);
  EXPECT_EQ(q.GreedyActionExcept(0, {10, 20}), kStraightAction);
  std::vector<int> all(kNumActions);
  for (int a = 0; a < kNumActions; ++a) all[a] = a;
  EXPECT_EQ(q.GreedyActionExcept(0, all), 10);
}

TEST(EpsilonGreedyTest, Frequencies) {
  QTable q(1, kNumActions, 0.0);
  q.SetValue(0, 42, 1.0);
  core::Rng rng(2024);
  const int n = 200000;
  const double eps = 0.2;
  std::vector<int> count(kNumActions, 0);
  for (int i = 0; i < n; ++i) ++count[EpsilonGreedy(q, 0, eps, rng)];
  // greedy: (1 - eps) + eps / 361, sd ~ 0.0009
  EXPECT_NEAR(static_cast<double>(count[42]) / n, (1 - eps) + eps / kNumActions, 0.004);
  // every other action: eps / 361 each (~111 draws, sd ~10.5), none starved or favoured
  const double each = n * eps / kNumActions;
  for (int a = 0; a < kNumActions; ++a) {
    if (a == 42) continue;
    EXPECT_NEAR(count[a], each, 6.0 * std::sqrt(each)) << a;
  }
  core::Rng r2(1);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(EpsilonGreedy(q, 0, 0.0, r2), 42);
  QTable flat(1, kNumActions, 0.0);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(EpsilonGreedy(flat, 0, 0.0, r2), kStraightAction);
  EXPECT_THROW(EpsilonGreedy(q, 0, 1.5, r2), std::invalid_argument);
}

TEST(QLearnerTest, CorridorReachesDiscountedValues) {
  Corridor env;
  QLearnerConfig c;
  c.epsilon = 0.5;
  c.batch_size = 8;
  QLearner learner(c, env.grid, {0, 1, 2, 3}, 11);
  learner.Train(std::cref(env), 3000);
  const QTable& q = learner.Table();
  double v = 100.0;
  for (int col = 3; col >= 0; --col) {
    EXPECT_NEAR(q.MaxValue(col), v, 1e-9) << "block " << col;
    EXPECT_GT(q.GreedyAction(col), kSteepAction) << "block " << col;
    v *= 0.9;
  }
  // a back kick from block 2 is worth gamma * V(block 1) at most
  for (int a = 0; a <= kSteepAction; ++a) EXPECT_LE(q.Value(2, a), 0.9 * 81.0 + 1e-9);
  // the terminal rows never move
  for (int a = 0; a < kNumActions; ++a) {
    EXPECT_EQ(q.Value(env.grid.GoalState(), a), 0.0);
    EXPECT_EQ(q.Value(env.grid.FailState(), a), 0.0);
  }
  EXPECT_EQ(learner.EpisodesCompleted(), 3000);
  EXPECT_EQ(learner.Goals() + learner.Fails() + learner.Capped(), 3000);
  EXPECT_GT(learner.Goals(), 1000);
}

TEST(QLearnerTest, StochasticEnvironmentConvergesNearExpectedValues) {
  Noisy env;
  QLearnerConfig c;
  c.alpha = 0.05;
  QLearner learner(c, env.grid, {0}, 5);
  learner.Train(std::cref(env), 4000);
  const QTable& q = learner.Table();
  const double v1 = 105.0;
  const double v0 = 0.9 * 0.8 * v1 / (1.0 - 0.9 * 0.2);  // Q0 = gamma (0.8 V1 + 0.2 Q0)
  EXPECT_NEAR(q.Value(1, kStraightAction), v1, 2.5);
  EXPECT_NEAR(q.Value(0, kStraightAction), v0, 3.0);
  EXPECT_EQ(q.GreedyAction(0), kStraightAction);
  EXPECT_EQ(q.GreedyAction(1), kStraightAction);
  // with eps = 0.1 about 90% of the chains score (two greedy kicks)
  EXPECT_NEAR(static_cast<double>(learner.Goals()) / 4000, 0.9 * 0.9, 0.05);
  EXPECT_GT(learner.RecentGoalRate(), 0.6);
}

TEST(QLearnerTest, IndependentOfEvaluationOrder) {
  Noisy env;
  QLearnerConfig c;
  c.alpha = 0.3;
  c.epsilon = 0.3;
  QLearner forward(c, env.grid, {0, 1}, 99), reverse(c, env.grid, {0, 1}, 99);
  for (int round = 0; round < 300; ++round) {
    const auto rf = forward.ProposeKicks();
    const auto rr = reverse.ProposeKicks();
    ASSERT_EQ(rf.size(), rr.size());
    std::vector<KickOutcomeLite> of, orev(rr.size());
    for (const auto& r : rf) of.push_back(env(r));
    // evaluate back to front (as an out-of-order worker pool would), hand back in request order
    for (std::size_t k = rr.size(); k-- > 0;) orev[k] = env(rr[k]);
    forward.ApplyOutcomes(of);
    reverse.ApplyOutcomes(orev);
  }
  ExpectSameState(forward.State(), reverse.State());
  EXPECT_GT(forward.EpisodesCompleted(), 1000);
}

TEST(QLearnerTest, DeterministicForSeedAndSeedMatters) {
  Corridor env;
  QLearnerConfig c;
  QLearner a(c, env.grid, {0, 1}, 1), b(c, env.grid, {0, 1}, 1), d(c, env.grid, {0, 1}, 2);
  a.Train(std::cref(env), 500);
  b.Train(std::cref(env), 500);
  d.Train(std::cref(env), 500);
  ExpectSameState(a.State(), b.State());
  EXPECT_NE(a.State().visits, d.State().visits);
}

TEST(QLearnerTest, EpisodeStartsDependOnSeedAndIndexOnly) {
  const FieldGrid grid;  // the paper's 60 x 30 grid
  const std::vector<int> starts = {grid.BlockContaining(10.0, 0.0), grid.BlockContaining(12.0, 2.0),
                                   grid.BlockContaining(13.0, 0.0)};
  auto first_kicks = [&](int batch) {
    QLearnerConfig c;
    c.batch_size = batch;
    QLearner l(c, grid, starts, 3);
    std::map<std::int64_t, KickRequest> first;
    l.Train(
        [&](const KickRequest& r) {
          if (r.kick == 0) first[r.episode] = r;
          KickOutcomeLite o;
          o.terminal = KickTerminal::kFail;
          return o;
        },
        40);
    return first;
  };
  const auto one = first_kicks(1), many = first_kicks(16);
  ASSERT_EQ(one.size(), 40u);
  ASSERT_EQ(many.size(), 40u);
  for (std::int64_t e = 0; e < 40; ++e) {
    EXPECT_EQ(one.at(e).ball_x, many.at(e).ball_x);
    EXPECT_EQ(one.at(e).ball_y, many.at(e).ball_y);
    EXPECT_EQ(one.at(e).state, many.at(e).state);
    EXPECT_TRUE(std::find(starts.begin(), starts.end(), one.at(e).state) != starts.end());
    EXPECT_EQ(grid.BlockOf(one.at(e).ball_x, one.at(e).ball_y), one.at(e).state);
  }
}

TEST(QLearnerTest, OutwardStartsSweepFromTheGoalThenGoUniform) {
  const FieldGrid grid;
  // given far to near; the sweep takes them near to far, 3 episodes each
  const std::vector<int> starts = {grid.BlockContaining(0.0, 5.0), grid.BlockContaining(8.0, 0.0),
                                   grid.BlockContaining(13.0, 2.0), grid.BlockContaining(14.0, 0.0)};
  QLearnerConfig c;
  c.start_order = QLearnerConfig::StartOrder::kOutward;
  c.sweep_episodes = 12;
  c.batch_size = 5;
  QLearner l(c, grid, starts, 7);
  std::map<std::int64_t, int> start_of;
  l.Train(
      [&](const KickRequest& r) {
        if (r.kick == 0) start_of[r.episode] = r.state;
        return KickOutcomeLite{};  // a fail
      },
      60);
  ASSERT_EQ(start_of.size(), 60u);
  for (std::int64_t e = 0; e < 12; ++e) EXPECT_EQ(start_of.at(e), starts[3 - e / 3]) << e;
  std::set<int> after;
  for (std::int64_t e = 12; e < 60; ++e) after.insert(start_of.at(e));
  EXPECT_EQ(after.size(), 4u);  // uniform again: every start block in 48 episodes
  c.sweep_episodes = 0;
  EXPECT_THROW(QLearner(c, grid, starts, 7), core::InputError);
}

TEST(QLearnerTest, CheckpointResumesBitIdentically) {
  Noisy env;
  QLearnerConfig c;
  c.alpha = 0.2;
  c.epsilon = 0.4;
  c.batch_size = 5;
  auto run_rounds = [&](QLearner& l, int rounds) {
    for (int i = 0; i < rounds; ++i) {
      const auto req = l.ProposeKicks();
      std::vector<KickOutcomeLite> out;
      for (const auto& r : req) out.push_back(env(r));
      l.ApplyOutcomes(out);
    }
  };
  QLearner straight(c, env.grid, {0, 1}, 42), first(c, env.grid, {0, 1}, 42);
  run_rounds(straight, 200);
  run_rounds(first, 77);
  QLearner resumed = QLearner::FromState(first.State());
  ExpectSameState(resumed.State(), first.State());
  run_rounds(resumed, 123);
  ExpectSameState(resumed.State(), straight.State());

  // a checkpoint taken between ProposeKicks and ApplyOutcomes keeps the pending round
  QLearner mid(c, env.grid, {0, 1}, 42);
  run_rounds(mid, 10);
  const auto req = mid.ProposeKicks();
  QLearner mid_resumed = QLearner::FromState(mid.State());
  const auto pending = mid_resumed.PendingKicks();
  ASSERT_EQ(pending.size(), req.size());
  std::vector<KickOutcomeLite> out;
  for (std::size_t k = 0; k < req.size(); ++k) {
    EXPECT_EQ(pending[k].action, req[k].action);
    EXPECT_EQ(pending[k].episode, req[k].episode);
    EXPECT_EQ(pending[k].ball_x, req[k].ball_x);
    out.push_back(env(req[k]));
  }
  EXPECT_THROW(mid_resumed.ProposeKicks(), std::logic_error);
  mid.ApplyOutcomes(out);
  mid_resumed.ApplyOutcomes(out);
  run_rounds(mid, 20);
  run_rounds(mid_resumed, 20);
  ExpectSameState(mid.State(), mid_resumed.State());
}

TEST(QLearnerTest, CorruptStateIsRejected) {
  Noisy env;
  QLearner l(QLearnerConfig{}, env.grid, {0}, 1);
  l.Train(std::cref(env), 20);
  using core::InputError;
  QLearnerState s = l.State();
  s.q.pop_back();
  EXPECT_THROW(QLearner::FromState(s), InputError);
  s = l.State();
  s.counts.goals += 1;
  EXPECT_THROW(QLearner::FromState(s), InputError);
  s = l.State();
  s.slots.pop_back();
  EXPECT_THROW(QLearner::FromState(s), InputError);
  s = l.State();
  s.q[env.grid.GoalState() * kNumActions] = 1.0;
  EXPECT_THROW(QLearner::FromState(s), InputError);
  s = l.State();
  s.start_blocks = {7};
  EXPECT_THROW(QLearner::FromState(s), InputError);
  s = l.State();
  s.config.gamma = 2.0;
  EXPECT_THROW(QLearner::FromState(s), InputError);
}

TEST(QLearnerTest, ChainCapAndOffGridFail) {
  const FieldGrid grid(4, 2, 4.0, 2.0);
  QLearnerConfig c;
  c.initial_q = 5.0;
  c.epsilon = 0.0;
  c.max_kicks_per_episode = 3;
  c.batch_size = 2;
  // the ball never leaves its block: every chain hits the cap
  auto stay = [](const KickRequest& r) {
    KickOutcomeLite o;
    o.terminal = KickTerminal::kContinue;
    o.final_x = r.ball_x;
    o.final_y = r.ball_y;
    return o;
  };
  QLearner stuck(c, grid, {5}, 1);
  const auto first = stuck.ProposeKicks();
  ASSERT_EQ(first.size(), 2u);
  // both untried: the second slot takes the next action in tie order, not the same one again
  EXPECT_EQ(first[0].action, kStraightAction);
  EXPECT_EQ(first[1].action, kStraightAction - 1);
  stuck.ApplyOutcomes({stay(first[0]), stay(first[1])});
  // non-terminal update into the same block: 0 + gamma * max Q(block) = 0.9 * 5
  EXPECT_DOUBLE_EQ(stuck.Table().Value(5, kStraightAction), 4.5);
  EXPECT_EQ(stuck.Table().Visits(5, kStraightAction), 1u);
  EXPECT_EQ(stuck.Table().Visits(5, kStraightAction - 1), 1u);
  int kicks = 2;
  stuck.Train(
      [&](const KickRequest& r) {
        ++kicks;
        return stay(r);
      },
      6);
  EXPECT_EQ(kicks, 18);
  EXPECT_EQ(stuck.Kicks(), 18);
  EXPECT_EQ(stuck.Capped(), 6);
  EXPECT_EQ(stuck.Goals(), 0);
  EXPECT_EQ(stuck.Fails(), 0);
  EXPECT_EQ(stuck.RecentGoalRate(), 0.0);
  EXPECT_EQ(stuck.Table().StateVisits(5), 18u);

  // a ball at rest off the grid is a fail: terminal update, Q = 0 (not gamma * 5)
  QLearner out(c, grid, {2}, 1);
  out.Train(
      [](const KickRequest&) {
        KickOutcomeLite o;
        o.terminal = KickTerminal::kContinue;
        o.final_x = 100.0;
        o.final_y = 0.0;
        return o;
      },
      4);
  EXPECT_EQ(out.Fails(), 4);
  EXPECT_EQ(out.Kicks(), 4);
  EXPECT_EQ(out.Table().StateVisits(2), 4u);
  int touched = 0;
  for (int a = 0; a < kNumActions; ++a) {
    if (out.Table().Visits(2, a) > 0) {
      ++touched;
      EXPECT_EQ(out.Table().Value(2, a), 0.0) << a;
    } else {
      EXPECT_EQ(out.Table().Value(2, a), 5.0) << a;  // untouched entries keep initial_q
    }
  }
  EXPECT_GE(touched, 2);
}

TEST(QLearnerTest, CountersEpisodeLimitAndRecentRate) {
  const FieldGrid grid(4, 2, 4.0, 2.0);
  QLearnerConfig c;
  c.batch_size = 16;
  QLearner l(c, grid, {0, 1, 2}, 8);
  // even episodes score, odd ones fail
  l.Train(
      [](const KickRequest& r) {
        KickOutcomeLite o;
        o.terminal = r.episode % 2 == 0 ? KickTerminal::kGoal : KickTerminal::kFail;
        o.ball_y_for_reward = 0.5;
        return o;
      },
      237);
  EXPECT_EQ(l.EpisodesStarted(), 237);
  EXPECT_EQ(l.EpisodesCompleted(), 237);
  EXPECT_EQ(l.Goals(), 119);
  EXPECT_EQ(l.Fails(), 118);
  EXPECT_TRUE(l.Done(237));
  EXPECT_FALSE(l.Done(238));
  EXPECT_NEAR(l.RecentGoalRate(), 0.5, 0.011);
  EXPECT_EQ(l.State().recent_goals.size(), 100u);
  EXPECT_TRUE(l.ProposeKicks(237).empty());
  // goal reward: lambda + phi * |0.5| = 105 on some scored (state, action)
  double best = 0.0;
  for (int s = 0; s < 3; ++s) best = std::max(best, l.Table().MaxValue(s));
  EXPECT_DOUBLE_EQ(best, 105.0);
  std::int64_t finished = 0;
  QLearner m(c, grid, {0}, 8);
  for (int round = 0; round < 3; ++round) {
    const auto req = m.ProposeKicks();
    EXPECT_EQ(req.size(), 16u);
    m.ApplyOutcomes(std::vector<KickOutcomeLite>(req.size()));  // default: fail
    finished += static_cast<std::int64_t>(m.LastFinished().size());
  }
  EXPECT_EQ(finished, 48);
  EXPECT_TRUE(std::isnan(QLearner(c, grid, {0}, 1).RecentGoalRate()));
}

TEST(QLearnerTest, RejectsMisuse) {
  const FieldGrid grid(4, 2, 4.0, 2.0);
  using core::InputError;
  QLearnerConfig bad;
  bad.epsilon = -0.1;
  EXPECT_THROW(QLearner(bad, grid, {0}, 1), InputError);
  bad = QLearnerConfig{};
  bad.alpha = 0.0;
  EXPECT_THROW(QLearner(bad, grid, {0}, 1), InputError);
  bad = QLearnerConfig{};
  bad.batch_size = 0;
  EXPECT_THROW(QLearner(bad, grid, {0}, 1), InputError);
  bad = QLearnerConfig{};
  bad.max_kicks_per_episode = 0;
  EXPECT_THROW(QLearner(bad, grid, {0}, 1), InputError);
  EXPECT_THROW(QLearner(QLearnerConfig{}, grid, {}, 1), InputError);
  EXPECT_THROW(QLearner(QLearnerConfig{}, grid, {8}, 1), InputError);

  QLearner l(QLearnerConfig{}, grid, {0}, 1);
  EXPECT_THROW(l.ApplyOutcomes({}), std::logic_error);
  const auto req = l.ProposeKicks();
  EXPECT_THROW(l.ProposeKicks(), std::logic_error);
  EXPECT_THROW(l.ApplyOutcomes({KickOutcomeLite{}}), std::invalid_argument);
  std::vector<KickOutcomeLite> out(req.size());
  out[3].terminal = KickTerminal::kContinue;
  out[3].final_x = std::nan("");
  EXPECT_THROW(l.ApplyOutcomes(out), std::invalid_argument);
  EXPECT_EQ(l.Kicks(), 0);  // rejected outcomes change nothing
  out[3].final_x = 0.1;
  EXPECT_NO_THROW(l.ApplyOutcomes(out));
  EXPECT_EQ(l.Kicks(), 16);
}

}  // namespace
}  // namespace learning
