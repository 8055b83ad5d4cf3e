#pragma once
// UrdfOutline: what the loader reads from a URDF with tinyxml2 next to urdfdom. urdfdom keeps links
// and joints in name-keyed maps and drops unknown elements, so this gives the file order, line
// numbers for messages, the tree checks (with better messages than urdfdom's) and the kicklab
// capsule extension:
//
//   <robot ... xmlns:kicklab="https://kicklab.invalid/urdf-extensions">
//     <collision>
//       <geometry><cylinder radius="0.015" length="0.08"/></geometry>
//       <kicklab:capsule radius="0.015" length="0.08"/>   <!-- length excludes the end caps -->
//     </collision>
//
// The cylinder keeps the file readable by other URDF tools; the loader turns the collision into a
// capsule. The prefix must be spelled "kicklab" (tinyxml2 does not resolve namespaces).
#include <optional>
#include <string>
#include <vector>

namespace robot_models {

struct OutlineCapsule {
  double radius_m = 0;
  double length_m = 0;  // cylinder part only
  int line = 0;
};

struct OutlineLink {
  std::string name;
  int line = 0;
  // one entry per <collision> in file order (urdfdom keeps that order in collision_array)
  std::vector<std::optional<OutlineCapsule>> collision_capsules;
  int visuals = 0;  // <visual> elements (urdfdom must keep them all)
};

struct OutlineJoint {
  std::string name, type, parent, child;
  int line = 0;
};

struct UrdfOutline {
  std::vector<OutlineLink> links;                // file order
  std::vector<OutlineJoint> joints;              // file order
  int root_link = -1;                            // index into links
  int LinkLine(const std::string& name) const;   // 0 if absent
  int JointLine(const std::string& name) const;  // 0 if absent
};

// Parses `text` (the contents of the file `path`) and checks that it is one tree of revolute
// joints: a <robot> root element, unique non-empty link and joint names, joints naming existing
// parent and child links, no link with two parents, exactly one root link, every link connected to
// it, and well-formed kicklab:capsule elements. Throws InputError "path:line: element: problem".
UrdfOutline ReadUrdfOutline(const std::string& path, const std::string& text);

// "path:line" (or just "path" when line is 0), the prefix of every loader message
std::string Where(const std::string& path, int line);

}  // namespace robot_models
