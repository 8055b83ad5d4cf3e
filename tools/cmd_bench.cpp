// kicklab bench world|...: throughput figures on the scenarios the tests use.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include "core/seed_streams.h"
#include "core/work_pool.h"
#include "sim/kick_context.h"
#include "render/kick_scenes.h"
#include "render/renderer.h"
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

// the largest peak RSS of one worker: this process when it ran the episodes itself (--jobs 1), else
// the largest of its reaped worker processes, whichever is larger
double PeakRssMb() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return std::max(self.ru_maxrss, children.ru_maxrss) / 1024.0;  // kB on Linux
}

// the fixed scenarios shared with the tests: the paper's stand, ball at a Table III point
std::vector<sim::KickScenario> BenchScenarios(int n, double ball_x) {
  std::vector<sim::KickScenario> s(n);
  for (int i = 0; i < n; ++i) {
    s[i].ball = {ball_x, 0.0};
    s[i].kick_angle_rad = ball_x > 0 ? 0.02 * (i % 9 - 4) : 0.0;
    s[i].seed = core::TrialSeed(1, i);
  }
  return s;
}

// kick episodes through RunKicks: episodes per wall second and simulated seconds per wall second
nlohmann::json BenchKicks(sim::GoalieMode goalie, double ball_x, int n, int jobs, bool cached) {
  sim::KickContextOptions opts;
  opts.goalie = goalie;
  opts.wind_up_cache = cached;
  sim::KickContext ctx(opts);
  const auto t0 = std::chrono::steady_clock::now();
  const auto outcomes = sim::RunKicks(ctx, BenchScenarios(n, ball_x), jobs);
  const double wall = Seconds(t0, std::chrono::steady_clock::now());
  double sim_s = 0, replayed = 0, settles_cached = 0;
  for (const auto& o : outcomes) {
    sim_s += o.cycles * ctx.GetWorld().Physics().step_s;
    replayed += o.wind_up_resume_cycle;
    settles_cached += o.goalie_settle_cached;
  }
  const int cores = jobs == 0 ? core::OnlineCores() : jobs;
  return {{"episodes", n},
          {"episodes_per_s", n / wall},
          {"sim_s_per_wall_s", sim_s / wall},
          {"sim_s_per_wall_s_per_core", sim_s / wall / cores},
          {"mean_episode_sim_s", sim_s / n},
          {"workers", cores},
          {"wind_up_cache", cached},
          {"striker_cycles_replayed_per_episode", replayed / n},
          {"goalie_settle_cached_fraction", settles_cached / n},
          {"peak_rss_mb", PeakRssMb()}};
}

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

  auto n = std::make_shared<int>(20);
  auto* k = cmd->add_subcommand("kick", "kick episodes/s: the ut kick at the paper's stand, no goalie, one process");
  k->add_flag("--json", *json, "print one JSON object");
  k->add_option("--episodes", *n, "episodes (default 20)")->check(CLI::Range(1, 100000));
  k->callback([json, n] { Print(BenchKicks(sim::GoalieMode::kNone, 0.0, *n, 1, false), *json); });
  auto* e = cmd->add_subcommand("episode", "a full phase-2 kick episode as phase 2 runs it: ball at (12, 0), diving goalie, cached wind-up, one process");
  e->add_flag("--json", *json, "print one JSON object");
  e->add_option("--episodes", *n, "episodes (default 20)")->check(CLI::Range(1, 100000));
  e->callback([json, n] { Print(BenchKicks(sim::GoalieMode::kDiving, 12.0, *n, 1, true), *json); });
  auto frames = std::make_shared<int>(200);
  auto* rd = cmd->add_subcommand("render", "frames/s at 640x480 for the kick scene (field, striker, goalie, ball, trajectory)");
  rd->add_flag("--json", *json, "print one JSON object");
  rd->add_option("--frames", *frames, "frames to render (default 200)")->check(CLI::Range(1, 100000));
  rd->callback([json, frames] {
    sim::KickContextOptions opts;
    opts.goalie = sim::GoalieMode::kDiving;
    sim::KickContext ctx(opts);
    sim::KickScenario s;
    s.ball = {12.0, 0.0};
    s.record = true;
    const sim::KickOutcome o = ctx.Run(s);
    const render::Scene scene = render::KickScene(o, ctx.GetWorld().Model(), ctx.GetWorld().Field());
    const render::Camera cam = render::KickCamera("side", o, 0.0, ctx.GetWorld().Field(), 640, 480);
    render::Renderer renderer;
    renderer.Render(scene, cam, 640, 480);  // context creation and first-frame setup not timed
    const double fps = render::BenchRenderFps(scene, cam, 640, 480, *frames);
    Print({{"width", 640}, {"height", 480}, {"frames", *frames}, {"frames_per_s", fps},
           {"peak_rss_mb", PeakRssMb()}}, *json);
  });
  auto* sc = cmd->add_subcommand("scaling", "speedup of the phase-2 episode at 1 and 2 worker processes");
  sc->add_flag("--json", *json, "print one JSON object");
  sc->add_option("--episodes", *n, "episodes per measurement (default 20)")->check(CLI::Range(2, 100000));
  sc->callback([json, n] {
    const nlohmann::json one = BenchKicks(sim::GoalieMode::kDiving, 12.0, *n, 1, true);
    const nlohmann::json two = BenchKicks(sim::GoalieMode::kDiving, 12.0, *n, 2, true);
    const double speedup = two["episodes_per_s"].get<double>() / one["episodes_per_s"].get<double>();
    Print({{"episodes_per_s_1", one["episodes_per_s"]}, {"episodes_per_s_2", two["episodes_per_s"]},
           {"speedup_2", speedup}, {"peak_rss_mb", PeakRssMb()}}, *json);
  });
}

}  // namespace tools
