// The primitive mesh generator: counts, sizes, outward winding and normals, and the committed OBJ
// files as its text, byte for byte.
#include "robot_models/primitive_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

#include "core/error.h"
#include "robot_models/obj_text.h"

namespace robot_models {
namespace {

// every triangle counter-clockwise seen from outside and every corner normal pointing outward;
// outward is away from the nearest point of the z segment of half-length `cap_half_length` (the
// origin for the box and the sphere, the axis along the capsule's cylinder)
void ExpectOutward(const PrimitiveMesh& m, double cap_half_length = 0) {
  auto outward = [cap_half_length](const Eigen::Vector3d& p) {
    const double z = std::clamp(p.z(), -cap_half_length, cap_half_length);
    return Eigen::Vector3d(p - Eigen::Vector3d(0, 0, z));
  };
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.positions[t[0].first], &b = m.positions[t[1].first],
                          &c = m.positions[t[2].first];
    const Eigen::Vector3d face = (b - a).cross(c - a), mid = (a + b + c) / 3;
    EXPECT_GT(face.norm(), 0) << "degenerate triangle";
    EXPECT_GT(face.dot(outward(mid)), 0) << "triangle wound inward";
    for (const auto& [p, n] : t) {
      EXPECT_NEAR(m.normals[n].norm(), 1, 1e-12);
      EXPECT_GT(m.normals[n].dot(outward(m.positions[p])), 0) << "normal points inward";
    }
  }
}

TEST(PrimitiveMeshesTest, UnitBoxIsAUnitCubeWithFaceNormals) {
  const PrimitiveMesh box = UnitBox();
  EXPECT_EQ(box.positions.size(), 8u);
  EXPECT_EQ(box.normals.size(), 6u);
  EXPECT_EQ(box.triangles.size(), 12u);
  for (const Eigen::Vector3d& p : box.positions)
    EXPECT_EQ(p.cwiseAbs(), Eigen::Vector3d::Constant(0.5));
  ExpectOutward(box);
  // a face's corners lie on the face its normal names
  for (const auto& t : box.triangles)
    for (const auto& [p, n] : t) EXPECT_DOUBLE_EQ(box.positions[p].dot(box.normals[n]), 0.5);
}

TEST(PrimitiveMeshesTest, UnitSphereHasRadiusOneAndSmoothNormals) {
  for (QuadSplit split : {QuadSplit::kAC, QuadSplit::kBD}) {
    for (auto [stacks, slices] : {std::pair{12, 16}, std::pair{16, 24}, std::pair{2, 3}}) {
      const PrimitiveMesh s = UnitSphere(stacks, slices, split);
      EXPECT_EQ(s.positions.size(), size_t(2 + (stacks - 1) * slices));
      EXPECT_EQ(s.normals.size(), s.positions.size());
      EXPECT_EQ(s.triangles.size(), size_t(2 * (stacks - 1) * slices));
      for (size_t i = 0; i < s.positions.size(); ++i) {
        EXPECT_NEAR(s.positions[i].norm(), 1, 1e-12);
        EXPECT_NEAR((s.normals[i] - s.positions[i]).norm(), 0, 1e-12);
      }
      ExpectOutward(s);
    }
  }
}

TEST(PrimitiveMeshesTest, QuadSplitChangesOnlyTheTriangles) {
  const PrimitiveMesh ac = UnitSphere(16, 24, QuadSplit::kAC);
  const PrimitiveMesh bd = UnitSphere(16, 24, QuadSplit::kBD);
  EXPECT_EQ(ac.positions, bd.positions);
  EXPECT_EQ(ac.normals, bd.normals);
  ASSERT_EQ(ac.triangles.size(), bd.triangles.size());
  EXPECT_NE(ac.triangles, bd.triangles);
}

TEST(PrimitiveMeshesTest, CapsuleHasItsRadiusAroundItsSegment) {
  const double r = 0.015, length = 0.08;
  const PrimitiveMesh c = Capsule(r, length, 4, 16);
  EXPECT_EQ(c.positions.size(), 130u);
  EXPECT_EQ(c.triangles.size(), 256u);
  for (const Eigen::Vector3d& p : c.positions) {
    const double z = std::clamp(p.z(), -length / 2, length / 2);
    EXPECT_NEAR((p - Eigen::Vector3d(0, 0, z)).norm(), r, 1e-12);
  }
  ExpectOutward(c, length / 2);
}

TEST(PrimitiveMeshesTest, RefusesTooFewRingsOrSlices) {
  EXPECT_THROW(UnitSphere(1, 16, QuadSplit::kAC), core::InputError);
  EXPECT_THROW(UnitSphere(12, 2, QuadSplit::kAC), core::InputError);
  EXPECT_THROW(Capsule(0, 0.08, 4, 16), core::InputError);
  EXPECT_THROW(Capsule(0.015, 0.08, 0, 16), core::InputError);
}

TEST(PrimitiveMeshesTest, ToTriangleMeshGivesOneVertexPerPositionNormalPair) {
  const TriangleMesh box = ToTriangleMesh(UnitBox());
  EXPECT_EQ(box.positions.size(), 24u);  // each corner once per face it is on
  EXPECT_EQ(box.normals.size(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  const PrimitiveMesh s = UnitSphere(16, 24, QuadSplit::kBD);
  const TriangleMesh sphere = ToTriangleMesh(s);
  EXPECT_EQ(sphere.positions.size(), s.positions.size());
  ASSERT_EQ(sphere.indices.size(), 3 * s.triangles.size());
  for (size_t t = 0; t < s.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto [p, n] = s.triangles[t][k];
      const unsigned v = sphere.indices[3 * t + k];
      EXPECT_EQ(sphere.positions[v], s.positions[p].cast<float>());
      EXPECT_EQ(sphere.normals[v], s.normals[n].cast<float>());
    }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// tools/make_meshes writes these; a change to the generator or the text that would change the
// committed files fails here first
TEST(PrimitiveMeshesTest, CommittedObjFilesAreTheGeneratorsText) {
  const std::string dir = KICKLAB_SOURCE_DIR "/robot_models/meshes/";
  const std::string tail = "generated by tools/make_meshes.cpp; do not edit";
  EXPECT_EQ(ObjText({"unit box: 1 m cube centred on the origin", tail}, UnitBox()),
            ReadFile(dir + "unit_box.obj"));
  EXPECT_EQ(ObjText({"unit sphere: radius 1 m, 12 stacks x 16 slices", tail},
                    UnitSphere(12, 16, QuadSplit::kAC)),
            ReadFile(dir + "unit_sphere.obj"));
  const std::string neck =
      "Nao neck capsule: radius 0.015 m, length 0.08 m along z (caps excluded)";
  EXPECT_EQ(ObjText({neck, tail}, Capsule(0.015, 0.08, 4, 16)),
            ReadFile(dir + "neck_capsule.obj"));
}

TEST(ObjTextTest, SixDecimalsAndNoSignedZero) {
  PrimitiveMesh m;
  m.positions = {{-0.0000001, 1.0 / 3, -2}};
  m.normals = {{0, 0, -1}};
  m.triangles = {{{{0, 0}, {0, 0}, {0, 0}}}};
  EXPECT_EQ(ObjText({"c"}, m),
            "# c\n"
            "v 0.000000 0.333333 -2.000000\n"
            "vn 0.000000 0.000000 -1.000000\n"
            "f 1//1 1//1 1//1\n");
}

}  // namespace
}  // namespace robot_models
