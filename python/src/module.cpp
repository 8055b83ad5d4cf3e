// kicklab._core: the C++ libraries as a Python extension module (pybind11). Only translation lives
// here: Python values in, one library call, library results out as dicts, JSON text and NumPy
// arrays. The typed, documented API is python/kicklab/__init__.py; the stubs are _core.pyi.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <tuple>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "learning/field_grid.h"
#include "learning/kick_actions.h"
#include "learning/q_table.h"
#include "learning/reward.h"
#include "core/rng.h"
#include "core/seed_streams.h"
#include "learning/protocols/chains.h"
#include "learning/protocols/field_eval.h"
#include "learning/protocols/greedy_check.h"
#include "learning/protocols/kick_mdp.h"
#include "learning/protocols/phase1.h"
#include "learning/protocols/phase2.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/stand.h"
#include "learning/protocols/table3.h"
#include "learning/protocols/table_header.h"
#include "learning/table_file.h"
#include "render/renderer.h"
#include "robot_models/robot_model.h"
#include "core/data_path.h"
#include "core/error.h"
#include "sim/input_bounds.h"
#include "sim/kick_context.h"
#include "sim/kick_stats.h"
#include "sim/specs.h"
#include "render/kick_scenes.h"

namespace py = pybind11;

namespace {

// a (rows, cols) float64 array copied from `values` (row-major)
py::array_t<double> Matrix(const std::vector<double>& values, py::ssize_t rows, py::ssize_t cols) {
  py::array_t<double> a({rows, cols});
  if (!values.empty()) std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(double));
  return a;
}

py::array_t<double> Vector(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  if (!values.empty()) std::memcpy(a.mutable_data(), values.data(), values.size() * sizeof(double));
  return a;
}

py::array_t<double> Points(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> flat;
  flat.reserve(points.size() * 3);
  for (const auto& p : points) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  return Matrix(flat, static_cast<py::ssize_t>(points.size()), 3);
}

void CheckJobs(int jobs) {
  if (jobs < 0 || jobs > 1024)
    throw core::InputError("jobs: expected 0 (all cores) .. 1024, got " +
                                   std::to_string(jobs));
}

// the validated stand and ball of one kick, named as the Python keywords
sim::KickScenario CheckedScenario(double radius, double offset, double angle, double ball_x,
                                  double ball_y) {
  sim::CheckBallOnField("ball", ball_x, ball_y);
  sim::CheckRadius("radius", radius);
  sim::CheckOffset("offset", offset);
  sim::CheckKickAngle("angle", angle);
  sim::KickScenario s;
  s.ball = {ball_x, ball_y};
  s.radius_m = radius;
  s.offset_m = offset;
  s.kick_angle_rad = angle;
  return s;
}

sim::GoalieMode Goalie(const std::string& goalie) {
  if (goalie != "none" && goalie != "standing" && goalie != "diving")
    throw core::InputError("goalie: '" + goalie + "': expected none, standing or diving");
  return sim::ParseGoalieMode(goalie, "goalie");
}

sim::KickContextOptions ContextOptions(const std::string& skill, const std::string& goalie,
                                       bool cached_wind_up) {
  sim::KickContextOptions o;
  o.skill = skill;
  o.goalie = Goalie(goalie);
  o.wind_up_cache = cached_wind_up;
  return o;
}

// per-kick outcome arrays (the fields of sim::KickOutcome a user plots or tests)
py::dict OutcomeArrays(const std::vector<sim::KickOutcome>& outcomes) {
  const auto n = static_cast<py::ssize_t>(outcomes.size());
  std::vector<double> range, offset, contact, height, fitness, start, final_pos, launch;
  py::list terminal;
  py::array_t<bool> fell(n), touched(n), goalie_touched(n), goalie_dived(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const sim::KickOutcome& o = outcomes[i];
    range.push_back(o.kick_range_m);
    offset.push_back(o.kick_offset_m);
    contact.push_back(o.time_to_contact_s);
    height.push_back(o.max_ball_height_m);
    fitness.push_back(sim::KickFitness(o));
    start.insert(start.end(), {o.ball_start.x(), o.ball_start.y(), o.ball_start.z()});
    final_pos.insert(final_pos.end(), {o.ball_final.x(), o.ball_final.y(), o.ball_final.z()});
    launch.insert(launch.end(),
                  {o.launch_velocity_W.x(), o.launch_velocity_W.y(), o.launch_velocity_W.z()});
    terminal.append(sim::KickTerminalName(o.terminal));
    fell.mutable_at(i) = o.fell;
    touched.mutable_at(i) = o.touched;
    goalie_touched.mutable_at(i) = o.goalie_touched;
    goalie_dived.mutable_at(i) = o.goalie_dived;
  }
  py::dict d;
  d["terminal"] = terminal;
  d["kick_range_m"] = Vector(range);
  d["kick_offset_m"] = Vector(offset);
  d["time_to_contact_s"] = Vector(contact);
  d["max_ball_height_m"] = Vector(height);
  d["fitness"] = Vector(fitness);
  d["ball_start"] = Matrix(start, n, 3);
  d["ball_final"] = Matrix(final_pos, n, 3);
  d["launch_velocity"] = Matrix(launch, n, 3);
  d["fell"] = fell;
  d["touched"] = touched;
  d["goalie_touched"] = goalie_touched;
  d["goalie_dived"] = goalie_dived;
  return d;
}

// `kicklab kick`: the same scenarios and seeds (trial t draws Rng::ForStream(seed, t)), the same
// statistics JSON; plus the per-kick arrays and, with trajectories, each kick's ball path
py::tuple Kick(const std::string& skill, double radius, double offset, double angle, double ball_x,
               double ball_y, const std::string& goalie, int trials, std::uint64_t seed, int jobs,
               bool noise, bool cached_wind_up, bool trajectories) {
  const sim::KickScenario base = CheckedScenario(radius, offset, angle, ball_x, ball_y);
  if (trials < 1 || trials > 1000000)
    throw core::InputError("trials: expected 1 .. 1000000, got " + std::to_string(trials));
  CheckJobs(jobs);
  if (trajectories && cached_wind_up)
    throw core::InputError(
        "trajectories: a recorded kick is simulated exactly; expected cached_wind_up=False");
  std::vector<sim::KickScenario> scenarios;
  for (int t = 0; t < trials; ++t) {
    sim::KickScenario s = base;
    if (!noise) s.noise = {0, 0};
    s.seed = core::TrialSeed(seed, t);
    s.record = trajectories;
    scenarios.push_back(s);
  }
  std::vector<sim::KickOutcome> outcomes;
  {
    py::gil_scoped_release release;
    sim::KickContext ctx(ContextOptions(skill, goalie, cached_wind_up));
    if (trajectories) {
      for (const auto& s : scenarios) outcomes.push_back(ctx.Run(s));  // records stay in-process
    } else {
      outcomes = sim::RunKicks(ctx, scenarios, jobs);
    }
  }
  py::dict arrays = OutcomeArrays(outcomes);
  if (trajectories) {
    py::list paths;
    for (const auto& o : outcomes) paths.append(Points(o.ball_path));
    arrays["ball_path"] = paths;
  }
  return py::make_tuple(sim::KickStatsJson(sim::SummarizeKicks(outcomes)).dump(), arrays);
}

// one recorded kick (the first trial of `kick` with this seed, as `kicklab render kick`) drawn as
// the CLI's still: robots at contact, the ball's path, the overlays
py::array_t<std::uint8_t> RenderKick(const std::string& skill, double radius, double offset,
                                     double angle, double ball_x, double ball_y,
                                     const std::string& goalie, std::uint64_t seed, int width,
                                     int height, const std::string& camera, int cycle,
                                     bool seed_of_trial) {
  sim::KickScenario sc = CheckedScenario(radius, offset, angle, ball_x, ball_y);
  bool known = false;
  std::string names;
  for (const auto& n : render::CameraNames()) {
    known = known || n == camera;
    names += (names.empty() ? "" : ", ") + n;
  }
  if (!known) throw core::InputError("camera: '" + camera + "': expected one of " + names);
  if (width < 16 || width > 4096 || height < 16 || height > 4096)
    throw core::InputError("width, height: expected 16 .. 4096 pixels each, got " +
                                   std::to_string(width) + " x " + std::to_string(height));
  render::Image image;
  {
    py::gil_scoped_release release;
    sim::KickContext ctx(ContextOptions(skill, goalie, false));
    // seed_of_trial: `seed` is kick's --seed (trial 0 draws its seed from it); else the kick's own
    sc.seed = seed_of_trial ? core::TrialSeed(seed, 0) : seed;
    sc.record = true;
    const sim::KickOutcome out = ctx.Run(sc);
    const int cycles = static_cast<int>(out.ball_path.size());
    if (cycle < -1 || cycle >= cycles)
      throw core::InputError("cycle: expected -1 (the whole kick) or 0 .. " +
                                     std::to_string(cycles - 1) + ", got " + std::to_string(cycle));
    const sim::FieldSpec& field = ctx.GetWorld().Field();
    render::Scene scene = render::KickScene(out, ctx.GetWorld().Model(), field, cycle);
    render::AddKickOverlays(scene, out, angle, cycle);
    const render::Camera cam = render::KickCamera(camera, out, angle, field, width, height);
    image = render::Renderer().Render(scene, cam, width, height);
  }
  py::array_t<std::uint8_t> rgb({image.h, image.w, 3});
  std::uint8_t* dst = rgb.mutable_data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(image.w) * image.h; i < n; ++i)
    std::memcpy(dst + 3 * i, image.rgba.data() + 4 * i, 3);
  return rgb;
}

learning::TableKind KindOf(const std::string& name) {
  for (auto k : {learning::TableKind::kPhase1, learning::TableKind::kPolicy,
                 learning::TableKind::kReport, learning::TableKind::kCheckpoint})
    if (learning::KindName(k) == name) return k;
  throw core::InputError("kind: '" + name +
                                 "': expected phase1, policy, report or checkpoint");
}

py::dict HeaderDict(const learning::TableHeader& h) {
  py::dict d;
  d["kind"] = std::string(learning::KindName(h.kind));
  d["format_version"] = h.format_version;
  d["program_version"] = h.program_version;
  d["command_line"] = h.command_line;
  d["seed"] = h.seed;
  d["config"] = h.config.dump();
  d["physics_fingerprint"] = h.physics_fingerprint;
  return d;
}

// the (num_states, num_actions) a policy's or checkpoint's JSON names for its sidecar
std::pair<int, int> TableDims(const std::string& path, const nlohmann::json& payload) {
  const auto q = payload.find("q_table");
  if (q == payload.end() || !q->is_object() || !q->contains("num_states") ||
      !q->contains("num_actions") || !(*q)["num_states"].is_number_integer() ||
      !(*q)["num_actions"].is_number_integer())
    throw core::InputError(path + ": field payload.q_table: expected an object with "
                                   "integer num_states and num_actions");
  return {(*q)["num_states"].get<int>(), (*q)["num_actions"].get<int>()};
}

// a table file: its header, the payload as JSON text and, for a policy or a checkpoint with a
// table, the Q-table (values and visit counts as (states, actions) arrays)
py::dict ReadTableFile(const std::string& path, const std::optional<std::string>& kind_name) {
  const learning::TableKind kind = kind_name ? KindOf(*kind_name) : learning::PeekTableKind(path);
  learning::TableHeader header;
  nlohmann::json payload;
  std::optional<learning::QTable> table;
  if (kind == learning::TableKind::kPolicy) {
    // dimensions are read from the JSON itself: a policy for any grid
    const learning::Table t = learning::ReadTable(path, kind);
    const auto [states, actions] = TableDims(path, t.payload);
    learning::QTableFile f = learning::ReadQTableFile(path, states, actions);
    header = f.header;
    payload = f.payload;
    table = std::move(f.table);
  } else if (kind == learning::TableKind::kCheckpoint) {
    const learning::Table t = learning::ReadTable(path, kind);
    const auto [states, actions] =
        t.payload.contains("q_table") ? TableDims(path, t.payload) : std::pair<int, int>{1, 1};
    learning::Checkpoint c = learning::ReadCheckpoint(path, states, actions);
    header = c.header;
    payload = c.payload;
    table = std::move(c.table);
  } else {
    const learning::Table t = learning::ReadTable(path, kind);
    header = t.header;
    payload = t.payload;
  }
  py::dict d = HeaderDict(header);
  d["payload"] = payload.dump();
  if (table) {
    std::vector<double> visits(table->VisitCounts().begin(), table->VisitCounts().end());
    d["q_values"] = Matrix(table->Values(), table->NumStates(), table->NumActions());
    d["q_visits"] = Matrix(visits, table->NumStates(), table->NumActions());
  }
  return d;
}

void WriteTableFile(const std::string& path, const std::string& kind_name,
                    const std::string& payload_json, std::uint64_t seed,
                    const std::string& config_json, const std::string& command_line,
                    const std::string& physics_fingerprint,
                    const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>&
                        q_values) {
  learning::TableHeader h;
  h.kind = KindOf(kind_name);
  h.seed = seed;
  h.command_line = command_line;
  h.physics_fingerprint = physics_fingerprint;
  const auto parse = [](const std::string& field, const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw core::InputError(field + ": expected a JSON object (a dict)");
    return j;
  };
  h.config = parse("config", config_json);
  const nlohmann::json payload = parse("payload", payload_json);
  const bool tabled = h.kind == learning::TableKind::kPolicy || h.kind == learning::TableKind::kCheckpoint;
  if (q_values && !tabled)
    throw core::InputError("q_values: only a policy or a checkpoint holds a Q-table");
  if (h.kind == learning::TableKind::kPolicy && !q_values)
    throw core::InputError("q_values: a policy needs its Q-table, a (states, actions) array");
  if (!q_values) {
    if (h.kind == learning::TableKind::kCheckpoint)
      learning::WriteCheckpoint(path, h, payload, nullptr);
    else
      learning::WriteTable(path, h, payload);
    return;
  }
  if (q_values->ndim() != 2)
    throw core::InputError("q_values: expected a (states, actions) array");
  const auto states = static_cast<int>(q_values->shape(0));
  const auto actions = static_cast<int>(q_values->shape(1));
  std::vector<double> values(q_values->data(), q_values->data() + q_values->size());
  const learning::QTable table = learning::QTable::FromData(
      states, actions, std::move(values),
      std::vector<std::uint32_t>(static_cast<std::size_t>(states) * actions, 0));
  if (h.kind == learning::TableKind::kPolicy)
    learning::WriteQTableFile(path, h, payload, table);
  else
    learning::WriteCheckpoint(path, h, payload, &table);
}

// ---- the paper's experiments (learning/protocols) ----------------------------------------------

const char* const kPythonCommand = "kicklab (Python)";

protocols::Stand StandOf(const std::string& skill, double radius, double offset) {
  sim::CheckRadius("radius", radius);
  sim::CheckOffset("offset", offset);
  protocols::Stand s;
  s.radius_m = radius;
  s.offset_m = offset;
  s.skill = skill;
  return s;
}

py::dict StatsDict(const sim::KickStats& stats) {
  return py::module_::import("json").attr("loads")(sim::KickStatsJson(stats).dump());
}

py::dict Phase1(const std::string& skill, int iterations, int kicks, int final_kicks,
                std::uint64_t seed, int jobs, const std::string& out) {
  CheckJobs(jobs);
  protocols::Phase1Options o;
  o.iterations = iterations;
  o.kicks = kicks;
  o.final_kicks = final_kicks;
  o.seed = seed;
  o.jobs = jobs;
  protocols::Phase1Result r;
  {
    py::gil_scoped_release release;
    sim::KickContextOptions co;
    co.skill = skill;
    sim::KickContext ctx(co);
    r = protocols::RunPhase1(ctx, o);
    if (!out.empty()) protocols::WritePhase1(out, o, r, ctx, kPythonCommand);
  }
  std::vector<double> trace;
  for (const auto& row : r.search.trace)
    trace.insert(trace.end(), {static_cast<double>(row.iteration), row.temperature,
                               row.candidate.x(), row.candidate.y(), row.candidate_fitness,
                               row.accepted ? 1.0 : 0.0, row.current.x(), row.current.y(),
                               row.current_fitness, row.best.x(), row.best.y(), row.best_fitness});
  py::dict d;
  d["radius"] = r.search.best.x();
  d["offset"] = r.search.best.y();
  d["best_fitness"] = r.search.best_fitness;
  d["evaluations"] = r.search.evaluations;
  d["trace"] = Matrix(trace, static_cast<py::ssize_t>(r.search.trace.size()), 12);
  d["at_optimum"] = StatsDict(r.at_optimum);
  d["wall_s"] = r.wall_s;
  return d;
}

// phase 2 from a stand against a goalie; `out`: also the policy table (and its checkpoint)
py::dict Phase2(const std::string& skill, double radius, double offset, const std::string& goalie,
                const std::string& blocks, std::int64_t episodes, double epsilon, double gamma,
                double alpha, bool alpha_by_visits, double initial_q, double start_mouth_q,
                const std::string& aim, bool gap_action, double phi, int max_kicks, int batch_size,
                std::uint64_t seed, int jobs, bool cached_wind_up, int eval_kicks, int confirm,
                int confirm_top, double confirm_within, const std::string& grid,
                const std::string& start_order, const std::string& out) {
  CheckJobs(jobs);
  if (episodes < 1) throw core::InputError("episodes: expected >= 1, got " + std::to_string(episodes));
  protocols::Phase2Options o;
  o.blocks = blocks;
  o.episodes = episodes;
  o.learner.epsilon = epsilon;
  o.learner.gamma = gamma;
  o.learner.alpha = alpha;
  o.learner.alpha_by_visits = alpha_by_visits;
  o.learner.initial_q = initial_q;
  o.learner.start_mouth_q = start_mouth_q;
  o.learner.aim = learning::ParseAimFrame("aim", aim);
  o.learner.gap_action = gap_action;
  o.learner.reward.phi = phi;
  o.learner.max_kicks_per_episode = max_kicks;
  o.learner.batch_size = batch_size;
  o.learner.start_order = learning::ParseStartOrder("start_order", start_order);
  o.seed = seed;
  o.jobs = jobs;
  o.eval_kicks = eval_kicks;
  o.confirm = {confirm, confirm_top, confirm_within};
  o.command_line = kPythonCommand;
  const learning::FieldGrid field_grid = learning::ParseGrid("grid", grid);
  py::gil_scoped_release release;
  sim::KickContext ctx(ContextOptions(skill, goalie, cached_wind_up));
  protocols::KickMdp mdp(ctx, StandOf(skill, radius, offset), field_grid);
  protocols::Phase2Result r = protocols::RunPhase2(mdp, o);
  if (!out.empty()) protocols::WritePhase2Policy(out, r, mdp, seed, kPythonCommand);
  py::gil_scoped_acquire acquire;
  const learning::QLearner& l = r.learner;
  const learning::QTable& t = l.Table();
  std::vector<double> visits(t.VisitCounts().begin(), t.VisitCounts().end());
  py::dict d;
  d["q_values"] = Matrix(t.Values(), t.NumStates(), t.NumActions());
  d["q_visits"] = Matrix(visits, t.NumStates(), t.NumActions());
  d["start_blocks"] = r.start_blocks;
  d["episodes"] = l.EpisodesCompleted();
  d["kicks"] = l.Kicks();
  d["goals"] = l.Goals();
  d["fails"] = l.Fails();
  d["capped"] = l.Capped();
  d["greedy_checks"] = protocols::GreedyChecksJson(r.evaluated).dump();
  py::dict confirmed;
  confirmed["blocks"] = r.confirmed.blocks;
  confirmed["chains"] = r.confirmed.chains;
  confirmed["kicks"] = r.confirmed.kicks;
  confirmed["changed"] = r.confirmed.changed;
  confirmed["unsettled"] = r.confirmed.unsettled;
  d["confirmed"] = confirmed;
  d["config"] = r.config.dump();
  return d;
}

// A protocol's report and the report table's config additions
struct ReportParts {
  nlohmann::json payload;
  std::string markdown;
  nlohmann::json config;
};

// A report on the policy table at `policy_path`, in its stand, skill and goalie (unless goalie is
// given): protocol(mdp, policy, actions, context config) runs it; the report table is written to
// `out` when given. Returns {"payload": its JSON text, "markdown"}.
template <typename Protocol>
py::dict PolicyReport(const std::string& policy_path, const std::string& goalie,
                      bool cached_wind_up, int jobs, std::uint64_t seed, const std::string& out,
                      const Protocol& protocol) {
  CheckJobs(jobs);
  py::gil_scoped_release release;
  const protocols::Policy policy = protocols::ReadPolicy(policy_path);
  const sim::KickContextOptions co =
      ContextOptions(policy.stand.skill, goalie.empty() ? policy.goalie : goalie, cached_wind_up);
  sim::KickContext ctx(co);
  protocols::KickMdp mdp(ctx, policy.stand, policy.grid);
  const ReportParts r = protocol(mdp, policy, protocols::ActionsFor(policy.aim, policy.gap_action, ctx),
                                 protocols::ContextConfig(co));
  if (!out.empty())
    learning::WriteTable(out, protocols::MakeHeader(learning::TableKind::kReport, seed, r.config, ctx,
                                                    kPythonCommand),
                         r.payload);
  py::gil_scoped_acquire acquire;
  py::dict d;
  d["payload"] = r.payload.dump();
  d["markdown"] = r.markdown;
  return d;
}

// Table III, as `evaluate --table3`
py::dict Evaluate(const std::string& policy_path, const std::string& goalie,
                  const std::string& points, int set_kicks, int test_kicks, int max_kicks,
                  int angle_bound_kicks, std::uint64_t seed, int jobs, bool cached_wind_up,
                  const std::string& out) {
  return PolicyReport(policy_path, goalie, cached_wind_up, jobs, seed, out,
                      [&](protocols::KickMdp& mdp, const protocols::Policy& policy,
                          const learning::KickActions& actions, const nlohmann::json& context) {
    protocols::Table3Options o;
    o.points = protocols::SelectTable3Points(points, mdp.Grid(), "points");
    o.set_kicks = set_kicks;
    o.test_kicks = test_kicks;
    o.max_kicks = max_kicks;
    o.angle_bound_kicks = angle_bound_kicks;
    o.seed = seed;
    o.jobs = jobs;
    const protocols::Table3Report report = protocols::RunTable3(mdp, policy.table, actions, o);
    return ReportParts{protocols::Table3Payload(report), protocols::Table3Markdown(report, kPythonCommand),
                       protocols::Table3Config(context, policy_path, policy.header.physics_fingerprint, o)};
  });
}

// The whole field, as `evaluate --field`; region: x0, x1, y0, y1 (m)
py::dict EvaluateField(const std::string& policy_path, const std::string& goalie,
                       const std::array<double, 4>& region, int starts_per_block, int max_kicks,
                       double shot_range_m, int chains_to_draw, std::uint64_t seed, int jobs,
                       bool cached_wind_up, const std::string& out) {
  return PolicyReport(policy_path, goalie, cached_wind_up, jobs, seed, out,
                      [&](protocols::KickMdp& mdp, const protocols::Policy& policy,
                          const learning::KickActions& actions, const nlohmann::json& context) {
    protocols::FieldEvalOptions o;
    o.region = region;
    o.starts_per_block = starts_per_block;
    o.max_kicks = max_kicks;
    o.shot_range_m = shot_range_m;
    o.chains_to_draw = chains_to_draw;
    o.seed = seed;
    o.jobs = jobs;
    const protocols::FieldReport report = protocols::RunFieldEval(mdp, policy.table, actions, o);
    return ReportParts{protocols::FieldEvalPayload(report), protocols::FieldEvalMarkdown(report, kPythonCommand),
                       protocols::FieldEvalConfig(context, policy_path, policy.header.physics_fingerprint, report)};
  });
}

// The phase-2 MDP (protocols::KickMdp) over its own KickContext: a kick from (ball_x, ball_y) at
// `angle` → the transition (goal, fail, or on from the next block), the reward (Eq. 4) and the
// kick's range and offset.
class KickMdp {
 public:
  KickMdp(const std::string& skill, double radius, double offset, const std::string& goalie,
          bool cached_wind_up) {
    const sim::KickContextOptions opts = ContextOptions(skill, goalie, cached_wind_up);
    const protocols::Stand stand = StandOf(skill, radius, offset);
    py::gil_scoped_release release;
    ctx_ = std::make_unique<sim::KickContext>(opts);
    mdp_ = std::make_unique<protocols::KickMdp>(*ctx_, stand);
  }

  // kicks: (ball_x, ball_y, angle, seed) each; results in order, identical for any jobs
  py::list Step(const std::vector<std::tuple<double, double, double, std::uint64_t>>& kicks, int jobs) {
    CheckJobs(jobs);
    std::vector<protocols::MdpKick> mdp_kicks;
    for (const auto& [x, y, angle, seed] : kicks) {
      sim::CheckBallOnField("ball", x, y);
      if (!std::isfinite(angle) || angle < -std::numbers::pi / 2 || angle > std::numbers::pi / 2)
        throw core::InputError("action: expected an angle in [-pi/2, pi/2], got " +
                               std::to_string(angle));
      mdp_kicks.push_back({x, y, angle, seed});
    }
    std::vector<protocols::MdpStep> steps;
    {
      py::gil_scoped_release release;
      steps = mdp_->Step(mdp_kicks, jobs);
    }
    const learning::FieldGrid& grid = mdp_->Grid();
    py::list out;
    for (const protocols::MdpStep& s : steps) {
      const bool goal = s.transition.terminal == learning::KickTerminal::kGoal;
      py::dict d;
      // a ball at rest off the grid ends the chain as a failure, as the Q-learner takes it
      d["outcome"] = goal ? "goal" : s.terminal ? "fail" : "continue";
      d["reward"] = s.reward;
      d["block"] = s.block;
      d["next_block"] = goal ? grid.GoalState() : s.terminal ? grid.FailState() : s.next_block;
      d["ball_final"] = py::make_tuple(s.outcome.ball_final.x(), s.outcome.ball_final.y());
      d["kick_range_m"] = s.outcome.kick_range_m;
      d["kick_offset_m"] = s.outcome.kick_offset_m;
      d["terminal"] = sim::KickTerminalName(s.outcome.terminal);
      out.append(d);
    }
    return out;
  }

  // where the goalie stands for a ball at (x, y) (its positioning point), None without a goalie
  py::object GoaliePosition(double x, double y) const {
    if (ctx_->Setup().goalie_mode == sim::GoalieMode::kNone) return py::none();
    const Eigen::Vector2d p = sim::Goalie::PositionFor(
        {x, y}, ctx_->GetWorld().Field().HalfLength(), ctx_->Setup().goalie_spec.distance_from_line_m,
        nullptr);
    return py::make_tuple(p.x(), p.y());
  }

 private:
  std::unique_ptr<sim::KickContext> ctx_;
  std::unique_ptr<protocols::KickMdp> mdp_;
};

// a robot model (URDF) as plain data: its bodies and hinge joints
py::dict LoadRobot(const std::string& path) {
  robot_models::RobotModel m;
  {
    py::gil_scoped_release release;
    m = robot_models::LoadRobotModel(path.empty() ? robot_models::DefaultRobotPath() : path);
  }
  py::list bodies, joints;
  for (const auto& b : m.bodies) {
    py::dict d;
    d["name"] = b.name;
    d["mass_kg"] = b.mass_kg;
    d["collisions"] = b.collisions.size();
    d["parent_joint"] = b.parent_joint;
    bodies.append(d);
  }
  for (const auto& j : m.joints) {
    py::dict d;
    d["name"] = j.name;
    d["parent_body"] = j.parent_body;
    d["child_body"] = j.child_body;
    d["axis"] = py::make_tuple(j.axis_M.x(), j.axis_M.y(), j.axis_M.z());
    d["lower_rad"] = j.lower_rad;
    d["upper_rad"] = j.upper_rad;
    d["max_speed_rad_s"] = j.max_speed_rad_s;
    d["max_torque_nm"] = j.max_torque_nm;
    joints.append(d);
  }
  py::dict d;
  d["name"] = m.name;
  d["source_path"] = m.source_path;
  d["total_mass_kg"] = m.TotalMassKg();
  d["bodies"] = bodies;
  d["joints"] = joints;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "kicklab's C++ libraries (use the kicklab package, not this module)";
  py::register_exception<core::InputError>(m, "InputError", PyExc_ValueError);

  m.attr("NUM_ACTIONS") = learning::kNumActions;
  m.attr("ACTION_STEP") = learning::kActionStep;
  m.def("program_version", &learning::ProgramVersion);
  m.def("angle_of_action", [](int a) {
    if (a < 0 || a >= learning::kNumActions)
      throw core::InputError("action: expected 0 .. " +
                                     std::to_string(learning::kNumActions - 1) + ", got " +
                                     std::to_string(a));
    return learning::AngleOfAction(a);
  });
  // the kick direction of action `a` for a ball at (x, y) with the actions measured in `aim`
  m.def("kick_angle", [](const std::string& aim, int a, double x, double y) {
    const learning::AimFrame frame = learning::ParseAimFrame("aim", aim);
    if (a < 0 || a >= learning::kNumActions)
      throw core::InputError("action: expected 0 .. " + std::to_string(learning::kNumActions - 1) +
                             ", got " + std::to_string(a));
    return learning::KickAngle(frame, a, x, y);
  }, py::arg("aim"), py::arg("action"), py::arg("x"), py::arg("y"));
  // the gap kick's direction (action NUM_ACTIONS of a gap table) for a ball at (x, y) against `goalie`
  m.def("gap_kick_angle", [](const std::string& goalie, double x, double y) {
    const sim::GoalieMode mode = sim::ParseGoalieMode(goalie, "goalie");
    return protocols::ActionsFor(learning::AimFrame::kField, true, mode).Angle(learning::kGapAction, x, y);
  }, py::arg("goalie"), py::arg("x"), py::arg("y"));
  m.def("kick", &Kick, py::arg("skill"), py::arg("radius"), py::arg("offset"), py::arg("angle"),
        py::arg("ball_x"), py::arg("ball_y"), py::arg("goalie"), py::arg("trials"), py::arg("seed"),
        py::arg("jobs"), py::arg("noise"), py::arg("cached_wind_up"), py::arg("trajectories"));
  m.def("render_kick", &RenderKick, py::arg("skill"), py::arg("radius"), py::arg("offset"),
        py::arg("angle"), py::arg("ball_x"), py::arg("ball_y"), py::arg("goalie"), py::arg("seed"),
        py::arg("width"), py::arg("height"), py::arg("camera"), py::arg("cycle"),
        py::arg("seed_of_trial"));
  py::class_<KickMdp>(m, "KickMdp")
      .def(py::init<const std::string&, double, double, const std::string&, bool>(),
           py::arg("skill"), py::arg("radius"), py::arg("offset"), py::arg("goalie"),
           py::arg("cached_wind_up"))
      .def("step", &KickMdp::Step, py::arg("kicks"), py::arg("jobs"))
      .def("goalie_position", &KickMdp::GoaliePosition, py::arg("x"), py::arg("y"));
  m.attr("NUM_BLOCKS") = learning::FieldGrid().NumBlocks();
  m.def("block_of", [](double x, double y, int columns, int rows) {
    return learning::FieldGrid(columns, rows).BlockOf(x, y);
  }, py::arg("x"), py::arg("y"), py::arg("columns") = 60, py::arg("rows") = 30);
  m.def("block_bounds", [](int block) {
    const learning::FieldGrid grid;
    if (!grid.IsBlock(block))
      throw core::InputError("block: expected 0 .. " + std::to_string(grid.NumBlocks() - 1) +
                                     ", got " + std::to_string(block));
    const auto b = grid.Bounds(block);
    return py::make_tuple(b.lower.x(), b.lower.y(), b.upper.x(), b.upper.y());
  });
  m.def("phase1", &Phase1, py::arg("skill"), py::arg("iterations"), py::arg("kicks"),
        py::arg("final_kicks"), py::arg("seed"), py::arg("jobs"), py::arg("out"));
  m.def("phase2", &Phase2, py::arg("skill"), py::arg("radius"), py::arg("offset"),
        py::arg("goalie"), py::arg("blocks"), py::arg("episodes"), py::arg("epsilon"),
        py::arg("gamma"), py::arg("alpha"), py::arg("alpha_by_visits"), py::arg("initial_q"),
        py::arg("start_mouth_q"), py::arg("aim"), py::arg("gap_action"), py::arg("phi"), py::arg("max_kicks"),
        py::arg("batch_size"),
        py::arg("seed"), py::arg("jobs"), py::arg("cached_wind_up"), py::arg("eval_kicks"),
        py::arg("confirm"), py::arg("confirm_top"), py::arg("confirm_within"), py::arg("grid"),
        py::arg("start_order"), py::arg("out"));
  m.def("evaluate", &Evaluate, py::arg("policy"), py::arg("goalie"), py::arg("points"),
        py::arg("set_kicks"), py::arg("test_kicks"), py::arg("max_kicks"),
        py::arg("angle_bound_kicks"), py::arg("seed"), py::arg("jobs"), py::arg("cached_wind_up"),
        py::arg("out"));
  m.def("evaluate_field", &EvaluateField, py::arg("policy"), py::arg("goalie"), py::arg("region"),
        py::arg("starts_per_block"), py::arg("max_kicks"), py::arg("shot_range"),
        py::arg("chains_to_draw"), py::arg("seed"), py::arg("jobs"), py::arg("cached_wind_up"),
        py::arg("out"));
  m.def("data_path", &core::DataPath, py::arg("relative"));
  m.def("load_robot", &LoadRobot, py::arg("path"));
  // QTable::GreedyAction over one state's Q values (ties: the action nearest angle 0, then lower),
  // the angles' or the angles' and the gap kick's
  m.def("greedy_action", [](const std::vector<double>& q) {
    if (q.size() != static_cast<std::size_t>(learning::NumActions(false)) &&
        q.size() != static_cast<std::size_t>(learning::NumActions(true)))
      throw core::InputError("q_values: expected " + std::to_string(learning::NumActions(false)) +
                             " or " + std::to_string(learning::NumActions(true)) +
                             " values of one state, got " + std::to_string(q.size()));
    return learning::QTable::FromData(1, static_cast<int>(q.size()), q,
                                      std::vector<std::uint32_t>(q.size(), 0))
        .GreedyAction(0);
  }, py::arg("q"));
  m.def("read_table", &ReadTableFile, py::arg("path"), py::arg("kind") = py::none());
  m.def("write_table", &WriteTableFile, py::arg("path"), py::arg("kind"), py::arg("payload"),
        py::arg("seed"), py::arg("config"), py::arg("command_line"),
        py::arg("physics_fingerprint"), py::arg("q_values") = py::none());
}
