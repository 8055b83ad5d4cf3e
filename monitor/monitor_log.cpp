#include "monitor/monitor_log.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"

namespace monitor {
namespace {

constexpr double kFullStatePeriodS = 3.0;
constexpr float kChange = 0.005f;  // the server resends a matrix when an entry moved more than this

// the server prints floats with %g (6 significant digits)
void Put(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(static_cast<float>(v)));
  out += buf;
}

void Pred(std::string& out, const char* name, double v) {
  out += '(';
  out += name;
  out += ' ';
  Put(out, v);
  out += ')';
}

Eigen::Matrix<float, 16, 1> Column(const Eigen::Matrix4d& m) {
  Eigen::Matrix<float, 16, 1> c;
  for (int i = 0; i < 16; ++i) c[i] = static_cast<float>(m(i % 4, i / 4));
  return c;
}

Eigen::Matrix4d Current(const SceneNode& n, const Frame& f) {
  switch (n.source.kind) {
    case PoseSource::kFixed: return n.fixed;
    case PoseSource::kBall: return f.ball.matrix();
    case PoseSource::kBody:
      return ServerBodyMatrix(f.robots.at(n.source.robot).at(n.source.body));
  }
  return n.fixed;
}

int CountTransforms(const std::vector<SceneNode>& nodes) {
  int n = 0;
  for (const SceneNode& s : nodes)
    n += (s.kind == NodeKind::kTransform ? 1 : 0) + CountTransforms(s.children);
  return n;
}

}  // namespace

const std::vector<std::string>& PlayModeNames() {
  static const std::vector<std::string> names = {
      "BeforeKickOff", "KickOff_Left", "KickOff_Right", "PlayOn", "KickIn_Left", "KickIn_Right",
      "corner_kick_left", "corner_kick_right", "goal_kick_left", "goal_kick_right", "offside_left",
      "offside_right", "GameOver", "Goal_Left", "Goal_Right", "free_kick_left", "free_kick_right",
      "direct_free_kick_left", "direct_free_kick_right", "pass_left", "pass_right"};
  return names;
}

MonitorLogWriter::MonitorLogWriter(std::vector<SceneNode> scene, LogHeader header)
    : scene_(std::move(scene)), header_(std::move(header)) {
  printed_.resize(CountTransforms(scene_));
}

void MonitorLogWriter::Predicates(const Frame& f, bool full) {
  text_ += '(';
  if (full) {
    // GameStateItem's initial predicates: field, rules, the play mode names
    const sim::FieldSpec& fs = header_.field;
    Pred(text_, "FieldLength", fs.length_m);
    Pred(text_, "FieldWidth", fs.width_m);
    Pred(text_, "FieldHeight", 40);  // rcssserver3d's value; not used by physics
    Pred(text_, "GoalWidth", fs.goal_width_m);
    Pred(text_, "GoalDepth", fs.goal_depth_m);
    Pred(text_, "GoalHeight", fs.goal_height_m);
    // the rest are the server's soccer rule settings, which kicklab's episodes do not use
    Pred(text_, "BorderSize", 0);
    Pred(text_, "FreeKickDistance", 2);
    Pred(text_, "WaitBeforeKickOff", 30);
    Pred(text_, "AgentRadius", 0.4);
    Pred(text_, "BallRadius", header_.ball.radius_m);
    Pred(text_, "BallMass", header_.ball.mass_kg);
    Pred(text_, "RuleGoalPauseTime", 3);
    Pred(text_, "RuleKickInPauseTime", 1);
    Pred(text_, "RuleHalfTime", 300);
    Pred(text_, "PassModeMinOppBallDist", 1);
    Pred(text_, "PassModeDuration", 4);
    text_ += "(play_modes";
    for (const std::string& m : PlayModeNames()) text_ += ' ' + m;
    text_ += ')';
    last_play_mode_ = last_score_left_ = last_score_right_ = -1;
  }
  // then as GetPredicates: time always; team names on a full state; the rest when changed
  Pred(text_, "time", f.time_s);
  if (full && !header_.team_left.empty()) text_ += "(team_left " + header_.team_left + ")";
  if (full && !header_.team_right.empty()) text_ += "(team_right " + header_.team_right + ")";
  if (full) text_ += "(half 1)";
  if (f.score_left != last_score_left_) Pred(text_, "score_left", f.score_left);
  if (f.score_right != last_score_right_) Pred(text_, "score_right", f.score_right);
  if (f.play_mode != last_play_mode_) Pred(text_, "play_mode", f.play_mode);
  last_score_left_ = f.score_left;
  last_score_right_ = f.score_right;
  last_play_mode_ = f.play_mode;
  text_ += ')';
}

void MonitorLogWriter::Node(const SceneNode& n, const Frame& f, bool full, std::size_t& ti) {
  switch (n.kind) {
    case NodeKind::kTransform: {
      const Eigen::Matrix<float, 16, 1> m = Column(Current(n, f));
      Eigen::Matrix<float, 16, 1>& last = printed_[ti++];
      text_ += full ? "(nd TRF" : "(nd";
      if (full || ((m - last).cwiseAbs().array() > kChange).any()) {
        text_ += " (SLT";
        for (int i = 0; i < 16; ++i) {
          text_ += ' ';
          Put(text_, m[i]);
        }
        text_ += ')';
        last = m;
      }
      for (const SceneNode& c : n.children) Node(c, f, full, ti);
      text_ += ')';
      return;
    }
    case NodeKind::kLight:
      text_ += full ? "(nd Light " + n.attributes + ")" : "(nd)";
      return;
    case NodeKind::kStaticMesh:
      text_ += full ? "(nd StaticMesh " + n.attributes + ")" : "(nd StaticMesh)";
      return;
    case NodeKind::kShape:
      text_ += full ? "(nd SMN " + n.attributes + ")" : "(nd SMN)";
      return;
  }
}

void MonitorLogWriter::Add(const Frame& frame, bool full_state) {
  const bool full = full_state || !any_full_ ||
                    frame.time_s - last_full_time_s_ > kFullStatePeriodS + 1e-9;
  if (full) {
    any_full_ = true;
    last_full_time_s_ = frame.time_s;
  }
  Predicates(frame, full);
  text_ += full ? "(RSG 0 1)(" : "(RDS 0 1)(";
  std::size_t ti = 0;
  for (const SceneNode& n : scene_) Node(n, frame, full, ti);
  text_ += ")\n";
  ++lines_;
}

int LogStride(const std::string& flag, double step_s, double cycle_s) {
  const double n = step_s / cycle_s;
  if (!std::isfinite(step_s) || !(step_s > 0) || std::abs(n - std::round(n)) > 1e-6 ||
      std::round(n) < 1) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: '%g': expected a positive multiple of the %g s cycle", flag.c_str(),
                  step_s, cycle_s);
    throw core::InputError(buf);
  }
  return static_cast<int>(std::lround(n));
}

namespace {
bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string Gzip(const std::string& text) {
  z_stream z{};
  // 15 + 16: a gzip wrapper (no file name, time 0, so the bytes depend only on the text)
  if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("monitor log: zlib deflateInit2 failed");
  std::string out(deflateBound(&z, text.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("monitor log: zlib deflate failed");
  return out;
}

std::string Gunzip(const std::string& bytes, const std::string& path) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw std::runtime_error("monitor log: inflateInit2 failed");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buf[1 << 16];
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(buf);
    z.avail_out = sizeof buf;
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      inflateEnd(&z);
      throw core::InputError(path + ": not valid gzip data");
    }
    out.append(buf, sizeof buf - z.avail_out);
  }
  inflateEnd(&z);
  return out;
}
}  // namespace

void WriteMonitorLog(const std::string& path, const std::string& text) {
  core::WriteFileAtomically(path, EndsWith(path, ".gz") ? Gzip(text) : text);
}

std::string ReadMonitorLog(const std::string& path) {
  const std::string bytes = core::ReadFile(path);
  const bool gz = bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
                  static_cast<unsigned char>(bytes[1]) == 0x8b;
  return gz ? Gunzip(bytes, path) : bytes;
}

}  // namespace monitor
