#include "learning/annealing.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace learning {
namespace {

// smooth bump on the paper's box with its maximum 600 at (0.2, 0.08)
double Bump(const Eigen::Vector2d& x) {
  const double u = (x[0] - 0.2) / 0.1, v = (x[1] - 0.08) / 0.03;
  return 600.0 - 100.0 * (u * u + v * v);
}

// on [0,1]^2: a broad local peak of 60 at (0.2, 0.2) and the global peak of 100 at (0.8, 0.75)
double Trap(const Eigen::Vector2d& x) {
  const double local = 60.0 * std::exp(-((x - Eigen::Vector2d(0.2, 0.2)).squaredNorm()) / 0.08);
  const double global = 100.0 * std::exp(-((x - Eigen::Vector2d(0.8, 0.75)).squaredNorm()) / 0.02);
  return local + global;
}

TEST(AnnealingTest, FindsBumpMaximumForSeveralSeeds) {
  AnnealConfig c;
  c.iterations = 300;
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    core::Rng rng(seed);
    const AnnealResult r = Anneal(c, [](const Eigen::Vector2d& x, int) { return Bump(x); }, rng);
    EXPECT_NEAR(r.best[0], 0.2, 0.01) << "seed " << seed;
    EXPECT_NEAR(r.best[1], 0.08, 0.003) << "seed " << seed;
    EXPECT_GT(r.best_fitness, 598.0) << "seed " << seed;
    EXPECT_EQ(r.evaluations, 301);
    EXPECT_EQ(r.trace.size(), 301u);
  }
}

TEST(AnnealingTest, DefaultBudgetImprovesOnStart) {
  AnnealConfig c;  // 60 moves like a phase-1 run
  c.start = Eigen::Vector2d(0.29, 0.06);
  core::Rng rng(8);
  const AnnealResult r = Anneal(c, [](const Eigen::Vector2d& x, int) { return Bump(x); }, rng);
  EXPECT_GT(r.best_fitness, Bump(*c.start) + 100.0);
  EXPECT_GT(r.best_fitness, 590.0);
}

TEST(AnnealingTest, EscapesLocalTrap) {
  AnnealConfig c;
  c.lower = {0.0, 0.0};
  c.upper = {1.0, 1.0};
  c.start = Eigen::Vector2d(0.2, 0.2);
  // the global peak is 0.78 away across a valley of ~0: needs a hot start and a longer run
  c.iterations = 800;
  c.initial_temperature = 80.0;
  c.final_temperature = 0.2;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    core::Rng rng(seed);
    const AnnealResult r = Anneal(c, [](const Eigen::Vector2d& x, int) { return Trap(x); }, rng);
    if ((r.best - Eigen::Vector2d(0.8, 0.75)).norm() < 0.05) ++found;
  }
  EXPECT_GE(found, 7);
}

TEST(AnnealingTest, StaysInBoundsAndTraceIsConsistent) {
  AnnealConfig c;
  c.iterations = 200;
  c.initial_step_fraction = 1.0;  // long steps exercise the reflection
  c.final_step_fraction = 0.5;
  core::Rng rng(21);
  int calls = 0;
  int seen_rows = 0;
  const AnnealResult r = Anneal(
      c,
      [&](const Eigen::Vector2d& x, int it) {
        EXPECT_EQ(it, calls);
        ++calls;
        EXPECT_GE(x[0], c.lower[0]);
        EXPECT_LE(x[0], c.upper[0]);
        EXPECT_GE(x[1], c.lower[1]);
        EXPECT_LE(x[1], c.upper[1]);
        // a linear slope: the maximum is the corner (upper radius, lower offset)
        return 1000.0 * x[0] - 1000.0 * x[1];
      },
      rng, [&](const AnnealTraceRow& row) { EXPECT_EQ(row.iteration, seen_rows++); });
  EXPECT_EQ(calls, 201);
  EXPECT_EQ(seen_rows, 201);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    const AnnealTraceRow& row = r.trace[i];
    if (row.accepted) {
      EXPECT_EQ(row.current, row.candidate);
      best = std::max(best, row.candidate_fitness);
    } else if (i > 0) {
      EXPECT_EQ(row.current, r.trace[i - 1].current);
    }
    EXPECT_EQ(row.best_fitness, best);
  }
  EXPECT_EQ(r.best_fitness, best);
  EXPECT_GT(r.best[0], 0.28);
  EXPECT_LT(r.best[1], 0.06);
  // temperatures cool geometrically from initial to final
  EXPECT_EQ(r.trace[1].temperature, c.initial_temperature);
  EXPECT_NEAR(r.trace.back().temperature, c.final_temperature, 1e-12);
  for (std::size_t i = 2; i < r.trace.size(); ++i) {
    EXPECT_LT(r.trace[i].temperature, r.trace[i - 1].temperature);
  }
}

TEST(AnnealingTest, DeterministicForSeed) {
  AnnealConfig c;
  auto f = [](const Eigen::Vector2d& x, int) { return Bump(x); };
  core::Rng a(77), b(77), d(78);
  const std::string ta = AnnealTraceCsv(Anneal(c, f, a).trace);
  EXPECT_EQ(ta, AnnealTraceCsv(Anneal(c, f, b).trace));
  EXPECT_NE(ta, AnnealTraceCsv(Anneal(c, f, d).trace));
}

TEST(AnnealingTest, NonFiniteCandidateNeverAccepted) {
  AnnealConfig c;
  c.iterations = 50;
  core::Rng rng(4);
  const AnnealResult r = Anneal(
      c,
      [](const Eigen::Vector2d& x, int it) {
        return it > 0 && it % 2 == 0 ? std::numeric_limits<double>::quiet_NaN() : Bump(x);
      },
      rng);
  for (const auto& row : r.trace) {
    if (std::isnan(row.candidate_fitness)) {
      EXPECT_FALSE(row.accepted);
    }
    EXPECT_TRUE(std::isfinite(row.best_fitness));
  }
  core::Rng rng2(4);
  EXPECT_THROW(
      Anneal(c, [](const Eigen::Vector2d&, int) { return std::nan(""); }, rng2), std::runtime_error);
}

TEST(AnnealingTest, ReflectIntoRange) {
  EXPECT_DOUBLE_EQ(ReflectIntoRange(0.5, 0.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(ReflectIntoRange(1.25, 0.0, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(ReflectIntoRange(-0.25, 0.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(ReflectIntoRange(2.25, 0.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(ReflectIntoRange(-1.75, 0.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(ReflectIntoRange(1.0, 0.0, 1.0), 1.0);
}

TEST(AnnealingTest, RejectsBadConfig) {
  auto bad = [](auto edit) {
    AnnealConfig c;
    edit(c);
    return c;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using core::InputError;
  EXPECT_THROW(ValidateAnnealConfig(bad([&](AnnealConfig& c) { c.lower[0] = nan; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.lower[1] = 0.2; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.upper[0] = 0.1; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.iterations = 0; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.initial_temperature = 0; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.final_temperature = -1; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([&](AnnealConfig& c) { c.final_temperature = nan; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.final_temperature = 80; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.initial_step_fraction = 0; })), InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([](AnnealConfig& c) { c.start = Eigen::Vector2d(0.05, 0.08); })),
               InputError);
  EXPECT_THROW(ValidateAnnealConfig(bad([&](AnnealConfig& c) { c.start = Eigen::Vector2d(0.2, nan); })),
               InputError);
  EXPECT_NO_THROW(ValidateAnnealConfig(AnnealConfig{}));
  core::Rng rng(1);
  EXPECT_THROW(Anneal(bad([](AnnealConfig& c) { c.iterations = 0; }),
                      [](const Eigen::Vector2d&, int) { return 0.0; }, rng),
               InputError);
}

TEST(AnnealingTest, CsvFormat) {
  AnnealConfig c;
  c.iterations = 3;
  core::Rng rng(2);
  const AnnealResult r = Anneal(c, [](const Eigen::Vector2d& x, int) { return Bump(x); }, rng);
  const std::string csv = AnnealTraceCsv(r.trace);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "iteration,temperature,radius,offset,fitness,accepted,current_radius,current_offset,"
            "current_fitness,best_radius,best_offset,best_fitness");
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string f;
    std::vector<std::string> v;
    while (std::getline(fields, f, ',')) v.push_back(f);
    ASSERT_EQ(v.size(), 12u);
    EXPECT_EQ(std::stoi(v[0]), rows);
    // numbers round-trip exactly
    EXPECT_EQ(std::stod(v[2]), r.trace[rows].candidate[0]);
    EXPECT_EQ(std::stod(v[11]), r.trace[rows].best_fitness);
    EXPECT_TRUE(v[5] == "0" || v[5] == "1");
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 2), "0,");
}

}  // namespace
}  // namespace learning
