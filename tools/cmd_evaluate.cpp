// kicklab evaluate --table3: the seed paper's Table III protocol in physics, beside the paper.
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/atomic_file.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/table3.h"
#include "learning/protocols/table_header.h"
#include "sim/physics_fingerprint.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/monitor_log_cli.h"

namespace tools {
namespace {

struct EvaluateFlags {
  std::string policy = "policy.json";
  bool table3 = false;
  std::string points;  // optional subset "X,Y;X,Y" of the Table III points
  std::string goalie;  // default: the goalie the policy was learned against
  std::string out = "report.json";
  bool exact = false;
  bool quiet = false;
  LogFlags log;                // --log-chains: a monitor log of a few learned chains
  int log_chains_per_point = 1;
  protocols::Table3Options run;
};

void Run(const EvaluateFlags& f) {
  if (!f.table3) throw core::InputError("evaluate: expected --table3 (the only protocol)");
  RequireWritableFolder("--out", f.out);
  const int log_stride = CheckLogFlags(f.log, "--log-chains", sim::PhysicsSpec{}.step_s);
  const protocols::Policy policy = protocols::ReadPolicy(f.policy);
  sim::KickContextOptions ctx_opts;
  ctx_opts.skill = policy.stand.skill;
  ctx_opts.wind_up_cache = !f.exact;
  ctx_opts.goalie = sim::ParseGoalieMode(f.goalie.empty() ? policy.goalie : f.goalie);
  sim::KickContext ctx(ctx_opts);
  std::unique_ptr<ChainLog> chain_log;
  if (!f.log.path.empty()) chain_log = std::make_unique<ChainLog>(ctx, f.log, log_stride);
  const std::string fingerprint = sim::PhysicsFingerprint(ctx);
  if (fingerprint != policy.header.physics_fingerprint)
    std::fprintf(stderr, "evaluate: note: %s was learned under physics fingerprint %s, this run is "
                 "%s (another goalie, cache setting or physics; `kicklab regress` shows the "
                 "drift)\n", f.policy.c_str(), policy.header.physics_fingerprint.c_str(),
                 fingerprint.c_str());
  protocols::KickMdp mdp(ctx, policy.stand);
  protocols::Table3Options o = f.run;
  o.points = protocols::SelectTable3Points(f.points, mdp.Grid());
  o.progress = !f.quiet;
  if (chain_log) {
    o.chains_to_show = f.log_chains_per_point;
    o.show_chain = [&](double x, double y, const protocols::AimFn& aim, int max_kicks,
                       const std::function<std::uint64_t(int)>& seed_of_kick) {
      chain_log->AddChain(policy.stand, x, y, aim, max_kicks, seed_of_kick);
    };
  }
  const protocols::Table3Report report = protocols::RunTable3(mdp, policy.table, o);

  const nlohmann::json config = protocols::Table3Config(
      protocols::ContextConfig(ctx_opts), f.policy, policy.header.physics_fingerprint, o);
  learning::WriteTable(f.out, protocols::MakeHeader(learning::TableKind::kReport, o.seed, config,
                                                    ctx, CommandLine()),
                       protocols::Table3Payload(report));
  const std::string md = protocols::Table3Markdown(report, CommandLine());
  if (chain_log) chain_log->Write();
  core::WriteFileAtomically(f.out.substr(0, f.out.rfind(".json")) + ".md", md);
  std::printf("%s", md.c_str());
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto f = std::make_shared<EvaluateFlags>();
  protocols::Table3Options& o = f->run;
  auto* cmd = app.add_subcommand("evaluate", "evaluate a policy as the seed paper's Table III");
  cmd->add_option("--policy", f->policy, "phase-2 policy (default policy.json)");
  cmd->add_flag("--table3", f->table3, "the Table III protocol (required)");
  cmd->add_option("--points", f->points, "a subset of the Table III points, X,Y[;X,Y...]");
  cmd->add_option("--goalie", f->goalie, "diving | standing | none (default: the policy's)");
  cmd->add_option("--set-kicks", o.set_kicks, "test kicks per parameter set (default 10)")->check(CLI::Range(1, 1000));
  cmd->add_option("--test-kicks", o.test_kicks, "kicks for the success rates (default 100)")->check(CLI::Range(1, 100000));
  cmd->add_option("--max-kicks", o.max_kicks, "kicks per chain (default 10)")->check(CLI::Range(1, 100));
  cmd->add_option("--angle-bound", o.angle_bound_kicks,
                  "also kick every candidate angle K times and report the best fixed angle's rate "
                  "(default 0: off)")->check(CLI::Range(0, 10000));
  cmd->add_option("--bound-stride", o.bound_stride,
                  "with --angle-bound, every S-th action (default 4: 2 degrees apart)")->check(CLI::Range(1, 90));
  cmd->add_option("--seed", o.seed, "seed (default 1)");
  cmd->add_option("--jobs", o.jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", f->out, "report table (default report.json; report.md beside it)");
  cmd->add_flag("--exact-wind-up", f->exact, "simulate every kick's wind-up instead of replaying the cached one");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  AddLogFlags(cmd, f->log, "--log-chains", "write the first learned chains of every point");
  cmd->add_option("--log-chains-per-point", f->log_chains_per_point,
                  "with --log-chains, chains per point (default 1)")->check(CLI::Range(1, 100000));
  cmd->callback([f] { Run(*f); });
}

}  // namespace tools
