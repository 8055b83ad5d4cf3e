#pragma once
// The generator of the primitive meshes: the URDF's visual meshes (robot_models/meshes/*.obj,
// written by tools/make_meshes) and the unit sphere the renderer draws the ball with. A
// PrimitiveMesh keeps positions and normals apart, as an OBJ file does, so a box corner is one
// position shared by three faces with three normals; ToTriangleMesh makes the
// one-normal-per-vertex form the renderer draws and the mesh loader returns.
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "robot_models/robot_model.h"

namespace robot_models {

struct PrimitiveMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  // corners as (position, normal) index pairs, 0-based, counter-clockwise seen from outside
  std::vector<std::array<std::pair<int, int>, 3>> triangles;
};

// 1 m cube centred on the origin, one normal per face (8 positions, 6 normals, 12 triangles)
PrimitiveMesh UnitBox();

// How each quad between two rings is cut in two. With a and b its corners at one slice on the upper
// and the lower ring, and c and d the next slice's on the lower and the upper ring, kAC gives
// (a, b, c), (a, c, d) and kBD gives (a, b, d), (d, b, c). The cut decides how the smooth normals
// are interpolated, so it shows in the pixels: the OBJ files use kAC, the renderer's ball kBD.
enum class QuadSplit { kAC, kBD };

// radius 1 about the origin, `stacks` bands from pole to pole and `slices` around z, one vertex at
// each pole, smooth normals: 2 + (stacks - 1) * slices vertices, 2 * (stacks - 1) * slices
// triangles
PrimitiveMesh UnitSphere(int stacks, int slices, QuadSplit split);

// along z: a cylinder of `length` between two hemispheres of `radius`, each cap `cap_rings` bands;
// cut kAC, as the neck's OBJ file
PrimitiveMesh Capsule(double radius, double length, int cap_rings, int slices);

// one vertex per distinct (position, normal) pair, in order of first use
TriangleMesh ToTriangleMesh(const PrimitiveMesh& mesh);

}  // namespace robot_models
