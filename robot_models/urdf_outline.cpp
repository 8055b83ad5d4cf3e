#include "robot_models/urdf_outline.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstring>
#include <map>

#include "core/error.h"
#include "robot_models/urdf_values.h"

namespace robot_models {

using core::InputError;
namespace {

constexpr const char* kCapsuleElement = "kicklab:capsule";

std::string Attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw InputError(Where(path, line) + ": " + what);
}

double PositiveAttribute(const std::string& path, const tinyxml2::XMLElement* e,
                         const std::string& owner, const char* name) {
  double v = 0;
  if (e->QueryDoubleAttribute(name, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v) || v <= 0)
    Fail(path, e->GetLineNum(),
         owner + ": <" + kCapsuleElement + "> attribute '" + name +
             "' must be a positive number of metres (got '" + Attribute(e, name) + "')");
  return v;
}

OutlineLink ReadLink(const std::string& path, const tinyxml2::XMLElement* e) {
  OutlineLink link;
  link.name = Attribute(e, "name");
  link.line = e->GetLineNum();
  if (link.name.empty()) Fail(path, link.line, "<link> needs a non-empty 'name' attribute");
  const std::string owner = "link '" + link.name + "'";
  for (const tinyxml2::XMLElement* c = e->FirstChildElement("collision"); c;
       c = c->NextSiblingElement("collision")) {
    std::optional<OutlineCapsule> capsule;
    for (const tinyxml2::XMLElement* x = c->FirstChildElement(); x; x = x->NextSiblingElement()) {
      if (std::strcmp(x->Name(), kCapsuleElement) != 0) continue;
      if (capsule)
        Fail(path, x->GetLineNum(),
             owner + ": a <collision> may hold only one <" + kCapsuleElement + ">");
      capsule = OutlineCapsule{PositiveAttribute(path, x, owner, "radius"),
                               PositiveAttribute(path, x, owner, "length"), x->GetLineNum()};
    }
    link.collision_capsules.push_back(capsule);
  }
  for (const tinyxml2::XMLElement* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
    ++link.visuals;
  return link;
}

OutlineJoint ReadJoint(const std::string& path, const tinyxml2::XMLElement* e) {
  OutlineJoint joint;
  joint.name = Attribute(e, "name");
  joint.line = e->GetLineNum();
  if (joint.name.empty()) Fail(path, joint.line, "<joint> needs a non-empty 'name' attribute");
  const std::string owner = "joint '" + joint.name + "'";
  joint.type = Attribute(e, "type");
  // SimSpark's Nao has hinges only; "fixed" joints are not merged away
  if (joint.type != "revolute")
    Fail(path, joint.line,
         owner + ": joint type '" + joint.type + "' is not supported (expected 'revolute')");
  for (const char* role : {"parent", "child"}) {
    const tinyxml2::XMLElement* r = e->FirstChildElement(role);
    const std::string link = r ? Attribute(r, "link") : "";
    if (link.empty())
      Fail(path, joint.line, owner + ": needs a <" + role + " link=\"...\"/> element");
    (std::strcmp(role, "parent") == 0 ? joint.parent : joint.child) = link;
  }
  if (joint.parent == joint.child)
    Fail(path, joint.line, owner + ": parent and child are the same link '" + joint.parent + "'");
  return joint;
}

}  // namespace

std::string Where(const std::string& path, int line) {
  return line > 0 ? path + ":" + std::to_string(line) : path;
}

int UrdfOutline::LinkLine(const std::string& name) const {
  for (const OutlineLink& l : links)
    if (l.name == name) return l.line;
  return 0;
}

int UrdfOutline::JointLine(const std::string& name) const {
  for (const OutlineJoint& j : joints)
    if (j.name == name) return j.line;
  return 0;
}

UrdfOutline ReadUrdfOutline(const std::string& path, const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    Fail(path, doc.ErrorLineNum(),
         std::string("malformed XML (expected a well-formed URDF document): ") +
             (doc.ErrorStr() ? doc.ErrorStr() : doc.ErrorName()));
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::strcmp(robot->Name(), "robot") != 0)
    Fail(path, robot ? robot->GetLineNum() : 0, "expected a <robot> root element");
  CheckUrdfValues(path, *robot);

  UrdfOutline out;
  std::map<std::string, int> link_index;
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    OutlineLink link = ReadLink(path, e);
    if (!link_index.emplace(link.name, static_cast<int>(out.links.size())).second)
      Fail(path, link.line, "link '" + link.name + "': a second link has this name");
    out.links.push_back(std::move(link));
  }
  if (out.links.empty()) Fail(path, robot->GetLineNum(), "<robot> has no <link> elements");

  std::map<std::string, int> joint_of_child;  // child link -> joint index
  std::map<std::string, bool> joint_names;
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    OutlineJoint joint = ReadJoint(path, e);
    const std::string owner = "joint '" + joint.name + "'";
    if (!joint_names.emplace(joint.name, true).second)
      Fail(path, joint.line, owner + ": a second joint has this name");
    for (const std::string& l : {joint.parent, joint.child})
      if (!link_index.count(l))
        Fail(path, joint.line,
             owner + ": link '" + l + "' is not defined (expected a <link name=\"" + l + "\">)");
    const int joint_index = static_cast<int>(out.joints.size());
    if (!joint_of_child.emplace(joint.child, joint_index).second)
      Fail(path, joint.line,
           owner + ": link '" + joint.child + "' is already the child of joint '" +
               out.joints[joint_of_child[joint.child]].name +
               "' (expected a tree: one parent per link)");
    out.joints.push_back(std::move(joint));
  }

  // the root is the one link that is nobody's child
  std::vector<int> roots;
  for (size_t i = 0; i < out.links.size(); ++i)
    if (!joint_of_child.count(out.links[i].name)) roots.push_back(static_cast<int>(i));
  if (roots.empty())
    Fail(path, robot->GetLineNum(), "no root link: every link is a child (the joints form a loop)");
  if (roots.size() > 1) {
    // a root that no joint touches is an unconnected body; otherwise there are two trees
    std::map<std::string, bool> is_parent;
    for (const OutlineJoint& j : out.joints) is_parent[j.parent] = true;
    std::vector<int> isolated;
    for (int r : roots)
      if (!is_parent.count(out.links[r].name)) isolated.push_back(r);
    if (!isolated.empty()) {
      const int r = isolated.size() == roots.size() ? roots[1] : isolated[0];
      Fail(path, out.links[r].line,
           "link '" + out.links[r].name +
               "' is not connected to the robot (expected it to be the child of a joint)");
    }
    Fail(path, out.links[roots[1]].line,
         "more than one root link: '" + out.links[roots[0]].name + "' and '" +
             out.links[roots[1]].name + "' (expected one tree)");
  }
  out.root_link = roots[0];

  // with one root and one parent per link, a link not reached from the root sits on a loop; a
  // walk over the children lists is linear in the links whatever order the file lists them in
  std::vector<std::vector<int>> children(out.links.size());
  for (const OutlineJoint& j : out.joints) children[link_index[j.parent]].push_back(link_index[j.child]);
  std::vector<bool> reached(out.links.size(), false);
  std::vector<int> todo = {out.root_link};
  reached[out.root_link] = true;
  while (!todo.empty()) {
    const int l = todo.back();
    todo.pop_back();
    for (int c : children[l])
      if (!reached[c]) reached[c] = true, todo.push_back(c);
  }
  for (size_t i = 0; i < out.links.size(); ++i)
    if (!reached[i])
      Fail(path, out.links[i].line,
           "link '" + out.links[i].name + "' is not connected to the root link '" +
               out.links[out.root_link].name + "' (its joints form a loop)");
  return out;
}

}  // namespace robot_models
