// libFuzzer target: the .skl parser against the repository's Nao, and the mirror of what parses.
// Bad input must be an InputError, nothing else.
#include <cstdint>
#include <string>

#include "core/error.h"
#include "robot_models/robot_model.h"
#include "sim/skill.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const robot_models::RobotModel model = robot_models::LoadRobotModel(robot_models::DefaultRobotPath());
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sim::Skill skill = sim::ParseSkill(text, "fuzz.skl", model);
    sim::SkillPlayer player(sim::Mirror(skill));
    player.At(player.TotalCycles());
  } catch (const core::InputError&) {
  }
  return 0;
}
