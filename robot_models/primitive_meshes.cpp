#include "robot_models/primitive_meshes.h"

#include <cmath>
#include <map>
#include <string>

#include "core/error.h"

namespace robot_models {

namespace {

constexpr double kPi = 3.14159265358979323846;

// a surface of revolution about z: rings from top to bottom, each ring `slices` vertices, with a
// pole vertex at each end; normals are given per ring by their polar angle
PrimitiveMesh Revolution(const std::vector<double>& ring_z, const std::vector<double>& ring_r,
                         const std::vector<double>& ring_polar, double top_z, double bottom_z,
                         int slices, QuadSplit split) {
  PrimitiveMesh m;
  m.positions.emplace_back(0, 0, top_z);
  m.normals.emplace_back(0, 0, 1);
  for (size_t k = 0; k < ring_z.size(); ++k) {
    for (int s = 0; s < slices; ++s) {
      const double phi = 2 * kPi * s / slices;
      const double c = std::cos(phi), sn = std::sin(phi);
      m.positions.emplace_back(ring_r[k] * c, ring_r[k] * sn, ring_z[k]);
      const double st = std::sin(ring_polar[k]), ct = std::cos(ring_polar[k]);
      m.normals.emplace_back(st * c, st * sn, ct);
    }
  }
  const int bottom = static_cast<int>(m.positions.size());
  m.positions.emplace_back(0, 0, bottom_z);
  m.normals.emplace_back(0, 0, -1);
  // every vertex has its own normal, so a corner's two indices are equal
  auto corner = [](int v) { return std::pair<int, int>{v, v}; };
  auto at = [slices](int ring, int s) { return 1 + ring * slices + (s % slices); };
  const int rings = static_cast<int>(ring_z.size());
  for (int s = 0; s < slices; ++s) {
    m.triangles.push_back({corner(0), corner(at(0, s)), corner(at(0, s + 1))});
    for (int k = 0; k + 1 < rings; ++k) {
      const int a = at(k, s), b = at(k + 1, s), c = at(k + 1, s + 1), d = at(k, s + 1);
      if (split == QuadSplit::kAC) {
        m.triangles.push_back({corner(a), corner(b), corner(c)});
        m.triangles.push_back({corner(a), corner(c), corner(d)});
      } else {
        m.triangles.push_back({corner(a), corner(b), corner(d)});
        m.triangles.push_back({corner(d), corner(b), corner(c)});
      }
    }
    const int a = at(rings - 1, s), d = at(rings - 1, s + 1);
    m.triangles.push_back({corner(bottom), corner(d), corner(a)});
  }
  return m;
}

}  // namespace

PrimitiveMesh UnitBox() {
  PrimitiveMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
  // each face: outward normal and its four corners, counter-clockwise seen from outside
  const struct {
    Eigen::Vector3d n;
    int c[4];
  } faces[6] = {{{1, 0, 0}, {1, 3, 7, 5}},  {{-1, 0, 0}, {0, 4, 6, 2}}, {{0, 1, 0}, {2, 6, 7, 3}},
                {{0, -1, 0}, {0, 1, 5, 4}}, {{0, 0, 1}, {4, 5, 7, 6}},  {{0, 0, -1}, {0, 2, 3, 1}}};
  for (int f = 0; f < 6; ++f) {
    m.normals.push_back(faces[f].n);
    const int* c = faces[f].c;
    m.triangles.push_back({{{c[0], f}, {c[1], f}, {c[2], f}}});
    m.triangles.push_back({{{c[0], f}, {c[2], f}, {c[3], f}}});
  }
  return m;
}

PrimitiveMesh UnitSphere(int stacks, int slices, QuadSplit split) {
  if (stacks < 2 || slices < 3)
    throw core::InputError("unit sphere: " + std::to_string(stacks) + " stacks x " +
                           std::to_string(slices) + " slices (expected >= 2 x >= 3)");
  std::vector<double> z, r, polar;
  for (int k = 1; k < stacks; ++k) {
    const double theta = kPi * k / stacks;
    z.push_back(std::cos(theta));
    r.push_back(std::sin(theta));
    polar.push_back(theta);
  }
  return Revolution(z, r, polar, 1.0, -1.0, slices, split);
}

PrimitiveMesh Capsule(double radius, double length, int cap_rings, int slices) {
  if (!(radius > 0) || !(length >= 0) || cap_rings < 1 || slices < 3)
    throw core::InputError("capsule: radius " + std::to_string(radius) + " m, length " +
                           std::to_string(length) + " m, " + std::to_string(cap_rings) +
                           " cap rings, " + std::to_string(slices) +
                           " slices (expected radius > 0, length >= 0, >= 1 ring, >= 3 slices)");
  std::vector<double> z, r, polar;
  const double h = length / 2;
  for (int k = 1; k <= cap_rings; ++k) {  // top cap, down to its equator at z = +h
    const double theta = 0.5 * kPi * k / cap_rings;
    z.push_back(h + radius * std::cos(theta));
    r.push_back(radius * std::sin(theta));
    polar.push_back(theta);
  }
  for (int k = cap_rings; k >= 1; --k) {  // bottom cap, from its equator at z = -h
    const double theta = kPi - 0.5 * kPi * k / cap_rings;
    z.push_back(-h + radius * std::cos(theta));
    r.push_back(radius * std::sin(theta));
    polar.push_back(theta);
  }
  return Revolution(z, r, polar, h + radius, -h - radius, slices, QuadSplit::kAC);
}

TriangleMesh ToTriangleMesh(const PrimitiveMesh& mesh) {
  TriangleMesh out;
  std::map<std::pair<int, int>, unsigned> vertex_of;
  for (const auto& triangle : mesh.triangles)
    for (const auto& corner : triangle) {
      auto [it, added] = vertex_of.try_emplace(corner, static_cast<unsigned>(out.positions.size()));
      if (added) {
        out.positions.push_back(mesh.positions[corner.first].cast<float>());
        out.normals.push_back(mesh.normals[corner.second].cast<float>());
      }
      out.indices.push_back(it->second);
    }
  return out;
}

}  // namespace robot_models
