#pragma once
// Regress: re-evaluate stored phase-1 and policy tables under the current physics with the seeds
// they were made with (phase 1's fresh-kick streams, phase 2's greedy check), and say how far each
// result moved.
#include <string>
#include <vector>

namespace protocols {

struct RegressOptions {
  int kicks = 0;          // 0: as many as the table was measured with
  double ball_drag = -1;  // >= 0: override the ball's linear drag, N per m/s (to test for drift)
  int jobs = 0;
};

struct RegressItem {
  std::string name;
  double stored = 0, now = 0;
  double floor = 0;  // the tolerance is relative to max(|stored|, floor)
};

struct RegressedTable {
  std::string path, kind;  // kind: "phase1" or "policy"
  std::string stored_fingerprint, current_fingerprint;
  std::vector<RegressItem> items;
};

// InputError for a table of another kind or one that cannot be re-evaluated (naming the file)
RegressedTable RegressTable(const std::string& path, const RegressOptions& options);

// |now - stored| <= tolerance * max(|stored|, floor)
bool WithinTolerance(const RegressItem& item, double tolerance);

}  // namespace protocols
