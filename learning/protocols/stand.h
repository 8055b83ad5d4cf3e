#pragma once
// The phase-1 result every later experiment kicks from: the stand (Radius, Offset) and its skill,
// and the scenario of one kick from it.
#include <cstdint>
#include <string>

#include "sim/kick_episode.h"

namespace protocols {

struct Stand {
  double radius_m = 0.202;  // the paper's stand (Table II)
  double offset_m = 0.053;
  std::string skill = "ut";
  std::string fingerprint;  // the physics it was found under
};
// a phase-1 table (kick_stand.json); InputError naming the file and field
Stand ReadStand(const std::string& kick_stand_json);

sim::KickScenario ScenarioFor(const Stand& stand, double ball_x, double ball_y, double angle,
                              std::uint64_t seed);

}  // namespace protocols
