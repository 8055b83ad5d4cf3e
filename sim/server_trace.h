#pragma once
// Per-cycle body traces in the format of the real-server measurements (simspark_trace_*.csv in
// tests/data/reference/): one row per cycle per body,
//   t_s,t_rel_s,body,x,y,z,r00,...,r22,vx,vy,vz,fullstate
// x,y,z the world position of the body centre; rIJ the world rotation whose columns are the body's
// SimSpark axes (x = robot right, y = forward, z = up); vx,vy,vz for the ball only, a backward
// difference of its positions over one step; t_rel_s = 0 is the percept the first kick (or dive)
// frame is computed from. kicklab's body frames are REP-103 (x forward, y left), so rows turn them.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot_models/robot_model.h"

namespace sim {

struct TraceRow {
  double t_s = 0, t_rel_s = 0;
  std::string body;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_server = Eigen::Matrix3d::Identity();  // columns: right, forward, up
  bool has_velocity = false;                             // ball rows
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  int fullstate = 1;
};

struct Trace {
  std::vector<std::string> comments;  // header lines without the leading "# "
  std::vector<TraceRow> rows;
};

// the bodies of the server's traces, in its row order
const std::vector<std::string>& KickTraceBodies();  // torso, thighs, shanks, feet, toes, ball
const std::vector<std::string>& DiveTraceBodies();  // also neck, head, upper and lower arms

// one simulated cycle: the state after a step
struct TraceFrame {
  double t_s = 0, t_rel_s = 0;
  std::vector<Eigen::Isometry3d> X_WB;  // every body of the robot, model order
  Eigen::Vector3d ball_p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond ball_q_WB = Eigen::Quaterniond::Identity();
};

// kicklab's body frame (x forward, y left, z up) to the server's columns (right, forward, up)
Eigen::Matrix3d ToServerAxes(const Eigen::Matrix3d& R_WB);

// rows for `bodies` (names of the model, and "ball") of consecutive frames; the ball's velocity is
// the backward difference to the previous frame (0 for the first, as the server's first row)
Trace TraceFromFrames(const std::vector<TraceFrame>& frames, const robot_models::RobotModel& model,
                      const std::vector<std::string>& bodies, double dt);

std::string TraceCsv(const Trace& trace);

// reads a trace; InputError naming the file, the line, the field and what was expected
Trace ReadTrace(const std::string& path);
Trace ParseTrace(const std::string& text, const std::string& name);

}  // namespace sim
