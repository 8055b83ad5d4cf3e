// kicklab regress TABLE...: re-evaluate stored tables under the current physics with their fixed
// seeds, and report how far each result moved. Exit 0: all within tolerance; 1: drift; 2: bad input.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "learning/protocols/regress.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct RegressFlags {
  std::vector<std::string> tables;
  double tolerance = 0.05;  // relative, with a floor per quantity (README "regress")
  bool json = false;
  protocols::RegressOptions run;
};

void Run(const RegressFlags& f) {
  // CLI::Range lets NaN through (every comparison with it is false)
  if (!(f.tolerance >= 0 && f.tolerance <= 100))
    throw core::InputError("--tolerance: " + std::to_string(f.tolerance) +
                           ": expected a relative tolerance in [0, 100]");
  if (std::isnan(f.run.ball_drag))
    throw core::InputError("--ball-drag: nan: expected a drag in [0, 10] N per m/s");
  nlohmann::json report = nlohmann::json::array();
  bool all_within = true;
  for (const auto& path : f.tables) {
    const protocols::RegressedTable t = protocols::RegressTable(path, f.run);
    const bool changed = t.current_fingerprint != t.stored_fingerprint;
    nlohmann::json entries = nlohmann::json::array();
    if (!f.json)
      std::printf("%s (%s): physics fingerprint %s (%s → %s)\n", path.c_str(), t.kind.c_str(),
                  changed ? "CHANGED" : "unchanged", t.stored_fingerprint.c_str(),
                  t.current_fingerprint.c_str());
    for (const auto& it : t.items) {
      const double delta = it.now - it.stored;
      const bool within = protocols::WithinTolerance(it, f.tolerance);
      all_within = all_within && within;
      entries.push_back({{"name", it.name}, {"stored", it.stored}, {"now", it.now}, {"delta", delta},
                         {"within_tolerance", within}});
      if (!f.json)
        std::printf("  %-32s stored %10.4f  now %10.4f  delta %+10.4f  %s\n", it.name.c_str(),
                    it.stored, it.now, delta, within ? "ok" : "DRIFT");
    }
    report.push_back({{"table", path}, {"kind", t.kind}, {"fingerprint_changed", changed},
                      {"stored_fingerprint", t.stored_fingerprint},
                      {"current_fingerprint", t.current_fingerprint}, {"items", entries}});
  }
  if (f.json)
    std::printf("%s\n", nlohmann::json{{"tables", report}, {"within_tolerance", all_within},
                                        {"tolerance", f.tolerance}}.dump().c_str());
  else
    std::printf("%s\n", all_within ? "regress: every result within tolerance"
                                   : "regress: results moved beyond tolerance");
  ExitStatus() = all_within ? 0 : 1;
}

}  // namespace

void AddRegressCommand(CLI::App& app) {
  auto f = std::make_shared<RegressFlags>();
  auto* cmd = app.add_subcommand("regress", "re-evaluate stored tables under the current physics");
  cmd->add_option("tables", f->tables, "phase-1 or policy tables")->required();
  cmd->add_option("--kicks", f->run.kicks, "kicks per item (default: as stored)")->check(CLI::Range(0, 1000000));
  cmd->add_option("--tolerance", f->tolerance, "relative tolerance (default 0.05)")->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--ball-drag", f->run.ball_drag, "override the ball's linear drag, N per m/s (drift test)")->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--jobs", f->run.jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", f->json, "print one JSON object");
  cmd->callback([f] { Run(*f); });
}

}  // namespace tools
