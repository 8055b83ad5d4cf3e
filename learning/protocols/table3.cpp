#include "learning/protocols/table3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/progress.h"
#include "learning/kick_actions.h"
#include "core/seed_streams.h"

namespace protocols {
namespace {

using core::GridSeed;

double Rate(const std::vector<Chain>& cs) { return cs.empty() ? 0.0 : 100.0 * Goals(cs) / cs.size(); }

// successful parameter sets: angles that score in every one of set_kicks test kicks (an angle is
// dropped at its first miss, so most cost one kick); adds the kicks made to *kicks_made
int SuccessfulSets(KickMdp& mdp, const learning::FieldGrid& paper, int block, std::size_t pi,
                   const Table3Options& o, int* kicks_made) {
  std::vector<char> alive(learning::kNumActions, 1);
  for (int k = 0; k < o.set_kicks; ++k) {
    std::vector<int> angles;
    std::vector<MdpKick> kicks;
    for (int a = 0; a < learning::kNumActions; ++a) {
      if (!alive[a]) continue;
      core::Rng rng(GridSeed(o.seed, pi, a, k));
      const auto ball = paper.UniformPointIn(block, rng);
      angles.push_back(a);
      kicks.push_back({ball.x(), ball.y(), learning::AngleOfAction(a), rng.NextU64()});
    }
    const auto transitions = mdp.Transitions(kicks, o.jobs);
    *kicks_made += static_cast<int>(transitions.size());
    for (std::size_t i = 0; i < transitions.size(); ++i)
      if (transitions[i].terminal != learning::KickTerminal::kGoal) alive[angles[i]] = 0;
  }
  int successful = 0;
  for (char a : alive) successful += a;
  return successful;
}

}  // namespace

std::vector<TablePoint> SelectTable3Points(const std::string& spec, const learning::FieldGrid& grid,
                                          const std::string& what) {
  if (spec.empty()) return Table3Points();
  std::vector<TablePoint> points;
  for (int b : ParseBlocks(spec, grid, what)) {
    bool found = false;
    for (const auto& p : Table3Points())
      if (grid.BlockContaining(p.x, p.y) == b) points.push_back(p), found = true;
    if (!found) throw core::InputError(what + ": expected Table III points (X in 10..13, Y in {0, 2})");
  }
  return points;
}

Table3Report RunTable3(KickMdp& mdp, const learning::QTable& table, const learning::KickActions& actions,
                       const Table3Options& o) {
  // the points' blocks and starts are the paper's 60 x 30 blocks; the policy looks the ball up in
  // its own grid (the mdp's), so a finer policy is measured from the same starts
  const learning::FieldGrid paper;
  const learning::FieldGrid& grid = mdp.Grid();
  sim::KickContext& ctx = mdp.Context();
  Table3Report report;
  report.options = o;
  report.goalie = sim::GoalieModeName(ctx.Options().goalie);
  const core::Progress progress(o.progress);
  for (std::size_t pi = 0; pi < o.points.size(); ++pi) {
    Table3Entry e;
    e.point = o.points[pi];
    e.block = paper.BlockContaining(e.point.x, e.point.y);
    const auto centre = paper.Centre(e.block);
    e.centre_x = centre.x();
    e.centre_y = centre.y();
    e.successful_parameter_sets = SuccessfulSets(mdp, paper, e.block, pi, o, &e.parameter_set_kicks_total);

    // the learned greedy policy and the hand-coded kick from the same random starts
    std::vector<Chain> starts;
    for (int t = 0; t < o.test_kicks; ++t) {
      core::Rng rng(GridSeed(o.seed + 1, pi, t, 0));
      const auto ball = paper.UniformPointIn(e.block, rng);
      starts.push_back(ChainFrom(ball));
    }
    std::vector<Chain> learned = starts, handcoded = starts;
    const AimFn learned_aim = GreedyAim(grid, table, actions);
    const std::uint64_t chain_seed = GridSeed(o.seed + 2, pi, 0, 0);
    RunChains(mdp, learned, learned_aim, o.max_kicks, chain_seed, o.jobs);
    // the first chains again, for whoever shows them (RunChains's seeds: the same kicks)
    for (int i = 0; o.show_chain && i < std::min<int>(o.chains_to_show, starts.size()); ++i)
      o.show_chain(starts[i].x, starts[i].y, learned_aim, o.max_kicks,
                   [&](int kick) { return ChainKickSeed(chain_seed, i, kick); });
    RunChains(mdp, handcoded, GapKickAim(ctx), o.max_kicks, chain_seed, o.jobs);
    e.learned_success_rate = Rate(learned);
    e.handcoded_success_rate = Rate(handcoded);
    e.learned_interval = core::WilsonInterval(Goals(learned), static_cast<int>(learned.size()));
    e.handcoded_interval = core::WilsonInterval(Goals(handcoded), static_cast<int>(handcoded.size()));
    for (const auto& c : learned) e.learned_kicks_total += c.kicks;
    if (o.angle_bound_kicks > 0) {
      e.has_bound = true;
      e.bound = BestFixedAngle(mdp, paper, e.block, o.angle_bound_kicks, o.bound_stride,
                               GridSeed(o.seed + 3, pi, 0, 0), o.jobs);
    }
    report.entries.push_back(e);
    char line[200];
    std::snprintf(line, sizeof line, "evaluate: point %zu/%zu (%.1f, %.0f): sets %d, learned %.1f %%, "
                  "hand-coded %.1f %%", pi + 1, o.points.size(), e.point.x, e.point.y,
                  e.successful_parameter_sets, e.learned_success_rate, e.handcoded_success_rate);
    progress.Report(line, pi + 1, o.points.size());
  }
  return report;
}

nlohmann::json Table3Config(nlohmann::json context_config, const std::string& policy_path,
                            const std::string& policy_fingerprint, const Table3Options& options) {
  nlohmann::json& c = context_config;
  c["policy"] = policy_path;
  c["policy_fingerprint"] = policy_fingerprint;
  c["set_kicks"] = options.set_kicks;
  c["test_kicks"] = options.test_kicks;
  c["max_kicks"] = options.max_kicks;
  c["angle_bound_kicks"] = options.angle_bound_kicks;
  c["bound_stride"] = options.bound_stride;
  return context_config;
}

nlohmann::json Table3Payload(const Table3Report& report) {
  nlohmann::json entries = nlohmann::json::array();
  for (const Table3Entry& e : report.entries) {
    const TablePoint& p = e.point;
    nlohmann::json entry = {{"x", p.x}, {"y", p.y}, {"block", e.block},
                            {"block_centre", {e.centre_x, e.centre_y}},
                            {"successful_parameter_sets", e.successful_parameter_sets},
                            {"learned_success_rate", e.learned_success_rate},
                            {"handcoded_success_rate", e.handcoded_success_rate},
                            {"learned_success_rate_ci95", core::InPercent(e.learned_interval)},
                            {"handcoded_success_rate_ci95", core::InPercent(e.handcoded_interval)},
                            {"kicks", report.options.test_kicks},
                            {"learned_kicks_total", e.learned_kicks_total},
                            {"parameter_set_kicks_total", e.parameter_set_kicks_total},
                            {"paper", {{"successful_parameter_sets", p.paper_successful_sets},
                                       {"success_rate", p.paper_success_rate},
                                       {"handcoded_success_rate", p.paper_handcoded_rate}}}};
    if (e.has_bound) {
      entry["best_angle_success_rate"] = e.bound.best_rate;
      entry["best_angle_rad"] = e.bound.best_angle_rad;
      entry["best_angle_fresh_success_rate"] = e.bound.fresh_rate;
      entry["best_angle_candidates"] = e.bound.angles;
      entry["best_angle_kicks_total"] = e.bound.kicks_total;
    }
    entries.push_back(entry);
  }
  return {{"goalie", report.goalie}, {"rates_unit", "percent"}, {"points", entries}};
}

std::string Table3Markdown(const Table3Report& report, const std::string& command_line) {
  const Table3Options& o = report.options;
  std::ostringstream md;
  md << "# Table III in kicklab (goalie: " << report.goalie << ")\n\n"
     << "Made by `" << command_line << "`. Rates in percent; kicklab's learned and hand-coded rates "
     << "over " << o.test_kicks << " kicks from random ball positions in the block.";
  const bool bound = o.angle_bound_kicks > 0;
  if (bound)
    md << " Best fixed angle: the best single-kick rate of any one angle (angles "
       << o.bound_stride * learning::kActionStep * 180 / M_PI << "° apart, aimed within 1 m of the "
       << "mouth, " << o.angle_bound_kicks << " kicks each), the ceiling on a block's first kick; "
       << "fresh: that angle over as many new kicks (the best of many noisy rates reads high).";
  md << "\n\n| X | Y | sets (paper) | sets (kicklab) | learned % (paper) | learned % (kicklab) | "
        "hand-coded % (paper) | hand-coded % (kicklab) |"
     << (bound ? " best fixed angle % (kicklab) | fresh % (kicklab) |\n" : "\n")
     << "|---|---|---|---|---|---|---|---|" << (bound ? "---|---|\n" : "\n");
  md.setf(std::ios::fixed);
  md.precision(1);
  for (const Table3Entry& e : report.entries) {
    md << "| " << e.point.x << " | " << e.point.y << " | " << e.point.paper_successful_sets << " | "
       << e.successful_parameter_sets << " | " << e.point.paper_success_rate << " | "
       << e.learned_success_rate << " | " << e.point.paper_handcoded_rate << " | "
       << e.handcoded_success_rate << " |";
    if (bound) md << " " << e.bound.best_rate << " | " << e.bound.fresh_rate << " |";
    md << "\n";
  }
  return md.str();
}

}  // namespace protocols
