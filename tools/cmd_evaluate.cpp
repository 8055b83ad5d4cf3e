// kicklab evaluate --table3 | --field: the seed paper's Table III protocol in physics, beside the
// paper, or the whole-field chains against the hand-coded chain.
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/atomic_file.h"
#include "core/number_list.h"
#include "learning/protocols/chains.h"
#include "learning/protocols/field_eval.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/table3.h"
#include "learning/protocols/table_header.h"
#include "monitor/kick_logs.h"
#include "sim/physics_fingerprint.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/log_flags.h"

namespace tools {
namespace {

struct EvaluateFlags {
  std::string policy = "policy.json";
  bool table3 = false;
  bool field = false;
  std::string region;  // X0,X1,Y0,Y1; empty: the whole field
  std::string points;  // optional subset "X,Y;X,Y" of the Table III points
  std::string goalie;  // default: the goalie the policy was learned against
  std::string out = "report.json";
  bool exact = false;
  bool quiet = false;
  LogFlags log;                // --log-chains: a monitor log of a few learned chains
  int log_chains_per_point = 1;
  protocols::Table3Options run;
  protocols::FieldEvalOptions field_run;
  std::vector<CLI::Option*> field_only, table3_only;  // options of one protocol
};

// the report table at --out, then its Markdown beside it (report.md), printed too
void WriteReport(const EvaluateFlags& f, const sim::KickContext& ctx, std::uint64_t seed,
                 const nlohmann::json& config, const nlohmann::json& payload, const std::string& md) {
  learning::WriteTable(f.out, protocols::MakeHeader(learning::TableKind::kReport, seed, config, ctx,
                                                    CommandLine()),
                       payload);
  core::WriteFileAtomically(f.out.substr(0, f.out.rfind(".json")) + ".md", md);
  std::printf("%s", md.c_str());
}

void RunField(const EvaluateFlags& f, sim::KickContext& ctx, const sim::KickContextOptions& ctx_opts,
              const protocols::Policy& policy) {
  protocols::KickMdp mdp(ctx, policy.stand, policy.grid);
  protocols::FieldEvalOptions o = f.field_run;
  if (!f.region.empty()) {
    const auto r = core::ParseNumberList("--region", f.region, 4);
    o.region = {r[0], r[1], r[2], r[3]};
  }
  o.seed = f.run.seed;
  o.jobs = f.run.jobs;
  o.max_kicks = f.run.max_kicks;
  o.progress = !f.quiet;
  const protocols::FieldReport report = protocols::RunFieldEval(
      mdp, policy.table, protocols::ActionsFor(policy.aim, policy.gap_action, ctx), o);
  const nlohmann::json config = protocols::FieldEvalConfig(
      protocols::ContextConfig(ctx_opts), f.policy, policy.header.physics_fingerprint, report);
  WriteReport(f, ctx, o.seed, config, protocols::FieldEvalPayload(report),
              protocols::FieldEvalMarkdown(report, CommandLine()));
}

void Run(const EvaluateFlags& f) {
  if (f.table3 == f.field) throw core::InputError("evaluate: expected one of --table3 and --field");
  for (const CLI::Option* opt : f.field ? f.table3_only : f.field_only)
    if (opt->count() > 0)
      throw core::InputError(opt->get_name() + ": an option of " + (f.field ? "--table3" : "--field") +
                             ", not of " + (f.field ? "--field" : "--table3"));
  RequireWritableFolder("--out", f.out);
  const int log_stride = CheckLogFlags(f.log, "--log-chains", sim::PhysicsSpec{}.step_s);
  const protocols::Policy policy = protocols::ReadPolicy(f.policy);
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = policy.stand.skill;
  ctx_opts.wind_up_cache = !f.exact;
  ctx_opts.goalie = sim::ParseGoalieMode(f.goalie.empty() ? policy.goalie : f.goalie, "--goalie");
  sim::KickContext ctx(ctx_opts);
  std::unique_ptr<monitor::KickLog> chain_log;
  if (f.field) return RunField(f, ctx, ctx_opts, policy);
  if (!f.log.path.empty()) chain_log = std::make_unique<monitor::KickLog>(ctx, log_stride);
  const std::string fingerprint = sim::PhysicsFingerprint(ctx);
  if (fingerprint != policy.header.physics_fingerprint)
    std::fprintf(stderr, "evaluate: note: %s was learned under physics fingerprint %s, this run is "
                 "%s (another goalie, cache setting or physics; `kicklab regress` shows the "
                 "drift)\n", f.policy.c_str(), policy.header.physics_fingerprint.c_str(),
                 fingerprint.c_str());
  protocols::KickMdp mdp(ctx, policy.stand, policy.grid);
  protocols::Table3Options o = f.run;
  o.points = protocols::SelectTable3Points(f.points, mdp.Grid(), "--points");
  o.progress = !f.quiet;
  if (chain_log) {
    o.chains_to_show = f.log_chains_per_point;
    o.show_chain = [&](double x, double y, const protocols::AimFn& aim, int max_kicks,
                       const std::function<std::uint64_t(int)>& seed_of_kick) {
      protocols::ReplayChain(policy.stand, x, y, aim, max_kicks, seed_of_kick,
                             [&](const sim::KickScenario& s) { return chain_log->Run(s); });
    };
  }
  const protocols::Table3Report report = protocols::RunTable3(
      mdp, policy.table, protocols::ActionsFor(policy.aim, policy.gap_action, ctx), o);

  const nlohmann::json config = protocols::Table3Config(
      protocols::ContextConfig(ctx_opts), f.policy, policy.header.physics_fingerprint, o);
  if (chain_log) chain_log->Write(f.log.path);
  WriteReport(f, ctx, o.seed, config, protocols::Table3Payload(report),
              protocols::Table3Markdown(report, CommandLine()));
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto f = std::make_shared<EvaluateFlags>();
  protocols::Table3Options& o = f->run;
  auto* cmd = app.add_subcommand("evaluate", "evaluate a policy as the seed paper's Table III or over the whole field");
  cmd->add_option("--policy", f->policy, "phase-2 policy (default policy.json)");
  cmd->add_flag("--table3", f->table3, "the Table III protocol at the 14 points");
  cmd->add_flag("--field", f->field, "the whole-field protocol: learned and hand-coded chains from random starts in every block of --region");
  f->field_only.push_back(cmd->add_option("--region", f->region, "with --field, X0,X1,Y0,Y1: the blocks whose centre lies in [X0, X1] x [Y0, Y1] m (default: the whole field)"));
  f->field_only.push_back(cmd->add_option("--starts-per-block", f->field_run.starts_per_block, "with --field, random starts per block (default 4)")->check(CLI::Range(1, 10000)));
  f->field_only.push_back(cmd->add_option("--shot-range", f->field_run.shot_range_m, "with --field, the hand-coded chain shoots from within this distance of the goal centre, m (default 5)"));
  f->field_only.push_back(cmd->add_option("--chains-to-draw", f->field_run.chains_to_draw, "with --field, learned chains kept as paths for render field (default 6)")->check(CLI::Range(0, 100)));
  f->table3_only.push_back(cmd->add_option("--points", f->points, "a subset of the Table III points, X,Y[;X,Y...]"));
  cmd->add_option("--goalie", f->goalie, "diving | standing | none (default: the policy's)");
  f->table3_only.push_back(cmd->add_option("--set-kicks", o.set_kicks, "test kicks per parameter set (default 10)")->check(CLI::Range(1, 1000)));
  f->table3_only.push_back(cmd->add_option("--test-kicks", o.test_kicks, "kicks for the success rates (default 100)")->check(CLI::Range(1, 100000)));
  cmd->add_option("--max-kicks", o.max_kicks, "kicks per chain (default 10)")->check(CLI::Range(1, 100));
  f->table3_only.push_back(cmd->add_option("--angle-bound", o.angle_bound_kicks,
                  "also kick every candidate angle K times and report the best fixed angle's rate "
                  "(default 0: off)")->check(CLI::Range(0, 10000)));
  f->table3_only.push_back(cmd->add_option("--bound-stride", o.bound_stride,
                  "with --angle-bound, every S-th action (default 4: 2 degrees apart)")->check(CLI::Range(1, 90)));
  cmd->add_option("--seed", o.seed, "seed (default 1)");
  cmd->add_option("--jobs", o.jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", f->out, "report table (default report.json; report.md beside it)");
  cmd->add_flag("--exact-wind-up", f->exact, "simulate every kick's wind-up instead of replaying the cached one");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  AddLogFlags(cmd, f->log, "--log-chains", "write the first learned chains of every point");
  f->table3_only.push_back(cmd->get_option("--log-chains"));
  f->table3_only.push_back(cmd->add_option("--log-chains-per-point", f->log_chains_per_point,
                  "with --log-chains, chains per point (default 1)")->check(CLI::Range(1, 100000)));
  cmd->callback([f] { Run(*f); });
}

}  // namespace tools
