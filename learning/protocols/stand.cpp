#include "learning/protocols/stand.h"

#include "learning/table_file.h"
#include "sim/input_bounds.h"

namespace protocols {

Stand ReadStand(const std::string& path) {
  const learning::Table t = learning::ReadTable(path, learning::TableKind::kPhase1);
  learning::StrictObject payload(t.payload, path, "payload");
  learning::StrictObject config(t.header.config, path, "created_by.config");
  Stand s;
  s.radius_m = payload.Number("radius_m");
  s.offset_m = payload.Number("offset_m");
  s.skill = config.String("skill");
  s.fingerprint = t.header.physics_fingerprint;
  sim::CheckRadius(path + ": field payload.radius_m", s.radius_m);
  sim::CheckOffset(path + ": field payload.offset_m", s.offset_m);
  return s;
}

sim::KickScenario ScenarioFor(const Stand& stand, double ball_x, double ball_y, double angle,
                              std::uint64_t seed) {
  sim::KickScenario s;
  s.ball = {ball_x, ball_y};
  s.radius_m = stand.radius_m;
  s.offset_m = stand.offset_m;
  s.kick_angle_rad = angle;
  s.seed = seed;
  return s;
}

}  // namespace protocols
