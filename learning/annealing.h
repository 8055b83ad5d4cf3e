#pragma once
// Our own simulated annealing over a 2-D box, maximising a fitness (phase 1 of the seed paper:
// x = (Radius, Offset) of the kick stand position, fitness = alpha*kickRange - beta*kickOffset).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rng.h"

namespace learning {

struct AnnealConfig {
  // search box; default is the paper's Radius [0.1, 0.3] m x Offset [0.05, 0.11] m
  Eigen::Vector2d lower{0.1, 0.05};
  Eigen::Vector2d upper{0.3, 0.11};
  // candidate moves after the start point (so evaluations = iterations + 1), >= 1
  int iterations = 60;
  // temperatures in fitness units, geometric cooling from initial (move 1) to final (last move);
  // both > 0, final <= initial
  double initial_temperature = 50.0;
  double final_temperature = 0.5;
  // neighbour step sd per axis as a fraction of the box size, shrinking geometrically with the
  // temperature from initial to final; both in (0, 1], final <= initial
  double initial_step_fraction = 0.25;
  double final_step_fraction = 0.05;
  // start point, inside the box; default the box centre
  std::optional<Eigen::Vector2d> start;
};

// throws core::InputError naming the field and what was expected
void ValidateAnnealConfig(const AnnealConfig& config);

struct AnnealTraceRow {
  int iteration = 0;  // 0 = the start point, then 1..iterations
  double temperature = 0.0;
  Eigen::Vector2d candidate{0.0, 0.0};
  double candidate_fitness = 0.0;
  bool accepted = false;
  Eigen::Vector2d current{0.0, 0.0};
  double current_fitness = 0.0;
  Eigen::Vector2d best{0.0, 0.0};
  double best_fitness = 0.0;
};

struct AnnealResult {
  Eigen::Vector2d best{0.0, 0.0};
  double best_fitness = 0.0;
  std::vector<AnnealTraceRow> trace;  // one row per evaluation, start point first
  int evaluations = 0;
};

// fitness(x, iteration) is evaluated once per row. A non-finite candidate fitness is never accepted
// and never best (a failed episode); a non-finite fitness at the start point throws
// std::runtime_error, since there is nothing to compare against.
// Metropolis rule for maximising: accept if f_new >= f_cur, else with probability
// exp((f_new - f_cur) / T). on_iteration (if set) sees every row as it is made.
AnnealResult Anneal(const AnnealConfig& config,
                    const std::function<double(const Eigen::Vector2d&, int iteration)>& fitness,
                    core::Rng& rng, const std::function<void(const AnnealTraceRow&)>& on_iteration = {});

// temperature and step fraction used for move k (1..iterations)
double AnnealTemperature(const AnnealConfig& config, int iteration);
double AnnealStepFraction(const AnnealConfig& config, int iteration);

// reflect x into [lo, hi] (mirror at each bound, repeated for long steps)
double ReflectIntoRange(double x, double lo, double hi);

// CSV text with header
// iteration,temperature,radius,offset,fitness,accepted,current_radius,current_offset,
// current_fitness,best_radius,best_offset,best_fitness  (x[0] = radius, x[1] = offset)
// numbers written shortest round-trip; accepted as 0/1
std::string AnnealTraceCsv(const std::vector<AnnealTraceRow>& trace);
std::string AnnealTraceCsvHeader();
std::string AnnealTraceCsvRow(const AnnealTraceRow& row);
// reads what AnnealTraceCsv wrote, strictly: the header, every column of every row a number (nan
// and inf as the writer emits them, but finite positions), at least one row. InputError
// "path:line: column NAME: ..." naming what was expected
std::vector<AnnealTraceRow> ReadAnnealTraceCsv(const std::string& path);

}  // namespace learning
