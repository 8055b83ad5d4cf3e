// kicklab render kick|policy|field|phase1: PNG pictures of one kick, a learned policy, a whole-field
// evaluation and a phase-1 trace.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "learning/annealing.h"
#include "learning/protocols/field_eval.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/stand.h"
#include "learning/field_grid.h"
#include "learning/kick_actions.h"
#include "learning/reward.h"
#include "core/seed_streams.h"
#include "render/charts.h"
#include "render/font.h"
#include "render/kick_scenes.h"
#include "render/renderer.h"
#include "core/error.h"
#include "sim/kick_context.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

using Eigen::Vector4f;
using core::InputError;

void RequirePngPath(const std::string& path) {
  if (path.size() < 5 || path.compare(path.size() - 4, 4, ".png") != 0)
    throw InputError("--out: '" + path + "': expected a file name ending in .png");
  RequireWritableFolder("--out", path);
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// chart titles are upper case (the font draws lower case as upper case anyway)
std::string Upper(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return text;
}

// ---------------------------------------------------------------------------------------- kick

struct KickRenderOptions : KickFlags {
  std::uint64_t seed = 1;
  std::string camera = "side";
  int width = 640, height = 480;
  int frames = 0;
  std::string out;
};

// a text line on a dark translucent band, so it reads on grass and sky alike
int DrawBandText(render::Image& image, int x, int y, const std::string& text, int s) {
  const int pad = 2 * s;
  render::FillRect(image, x - pad, y - pad, x + render::TextWidth(text, s) + pad,
                   y + render::kGlyphHeight * s + pad, {0, 0, 0, 0.55f});
  return render::DrawText(image, x, y, text, {1, 1, 1, 1}, s);
}

// the caption on top and the overlay legend at the bottom
void DrawKickText(render::Image& image, const std::string& caption, bool goalie) {
  const int s = image.h >= 400 ? 2 : 1, pad = 4 * s, line_h = render::kGlyphHeight * s;
  DrawBandText(image, pad + 2 * s, pad + 2 * s, caption, s);
  struct Item {
    Vector4f rgba;
    std::string text;
  };
  std::vector<Item> items = {{render::kTrajectoryColour, "BALL (DOT / 0.2 S)"},
                             {render::kFootPathColour, "FOOT"},
                             {render::kStandColour, "STAND P, AIM"}};
  if (goalie) items.push_back({render::kGoalieTint, "GOALIE"});
  int width = 0;
  for (const Item& it : items) width += line_h + s + render::TextWidth(it.text, s) + 3 * pad;
  const int y = image.h - pad - line_h - 2 * s;
  int x = pad + 2 * s;
  if (width > image.w) return;  // too small an image for a legend
  render::FillRect(image, x - 2 * s, y - 2 * s, x + width - 2 * pad, y + line_h + 2 * s, {0, 0, 0, 0.55f});
  for (const Item& it : items) {
    render::FillRect(image, x, y, x + line_h, y + line_h, it.rgba);
    x += line_h + s;
    x += render::DrawText(image, x, y, it.text, {1, 1, 1, 1}, s) + 3 * pad;
  }
}

// a close-up of the striker in the top-right corner, since in a view of the whole kick the robot
// is only a few dozen pixels tall ("behind" already shows it large)
void DrawStrikerInset(render::Image& image, const render::Renderer& renderer, const render::Scene& scene,
                      const render::Camera& main, const sim::KickOutcome& out, int cycle,
                      const sim::FieldSpec& field, const std::string& label) {
  if (main.name == "behind" || image.w < 320 || image.h < 240) return;
  const int iw = image.w * 3 / 10, ih = image.h * 3 / 10, pad = image.h >= 400 ? 8 : 4;
  const render::Camera cam = render::StrikerCamera(main, out, cycle, field, iw, ih);
  render::Image inset = renderer.Render(scene, cam, iw, ih);
  render::FillRect(inset, 0, 0, render::TextWidth(label) + 4, render::kGlyphHeight + 4, {0, 0, 0, 0.55f});
  render::DrawText(inset, 2, 2, label, {1, 1, 1, 1});
  const int x = image.w - iw - pad, y = pad;
  render::FillRect(image, x - 2, y - 2, x + iw + 2, y + ih + 2, {1, 1, 1, 1});
  render::Blit(image, inset, x, y);
}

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

  const robot_models::RobotModel& model = ctx.GetWorld().Model();
  const sim::FieldSpec& field = ctx.GetWorld().Field();
  const double dt = ctx.GetWorld().Physics().step_s;
  const render::Camera cam = render::KickCamera(o.camera, out, angle, field, o.width, o.height);
  const render::Renderer renderer;
  const bool goalie = !out.goalie_poses.empty();
  const std::string summary = "RANGE " + Fixed(out.kick_range_m, 2) + " M  OFFSET " +
                              Fixed(out.kick_offset_m, 2) + " M  " +
                              sim::KickTerminalName(out.terminal) + (out.fell ? "  FELL" : "");

  render::Scene scene = render::KickScene(out, model, field, -1);
  render::AddKickOverlays(scene, out, angle, -1);
  render::Image still = renderer.Render(scene, cam, o.width, o.height);
  DrawStrikerInset(still, renderer, scene, cam, out, -1, field, "STRIKER AT CONTACT");
  DrawKickText(still, summary, goalie);
  render::WritePng(o.out, still);

  const int n = static_cast<int>(out.ball_path.size());
  for (int i = 0; i < o.frames; ++i) {
    // evenly spaced from the first to the last recorded cycle
    const int c = o.frames == 1 ? n - 1
                                : static_cast<int>(std::lround(static_cast<double>(i) * (n - 1) / (o.frames - 1)));
    render::Scene fs = render::KickScene(out, model, field, c);
    render::AddKickOverlays(fs, out, angle, c);
    render::Image frame = renderer.Render(fs, cam, o.width, o.height);
    DrawStrikerInset(frame, renderer, fs, cam, out, c, field, "STRIKER");
    DrawKickText(frame, "T " + Fixed((c + 1) * dt, 2) + " S  FRAME " + std::to_string(i + 1) + "/" +
                            std::to_string(o.frames), goalie);
    render::WritePng(FramePath(o.out, i), frame);
  }
  const nlohmann::json j = {{"out", o.out},
                            {"frames", o.frames},
                            {"kick_range_m", out.kick_range_m},
                            {"kick_offset_m", out.kick_offset_m},
                            {"terminal", sim::KickTerminalName(out.terminal)},
                            {"touched", out.touched},
                            {"fell", out.fell},
                            {"cycles", n},
                            {"contact_cycle", render::ContactCycle(out)},
                            {"time_to_contact_s", out.time_to_contact_s}};
  std::printf("%s\n", j.dump().c_str());
}

// -------------------------------------------------------------------------------------- policy

struct PolicyRenderOptions {
  std::string policy;
  std::string goalie;  // empty: the policy's
  int width = 640, height = 480;
  std::string out;
};

void RunPolicy(const PolicyRenderOptions& o) {
  RequirePngPath(o.out);
  std::string mode = o.goalie.empty() ? "" : sim::GoalieModeName(sim::ParseGoalieMode(o.goalie, "--goalie"));
  const protocols::Policy p = protocols::ReadPolicy(o.policy);
  if (mode.empty()) mode = p.goalie;

  const learning::FieldGrid& grid = p.grid;
  const learning::RewardSpec reward;
  // the largest reward: a goal at the post, |ballY| = half the goal width
  const double q_max = reward.lambda + reward.phi * sim::FieldSpec().goal_width_m / 2;
  std::vector<render::PolicyMapBlock> blocks;
  int learned = 0;
  for (int b = 0; b < grid.NumBlocks(); ++b) {
    const bool visited = p.table.StateVisits(b) > 0;
    const bool start = std::find(p.start_blocks.begin(), p.start_blocks.end(), b) != p.start_blocks.end();
    if (!visited && !start) continue;
    const learning::BlockBounds bb = grid.Bounds(b);
    render::PolicyMapBlock m;
    m.x_min = bb.lower.x(), m.x_max = bb.upper.x(), m.y_min = bb.lower.y(), m.y_max = bb.upper.y();
    m.learned = visited;
    if (visited) {
      m.angle_rad = learning::AngleOfAction(p.table.GreedyAction(b));
      m.value01 = std::clamp(p.table.MaxValue(b) / q_max, 0.0, 1.0);
      ++learned;
    }
    blocks.push_back(m);
  }
  std::string title = "PHASE 2 POLICY, GOALIE " + Upper(mode);
  if (mode != p.goalie) title += " (LEARNED VS " + p.goalie + ")";
  title += ": " + std::to_string(learned) + " LEARNED BLOCKS";
  const std::string label = "value (max Q / " + Fixed(q_max, 1) + ")";
  const render::Image image = render::RenderPolicyMap(blocks, sim::FieldSpec(), title, label, o.width, o.height);
  render::WritePng(o.out, image);
  const nlohmann::json j = {{"out", o.out}, {"goalie", mode}, {"learned_blocks", learned},
                            {"blocks", blocks.size()}};
  std::printf("%s\n", j.dump().c_str());
}

// --------------------------------------------------------------------------------------- field

struct FieldRenderOptions {
  std::string report;
  int width = 1280, height = 480;
  std::string out;
};

void RunField(const FieldRenderOptions& o) {
  RequirePngPath(o.out);
  const protocols::FieldReport r = protocols::ReadFieldReport(o.report);
  std::vector<render::FieldMapBlock> blocks;
  for (const protocols::FieldBlockResult& b : r.blocks) {
    const learning::BlockBounds bb = r.grid.Bounds(b.block);
    const protocols::FieldRates rates = protocols::RatesOf({b});
    blocks.push_back({bb.lower.x(), bb.upper.x(), bb.lower.y(), bb.upper.y(), rates.learned_goal_rate / 100,
                      rates.learned_mean_kicks, b.angle_rad, b.visited});
  }
  std::vector<render::FieldMapChain> chains;
  for (const protocols::Chain& c : r.drawn) chains.push_back({c.path, c.scored});
  const protocols::FieldRates all = protocols::RatesOf(r.blocks);
  const std::string title = "WHOLE FIELD, GOALIE " + Upper(r.goalie) + ", GRID " + learning::GridName(r.grid) +
                            ": LEARNED " + Fixed(all.learned_goal_rate, 1) + "% VS HAND-CODED " +
                            Fixed(all.handcoded_goal_rate, 1) + "% WITHIN " +
                            std::to_string(r.options.max_kicks) + " KICKS";
  render::WritePng(o.out, render::RenderFieldMap(blocks, chains, sim::FieldSpec(), title,
                                                 r.options.max_kicks, o.width, o.height));
  const nlohmann::json j = {{"out", o.out}, {"blocks", blocks.size()}, {"chains", chains.size()}};
  std::printf("%s\n", j.dump().c_str());
}

// -------------------------------------------------------------------------------------- phase1

struct Phase1RenderOptions {
  std::string trace;
  int width = 640, height = 480;
  std::string out;
};

void RunPhase1(const Phase1RenderOptions& o) {
  RequirePngPath(o.out);
  const std::vector<learning::AnnealTraceRow> rows = learning::ReadAnnealTraceCsv(o.trace);
  // phase 1 searches the annealer's default box; widen it if a trace reaches outside
  const learning::AnnealConfig cfg;
  render::Phase1Bounds b{cfg.lower.x(), cfg.upper.x(), cfg.lower.y(), cfg.upper.y()};
  const learning::AnnealTraceRow& last = rows.back();
  std::vector<render::Phase1Point> points;
  bool best_marked = false;
  int skipped = 0;
  for (const learning::AnnealTraceRow& r : rows) {
    if (!std::isfinite(r.candidate_fitness)) {  // a failed evaluation: nothing to shade
      ++skipped;
      continue;
    }
    const double radius = r.candidate.x(), offset = r.candidate.y();
    b.radius_min = std::min(b.radius_min, radius), b.radius_max = std::max(b.radius_max, radius);
    b.offset_min = std::min(b.offset_min, offset), b.offset_max = std::max(b.offset_max, offset);
    render::Phase1Point p{radius, offset, r.candidate_fitness, r.accepted, false};
    if (!best_marked && radius == last.best.x() && offset == last.best.y()) p.is_best = best_marked = true;
    points.push_back(p);
  }
  // short enough for 640 pixels at the charts' text scale
  const std::string title = "PHASE 1: BEST R " + Fixed(last.best.x(), 3) + " M  O " + Fixed(last.best.y(), 3) +
                            " M  FITNESS " + Fixed(last.best_fitness, 1);
  const render::Image image = render::RenderPhase1Map(points, b, o.width, o.height, title);
  render::WritePng(o.out, image);
  const nlohmann::json j = {{"out", o.out},
                            {"rows", rows.size()},
                            {"skipped_non_finite", skipped},
                            {"best_radius_m", last.best.x()},
                            {"best_offset_m", last.best.y()},
                            {"best_fitness", last.best_fitness}};
  std::printf("%s\n", j.dump().c_str());
}

void AddSize(CLI::App* cmd, int& width, int& height) {
  cmd->add_option("--width", width, "image width in pixels (default 640)")->check(CLI::Range(1, 4096));
  cmd->add_option("--height", height, "image height in pixels (default 480)")->check(CLI::Range(1, 4096));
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
  policy->add_option("--policy", p->policy, "policy table written by kicklab phase2")->required();
  policy->add_option("--goalie", p->goalie, "none | standing | diving for the title (default: the policy's)");
  AddSize(policy, p->width, p->height);
  policy->add_option("--out", p->out, "FILE.png")->required();
  policy->callback([p] { RunPolicy(*p); });

  auto fm = std::make_shared<FieldRenderOptions>();
  auto* field = cmd->add_subcommand("field", "map of a whole-field evaluation: goal rate, learned angle and kicks to score per block, and learned chains");
  field->add_option("--report", fm->report, "report table written by kicklab evaluate --field")->required();
  field->add_option("--width", fm->width, "image width in pixels (default 1280)")->check(CLI::Range(320, 4096));
  field->add_option("--height", fm->height, "image height in pixels (default 480)")->check(CLI::Range(160, 4096));
  field->add_option("--out", fm->out, "FILE.png")->required();
  field->callback([fm] { RunField(*fm); });

  auto t = std::make_shared<Phase1RenderOptions>();
  auto* phase1 = cmd->add_subcommand("phase1", "fitness map and annealing path of a phase-1 trace");
  phase1->add_option("--trace", t->trace, "phase1_trace.csv written by kicklab phase1")->required();
  AddSize(phase1, t->width, t->height);
  phase1->add_option("--out", t->out, "FILE.png")->required();
  phase1->callback([t] { RunPhase1(*t); });
}

}  // namespace tools
