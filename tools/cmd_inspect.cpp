// kicklab inspect [--urdf FILE] [--json]: what the robot model holds, as loaded and validated.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "robot_models/robot_model.h"
#include "tools/commands.h"

namespace tools {
namespace {

const char* ShapeName(const robot_models::Body& body) {
  if (body.collisions.empty()) return "none";
  switch (body.collisions.front().kind) {
    case robot_models::ShapeKind::kBox: return "box";
    case robot_models::ShapeKind::kSphere: return "sphere";
    case robot_models::ShapeKind::kCapsule: return "capsule";
    case robot_models::ShapeKind::kCylinder: return "cylinder";
  }
  return "?";
}

nlohmann::json Describe(const robot_models::RobotModel& m) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : m.joints) {
    joints.push_back({{"name", j.name},
                      {"parent", m.bodies[j.parent_body].name},
                      {"child", m.bodies[j.child_body].name},
                      {"axis", {j.axis_M.x(), j.axis_M.y(), j.axis_M.z()}},
                      {"lower_deg", j.lower_rad * 180.0 / M_PI},
                      {"upper_deg", j.upper_rad * 180.0 / M_PI},
                      {"max_speed_rad_s", j.max_speed_rad_s},
                      {"max_torque_nm", j.max_torque_nm}});
  }
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& b : m.bodies)
    bodies.push_back({{"name", b.name}, {"mass_kg", b.mass_kg}, {"shape", ShapeName(b)}});
  return {{"robot", m.name},          {"mass_kg", m.TotalMassKg()},
          {"bodies", m.bodies.size()}, {"hinges", m.joints.size()},
          {"joints", joints},          {"bodies_list", bodies}};
}

}  // namespace

void AddInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "load and validate a robot model, print what it holds");
  auto urdf = std::make_shared<std::string>(robot_models::DefaultRobotPath());
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--urdf", *urdf, "URDF file (default: robot_models/nao_type4.urdf)");
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([urdf, json] {
    const robot_models::RobotModel model = robot_models::LoadRobotModel(*urdf);
    const nlohmann::json d = Describe(model);
    if (*json) {
      std::printf("%s\n", d.dump().c_str());
      return;
    }
    std::printf("robot %s: %zu bodies, %zu hinges, %.4f kg\n", model.name.c_str(),
                model.bodies.size(), model.joints.size(), model.TotalMassKg());
    for (const auto& j : d["joints"])
      std::printf("  %-5s %-10s <- %-10s limits [%7.2f, %7.2f] deg\n",
                  j["name"].get<std::string>().c_str(), j["child"].get<std::string>().c_str(),
                  j["parent"].get<std::string>().c_str(), j["lower_deg"].get<double>(),
                  j["upper_deg"].get<double>());
  });
}

}  // namespace tools
