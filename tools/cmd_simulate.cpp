// kicklab simulate ball|stand: the world's two reference experiments against SimSpark's measurements.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/input_bounds.h"
#include "sim/scenarios.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct BallOptions {
  std::string pos = "0,0";
  std::string vel;
  std::string csv;
  double max_s = 60.0;
  double rest_speed = 0.001;  // m/s; as tests/sim/ball_roll_test.cpp, < 1 mm left to roll
};

void RunBall(const BallOptions& o) {
  const auto p = ParseNumberList("--pos", o.pos, 2);
  const auto v = ParseNumberList("--vel", o.vel, 3);
  sim::CheckBallOnField("--pos", p[0], p[1]);
  sim::CheckBallSpeed("--vel", v[0], v[1], v[2]);
  sim::CheckRollSeconds("--max-s", o.max_s);
  sim::CheckRestSpeed("--rest-speed", o.rest_speed);
  auto world = sim::MakeDefaultWorld(0);
  const sim::BallRollResult r =
      sim::RunBallRoll(*world, {p[0], p[1]}, {v[0], v[1], v[2]}, o.max_s, o.rest_speed);
  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv.precision(9);
    csv << "t_s,x_m,y_m,z_m,vx,vy,vz\n";
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      const auto& q = r.positions[i];
      const auto& w = r.velocities[i];
      csv << i * world->Physics().step_s << ',' << q.x() << ',' << q.y() << ',' << q.z() << ','
          << w.x() << ',' << w.y() << ',' << w.z() << '\n';
    }
    core::WriteFileAtomically(o.csv, csv.str());
  }
  // in play and still rolling when --max-s ran out: not at rest
  const bool rolling = r.velocities.back().norm() >= o.rest_speed;
  const char* outcome = r.outcome != sim::BallZone::kInPlay ? sim::BallZoneName(r.outcome)
                        : rolling                          ? "time_limit"
                                                           : "rest";
  if (r.status != sim::StepStatus::kOk) outcome = "invalid";
  const nlohmann::json j = {{"distance_m", r.distance_m},
                            {"time_to_rest_s", r.time_to_rest_s},
                            {"final", {r.final_W.x(), r.final_W.y(), r.final_W.z()}},
                            {"outcome", outcome}};
  std::printf("%s\n", j.dump().c_str());
}

struct StandOptions {
  double seconds = 10.0;
  std::string csv;
};

void RunStandCommand(const StandOptions& o) {
  const double seconds = RequireFinite("--seconds", o.seconds);
  if (seconds <= 0 || seconds > 3600)
    throw core::InputError("--seconds: expected a duration in (0, 3600] s");
  auto world = sim::MakeDefaultWorld(1);
  const sim::StandResult r = sim::RunStand(*world, 0, seconds);
  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv.precision(9);
    csv << "cycle,t_s,torso_z_m\n";
    for (std::size_t i = 0; i < r.torso_z.size(); ++i)
      csv << i + 1 << ',' << (i + 1) * world->Physics().step_s << ',' << r.torso_z[i] << '\n';
    core::WriteFileAtomically(o.csv, csv.str());
  }
  const nlohmann::json j = {{"torso_z_final_m", r.torso_z_final_m},
                            {"torso_z_min_m", r.torso_z_min_m},
                            {"fell", r.fell},
                            {"cycles", r.cycles}};
  std::printf("%s\n", j.dump().c_str());
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "run the ball or a standing robot alone");
  cmd->require_subcommand(1);
  auto ball = std::make_shared<BallOptions>();
  auto* b = cmd->add_subcommand("ball", "launch the ball on the ground with no spin, until it rests");
  b->add_option("--pos", ball->pos, "launch point X,Y in m (default 0,0)");
  b->add_option("--vel", ball->vel, "launch velocity VX,VY,VZ in m/s")->required();
  b->add_option("--csv", ball->csv, "write one row per cycle: t_s,x_m,y_m,z_m,vx,vy,vz");
  b->add_option("--max-s", ball->max_s, "time limit in s, (0, 600] (default 60); outcome time_limit if the ball still rolls then");
  b->add_option("--rest-speed", ball->rest_speed, "speed in m/s below which the ball is at rest, (0, 1] (default 0.001)");
  b->callback([ball] { RunBall(*ball); });
  auto stand = std::make_shared<StandOptions>();
  auto* s = cmd->add_subcommand("stand", "a Nao type 4 at (-1, 0) facing +x, every joint commanded 0");
  s->add_option("--seconds", stand->seconds, "simulated time in s (default 10)");
  s->add_option("--csv", stand->csv, "write the per-cycle torso height");
  s->callback([stand] { RunStandCommand(*stand); });
}

}  // namespace tools
