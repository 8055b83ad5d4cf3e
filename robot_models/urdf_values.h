#pragma once
// Checks every number kicklab's URDF loader relies on, in the tinyxml2 tree, before urdfdom sees
// the text. urdfdom 3.0.1 (Debian 12) drops an element whose number does not parse (a NaN box
// size, a NaN origin) and still returns a model, and it passes attribute text to its logger as a
// printf format string; so here every attribute and text node must be free of '%', and every
// numeric attribute the loader uses must hold the right count of finite numbers within a physical
// range. Throws InputError "path:line: <element> attribute 'name': 'value': expected ...".
#include <string>

namespace tinyxml2 {
class XMLElement;
}

namespace robot_models {

// at most this many links (a Nao has 25; ODE's dense solver makes a far bigger robot unusable)
inline constexpr int kMaxUrdfLinks = 1000;

void CheckUrdfValues(const std::string& path, const tinyxml2::XMLElement& robot);

}  // namespace robot_models
