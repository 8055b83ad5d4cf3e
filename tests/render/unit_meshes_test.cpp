// The renderer's unit meshes against robot_models' primitive generator, which also writes the
// URDF's OBJ files: the ball is the generator's sphere, and the box, which keeps its own triangle
// order, covers the same faces with the same normals as the OBJ box.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "render/scene.h"
#include "robot_models/primitive_meshes.h"

namespace render {
namespace {

using robot_models::QuadSplit;
using robot_models::TriangleMesh;

TEST(UnitMeshesTest, BallIsTheGeneratorsSphere) {
  const TriangleMesh expected =
      robot_models::ToTriangleMesh(robot_models::UnitSphere(16, 24, QuadSplit::kBD));
  const TriangleMesh& ball = *UnitSphereMesh();
  EXPECT_EQ(ball.positions, expected.positions);
  EXPECT_EQ(ball.normals, expected.normals);
  EXPECT_EQ(ball.indices, expected.indices);
  // unit radius after the cast to float, as the OBJ sphere
  for (const Eigen::Vector3f& p : ball.positions) EXPECT_NEAR(p.norm(), 1.0f, 1e-6f);
}

using Key = std::tuple<float, float, float>;
Key KeyOf(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

// for each face normal, the corners of the triangles with that normal
std::map<Key, std::set<Key>> Faces(const TriangleMesh& m) {
  std::map<Key, std::set<Key>> faces;
  for (unsigned i : m.indices) faces[KeyOf(m.normals[i])].insert(KeyOf(m.positions[i]));
  return faces;
}

TEST(UnitMeshesTest, BoxHasTheObjBoxsFacesAndWinding) {
  const TriangleMesh& box = *UnitBoxMesh();
  const TriangleMesh obj = robot_models::ToTriangleMesh(robot_models::UnitBox());
  EXPECT_EQ(box.positions.size(), obj.positions.size());
  EXPECT_EQ(box.indices.size(), obj.indices.size());
  const auto faces = Faces(box);
  EXPECT_EQ(faces, Faces(obj));
  EXPECT_EQ(faces.size(), 6u);
  for (const auto& [normal, corners] : faces) EXPECT_EQ(corners.size(), 4u);
  // both wound counter-clockwise seen from outside
  for (const TriangleMesh* m : {&box, &obj})
    for (size_t t = 0; t < m->indices.size(); t += 3) {
      const Eigen::Vector3f &a = m->positions[m->indices[t]], &b = m->positions[m->indices[t + 1]],
                            &c = m->positions[m->indices[t + 2]];
      EXPECT_GT((b - a).cross(c - a).dot(m->normals[m->indices[t]]), 0);
    }
}

}  // namespace
}  // namespace render
