#include "robot_models/urdf_values.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "robot_models/urdf_outline.h"

namespace robot_models {

using core::InputError;
namespace {

struct Rule {
  const char* element;
  const char* attribute;
  int count;         // numbers in the attribute
  double lo, hi;     // each within [lo, hi], or (lo, hi] when lo_open
  bool lo_open;
  const char* unit;
};

// the attributes the loader reads; the ranges are what a robot like the Nao can physically have
constexpr double kPi = 3.14159265358979323846;
const Rule kRules[] = {
    {"origin", "xyz", 3, -10, 10, false, "m"},
    {"origin", "rpy", 3, -2 * kPi, 2 * kPi, false, "rad"},
    {"mass", "value", 1, 0, 1000, true, "kg"},
    {"inertia", "ixx", 1, -1000, 1000, false, "kg·m²"},
    {"inertia", "ixy", 1, -1000, 1000, false, "kg·m²"},
    {"inertia", "ixz", 1, -1000, 1000, false, "kg·m²"},
    {"inertia", "iyy", 1, -1000, 1000, false, "kg·m²"},
    {"inertia", "iyz", 1, -1000, 1000, false, "kg·m²"},
    {"inertia", "izz", 1, -1000, 1000, false, "kg·m²"},
    {"box", "size", 3, 0, 10, true, "m"},
    {"sphere", "radius", 1, 0, 10, true, "m"},
    {"cylinder", "radius", 1, 0, 10, true, "m"},
    {"cylinder", "length", 1, 0, 10, true, "m"},
    {"mesh", "scale", 3, 0, 100, true, ""},
    {"axis", "xyz", 3, -1e3, 1e3, false, ""},
    // ODE's hinge stops work within [-pi, pi]
    {"limit", "lower", 1, -kPi, kPi, false, "rad"},
    {"limit", "upper", 1, -kPi, kPi, false, "rad"},
    {"limit", "effort", 1, 0, 1000, true, "N·m"},
    {"limit", "velocity", 1, 0, 100, true, "rad/s"},
    {"color", "rgba", 4, 0, 1, false, ""},
};

std::string Num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// "link 'arm': " for an element inside a link (or joint), so messages name the owner
std::string Owner(const tinyxml2::XMLElement& e) {
  for (const tinyxml2::XMLNode* n = &e; n; n = n->Parent()) {
    const tinyxml2::XMLElement* x = n->ToElement();
    if (x && (std::strcmp(x->Name(), "link") == 0 || std::strcmp(x->Name(), "joint") == 0))
      return std::string(x->Name()) + " '" + (x->Attribute("name") ? x->Attribute("name") : "") + "': ";
  }
  return "";
}

[[noreturn]] void Fail(const std::string& path, const tinyxml2::XMLElement& e, const std::string& what) {
  throw InputError(Where(path, e.GetLineNum()) + ": " + Owner(e) + "<" + e.Name() + "> " + what);
}

// no '%' anywhere (urdfdom formats it), printable names
void CheckText(const std::string& path, const tinyxml2::XMLElement& e) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    if (std::strchr(a->Value(), '%'))
      Fail(path, e, std::string("attribute '") + a->Name() +
                        "' holds '%'; expected no '%' in URDF text (urdfdom 3.0.1 would read it as "
                        "a printf format)");
  }
  // names are identifiers: urdfdom and the outline may disagree on one with a control character
  for (const char* attr : {"name", "link"}) {
    const char* v = e.Attribute(attr);
    if (!v) continue;
    for (const char* c = v; *c; ++c) {
      const unsigned char u = static_cast<unsigned char>(*c);
      if (u < 0x20 || u == 0x7f)
        Fail(path, e, std::string("attribute '") + attr + "' holds control character " +
                          std::to_string(int(u)) + " at offset " + std::to_string(c - v) +
                          "; expected a printable name");
    }
  }
  for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling()) {
    if (n->ToText() && std::strchr(n->Value(), '%'))
      Fail(path, e, "text holds '%'; expected no '%' in URDF text (urdfdom 3.0.1 would read it as "
                    "a printf format)");
  }
}

void CheckNumbers(const std::string& path, const tinyxml2::XMLElement& e, const Rule& r) {
  const char* text = e.Attribute(r.attribute);
  if (!text) return;  // urdfdom's default applies; the loader checks what it needs
  const std::string unit = *r.unit ? std::string(" ") + r.unit : "";
  const std::string count = r.count == 1 ? "a" : std::to_string(r.count);
  const std::string noun = r.count == 1 ? " number" : " numbers";
  const std::string range = r.lo_open && r.lo == 0
                                ? count + " positive" + noun + " of at most " + Num(r.hi) + unit
                                : count + " finite" + noun + " in [" + Num(r.lo) + ", " + Num(r.hi) + "]" + unit;
  const std::string what = std::string("attribute '") + r.attribute + "': '" + text + "': expected " + range;
  std::vector<double> values;
  const char* p = text;
  for (;;) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    // strtod reads "nan", "inf" and hex floats; a URDF number is a plain decimal
    if (end == p || (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r') ||
        !std::isfinite(v) || std::string(p, static_cast<std::size_t>(end - p)).find_first_of("xXnNiI") != std::string::npos)
      Fail(path, e, what);
    values.push_back(v);
    p = end;
  }
  if (static_cast<int>(values.size()) != r.count) Fail(path, e, what);
  for (double v : values)
    if (!((r.lo_open ? v > r.lo : v >= r.lo) && v <= r.hi)) Fail(path, e, what);
}

}  // namespace

void CheckUrdfValues(const std::string& path, const tinyxml2::XMLElement& robot) {
  int links = 0;
  for (const tinyxml2::XMLElement* l = robot.FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (++links > kMaxUrdfLinks)
      Fail(path, *l, "is link " + std::to_string(links) + "; expected at most " +
                         std::to_string(kMaxUrdfLinks) + " links");
  // depth first without recursion (tinyxml2 already bounds the depth, but keep the stack flat)
  std::vector<const tinyxml2::XMLElement*> todo = {&robot};
  while (!todo.empty()) {
    const tinyxml2::XMLElement& e = *todo.back();
    todo.pop_back();
    CheckText(path, e);
    for (const Rule& r : kRules)
      if (std::strcmp(e.Name(), r.element) == 0) CheckNumbers(path, e, r);
    for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
      todo.push_back(c);
  }
}

}  // namespace robot_models
