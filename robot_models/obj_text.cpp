#include "robot_models/obj_text.h"

#include <cstdio>
#include <sstream>

namespace robot_models {

namespace {

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  std::string s = buf;
  if (s == "-0.000000") s = "0.000000";  // no signed zeros in the data files
  return s;
}

void PutVector(std::ostringstream& out, const char* tag, const Eigen::Vector3d& p) {
  out << tag << ' ' << Format(p.x()) << ' ' << Format(p.y()) << ' ' << Format(p.z()) << '\n';
}

}  // namespace

std::string ObjText(const std::vector<std::string>& comments, const PrimitiveMesh& mesh) {
  std::ostringstream out;
  for (const std::string& c : comments) out << "# " << c << '\n';
  for (const Eigen::Vector3d& p : mesh.positions) PutVector(out, "v", p);
  for (const Eigen::Vector3d& n : mesh.normals) PutVector(out, "vn", n);
  for (const auto& triangle : mesh.triangles) {
    out << 'f';
    for (const auto& [p, n] : triangle) out << ' ' << p + 1 << "//" << n + 1;
    out << '\n';
  }
  return out.str();
}

}  // namespace robot_models
