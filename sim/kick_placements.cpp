#include "sim/kick_placements.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/csv_reader.h"

namespace sim {

std::vector<Placement> ParsePlacements(const std::string& text, const std::string& name) {
  const CsvTable t(text, name, {"dx_m", "dy_m", "dyaw_deg"});
  std::vector<Placement> out;
  for (int r = 0; r < t.Rows(); ++r) {
    Placement p{t.Number(r, 0), t.Number(r, 1), t.Number(r, 2)};
    for (int c = 0; c < 2; ++c) {
      const double v = c == 0 ? p.dx_m : p.dy_m;
      if (std::abs(v) > 0.5)
        throw core::InputError(t.Where(r, c) + " " + t.Text(r, c) +
                                       ": expected within -0.5..0.5 m");
    }
    if (std::abs(p.dyaw_deg) > 180)
      throw core::InputError(t.Where(r, 2) + " " + t.Text(r, 2) +
                                     ": expected within -180..180 deg");
    out.push_back(p);
  }
  if (out.empty())
    throw core::InputError(name + ": no placement rows: expected at least one row of "
                                          "dx_m,dy_m,dyaw_deg");
  return out;
}

std::vector<Placement> ReadPlacements(const std::string& path) {
  return ParsePlacements(core::ReadFile(path), path);
}

KickScenario WithPlacement(const KickScenario& base, const Placement& p) {
  KickScenario s = base;
  s.noise = {0, 0};
  s.placement_error_m = {p.dx_m, p.dy_m};
  s.heading_error_rad = p.dyaw_deg * 3.14159265358979323846 / 180.0;
  return s;
}

}  // namespace sim
