#pragma once
// Phase 1 (seed paper §II.A): simulated annealing of the kick stand (Radius, Offset) over the
// physics. Common random numbers: every state is judged on the same K placement errors, so the
// search compares stands rather than luck; the optimum is then re-measured on fresh ones.
#include <cstdint>
#include <string>
#include <vector>

#include "learning/annealing.h"
#include "sim/kick_context.h"
#include "sim/kick_stats.h"

namespace protocols {

struct Phase1Options {
  int iterations = 40;   // annealing moves
  int kicks = 10;        // kicks per state
  int final_kicks = 100; // fresh kicks at the optimum
  std::uint64_t seed = 1;
  int jobs = 0;
  double initial_temperature = 50.0, final_temperature = 0.5;  // fitness units
  bool progress = false;  // a progress line per iteration on stderr
};

// `count` kicks from the stand (radius, offset), kick k seeded by core::TrialSeed(seed,
// stream_base + k); the bases are core::kPhase1Search and core::kPhase1Final (core/seed_streams.h)
std::vector<sim::KickScenario> Phase1Kicks(double radius_m, double offset_m, int count,
                                           std::uint64_t seed, std::uint64_t stream_base);

struct Phase1Result {
  learning::AnnealConfig config;  // as validated (the search box included)
  learning::AnnealResult search;
  sim::KickStats at_optimum;      // over final_kicks fresh kicks
  double wall_s = 0;
};

// InputError for bad annealing settings before any kick
Phase1Result RunPhase1(sim::KickContext& context, const Phase1Options& options);

// OUT.json → OUT_trace.csv
std::string Phase1TracePath(const std::string& out);
// the trace CSV and then the phase-1 table (kind phase1, docs/table-format.md)
void WritePhase1(const std::string& out, const Phase1Options& options, const Phase1Result& result,
                 const sim::KickContext& context, const std::string& command_line);

}  // namespace protocols
