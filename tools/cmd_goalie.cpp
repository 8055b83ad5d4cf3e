// kicklab goalie: the goalie dive alone, in the real-server setup of goalie-dive.md, measured the
// same way (torso-down time, lateral reach over time) and printed beside the server's figures.
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "monitor/kick_logs.h"
#include "sim/dive_run.h"
#include "sim/dive_trial.h"
#include "sim/server_trace.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/log_flags.h"

namespace tools {
namespace {

struct GoalieOptions {
  std::string dive;
  std::string csv;
  std::string trace;  // server-format trace
  bool json = false;
  LogFlags log;
};

// rcssserver3d 0.7.3, goalie-dive.md "What it did"
constexpr double kServerBelowS = 0.42;
constexpr double kServerReachM[] = {0.27, 0.56, 0.89, 0.97, 0.97};

void Run(const GoalieOptions& o) {
  sim::DiveTrialOptions opts;
  if (o.dive == "left") {
    opts.side = sim::Side::kLeft;
  } else if (o.dive == "right") {
    opts.side = sim::Side::kRight;
  } else {
    throw core::InputError("--dive: '" + o.dive + "': expected left or right");
  }
  const int log_stride = CheckLogFlags(o.log, "--log", sim::PhysicsSpec{}.step_s);
  if (!o.trace.empty()) {
    RequireWritableFolder("--trace", o.trace);
    opts.trace_cycles_before = sim::kDiveTraceCyclesBefore;
  }
  // a log shows the whole trial; the trace is then cut from it
  if (!o.log.path.empty()) opts.trace_cycles_before = sim::DiveTrialOptions::kFromPlacement;
  const sim::DiveRun run = sim::RunDefaultDive(opts);
  const sim::DiveTrialResult& r = run.result;
  if (r.status != sim::StepStatus::kOk) {
    std::fprintf(stderr, "kicklab goalie: numerical trouble in the physics step\n");
    ExitStatus() = 1;
  }
  if (!o.csv.empty()) core::WriteFileAtomically(o.csv, sim::DiveCsv(r));
  if (!o.log.path.empty()) monitor::LogDive(*run.world, r, o.log.path, log_stride);
  if (!o.trace.empty()) {
    sim::Trace trace = sim::DiveTrace(run, sim::kDiveTraceCyclesBefore);
    trace.comments = {"kicklab goalie --dive " + o.dive + ": " + CommandLine(),
                      "columns and frames as the server's simspark_trace_*.csv; t_s = simulated "
                      "time since the placement; t_rel_s = 0: the percept the first dive command "
                      "is computed from"};
    core::WriteFileAtomically(o.trace, sim::TraceCsv(trace));
  }
  if (o.json) {
    std::printf("%s\n", sim::DiveJson(r).dump().c_str());
    return;
  }
  std::printf("goalie dive %s from (%.2f, %.2f), torso z at t = 0: %.3f m\n", o.dive.c_str(),
              opts.x_m, opts.y_m, r.torso_start_W.z());
  std::printf("  %-22s %9s %9s\n", "", "kicklab", "server");
  if (r.torso_below_s < 0) {
    std::printf("  %-22s %9s %9.2f\n", "torso below 0.25 m s", "never", kServerBelowS);
  } else {
    std::printf("  %-22s %9.2f %9.2f\n", "torso below 0.25 m s", r.torso_below_s, kServerBelowS);
  }
  for (std::size_t i = 0; i < r.reach_m.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "reach at %.1f s m", opts.reach_times_s[i]);
    std::printf("  %-22s %9.3f %9.2f\n", name, r.reach_m[i], kServerReachM[i]);
  }
  std::printf("  final torso (%.3f, %.3f, %.3f); server (-14.60, %.2f, 0.135)\n",
              r.torso_final_W.x(), r.torso_final_W.y(), r.torso_final_W.z(),
              opts.side == sim::Side::kLeft ? 0.70 : -0.70);
}

}  // namespace

void AddGoalieCommand(CLI::App& app) {
  auto o = std::make_shared<GoalieOptions>();
  auto* cmd =
      app.add_subcommand("goalie", "run the goalie dive alone and compare it with the real server");
  cmd->add_option("--dive", o->dive, "left (the goalie's +y) | right")->required();
  cmd->add_option("--csv", o->csv, "write one row per cycle: t_s, torso x y z, reach");
  cmd->add_option("--trace", o->trace,
                  "write every body's per-cycle pose in the server's simspark_trace_*.csv format");
  cmd->add_flag("--json", o->json, "print one JSON object");
  AddLogFlags(cmd, o->log, "--log", "write the dive, from the placement,");
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
