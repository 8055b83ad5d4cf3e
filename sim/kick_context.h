#pragma once
// Many kick episodes on one world, each starting from the same snapshot, so an episode's outcome
// depends only on its scenario (and seed), never on which episodes ran before it in the process.
// That is what lets worker processes share the work in any split and still agree bit for bit.
#include <memory>
#include <string>
#include <vector>

#include "sim/kick_episode.h"

namespace sim {

struct KickContextOptions {
  std::string skill = "ut";             // built-in name or .skl path
  GoalieMode goalie = GoalieMode::kNone;
  PhysicsSpec physics;
  BallSpec ball;
  int latency_cycles = 1;
  bool wind_up_cache = false;  // replay the striker's wind-up from a cache (kick_episode.h)
  // with wind_up_cache and a goalie: also the goalie's settle (GoalieSettleCache), so the one
  // recorded option covers both robots' motion before the kick
  bool goalie_settle_cache = true;
};

class KickContext {
 public:
  explicit KickContext(const KickContextOptions& options);
  KickOutcome Run(const KickScenario& scenario);
  World& GetWorld() { return *world_; }
  const KickSetup& Setup() const { return setup_; }
  const KickContextOptions& Options() const { return options_; }

 private:
  KickContextOptions options_;
  std::unique_ptr<World> world_;
  WorldSnapshot initial_;
  KickSetup setup_;
};

// the outcome fields learning needs, as bytes for a worker pipe (exact doubles)
std::string EncodeOutcome(const KickOutcome& outcome);
KickOutcome DecodeOutcome(const std::string& bytes);

// runs the scenarios over `jobs` worker processes (1 = in this process), results in scenario order
std::vector<KickOutcome> RunKicks(KickContext& context, const std::vector<KickScenario>& scenarios,
                                  int jobs);

}  // namespace sim
