#pragma once
// Shared by the protocol tests: one kick context per goalie (building one loads the model and the
// skill), the golden tables, and a fresh temporary folder.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/kick_context.h"

namespace protocols::testing {

inline sim::KickContext& CachedContext(sim::GoalieMode goalie = sim::GoalieMode::kNone) {
  static sim::KickContext none{[] {
    sim::KickContextOptions o;
    o.wind_up_cache = true;
    return o;
  }()};
  static sim::KickContext standing{[] {
    sim::KickContextOptions o;
    o.wind_up_cache = true;
    o.goalie = sim::GoalieMode::kStanding;
    return o;
  }()};
  return goalie == sim::GoalieMode::kNone ? none : standing;
}

inline std::string Golden(const std::string& name) {
  return std::string(KICKLAB_TEST_DATA) + "/golden/" + name;
}

inline std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kicklab_protocols_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace protocols::testing
