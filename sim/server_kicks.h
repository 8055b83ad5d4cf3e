#pragma once
// The real server's kick-by-kick measurements (tests/data/reference/: simspark_ut_kicks100.csv and
// simspark_best_R188_O081_runs.csv, rcssserver3d 0.7.3) read into one form, and the paired
// figures that compare kicklab's replay of the same placements with them (issue 12's targets).
#include <string>
#include <vector>

#include "core/stats.h"
#include "sim/kick_episode.h"
#include "sim/kick_placements.h"

namespace sim {

struct ServerKick {
  Placement placement;
  double kick_range_m = 0, kick_offset_m = 0;
  double max_ball_z_m = 0;  // highest ball-centre z
  double launch_speed_m_s = 0;
  bool has_elevation = false;  // the `best` file gives the launch speed only
  double launch_elevation_deg = 0;
  double contact_s = 0;
};

// the format of simspark_ut_kicks100.csv (run,dx,dy,dyaw,kickRange,...)
std::vector<ServerKick> ReadServerUtKicks(const std::string& path);
// the format of simspark_best_R188_O081_runs.csv (run,dx_m,dy_m,dyaw_deg,kick_range_m,...)
std::vector<ServerKick> ReadServerBestKicks(const std::string& path);

// kicks at one stand, in the order the file gives them
struct ServerStandKicks {
  double radius_m = 0, offset_m = 0;
  std::vector<ServerKick> kicks;  // placement, kick_range_m and kick_offset_m only
};
// the format of oracle_ut_other_stands.csv (radius_m,offset_m,dx_m,dy_m,dyaw_deg,kick_range_m,
// kick_offset_m): one group per stand, in the order the stands first appear
std::vector<ServerStandKicks> ReadServerStandKicks(const std::string& path);

// one set of kicks (the server's or kicklab's) in the measurements' terms
struct KickFigures {
  core::Summary range_m, max_ball_z_m, launch_speed_m_s, launch_elevation_deg, contact_s;
  int weak = 0;                 // kicks below weak_below_m
  core::Summary weak_range_m, weak_elevation_deg, weak_speed_m_s;
};
constexpr double kWeakBelowM = 4.5;
KickFigures FiguresOf(const std::vector<ServerKick>& kicks);

// kicklab's outcome in the same form (the placement is the one replayed)
ServerKick AsServerKick(const KickOutcome& outcome, const Placement& placement,
                        double ball_radius_m);

struct PairedFigures {
  core::Summary range_difference_m;  // kicklab - server, kick by kick
  double range_correlation = 0;          // Pearson r of the ranges
  int weak_both = 0, weak_only_server = 0, weak_only_kicklab = 0;
};
// the two lists are the same placements in the same order
PairedFigures Paired(const std::vector<ServerKick>& server, const std::vector<ServerKick>& kicklab);

}  // namespace sim
