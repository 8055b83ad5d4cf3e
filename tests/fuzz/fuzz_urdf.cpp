// libFuzzer target: the URDF loader (tinyxml2 outline and value checks, urdfdom, the model
// builder) and the mesh loader. Input: URDF text, optionally followed by "\n#MESH\n" and the bytes
// of meshes/fuzz.obj, which the URDF may name. Bad input must be an InputError, nothing else.
#include <cstdint>

#include "core/error.h"
#include "robot_models/robot_model.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const auto [urdf, mesh] = kicklab_fuzz::Split(in, "\n#MESH\n");
  std::filesystem::create_directories(kicklab_fuzz::ScratchDir() / "meshes");
  kicklab_fuzz::WriteScratch("meshes/fuzz.obj", mesh);
  const std::string path = kicklab_fuzz::WriteScratch("robot.urdf", urdf);
  try {
    robot_models::LoadRobotModel(path);
  } catch (const core::InputError&) {
  }
  return 0;
}
