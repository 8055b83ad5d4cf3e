// kicklab render kick|policy|field|phase1: PNG pictures of one kick, a learned policy, a whole-field
// evaluation and a phase-1 trace. The pictures are drawn by render/, which knows no learner, so the
// tables are read here and handed over as plain numbers.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/seed_streams.h"
#include "learning/annealing.h"
#include "learning/field_grid.h"
#include "learning/protocols/field_eval.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/stand.h"
#include "learning/reward.h"
#include "render/field_chart.h"
#include "render/kick_picture.h"
#include "render/kick_scenes.h"
#include "render/phase1_chart.h"
#include "render/policy_chart.h"
#include "sim/kick_context.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

using core::InputError;

void RequirePngPath(const std::string& path) {
  if (path.size() < 5 || path.compare(path.size() - 4, 4, ".png") != 0)
    throw InputError("--out: '" + path + "': expected a file name ending in .png");
  RequireWritableFolder("--out", path);
}

// the summary line every render prints, naming the picture written
void PrintSummary(const std::string& out, nlohmann::json summary) {
  summary["out"] = out;
  std::printf("%s\n", summary.dump().c_str());
}

// the charts' flags: the table drawn, the image size and the PNG
struct ChartFlags {
  std::string in;
  int width = 640, height = 480;
  std::string out;
};

void AddSize(CLI::App* cmd, int& width, int& height, int min_width = 1, int min_height = 1) {
  cmd->add_option("--width", width, "image width in pixels (default " + std::to_string(width) + ")")
      ->check(CLI::Range(min_width, 4096));
  cmd->add_option("--height", height, "image height in pixels (default " + std::to_string(height) + ")")
      ->check(CLI::Range(min_height, 4096));
}

// ---------------------------------------------------------------------------------------- kick

struct KickRenderOptions : KickFlags {
  std::uint64_t seed = 1;
  std::string camera = "side";
  int width = 640, height = 480;
  int frames = 0;
  std::string out;
};

std::string FramePath(const std::string& out, int i) {
  char num[16];
  std::snprintf(num, sizeof num, "_%04d", i);
  return out.substr(0, out.size() - 4) + num + ".png";
}

void RunKick(const KickRenderOptions& o) {
  RequirePngPath(o.out);
  const auto names = render::CameraNames();
  if (std::find(names.begin(), names.end(), o.camera) == names.end()) {
    std::string valid;
    for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("--camera: '" + o.camera + "': expected one of " + valid);
  }
  const auto ball = CheckKickFlags(o);
  protocols::Stand stand;
  stand.radius_m = RequireFinite("--radius", o.radius);
  stand.offset_m = RequireFinite("--offset", o.offset);
  stand.skill = o.skill;
  const double angle = RequireFinite("--angle", o.angle);

  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = o.skill;
  ctx_opts.goalie = sim::ParseGoalieMode(o.goalie, "--goalie");
  sim::KickContext ctx(ctx_opts);
  // the same placement error as the first trial of `kicklab kick --seed S`
  sim::KickScenario sc =
      protocols::ScenarioFor(stand, ball[0], ball[1], angle, core::TrialSeed(o.seed, 0));
  sc.record = true;
  const sim::KickOutcome out = ctx.Run(sc);

  const sim::World& world = ctx.GetWorld();
  const render::KickPictures pictures(out, world.Model(), world.Field(), angle, world.Physics().step_s,
                                      o.camera, o.width, o.height);
  render::WritePng(o.out, pictures.Still(sim::KickTerminalName(out.terminal)));
  for (int i = 0; i < o.frames; ++i) render::WritePng(FramePath(o.out, i), pictures.Frame(i, o.frames));
  PrintSummary(o.out, {{"frames", o.frames},
                       {"kick_range_m", out.kick_range_m},
                       {"kick_offset_m", out.kick_offset_m},
                       {"terminal", sim::KickTerminalName(out.terminal)},
                       {"touched", out.touched},
                       {"fell", out.fell},
                       {"cycles", out.ball_path.size()},
                       {"contact_cycle", render::ContactCycle(out)},
                       {"time_to_contact_s", out.time_to_contact_s}});
}

// -------------------------------------------------------------------------------------- policy

struct PolicyRenderOptions : ChartFlags {
  std::string goalie;  // empty: the policy's
};

void RunPolicy(const PolicyRenderOptions& o) {
  RequirePngPath(o.out);
  std::string mode = o.goalie.empty() ? "" : sim::GoalieModeName(sim::ParseGoalieMode(o.goalie, "--goalie"));
  const protocols::Policy p = protocols::ReadPolicy(o.in);
  if (mode.empty()) mode = p.goalie;
  // a gap kick aims beside the goalie drawn
  const learning::KickActions actions =
      protocols::ActionsFor(p.aim, p.gap_action, sim::ParseGoalieMode(mode, "--goalie"));
  std::vector<render::PolicyBlock> blocks;
  for (int b = 0; b < p.grid.NumBlocks(); ++b) {
    const learning::BlockBounds bb = p.grid.Bounds(b);
    render::PolicyBlock m{bb.lower.x(), bb.upper.x(), bb.lower.y(), bb.upper.y()};
    m.visited = p.table.StateVisits(b) > 0;
    m.start = std::find(p.start_blocks.begin(), p.start_blocks.end(), b) != p.start_blocks.end();
    if (m.visited) {
      m.greedy_angle_rad = protocols::GreedyAngleAtCentre(p.table, p.grid, actions, b);
      m.max_q = p.table.MaxValue(b);
    }
    blocks.push_back(m);
  }
  const sim::FieldSpec field;
  // the largest reward: a goal at the post, |ballY| = half the goal width
  const double q_max = learning::GoalReward(field.goal_width_m / 2);
  const render::PolicyChart chart =
      render::RenderPolicyChart(blocks, q_max, mode, p.goalie, field, o.width, o.height);
  render::WritePng(o.out, chart.image);
  PrintSummary(o.out,
               {{"goalie", mode}, {"learned_blocks", chart.learned_blocks}, {"blocks", chart.drawn_blocks}});
}

// --------------------------------------------------------------------------------------- field

void RunField(const ChartFlags& o) {
  RequirePngPath(o.out);
  const protocols::FieldReport r = protocols::ReadFieldReport(o.in);
  std::vector<render::FieldMapBlock> blocks;
  for (const protocols::FieldBlockResult& b : r.blocks) {
    const learning::BlockBounds bb = r.grid.Bounds(b.block);
    const protocols::FieldRates rates = protocols::RatesOf({b});
    blocks.push_back({bb.lower.x(), bb.upper.x(), bb.lower.y(), bb.upper.y(), rates.learned_goal_rate / 100,
                      rates.learned_mean_kicks, b.angle_rad, b.visited, b.gap_kick});
  }
  std::vector<render::FieldMapChain> chains;
  for (const protocols::Chain& c : r.drawn) chains.push_back({c.path, c.scored});
  const protocols::FieldRates all = protocols::RatesOf(r.blocks);
  const render::FieldChartSummary summary{r.goalie, learning::GridName(r.grid), all.learned_goal_rate,
                                          all.handcoded_goal_rate, r.options.max_kicks};
  render::WritePng(o.out,
                   render::RenderFieldChart(blocks, chains, summary, sim::FieldSpec(), o.width, o.height));
  PrintSummary(o.out, {{"blocks", blocks.size()}, {"chains", chains.size()}});
}

// -------------------------------------------------------------------------------------- phase1

void RunPhase1(const ChartFlags& o) {
  RequirePngPath(o.out);
  const std::vector<learning::AnnealTraceRow> rows = learning::ReadAnnealTraceCsv(o.in);
  std::vector<render::Phase1Evaluation> evaluations;
  for (const learning::AnnealTraceRow& r : rows)
    evaluations.push_back({r.candidate.x(), r.candidate.y(), r.candidate_fitness, r.accepted});
  // phase 1 searches the annealer's default box (the chart widens it to a trace reaching outside)
  const learning::AnnealConfig cfg;
  const learning::AnnealTraceRow& last = rows.back();
  const render::Phase1Chart chart = render::RenderPhase1Chart(
      evaluations, {cfg.lower.x(), cfg.upper.x(), cfg.lower.y(), cfg.upper.y()},
      {last.best.x(), last.best.y(), last.best_fitness}, o.width, o.height);
  render::WritePng(o.out, chart.image);
  PrintSummary(o.out, {{"rows", rows.size()},
                       {"skipped_non_finite", chart.skipped_non_finite},
                       {"best_radius_m", last.best.x()},
                       {"best_offset_m", last.best.y()},
                       {"best_fitness", last.best_fitness}});
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "write PNG pictures of a kick, a policy, a whole-field evaluation or a phase-1 trace");
  cmd->require_subcommand(1);

  auto k = std::make_shared<KickRenderOptions>();
  auto* kick = cmd->add_subcommand("kick", "run one recorded kick and draw it (and optional frames)");
  AddKickFlags(kick, *k);
  kick->add_option("--seed", k->seed, "seed of the placement noise, as `kicklab kick` trial 0 (default 1)");
  kick->add_option("--camera", k->camera, "side | behind | top | goal (default side)");
  AddSize(kick, k->width, k->height);
  kick->add_option("--frames", k->frames, "also K frames over the episode as OUT_0000.png ... (default 0)")
      ->check(CLI::Range(0, 100000));
  kick->add_option("--out", k->out, "the still, FILE.png")->required();
  kick->callback([k] { RunKick(*k); });

  auto p = std::make_shared<PolicyRenderOptions>();
  auto* policy = cmd->add_subcommand("policy", "top view of a phase-2 policy's greedy kick angles");
  policy->add_option("--policy", p->in, "policy table written by kicklab phase2")->required();
  policy->add_option("--goalie", p->goalie, "none | standing | diving for the title (default: the policy's)");
  AddSize(policy, p->width, p->height);
  policy->add_option("--out", p->out, "FILE.png")->required();
  policy->callback([p] { RunPolicy(*p); });

  auto fm = std::make_shared<ChartFlags>();
  fm->width = 1280;  // two maps side by side
  auto* field = cmd->add_subcommand("field", "map of a whole-field evaluation: goal rate, learned angle and kicks to score per block, and learned chains");
  field->add_option("--report", fm->in, "report table written by kicklab evaluate --field")->required();
  AddSize(field, fm->width, fm->height, 320, 160);
  field->add_option("--out", fm->out, "FILE.png")->required();
  field->callback([fm] { RunField(*fm); });

  auto t = std::make_shared<ChartFlags>();
  auto* phase1 = cmd->add_subcommand("phase1", "fitness map and annealing path of a phase-1 trace");
  phase1->add_option("--trace", t->in, "phase1_trace.csv written by kicklab phase1")->required();
  AddSize(phase1, t->width, t->height);
  phase1->add_option("--out", t->out, "FILE.png")->required();
  phase1->callback([t] { RunPhase1(*t); });
}

}  // namespace tools
