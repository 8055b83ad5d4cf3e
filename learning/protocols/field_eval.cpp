#include "learning/protocols/field_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/progress.h"
#include "core/seed_streams.h"
#include "core/stats.h"
#include "learning/kick_actions.h"
#include "learning/protocols/policy_file.h"
#include "learning/table_file.h"
#include "sim/goalie.h"

namespace protocols {
namespace {

double Percent(int n, int of) { return of > 0 ? 100.0 * n / of : 0.0; }
double MeanOrNaN(int total, int n) { return n > 0 ? static_cast<double>(total) / n : std::nan(""); }
nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void CheckOptions(const FieldEvalOptions& o) {
  const auto fail = [](const std::string& what) { throw core::InputError("field evaluation: " + what); };
  if (o.starts_per_block < 1 || o.starts_per_block > 10000) fail("starts per block: expected 1..10000");
  if (o.max_kicks < 1 || o.max_kicks > 100) fail("max kicks: expected 1..100");
  if (!(std::isfinite(o.shot_range_m) && o.shot_range_m > 0 && o.shot_range_m <= 30))
    fail("shot range: expected a distance in (0, 30] m");
  if (o.chains_to_draw < 0 || o.chains_to_draw > 100) fail("chains to draw: expected 0..100");
}

// the first start of `count` blocks spread evenly over the rows of the region's farthest column
std::vector<int> FarStarts(const learning::FieldGrid& grid, const std::vector<int>& blocks, int count,
                           int starts_per_block) {
  if (count == 0) return {};
  int far_col = grid.Columns();
  for (int b : blocks) far_col = std::min(far_col, grid.RowCol(b).col);
  std::vector<int> column;  // indices into `blocks`, by row
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (grid.RowCol(blocks[i]).col == far_col) column.push_back(static_cast<int>(i));
  std::vector<int> picks;
  const int n = static_cast<int>(column.size());
  for (int k = 0; k < std::min(count, n); ++k) {
    const int i = column[(2 * k + 1) * n / (2 * std::min(count, n))];
    picks.push_back(i * starts_per_block);
  }
  return picks;
}

}  // namespace

FieldRates RatesOf(const std::vector<FieldBlockResult>& blocks) {
  FieldRates r;
  int lk = 0, hk = 0, lkb = 0, hkb = 0;  // kicks of the chains that scored; where both scored
  for (const FieldBlockResult& b : blocks) {
    r.starts += b.starts;
    r.learned_goals += b.learned_goals, r.handcoded_goals += b.handcoded_goals;
    lk += b.learned_kicks_scored, hk += b.handcoded_kicks_scored;
    r.both_scored += b.both_scored, lkb += b.learned_kicks_both, hkb += b.handcoded_kicks_both;
  }
  r.learned_goal_rate = Percent(r.learned_goals, r.starts);
  r.handcoded_goal_rate = Percent(r.handcoded_goals, r.starts);
  r.learned_mean_kicks = MeanOrNaN(lk, r.learned_goals);
  r.handcoded_mean_kicks = MeanOrNaN(hk, r.handcoded_goals);
  r.learned_mean_kicks_both_scored = MeanOrNaN(lkb, r.both_scored);
  r.handcoded_mean_kicks_both_scored = MeanOrNaN(hkb, r.both_scored);
  return r;
}

std::vector<int> RegionBlocks(const learning::FieldGrid& grid, const std::array<double, 4>& r) {
  for (double v : r)
    if (!std::isfinite(v)) throw core::InputError("field evaluation: region: expected finite X0,X1,Y0,Y1 (m)");
  if (!(r[0] <= r[1] && r[2] <= r[3]))
    throw core::InputError("field evaluation: region: expected X0 <= X1 and Y0 <= Y1");
  std::vector<int> blocks;
  for (int b = 0; b < grid.NumBlocks(); ++b) {
    const auto c = grid.Centre(b);
    if (c.x() >= r[0] && c.x() <= r[1] && c.y() >= r[2] && c.y() <= r[3]) blocks.push_back(b);
  }
  if (blocks.empty())
    throw core::InputError("field evaluation: region: no block centre of the " + learning::GridName(grid) +
                           " grid lies in x [" + std::to_string(r[0]) + ", " + std::to_string(r[1]) +
                           "], y [" + std::to_string(r[2]) + ", " + std::to_string(r[3]) + "]");
  return blocks;
}

FieldReport RunFieldEval(KickMdp& mdp, const learning::QTable& table, const learning::KickActions& actions,
                         const FieldEvalOptions& o) {
  CheckOptions(o);
  const learning::FieldGrid& grid = mdp.Grid();
  FieldReport report{o, sim::GoalieModeName(mdp.Context().Options().goalie), grid, {}, {}, 0, 0};
  const std::vector<int> blocks = RegionBlocks(grid, o.region);
  const core::Progress progress(o.progress);

  // the same starts and kick seeds for both chains (common random numbers)
  std::vector<Chain> starts;
  for (int b : blocks)
    for (int t = 0; t < o.starts_per_block; ++t) {
      core::Rng rng(core::GridSeed(o.seed + 1, b, t, 1));
      const auto ball = grid.UniformPointIn(b, rng);
      starts.push_back(ChainFrom(ball));
    }
  const std::uint64_t chain_seed = core::GridSeed(o.seed + 2, 0, 0, 1);
  std::vector<Chain> learned = starts, handcoded = starts;
  RunChains(mdp, learned, GreedyAim(grid, table, actions), o.max_kicks, chain_seed, o.jobs, true);
  progress.Report("evaluate --field: learned chains done", 1, 2);
  RunChains(mdp, handcoded, HandCodedChainAim(mdp.Context(), o.shot_range_m), o.max_kicks, chain_seed,
            o.jobs);
  progress.Report("evaluate --field: hand-coded chains done", 2, 2);

  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    FieldBlockResult r;
    r.block = blocks[bi];
    const auto c = grid.Centre(r.block);
    r.x = c.x(), r.y = c.y();
    r.starts = o.starts_per_block;
    r.visited = table.StateVisits(r.block) > 0;
    r.angle_rad = GreedyAngleAtCentre(table, grid, actions, r.block);
    r.gap_kick = r.visited && table.GreedyAction(r.block) == learning::kGapAction && actions.HasGapKick();
    for (int t = 0; t < o.starts_per_block; ++t) {
      const Chain& l = learned[bi * o.starts_per_block + t];
      const Chain& h = handcoded[bi * o.starts_per_block + t];
      if (l.scored) ++r.learned_goals, r.learned_kicks_scored += l.kicks;
      if (h.scored) ++r.handcoded_goals, r.handcoded_kicks_scored += h.kicks;
      if (l.scored && h.scored) {
        ++r.both_scored;
        r.learned_kicks_both += l.kicks, r.handcoded_kicks_both += h.kicks;
      }
    }
    const double p = static_cast<double>(r.handcoded_goals) / r.starts;
    const double se = std::sqrt(p * (1 - p) / r.starts);
    if (r.learned_goals >= r.handcoded_goals - se * r.starts - 1e-9) ++report.blocks_not_worse;
    if (r.learned_goals > r.handcoded_goals) ++report.blocks_better;
    report.blocks.push_back(r);
  }
  for (int i : FarStarts(grid, blocks, o.chains_to_draw, o.starts_per_block)) report.drawn.push_back(learned[i]);
  return report;
}

nlohmann::json FieldEvalConfig(nlohmann::json c, const std::string& policy_path,
                               const std::string& policy_fingerprint, const FieldReport& r) {
  const FieldEvalOptions& o = r.options;
  c["protocol"] = "field";
  c["policy"] = policy_path;
  c["policy_fingerprint"] = policy_fingerprint;
  c["grid"] = {r.grid.Columns(), r.grid.Rows()};
  c["region"] = o.region;
  c["starts_per_block"] = o.starts_per_block;
  c["max_kicks"] = o.max_kicks;
  c["shot_range_m"] = o.shot_range_m;
  c["chains_to_draw"] = o.chains_to_draw;
  return c;
}

namespace {

nlohmann::json RatesJson(const FieldRates& r) {
  return {{"starts", r.starts},
          {"learned_goal_rate", r.learned_goal_rate},
          {"handcoded_goal_rate", r.handcoded_goal_rate},
          {"learned_goal_rate_ci95", core::InPercent(core::WilsonInterval(r.learned_goals, r.starts))},
          {"handcoded_goal_rate_ci95", core::InPercent(core::WilsonInterval(r.handcoded_goals, r.starts))},
          {"learned_mean_kicks", NumberOrNull(r.learned_mean_kicks)},
          {"handcoded_mean_kicks", NumberOrNull(r.handcoded_mean_kicks)},
          {"both_scored", r.both_scored},
          {"learned_mean_kicks_both_scored", NumberOrNull(r.learned_mean_kicks_both_scored)},
          {"handcoded_mean_kicks_both_scored", NumberOrNull(r.handcoded_mean_kicks_both_scored)}};
}

}  // namespace

nlohmann::json FieldEvalPayload(const FieldReport& report) {
  nlohmann::json blocks = nlohmann::json::array();
  for (const FieldBlockResult& b : report.blocks) {
    nlohmann::json j = RatesJson(RatesOf({b}));
    j["block"] = b.block;
    j["x"] = b.x;
    j["y"] = b.y;
    j["learned_goals"] = b.learned_goals;
    j["handcoded_goals"] = b.handcoded_goals;
    j["visited"] = b.visited;
    j["learned_angle_rad"] = b.angle_rad;
    j["learned_gap_kick"] = b.gap_kick;
    blocks.push_back(j);
  }
  nlohmann::json summary = RatesJson(RatesOf(report.blocks));
  const double n = static_cast<double>(report.blocks.size());
  summary["blocks"] = report.blocks.size();
  summary["blocks_not_worse"] = report.blocks_not_worse;
  summary["blocks_better"] = report.blocks_better;
  summary["fraction_not_worse"] = report.blocks_not_worse / n;
  summary["fraction_better"] = report.blocks_better / n;
  nlohmann::json chains = nlohmann::json::array();
  for (const Chain& c : report.drawn) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& p : c.path) path.push_back({p.x(), p.y()});
    chains.push_back({{"scored", c.scored}, {"kicks", c.kicks}, {"path", path}});
  }
  return {{"protocol", "field"},
          {"goalie", report.goalie},
          {"grid", {report.grid.Columns(), report.grid.Rows()}},
          {"rates_unit", "percent"},
          {"blocks", blocks},
          {"summary", summary},
          {"chains", chains}};
}

std::string FieldEvalMarkdown(const FieldReport& report, const std::string& command_line) {
  const FieldEvalOptions& o = report.options;
  const auto fixed = [](double v) {
    if (!std::isfinite(v)) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return std::string(buf);
  };
  std::ostringstream md;
  const FieldRates all = RatesOf(report.blocks);
  const std::size_t n = report.blocks.size();
  md << "# Whole-field evaluation in kicklab (goalie: " << report.goalie << ", grid "
     << learning::GridName(report.grid) << ")\n\n"
     << "Made by `" << command_line << "`. From " << o.starts_per_block << " random starts in each of "
     << n << " blocks, the learned greedy chain and the hand-coded chain (at the goal centre until "
     << "within " << fixed(o.shot_range_m) << " m of it, then the gap kick beside the goalie), with the "
     << "same starts and kick seeds; a goal counts within " << o.max_kicks << " kicks. Kicks: the mean "
     << "over the chains that scored.\n\n"
     << "| | learned | hand-coded |\n|---|---|---|\n"
     << "| goal rate % | " << fixed(all.learned_goal_rate) << " | " << fixed(all.handcoded_goal_rate) << " |\n"
     << "| mean kicks to score | " << fixed(all.learned_mean_kicks) << " | " << fixed(all.handcoded_mean_kicks)
     << " |\n| mean kicks where both scored (" << all.both_scored << " starts) | "
     << fixed(all.learned_mean_kicks_both_scored) << " | " << fixed(all.handcoded_mean_kicks_both_scored)
     << " |\n\nBlocks where learned >= hand-coded minus one standard error: " << report.blocks_not_worse
     << " of " << n << "; strictly above: " << report.blocks_better << " of " << n << ".\n\n"
     << "By column (x of the block centres, all rows together):\n\n"
     << "| x | blocks | learned % | hand-coded % | learned kicks | hand-coded kicks |\n"
     << "|---|---|---|---|---|---|\n";
  // by grid column (equal x centres can differ in the last bit between rows)
  std::map<int, std::vector<FieldBlockResult>> columns;
  for (const FieldBlockResult& b : report.blocks) columns[report.grid.RowCol(b.block).col].push_back(b);
  for (const auto& [col, blocks] : columns) {
    const FieldRates r = RatesOf(blocks);
    md << "| " << blocks.front().x << " | " << blocks.size() << " | " << fixed(r.learned_goal_rate) << " | "
       << fixed(r.handcoded_goal_rate) << " | " << fixed(r.learned_mean_kicks) << " | "
       << fixed(r.handcoded_mean_kicks) << " |\n";
  }
  return md.str();
}

FieldReport ReadFieldReport(const std::string& path) {
  const learning::Table t = learning::ReadTable(path, learning::TableKind::kReport);
  learning::StrictObject config(t.header.config, path, "created_by.config");
  if (!config.Has("protocol") || config.String("protocol") != "field")
    config.Fail("protocol", "expected \"field\" (a report of evaluate --field)");
  FieldReport r;
  r.grid = GridOfConfig(path, t.header.config);
  r.options.max_kicks = static_cast<int>(config.Integer("max_kicks", 1, 100));
  r.options.starts_per_block = static_cast<int>(config.Integer("starts_per_block", 1, 10000));
  learning::StrictObject p(t.payload, path, "payload");
  r.goalie = p.String("goalie");
  for (learning::StrictObject& b : p.Objects("blocks")) {
    FieldBlockResult e;
    e.block = static_cast<int>(b.Integer("block", 0, r.grid.NumBlocks() - 1));
    const auto c = r.grid.Centre(e.block);
    e.x = c.x(), e.y = c.y();
    e.starts = static_cast<int>(b.Integer("starts", 1, 10000));
    e.learned_goals = static_cast<int>(b.Integer("learned_goals", 0, e.starts));
    e.handcoded_goals = static_cast<int>(b.Integer("handcoded_goals", 0, e.starts));
    e.visited = b.Bool("visited");
    e.angle_rad = b.Number("learned_angle_rad");
    e.gap_kick = b.Has("learned_gap_kick") && b.Bool("learned_gap_kick");  // absent in older reports
    // the kick total back from the mean, written with full precision
    if (e.learned_goals > 0)
      e.learned_kicks_scored = static_cast<int>(std::lround(b.Number("learned_mean_kicks") * e.learned_goals));
    if (e.handcoded_goals > 0)
      e.handcoded_kicks_scored = static_cast<int>(std::lround(b.Number("handcoded_mean_kicks") * e.handcoded_goals));
    const int both_max = std::min(e.learned_goals, e.handcoded_goals);
    e.both_scored = static_cast<int>(b.Integer("both_scored", 0, both_max));
    if (e.both_scored > 0) {
      const auto kicks = [&](std::string_view mean) {
        return static_cast<int>(std::lround(b.Number(mean) * e.both_scored));
      };
      e.learned_kicks_both = kicks("learned_mean_kicks_both_scored");
      e.handcoded_kicks_both = kicks("handcoded_mean_kicks_both_scored");
    }
    r.blocks.push_back(e);
  }
  for (learning::StrictObject& c : p.Objects("chains")) {
    Chain chain;
    chain.scored = c.Bool("scored");
    chain.kicks = static_cast<int>(c.Integer("kicks", 0, 100));
    const nlohmann::json& path_json = c.Any("path");
    if (!path_json.is_array()) c.Fail("path", "expected an array of [x, y] points");
    for (const auto& point : path_json) {
      if (!point.is_array() || point.size() != 2 || !point[0].is_number() || !point[1].is_number())
        c.Fail("path", "expected [x, y] points, got " + point.dump());
      chain.path.emplace_back(point[0].get<double>(), point[1].get<double>());
    }
    r.drawn.push_back(chain);
  }
  return r;
}

}  // namespace protocols
