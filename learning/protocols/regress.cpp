#include "learning/protocols/regress.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/seed_streams.h"
#include "learning/field_grid.h"
#include "learning/protocols/chains.h"
#include "learning/protocols/greedy_check.h"
#include "learning/protocols/phase1.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/table_header.h"
#include "sim/input_bounds.h"
#include "sim/kick_stats.h"
#include "sim/physics_fingerprint.h"

namespace protocols {
namespace {

sim::KickContextOptions ContextFor(const learning::TableHeader& h, const std::string& path,
                                   const RegressOptions& o) {
  sim::KickContextOptions c = ContextFromConfig(learning::StrictObject(h.config, path, "created_by.config"));
  if (o.ball_drag >= 0) c.ball.linear_drag = o.ball_drag;
  return c;
}

void RegressPhase1(const RegressOptions& o, RegressedTable& r) {
  const learning::Table t = learning::ReadTable(r.path, learning::TableKind::kPhase1);
  sim::KickContext ctx(ContextFor(t.header, r.path, o));
  r.current_fingerprint = sim::PhysicsFingerprint(ctx);
  r.stored_fingerprint = t.header.physics_fingerprint;
  learning::StrictObject p(t.payload, r.path, "payload");
  learning::StrictObject at = p.Object("at_optimum");
  // phase1 --final-kicks is at most 100000
  const int stored_trials = static_cast<int>(at.Integer("trials", 1, 100000));
  const double radius = p.Number("radius_m"), offset = p.Number("offset_m");
  sim::CheckRadius(r.path + ": field payload.radius_m", radius);
  sim::CheckOffset(r.path + ": field payload.offset_m", offset);
  const int n = o.kicks > 0 ? o.kicks : stored_trials;
  // the streams phase 1 measured its optimum with
  const auto kicks = Phase1Kicks(radius, offset, n, t.header.seed, core::kPhase1Final);
  const sim::KickStats now = sim::SummarizeKicks(sim::RunKicks(ctx, kicks, o.jobs));
  r.items = {{"kick_range_m.mean", at.Object("kick_range_m").Number("mean"), now.kick_range_m.mean, 1.0},
             {"kick_offset_m.mean", at.Object("kick_offset_m").Number("mean"), now.kick_offset_m.mean, 1.0},
             {"fitness.mean", at.Object("fitness").Number("mean"), now.fitness.mean, 100.0},
             {"falls", static_cast<double>(at.Integer("falls")), static_cast<double>(now.falls), 1.0}};
}

void RegressPolicy(const RegressOptions& o, RegressedTable& r) {
  const Policy policy = ReadPolicy(r.path);
  sim::KickContext ctx(ContextFor(policy.header, r.path, o));
  r.current_fingerprint = sim::PhysicsFingerprint(ctx);
  r.stored_fingerprint = policy.header.physics_fingerprint;
  learning::StrictObject p(policy.payload, r.path, "payload");
  std::vector<int> blocks;
  std::vector<double> stored;
  int kicks = 0;
  const learning::FieldGrid& grid = policy.grid;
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
  KickMdp mdp(ctx, policy.stand, grid);
  const std::vector<GreedyCheck> now =
      CheckGreedy(mdp, policy.table, ActionsFor(policy.aim, policy.gap_action, ctx), blocks,
                  o.kicks > 0 ? o.kicks : kicks, policy.header.seed, o.jobs);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    char name[96];
    std::snprintf(name, sizeof name, "success_rate_pct@(%.2f,%.2f)", now[i].x, now[i].y);
    r.items.push_back({name, stored[i], now[i].success_rate, 100.0});
  }
}

}  // namespace

RegressedTable RegressTable(const std::string& path, const RegressOptions& o) {
  RegressedTable r;
  r.path = path;
  r.kind = learning::KindName(learning::PeekTableKind(path));
  if (r.kind != "phase1" && r.kind != "policy")
    throw core::InputError(path + ": field kind: '" + r.kind + "': regress takes phase1 and policy tables");
  try {
    if (r.kind == "phase1") RegressPhase1(o, r);
    else RegressPolicy(o, r);
  } catch (const core::InputError&) {
    throw;
  } catch (const std::exception& e) {
    // a drift is a result; a table the evaluator cannot run is bad input
    throw core::InputError(path + ": cannot be re-evaluated: " + e.what());
  }
  return r;
}

bool WithinTolerance(const RegressItem& it, double tolerance) {
  return std::abs(it.now - it.stored) <= tolerance * std::max(std::abs(it.stored), it.floor);
}

}  // namespace protocols
