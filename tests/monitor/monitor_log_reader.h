#pragma once
// A reader of rcssserver3d's monitor log for the tests, written from the format as the server's own
// logs show it (tests/data/reference/README.md), independent of monitor/'s writer: one message per
// line; each line exactly three expressions: a predicate group, "(RSG 0 1)" (full state) or
// "(RDS 0 1)" (diff), and the scene's node list. It checks the grammar strictly and throws
// std::runtime_error naming the line and column of the first fault.
#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace monitor_test {

struct SExp {
  bool is_list = false;
  std::string atom;
  std::vector<SExp> items;
  std::string Text() const {  // canonical: atoms joined by single spaces
    if (!is_list) return atom;
    std::string s = "(";
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i) s += ' ';
      s += items[i].Text();
    }
    return s + ")";
  }
};

struct Node {
  std::string kind;                  // TRF, Light, StaticMesh, SMN; empty for a diff's transform or light
  bool has_matrix = false;           // (SLT m0 .. m15) present
  std::array<double, 16> matrix{};   // column-major
  std::vector<std::string> attributes;  // a full state's (setVisible 1), (load ..), ... as text
  std::vector<Node> children;
};

struct Line {
  bool full = false;
  std::vector<SExp> predicates;  // (name value...)
  std::vector<Node> nodes;
  // the value of a predicate, or empty
  std::vector<std::string> Predicate(const std::string& name) const {
    for (const SExp& p : predicates)
      if (!p.items.empty() && p.items[0].atom == name) {
        std::vector<std::string> v;
        for (std::size_t i = 1; i < p.items.size(); ++i) v.push_back(p.items[i].Text());
        return v;
      }
    return {};
  }
};

namespace detail {
inline void Fail(int line, std::size_t col, const std::string& what) {
  throw std::runtime_error("monitor log line " + std::to_string(line) + ", column " +
                           std::to_string(col + 1) + ": " + what);
}

inline SExp ParseExp(const std::string& s, std::size_t& i, int line) {
  if (i >= s.size()) Fail(line, i, "unexpected end");
  if (s[i] != '(') Fail(line, i, "expected '('");
  ++i;
  SExp e;
  e.is_list = true;
  while (true) {
    while (i < s.size() && s[i] == ' ') ++i;
    if (i >= s.size()) Fail(line, i, "unclosed '('");
    if (s[i] == ')') {
      ++i;
      return e;
    }
    if (s[i] == '(') {
      e.items.push_back(ParseExp(s, i, line));
    } else {
      const std::size_t start = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '(' && s[i] != ')') {
        if (static_cast<unsigned char>(s[i]) < 0x21 || static_cast<unsigned char>(s[i]) > 0x7e)
          Fail(line, i, "a byte that is not printable ASCII");
        ++i;
      }
      SExp a;
      a.atom = s.substr(start, i - start);
      e.items.push_back(a);
    }
  }
}

inline double Number(const SExp& e, int line) {
  if (e.is_list) Fail(line, 0, "expected a number, got a list");
  char* end = nullptr;
  const double v = std::strtod(e.atom.c_str(), &end);
  if (e.atom.empty() || *end != '\0') Fail(line, 0, "expected a number, got '" + e.atom + "'");
  return v;
}

inline Node ParseNode(const SExp& e, bool full, int line) {
  if (!e.is_list || e.items.empty() || e.items[0].is_list || e.items[0].atom != "nd")
    Fail(line, 0, "expected a node (nd ...), got " + e.Text().substr(0, 40));
  Node n;
  std::size_t k = 1;
  if (k < e.items.size() && !e.items[k].is_list) n.kind = e.items[k++].atom;
  static const std::vector<std::string> kinds = {"TRF", "Light", "StaticMesh", "SMN"};
  bool known = n.kind.empty();
  for (const auto& kind : kinds) known = known || n.kind == kind;
  if (!known) Fail(line, 0, "unknown node kind '" + n.kind + "'");
  if (full && n.kind.empty()) Fail(line, 0, "a full state's node without a kind");
  for (; k < e.items.size(); ++k) {
    const SExp& c = e.items[k];
    if (!c.is_list || c.items.empty() || c.items[0].is_list)
      Fail(line, 0, "expected (name ...) inside a node, got " + c.Text().substr(0, 40));
    const std::string& head = c.items[0].atom;
    if (head == "nd") {
      n.children.push_back(ParseNode(c, full, line));
    } else if (head == "SLT") {
      if (c.items.size() != 17) Fail(line, 0, "SLT with " + std::to_string(c.items.size() - 1) + " numbers");
      if (n.has_matrix || !n.children.empty()) Fail(line, 0, "SLT after the node's children");
      n.has_matrix = true;
      for (int i = 0; i < 16; ++i) n.matrix[i] = Number(c.items[i + 1], line);
    } else {
      if (!n.children.empty()) Fail(line, 0, "an attribute after the node's children");
      n.attributes.push_back(c.Text());
    }
  }
  if (full && n.kind == "TRF" && !n.has_matrix) Fail(line, 0, "a full state's TRF without SLT");
  if (n.kind != "TRF" && !n.kind.empty() && n.has_matrix) Fail(line, 0, n.kind + " with a matrix");
  if ((n.kind == "StaticMesh" || n.kind == "SMN" || n.kind == "Light") && !n.children.empty())
    Fail(line, 0, n.kind + " with children");
  if (!full && !n.attributes.empty() && n.kind != "StaticMesh" && n.kind != "SMN")
    Fail(line, 0, "a diff's transform with attributes");
  return n;
}
}  // namespace detail

inline Line ParseLine(const std::string& s, int line_number) {
  using namespace detail;
  std::size_t i = 0;
  std::vector<SExp> top;
  while (i < s.size()) top.push_back(ParseExp(s, i, line_number));
  if (top.size() != 3) Fail(line_number, i, "expected 3 expressions, got " + std::to_string(top.size()));
  Line l;
  for (const SExp& p : top[0].items) {
    if (!p.is_list || p.items.size() < 2 || p.items[0].is_list)
      Fail(line_number, 0, "a predicate must be (name value...): " + p.Text().substr(0, 40));
    l.predicates.push_back(p);
  }
  const std::string header = top[1].Text();
  if (header == "(RSG 0 1)") l.full = true;
  else if (header != "(RDS 0 1)") Fail(line_number, 0, "expected (RSG 0 1) or (RDS 0 1), got " + header);
  if (l.Predicate("time").size() != 1) Fail(line_number, 0, "no (time t) predicate");
  for (const SExp& n : top[2].items) l.nodes.push_back(ParseNode(n, l.full, line_number));
  return l;
}

// every line of a log; the text must end with a newline and hold no empty line
inline std::vector<Line> ParseLog(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  int n = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) detail::Fail(n + 1, 0, "the last line has no newline");
    if (end == start) detail::Fail(n + 1, 0, "an empty line");
    lines.push_back(ParseLine(text.substr(start, end - start), ++n));
    start = end + 1;
  }
  return lines;
}

inline int CountNodes(const std::vector<Node>& nodes) {
  int n = 0;
  for (const Node& c : nodes) n += 1 + CountNodes(c.children);
  return n;
}

// the tree without matrices: one entry per node, "depth kind attributes..."
inline void Outline(const std::vector<Node>& nodes, int depth, std::vector<std::string>& out) {
  for (const Node& n : nodes) {
    std::string s = std::to_string(depth) + " " + n.kind;
    for (const std::string& a : n.attributes) s += " " + a;
    out.push_back(s);
    Outline(n.children, depth + 1, out);
  }
}

// walks a line's nodes beside the last full state's tree (a diff does not repeat the kinds, and a
// light and a transform both print as "(nd)" there) and updates the current matrix of every
// transform, numbered in tree order; throws if the line does not repeat the tree's shape
inline void Track(const std::vector<Node>& tree, const std::vector<Node>& line,
                  std::vector<std::array<double, 16>>& current, std::size_t& i) {
  if (tree.size() != line.size())
    throw std::runtime_error("a line with " + std::to_string(line.size()) + " nodes where the full "
                             "state has " + std::to_string(tree.size()));
  for (std::size_t k = 0; k < tree.size(); ++k) {
    if (tree[k].kind == "TRF") {
      if (i >= current.size()) current.resize(i + 1);
      if (line[k].has_matrix) current[i] = line[k].matrix;
      ++i;
    } else if (line[k].has_matrix) {
      throw std::runtime_error("a matrix on a " + tree[k].kind + " node");
    }
    Track(tree[k].children, line[k].children, current, i);
  }
}

}  // namespace monitor_test
