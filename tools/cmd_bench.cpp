// kicklab bench world|...: throughput figures on the scenarios the tests use.
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/scenarios.h"
#include "tools/commands.h"

namespace tools {
namespace {

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// steps per wall second for the ball rolling alone, restarted whenever it stops
nlohmann::json BenchBall(int steps) {
  auto world = sim::MakeDefaultWorld(0);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    if (i % 250 == 0) world->PlaceBall({0, 0, world->Ball().radius_m}, {5, 0, 0});
    world->Step();
  }
  const double wall = Seconds(t0, std::chrono::steady_clock::now());
  return {{"steps_per_s", steps / wall}, {"sim_s_per_wall_s", steps * 0.02 / wall}};
}

// a standing Nao, kept awake by tiny alternating joint commands as a controller would
nlohmann::json BenchStand(int steps) {
  auto world = sim::MakeDefaultWorld(1);
  world->PlaceRobot(0, -1, 0, 0);
  world->PlaceBall({0, 0, world->Ball().radius_m});
  const int joints = static_cast<int>(world->Model().joints.size());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < joints; ++j) world->SetJointVelocity(0, j, (i % 2 ? 1e-3 : -1e-3));
    world->Step();
  }
  const double wall = Seconds(t0, std::chrono::steady_clock::now());
  return {{"steps_per_s", steps / wall}, {"sim_s_per_wall_s", steps * 0.02 / wall}};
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
    const nlohmann::json j = {{"ball", BenchBall(*steps)}, {"nao_and_ball", BenchStand(*steps)}};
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
}

}  // namespace tools
