// kicklab regress TABLE...: re-evaluate stored tables under the current physics with their fixed
// seeds, and report how far each result moved. Exit 0: all within tolerance; 1: drift; 2: bad input.
#include <cmath>
#include <cstdio>

#include "learning/atomic_file.h"
#include "learning/field_grid.h"
#include "learning/rng.h"
#include "robot_models/input_error.h"
#include "sim/input_bounds.h"
#include "sim/kick_stats.h"
#include "sim/physics_fingerprint.h"
#include "tools/commands.h"
#include "tools/policy_eval.h"
#include "tools/policy_file.h"
#include "tools/table_util.h"

namespace tools {
namespace {

struct RegressOptions {
  std::vector<std::string> tables;
  int kicks = 0;            // 0: as many as the table was measured with
  double tolerance = 0.05;  // relative, with a floor per quantity (README "regress")
  double ball_drag = -1;    // override of the ball's linear drag, N per m/s (to test for drift)
  int jobs = 0;
  bool json = false;
};

struct Item {
  std::string name;
  double stored, now, floor;
};

sim::KickContextOptions ContextFor(const learning::TableHeader& h, const std::string& path,
                                   const RegressOptions& o) {
  sim::KickContextOptions c = ContextFromConfig(learning::StrictObject(h.config, path, "created_by.config"));
  if (o.ball_drag >= 0) c.ball.linear_drag = o.ball_drag;
  return c;
}

std::vector<Item> RegressPhase1(const std::string& path, const RegressOptions& o, std::string* fp_now,
                                std::string* fp_stored) {
  const learning::Table t = learning::ReadTable(path, learning::TableKind::kPhase1);
  sim::KickContext ctx(ContextFor(t.header, path, o));
  *fp_now = sim::PhysicsFingerprint(ctx);
  *fp_stored = t.header.physics_fingerprint;
  learning::StrictObject p(t.payload, path, "payload");
  learning::StrictObject at = p.Object("at_optimum");
  // phase1 --final-kicks is at most 100000
  const int stored_trials = static_cast<int>(at.Integer("trials", 1, 100000));
  const double radius = p.Number("radius_m"), offset = p.Number("offset_m");
  sim::CheckRadius(path + ": field payload.radius_m", radius);
  sim::CheckOffset(path + ": field payload.offset_m", offset);
  const int n = o.kicks > 0 ? o.kicks : stored_trials;
  std::vector<sim::KickScenario> s(n);
  for (int k = 0; k < n; ++k) {
    s[k].radius_m = radius;
    s[k].offset_m = offset;
    // the streams phase 1 measured its optimum with
    s[k].seed = learning::Rng::ForStream(t.header.seed, (1u << 20) + k).NextU64();
  }
  const sim::KickStats now = sim::SummarizeKicks(sim::RunKicks(ctx, s, o.jobs));
  return {{"kick_range_m.mean", at.Object("kick_range_m").Number("mean"), now.kick_range_m.mean, 1.0},
          {"kick_offset_m.mean", at.Object("kick_offset_m").Number("mean"), now.kick_offset_m.mean, 1.0},
          {"fitness.mean", at.Object("fitness").Number("mean"), now.fitness.mean, 100.0},
          {"falls", static_cast<double>(at.Integer("falls")), static_cast<double>(now.falls), 1.0}};
}

std::vector<Item> RegressPolicy(const std::string& path, const RegressOptions& o, std::string* fp_now,
                                std::string* fp_stored) {
  const Policy policy = ReadPolicy(path);
  sim::KickContext ctx(ContextFor(policy.header, path, o));
  *fp_now = sim::PhysicsFingerprint(ctx);
  *fp_stored = policy.header.physics_fingerprint;
  learning::StrictObject p(policy.payload, path, "payload");
  std::vector<int> blocks;
  std::vector<double> stored;
  int kicks = 0;
  const learning::FieldGrid grid;
  for (auto& e : p.Objects("evaluated")) {
    blocks.push_back(static_cast<int>(e.Integer("block", 0, grid.NumBlocks() - 1)));
    stored.push_back(e.Number("success_rate"));
    if (!(stored.back() >= 0 && stored.back() <= 100))
      e.Fail("success_rate", "expected a percentage in [0, 100], got " + std::to_string(stored.back()));
    kicks = static_cast<int>(e.Integer("kicks", 1, 100000));  // phase2 --eval-kicks
    e.Number("x");
    e.Number("y");
    e.RejectUnknownFields();
  }
  // an empty list would pass having checked nothing
  if (blocks.empty()) p.Fail("evaluated", "expected at least one evaluated block, got none");
  const nlohmann::json now =
      EvaluateGreedy(ctx, policy.table, policy.stand, blocks, o.kicks > 0 ? o.kicks : kicks,
                     policy.header.seed, o.jobs);
  std::vector<Item> items;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    char name[96];
    std::snprintf(name, sizeof name, "success_rate_pct@(%.2f,%.2f)", now[i]["x"].get<double>(),
                  now[i]["y"].get<double>());
    items.push_back({name, stored[i], now[i]["success_rate"].get<double>(), 100.0});
  }
  return items;
}

void Run(const RegressOptions& o) {
  // CLI::Range lets NaN through (every comparison with it is false)
  if (!(o.tolerance >= 0 && o.tolerance <= 100))
    throw robot_models::InputError("--tolerance: " + std::to_string(o.tolerance) +
                                   ": expected a relative tolerance in [0, 100]");
  if (std::isnan(o.ball_drag))
    throw robot_models::InputError("--ball-drag: nan: expected a drag in [0, 10] N per m/s");
  nlohmann::json report = nlohmann::json::array();
  bool all_within = true;
  for (const auto& path : o.tables) {
    const std::string kind(learning::KindName(learning::PeekTableKind(path)));
    std::string fp_now, fp_stored;
    std::vector<Item> items;
    if (kind != "phase1" && kind != "policy")
      throw robot_models::InputError(path + ": field kind: '" + kind + "': regress takes phase1 and policy tables");
    try {
      items = kind == "phase1" ? RegressPhase1(path, o, &fp_now, &fp_stored)
                               : RegressPolicy(path, o, &fp_now, &fp_stored);
    } catch (const robot_models::InputError&) {
      throw;
    } catch (const std::exception& e) {
      // exit 1 means drift; a table the evaluator cannot run is bad input
      throw robot_models::InputError(path + ": cannot be re-evaluated: " + e.what());
    }
    const bool changed = fp_now != fp_stored;
    nlohmann::json entries = nlohmann::json::array();
    if (!o.json)
      std::printf("%s (%s): physics fingerprint %s (%s → %s)\n", path.c_str(), kind.c_str(),
                  changed ? "CHANGED" : "unchanged", fp_stored.c_str(), fp_now.c_str());
    for (const auto& it : items) {
      const double delta = it.now - it.stored;
      const bool within = std::abs(delta) <= o.tolerance * std::max(std::abs(it.stored), it.floor);
      all_within = all_within && within;
      entries.push_back({{"name", it.name}, {"stored", it.stored}, {"now", it.now}, {"delta", delta},
                         {"within_tolerance", within}});
      if (!o.json)
        std::printf("  %-32s stored %10.4f  now %10.4f  delta %+10.4f  %s\n", it.name.c_str(),
                    it.stored, it.now, delta, within ? "ok" : "DRIFT");
    }
    report.push_back({{"table", path}, {"kind", kind}, {"fingerprint_changed", changed},
                      {"stored_fingerprint", fp_stored}, {"current_fingerprint", fp_now},
                      {"items", entries}});
  }
  if (o.json)
    std::printf("%s\n", nlohmann::json{{"tables", report}, {"within_tolerance", all_within},
                                        {"tolerance", o.tolerance}}.dump().c_str());
  else
    std::printf("%s\n", all_within ? "regress: every result within tolerance"
                                   : "regress: results moved beyond tolerance");
  ExitStatus() = all_within ? 0 : 1;
}

}  // namespace

void AddRegressCommand(CLI::App& app) {
  auto o = std::make_shared<RegressOptions>();
  auto* cmd = app.add_subcommand("regress", "re-evaluate stored tables under the current physics");
  cmd->add_option("tables", o->tables, "phase-1 or policy tables")->required();
  cmd->add_option("--kicks", o->kicks, "kicks per item (default: as stored)")->check(CLI::Range(0, 1000000));
  cmd->add_option("--tolerance", o->tolerance, "relative tolerance (default 0.05)")->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--ball-drag", o->ball_drag, "override the ball's linear drag, N per m/s (drift test)")->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
