#pragma once
// Reads a triangle mesh file (OBJ, STL, glTF, ... anything assimp reads) into a TriangleMesh.
#include <memory>
#include <string>

#include "robot_models/robot_model.h"

namespace robot_models {

// Loads every mesh of the file, triangulated, with normals generated where the file has none and
// node transforms applied, merged into one TriangleMesh. Throws InputError starting with `context`
// (e.g. "nao.urdf:12: link 'torso' visual") and naming the mesh path when the file is missing,
// assimp cannot read it, or it holds no triangles.
std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::string& mesh_path,
                                                     const std::string& context);

}  // namespace robot_models
