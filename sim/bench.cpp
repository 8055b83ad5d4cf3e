#include "sim/bench.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>

#include "core/seed_streams.h"
#include "core/work_pool.h"
#include "sim/scenarios.h"

namespace sim {
namespace {

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

nlohmann::json BenchBall(int steps) {
  auto world = MakeDefaultWorld(0);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    if (i % 250 == 0) world->PlaceBall({0, 0, world->Ball().radius_m}, {5, 0, 0});
    world->Step();
  }
  const double wall = Seconds(t0, std::chrono::steady_clock::now());
  return {{"steps_per_s", steps / wall}, {"sim_s_per_wall_s", steps * 0.02 / wall}};
}

nlohmann::json BenchStand(int steps) {
  auto world = MakeDefaultWorld(1);
  world->PlaceRobot(0, -1, 0, 0);
  world->PlaceBall({0, 0, world->Ball().radius_m});
  const int joints = static_cast<int>(world->Model().joints.size());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    // a controller's commands keep the bodies awake, as in a real run
    for (int j = 0; j < joints; ++j) world->SetJointVelocity(0, j, (i % 2 ? 1e-3 : -1e-3));
    world->Step();
  }
  const double wall = Seconds(t0, std::chrono::steady_clock::now());
  return {{"steps_per_s", steps / wall}, {"sim_s_per_wall_s", steps * 0.02 / wall}};
}

nlohmann::json BenchWorld(int steps) {
  return {{"ball", BenchBall(steps)}, {"nao_and_ball", BenchStand(steps)}};
}

std::vector<KickScenario> BenchScenarios(int n, double ball_x) {
  std::vector<KickScenario> s(n);
  for (int i = 0; i < n; ++i) {
    s[i].ball = {ball_x, 0.0};
    s[i].kick_angle_rad = ball_x > 0 ? 0.02 * (i % 9 - 4) : 0.0;
    s[i].seed = core::TrialSeed(1, i);
  }
  return s;
}

nlohmann::json BenchKicks(GoalieMode goalie, double ball_x, int n, int jobs, bool cached) {
  KickContextOptions opts;
  opts.goalie = goalie;
  opts.wind_up_cache = cached;
  KickContext ctx(opts);
  const auto t0 = std::chrono::steady_clock::now();
  const auto outcomes = RunKicks(ctx, BenchScenarios(n, ball_x), jobs);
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

nlohmann::json BenchScaling(int n) {
  const nlohmann::json one = BenchKicks(GoalieMode::kDiving, 12.0, n, 1, true);
  const nlohmann::json two = BenchKicks(GoalieMode::kDiving, 12.0, n, 2, true);
  const double speedup = two["episodes_per_s"].get<double>() / one["episodes_per_s"].get<double>();
  return {{"episodes_per_s_1", one["episodes_per_s"]},
          {"episodes_per_s_2", two["episodes_per_s"]},
          {"speedup_2", speedup},
          {"peak_rss_mb", PeakRssMb()}};
}

double PeakRssMb() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return std::max(self.ru_maxrss, children.ru_maxrss) / 1024.0;  // kB on Linux
}

BenchEpisode RecordBenchEpisode() {
  KickContextOptions opts;
  opts.goalie = GoalieMode::kDiving;
  BenchEpisode e;
  e.context = std::make_unique<KickContext>(opts);
  KickScenario s;
  s.ball = {12.0, 0.0};
  s.record = true;
  e.outcome = e.context->Run(s);
  return e;
}

}  // namespace sim
