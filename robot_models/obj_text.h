#pragma once
// The Wavefront OBJ text of a PrimitiveMesh, fixed-precision (six decimals, no signed zeros), so
// the same mesh always gives the same bytes.
#include <string>
#include <vector>

#include "robot_models/primitive_meshes.h"

namespace robot_models {

// `comments` become the leading "# ..." lines; then v, vn and f (p//n, 1-based) lines
std::string ObjText(const std::vector<std::string>& comments, const PrimitiveMesh& mesh);

}  // namespace robot_models
