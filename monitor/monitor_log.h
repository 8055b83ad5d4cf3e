#pragma once
// Writes rcssserver3d's monitor log (sparkmonitor.log, what RoboViz plays back) from recorded world
// states: one message per line, each a predicate group then "(RSG 0 1)" and the whole scene (a full
// state) or "(RDS 0 1)" and a diff that repeats every node in the same order. As the server does:
// - a full state carries the field predicates, play_modes, time, team names, half, scores and play
//   mode; a diff carries the time and whichever of half, scores and play mode changed;
// - a diff prints a transform's matrix only when an entry moved more than 0.005 since it was last
//   printed; numbers are floats printed with 6 significant digits (%g);
// - a full state follows once more than 3 s have passed since the last one (so 150 diffs come
//   between two at the 0.02 s log step, 15 at 0.2 s).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "monitor/monitor_scene.h"
#include "sim/specs.h"

namespace monitor {

// play modes by the server's index (soccertypes.h); the log sends the index
enum PlayMode : int {
  kBeforeKickOff = 0, kPlayOn = 3, kKickInLeft = 4, kKickInRight = 5, kCornerKickLeft = 6,
  kCornerKickRight = 7, kGoalKickLeft = 8, kGoalKickRight = 9, kGoalLeft = 13, kGoalRight = 14
};
const std::vector<std::string>& PlayModeNames();  // all 21, in index order

// the world at one cycle
struct Frame {
  double time_s = 0;
  Eigen::Isometry3d ball = Eigen::Isometry3d::Identity();  // X_W of the ball's centre
  std::vector<std::vector<Eigen::Isometry3d>> robots;       // per robot, X_WB per model body
  int play_mode = kPlayOn;
  int score_left = 0, score_right = 0;
};

struct LogHeader {
  sim::FieldSpec field;
  sim::BallSpec ball;
  std::string team_left, team_right;  // empty: not sent
};

class MonitorLogWriter {
 public:
  MonitorLogWriter(std::vector<SceneNode> scene, LogHeader header);
  // appends one line: a full state when asked (the scene changed: robots placed anew), for the
  // first line, and when more than 3 s have passed since the last full state; a diff otherwise
  void Add(const Frame& frame, bool full_state);
  void Add(const Frame& frame) { Add(frame, false); }
  const std::string& Text() const { return text_; }
  int Lines() const { return lines_; }

 private:
  void Predicates(const Frame& f, bool full);
  void Node(const SceneNode& n, const Frame& f, bool full, std::size_t& transform_index);

  std::vector<SceneNode> scene_;
  LogHeader header_;
  std::string text_;
  int lines_ = 0;
  bool any_full_ = false;
  double last_full_time_s_ = 0;
  int last_play_mode_ = -1, last_score_left_ = -1, last_score_right_ = -1;
  std::vector<Eigen::Matrix<float, 16, 1>> printed_;  // every transform's last printed matrix
};

// the cycles to log: every n-th (n = step / cycle) from the first, and the last one. Throws
// core::InputError naming `flag` unless step is a positive whole multiple of cycle.
int LogStride(const std::string& flag, double step_s, double cycle_s);

// writes the text to path atomically (never a torn file), gzip-compressed when path ends in ".gz"
void WriteMonitorLog(const std::string& path, const std::string& text);
// a log file's text, gunzipped if it is gzip data; throws core::InputError if unreadable
std::string ReadMonitorLog(const std::string& path);

}  // namespace monitor
