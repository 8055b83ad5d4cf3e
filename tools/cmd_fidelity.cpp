// kicklab fidelity: issue 12's figures, kicklab beside the real server (rcssserver3d 0.7.3
// measurements in --reference), made by sim/fidelity.h and printed here as a table per section.
#include <cstdio>
#include <string>

#include "sim/fidelity.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct FidelityOptions {
  std::string reference = "tests/data/reference";
  int jobs = 0;
};

// one section a header, then "figure | server | kicklab | target | met" per row
class TablePrinter : public sim::FidelityReport {
 public:
  void Section(const std::string& title) override {
    std::printf("%s\n  %-40s %10s %10s   %-22s %s\n", title.c_str(), "figure", "server", "kicklab",
                "target", "met");
  }
  void Row(const sim::FidelityRow& r) override {
    std::printf("  %-40s %10.3f %10.3f   %-22s %s\n", r.figure.c_str(), r.server, r.kicklab,
                r.target.c_str(), r.met ? "yes" : "NO");
  }
  void WeakKicks(const sim::PairedFigures& p) override {
    std::printf("  weak on both %d, only on the server %d, only in kicklab %d\n", p.weak_both,
                p.weak_only_server, p.weak_only_kicklab);
  }
  void Departures(const sim::TraceComparison& c) override {
    std::printf("    first cycle over 2 mm / 1 deg (t_rel s):");
    for (const sim::BodyDifference& d : c.bodies) {
      std::printf(" %s ", d.body.c_str());
      if (d.position_crossed) std::printf("%.2f", d.first_position_t_s); else std::printf("-");
      std::printf("/");
      if (d.angle_crossed) std::printf("%.2f", d.first_angle_t_s); else std::printf("-");
    }
    std::printf("\n");
  }
};

}  // namespace

void AddFidelityCommand(CLI::App& app) {
  auto o = std::make_shared<FidelityOptions>();
  auto* cmd = app.add_subcommand(
      "fidelity", "replay the real server's kick placements, traces and dive; print every "
                  "figure of issue 12 beside the server's");
  cmd->add_option("--reference", o->reference,
                  "folder of the server measurements (default tests/data/reference)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->callback([o] {
    TablePrinter printer;
    sim::RunFidelity(o->reference, o->jobs, printer);
  });
}

}  // namespace tools
