// kicklab bench world|kick|episode|render|scaling: the throughput figures of sim/bench.h (and
// render's frame rate), printed as JSON or one line per figure.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "render/kick_scenes.h"
#include "sim/bench.h"
#include "tools/commands.h"

namespace tools {
namespace {

void Print(const nlohmann::json& j, bool json) {
  if (json) {
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  for (const auto& [k, v] : j.items()) std::printf("  %-28s %s\n", k.c_str(), v.dump().c_str());
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "print throughput figures");
  cmd->require_subcommand(1);
  auto json = std::make_shared<bool>(false);
  auto steps = std::make_shared<int>(5000);
  auto* w = cmd->add_subcommand("world", "steps/s for the ball alone and a standing Nao with the ball");
  w->add_flag("--json", *json, "print one JSON object");
  w->add_option("--steps", *steps, "steps per measurement (default 5000)")->check(CLI::Range(1, 10000000));
  w->callback([json, steps] {
    const nlohmann::json j = sim::BenchWorld(*steps);
    if (*json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf("ball alone:        %9.0f steps/s  %7.1f sim s per wall s\n",
                j["ball"]["steps_per_s"].get<double>(), j["ball"]["sim_s_per_wall_s"].get<double>());
    std::printf("standing Nao+ball: %9.0f steps/s  %7.1f sim s per wall s\n",
                j["nao_and_ball"]["steps_per_s"].get<double>(),
                j["nao_and_ball"]["sim_s_per_wall_s"].get<double>());
  });

  auto n = std::make_shared<int>(20);
  auto* k = cmd->add_subcommand("kick", "kick episodes/s: the ut kick at the paper's stand, no goalie, one process");
  k->add_flag("--json", *json, "print one JSON object");
  k->add_option("--episodes", *n, "episodes (default 20)")->check(CLI::Range(1, 100000));
  k->callback([json, n] { Print(sim::BenchKicks(sim::GoalieMode::kNone, 0.0, *n, 1, false), *json); });
  auto* e = cmd->add_subcommand("episode", "a full phase-2 kick episode as phase 2 runs it: ball at (12, 0), diving goalie, cached wind-up, one process");
  e->add_flag("--json", *json, "print one JSON object");
  e->add_option("--episodes", *n, "episodes (default 20)")->check(CLI::Range(1, 100000));
  e->callback([json, n] { Print(sim::BenchKicks(sim::GoalieMode::kDiving, 12.0, *n, 1, true), *json); });
  auto frames = std::make_shared<int>(200);
  auto* rd = cmd->add_subcommand("render", "frames/s at 640x480 for the kick scene (field, striker, goalie, ball, trajectory)");
  rd->add_flag("--json", *json, "print one JSON object");
  rd->add_option("--frames", *frames, "frames to render (default 200)")->check(CLI::Range(1, 100000));
  rd->callback([json, frames] {
    const sim::BenchEpisode e = sim::RecordBenchEpisode();
    const sim::World& world = e.context->GetWorld();
    const double fps =
        render::BenchKickSceneFps(e.outcome, world.Model(), world.Field(), 640, 480, *frames);
    Print({{"width", 640}, {"height", 480}, {"frames", *frames}, {"frames_per_s", fps},
           {"peak_rss_mb", sim::PeakRssMb()}}, *json);
  });
  auto* sc = cmd->add_subcommand("scaling", "speedup of the phase-2 episode at 1 and 2 worker processes");
  sc->add_flag("--json", *json, "print one JSON object");
  sc->add_option("--episodes", *n, "episodes per measurement (default 20)")->check(CLI::Range(2, 100000));
  sc->callback([json, n] { Print(sim::BenchScaling(*n), *json); });
}

}  // namespace tools
