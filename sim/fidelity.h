#pragma once
// Issue 12's figures, kicklab beside the real server (rcssserver3d 0.7.3, the measurements in a
// reference folder such as tests/data/reference/), as `kicklab fidelity` reports them: the `ut`
// kick replayed at the server's 100 placements, `best` at its 20, the nominal, weak and strong kick
// traces, `ut` and `best` at other stands and the dive, each figure with its target and whether
// kicklab meets it.
#include <string>
#include <vector>

#include "sim/dive_trial.h"
#include "sim/server_kicks.h"
#include "sim/trace_compare.h"

namespace sim {

struct FidelityRow {
  std::string figure;
  double server = 0, kicklab = 0;
  std::string target;  // "-": no target
  bool met = false;
};

// receives the report as it is made, section by section, so what was measured before a bad
// reference file is still shown
class FidelityReport {
 public:
  virtual ~FidelityReport() = default;
  virtual void Section(const std::string& title) = 0;
  virtual void Row(const FidelityRow& row) = 0;
  // how many kicks were weak (below kWeakBelowM) on both, on the server only, in kicklab only
  virtual void WeakKicks(const PairedFigures& paired) = 0;
  // the first cycle each body departs from the server's trace
  virtual void Departures(const TraceComparison& comparison) = 0;
};

// the server's kicks replayed in kicklab at their placements: `skill` from (radius_m, offset_m)
std::vector<ServerKick> ReplayServerKicks(const std::string& skill, double radius_m, double offset_m,
                                          const std::vector<ServerKick>& server, int jobs);

// the figures of the `ut` kicks and of the `best` kicks (the same placements in both lists)
std::vector<FidelityRow> UtKickRows(const std::vector<ServerKick>& server,
                                    const std::vector<ServerKick>& kicklab);
std::vector<FidelityRow> BestKickRows(const std::vector<ServerKick>& server,
                                      const std::vector<ServerKick>& kicklab);
// the mean range at a stand the other measurements do not have (issue 12: within 10 %)
FidelityRow OtherStandRow(const ServerStandKicks& server, const std::vector<ServerKick>& kicklab);
// a kick trace's figures (a = the server, b = kicklab); without targets each row's target is "-"
// (met is still computed against the nominal placement's tolerances)
std::vector<FidelityRow> KickTraceRows(const TraceComparison& comparison, bool targets);
// the dive's torso-down time and its reaches at 0.2, 0.4, 0.6 and 0.8 s against the server's trace
std::vector<FidelityRow> DiveRows(const DiveTrialResult& dive, const DiveTrialOptions& options);
// the options of the dive DiveRows expects: the left dive, its trace from the server's window
DiveTrialOptions FidelityDiveOptions();

// the whole report from the files in `reference_dir`; InputError when a file cannot be read
void RunFidelity(const std::string& reference_dir, int jobs, FidelityReport& report);

}  // namespace sim
