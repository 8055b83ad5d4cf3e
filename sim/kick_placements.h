#pragma once
// Exact kick placements, as the real-server measurements give them: one kick per row of a CSV
// with the header dx_m,dy_m,dyaw_deg, the perturbation of the torso's placement in the server's
// convention (world x and y added to the nominal torso position, degrees added to the heading).
#include <string>
#include <vector>

#include "sim/kick_episode.h"

namespace sim {

struct Placement {
  double dx_m = 0, dy_m = 0, dyaw_deg = 0;
};

// InputError naming the file, the line, the field and what was expected; at least one row, each
// |dx|, |dy| <= 0.5 m and |dyaw| <= 180 deg
std::vector<Placement> ParsePlacements(const std::string& text, const std::string& name);
std::vector<Placement> ReadPlacements(const std::string& path);

// `base` with the random placement error off and exactly this error in its place
KickScenario WithPlacement(const KickScenario& base, const Placement& p);

}  // namespace sim
