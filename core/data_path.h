#pragma once
// Run-time lookup of kicklab's data (the robot's URDF and meshes, the skills), so a built, an
// installed and an embedded kicklab (a Python module) all find it. A data dir mirrors the source
// tree: robot_models/nao_type4.urdf, robot_models/meshes/..., robot_models/skills/*.skl.
#include <string>
#include <vector>

namespace core {

// the dirs searched, in order: $KICKLAB_DATA_DIR (when set and not empty); the install prefix's
// share/kicklab; share/kicklab beside the folder holding the running executable or the shared
// module this code is linked into (<dir>/../share/kicklab), and <dir>/kicklab_data; the source tree
std::vector<std::string> DataDirs();

// the first dir of DataDirs() holding `relative` (e.g. "robot_models/nao_type4.urdf"), joined with
// it; when none holds it: $KICKLAB_DATA_DIR's path if that is set, else the source tree's, so the
// error of whoever opens it names the place one would look
std::string DataPath(const std::string& relative);

}  // namespace core
