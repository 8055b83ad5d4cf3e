#include "sim/server_trace.h"

#include <cstdio>
#include <stdexcept>

#include "core/error.h"
#include "core/atomic_file.h"
#include "sim/csv_reader.h"

namespace sim {
namespace {
const std::vector<std::string> kColumns = {
    "t_s", "t_rel_s", "body", "x",   "y",   "z",   "r00", "r01", "r02", "r10",
    "r11", "r12",     "r20",  "r21", "r22", "vx",  "vy",  "vz",  "fullstate"};
}  // namespace

const std::vector<std::string>& KickTraceBodies() {
  static const std::vector<std::string> names = {"torso", "lthigh", "rthigh", "lshank", "rshank",
                                                 "lfoot", "rfoot",  "ltoe",   "rtoe",   "ball"};
  return names;
}

const std::vector<std::string>& DiveTraceBodies() {
  static const std::vector<std::string> names = {
      "torso",  "neck",   "head",   "lupperarm", "rupperarm", "llowerarm", "rlowerarm", "lthigh",
      "rthigh", "lshank", "rshank", "lfoot",     "rfoot",     "ltoe",      "rtoe",      "ball"};
  return names;
}

Eigen::Matrix3d ToServerAxes(const Eigen::Matrix3d& R_WB) {
  // SimSpark's body axes in kicklab's frame: right = -y, forward = +x, up = +z
  Eigen::Matrix3d C;
  C << 0, 1, 0,
      -1, 0, 0,
       0, 0, 1;
  return R_WB * C;
}

Trace TraceFromFrames(const std::vector<TraceFrame>& frames, const robot_models::RobotModel& model,
                      const std::vector<std::string>& bodies, double dt) {
  std::vector<int> index;
  for (const std::string& name : bodies) {
    const int b = name == "ball" ? -1 : model.FindBody(name);
    if (name != "ball" && b < 0)
      throw std::logic_error("trace: the model has no body '" + name + "'");
    index.push_back(b);
  }
  Trace trace;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const TraceFrame& fr = frames[f];
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      TraceRow row;
      row.t_s = fr.t_s;
      row.t_rel_s = fr.t_rel_s;
      row.body = bodies[i];
      if (index[i] < 0) {
        row.p_W = fr.ball_p_W;
        row.R_server = fr.ball_q_WB.toRotationMatrix();  // a sphere: no model frame to turn
        row.has_velocity = true;
        row.v_W = f == 0 ? Eigen::Vector3d::Zero().eval()
                         : ((fr.ball_p_W - frames[f - 1].ball_p_W) / dt).eval();
      } else {
        const Eigen::Isometry3d& X = fr.X_WB[index[i]];
        row.p_W = X.translation();
        row.R_server = ToServerAxes(X.linear());
      }
      trace.rows.push_back(row);
    }
  }
  return trace;
}

std::string TraceCsv(const Trace& trace) {
  std::string out;
  for (const std::string& c : trace.comments) out += "# " + c + "\n";
  for (std::size_t i = 0; i < kColumns.size(); ++i) out += (i ? "," : "") + kColumns[i];
  out += "\n";
  char buf[64];
  auto num = [&](double v, const char* fmt) {
    std::snprintf(buf, sizeof buf, fmt, v);
    out += buf;
  };
  for (const TraceRow& r : trace.rows) {
    num(r.t_s, "%.2f");
    out += ",";
    num(r.t_rel_s, "%.2f");
    out += "," + r.body;
    for (int i = 0; i < 3; ++i) {
      out += ",";
      num(r.p_W[i], "%.9g");
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        out += ",";
        num(r.R_server(i, j), "%.9g");
      }
    for (int i = 0; i < 3; ++i) {
      out += ",";
      if (r.has_velocity) num(r.v_W[i], "%.6f");
    }
    out += "," + std::to_string(r.fullstate) + "\n";
  }
  return out;
}

Trace ParseTrace(const std::string& text, const std::string& name) {
  const CsvTable t(text, name, kColumns);
  Trace trace;
  trace.comments = t.Comments();
  for (int r = 0; r < t.Rows(); ++r) {
    TraceRow row;
    row.t_s = t.Number(r, 0);
    row.t_rel_s = t.Number(r, 1);
    row.body = t.Text(r, 2);
    if (row.body.empty())
      throw core::InputError(t.Where(r, 2) + " is empty: expected a body name");
    for (int i = 0; i < 3; ++i) row.p_W[i] = t.Number(r, 3 + i);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.R_server(i, j) = t.Number(r, 6 + 3 * i + j);
    const bool any = !t.Empty(r, 15) || !t.Empty(r, 16) || !t.Empty(r, 17);
    if (any) {
      row.has_velocity = true;
      for (int i = 0; i < 3; ++i) row.v_W[i] = t.Number(r, 15 + i);
    }
    row.fullstate = t.Integer(r, 18);
    trace.rows.push_back(row);
  }
  return trace;
}

Trace ReadTrace(const std::string& path) {
  return ParseTrace(core::ReadFile(path), path);
}

}  // namespace sim
