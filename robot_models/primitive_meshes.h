#pragma once
// The generator of the primitive meshes: the URDF's visual meshes (robot_models/meshes/*.obj,
// written by tools/make_meshes). A PrimitiveMesh keeps positions and normals apart, as an OBJ file
// does, so a box corner is one position shared by three faces with three normals.
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace robot_models {

struct PrimitiveMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  // corners as (position, normal) index pairs, 0-based, counter-clockwise seen from outside
  std::vector<std::array<std::pair<int, int>, 3>> triangles;
};

// 1 m cube centred on the origin, one normal per face (8 positions, 6 normals, 12 triangles)
PrimitiveMesh UnitBox();

// radius 1 about the origin, `stacks` bands from pole to pole and `slices` around z, one vertex at
// each pole, smooth normals: 2 + (stacks - 1) * slices vertices, 2 * (stacks - 1) * slices
// triangles
PrimitiveMesh UnitSphere(int stacks, int slices);

// along z: a cylinder of `length` between two hemispheres of `radius`, each cap `cap_rings` bands
PrimitiveMesh Capsule(double radius, double length, int cap_rings, int slices);

}  // namespace robot_models
