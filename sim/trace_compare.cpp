#include "sim/trace_compare.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace sim {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;

// rows are matched by time in whole milliseconds, which both kicklab and the server print exactly
long TimeKey(double t_s) { return std::lround(t_s * 1000.0); }

// the angle of the rotation taking one orientation to the other, from both its sine (the skew
// part) and its cosine (the trace): acos alone reads 0.1 deg between two equal float32 matrices,
// which are orthonormal only to about 1e-6
double AngleBetweenDeg(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb) {
  const Eigen::Matrix3d M = Ra.transpose() * Rb;
  const Eigen::Vector3d skew(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
  return std::atan2(skew.norm() / 2.0, (M.trace() - 1.0) / 2.0) * kDeg;
}

std::vector<std::string> BodyOrder(const Trace& t) {
  std::vector<std::string> order;
  for (const TraceRow& r : t.rows)
    if (std::find(order.begin(), order.end(), r.body) == order.end()) order.push_back(r.body);
  return order;
}

std::map<long, const TraceRow*> RowsOf(const Trace& t, const std::string& body) {
  std::map<long, const TraceRow*> rows;
  for (const TraceRow& r : t.rows)
    if (r.body == body) rows.emplace(TimeKey(r.t_rel_s), &r);
  return rows;
}
}  // namespace

TraceSummary SummarizeTrace(const Trace& trace) {
  TraceSummary s;
  const auto ball = RowsOf(trace, "ball");
  if (!ball.empty()) {
    const Eigen::Vector3d p0 = ball.begin()->second->p_W;
    const TraceRow* prev = nullptr;
    for (const auto& [key, row] : ball) {
      s.max_ball_z_m = std::max(s.max_ball_z_m, row->p_W.z());
      if (!s.launch.moved && prev && (row->p_W - p0).head<2>().norm() > 0.001) {
        BallLaunch& l = s.launch;
        l.moved = true;
        l.t_rel_s = row->t_rel_s;
        l.v_W = (row->p_W - prev->p_W) / (row->t_rel_s - prev->t_rel_s);
        l.speed_m_s = l.v_W.norm();
        l.elevation_deg = std::atan2(l.v_W.z(), l.v_W.head<2>().norm()) * kDeg;
        l.heading_deg = std::atan2(l.v_W.y(), l.v_W.x()) * kDeg;
      }
      prev = row;
    }
  }
  const auto torso = RowsOf(trace, "torso");
  const auto t0 = torso.find(0);
  if (t0 != torso.end()) {
    s.torso.found = true;
    s.torso.p_W = t0->second->p_W;
    s.torso.pitch_deg = std::asin(std::clamp(-t0->second->R_server(2, 1), -1.0, 1.0)) * kDeg;
  }
  return s;
}

TraceComparison CompareTraces(const Trace& a, const Trace& b, const TraceThresholds& th) {
  TraceComparison c;
  c.thresholds = th;
  c.a = SummarizeTrace(a);
  c.b = SummarizeTrace(b);
  const auto order_a = BodyOrder(a), order_b = BodyOrder(b);
  for (const auto& name : order_b)
    if (std::find(order_a.begin(), order_a.end(), name) == order_a.end()) c.only_in_b.push_back(name);
  for (const auto& name : order_a) {
    if (std::find(order_b.begin(), order_b.end(), name) == order_b.end()) {
      c.only_in_a.push_back(name);
      continue;
    }
    BodyDifference d;
    d.body = name;
    const auto rows_b = RowsOf(b, name);
    for (const auto& [key, ra] : RowsOf(a, name)) {
      const auto it = rows_b.find(key);
      if (it == rows_b.end()) continue;
      const TraceRow& rb = *it->second;
      ++d.cycles;
      const double dp = (rb.p_W - ra->p_W).norm();
      const double da = AngleBetweenDeg(ra->R_server, rb.R_server);
      if (dp > d.max_position_m) { d.max_position_m = dp; d.max_position_t_s = ra->t_rel_s; }
      if (da > d.max_angle_deg) { d.max_angle_deg = da; d.max_angle_t_s = ra->t_rel_s; }
      if (!d.position_crossed && dp > th.position_m) {
        d.position_crossed = true;
        d.first_position_t_s = ra->t_rel_s;
      }
      if (!d.angle_crossed && da > th.angle_deg) {
        d.angle_crossed = true;
        d.first_angle_t_s = ra->t_rel_s;
      }
      if (key == 0) {
        d.at_t0 = true;
        d.dp_t0 = rb.p_W - ra->p_W;
        d.angle_t0_deg = da;
      }
    }
    c.bodies.push_back(d);
  }
  return c;
}

nlohmann::ordered_json TraceComparisonJson(const TraceComparison& c) {
  using json = nlohmann::ordered_json;
  auto summary = [](const TraceSummary& s) {
    json j;
    if (s.torso.found) {
      j["torso_t0"] = {{"x_m", s.torso.p_W.x()}, {"y_m", s.torso.p_W.y()},
                       {"z_m", s.torso.p_W.z()}, {"pitch_deg", s.torso.pitch_deg}};
    } else {
      j["torso_t0"] = nullptr;
    }
    if (s.launch.moved) {
      j["launch"] = {{"t_rel_s", s.launch.t_rel_s},
                     {"v_m_s", {s.launch.v_W.x(), s.launch.v_W.y(), s.launch.v_W.z()}},
                     {"speed_m_s", s.launch.speed_m_s},
                     {"elevation_deg", s.launch.elevation_deg},
                     {"heading_deg", s.launch.heading_deg}};
    } else {
      j["launch"] = nullptr;
    }
    j["max_ball_z_m"] = s.max_ball_z_m;
    return j;
  };
  auto when = [](bool crossed, double t) { return crossed ? json(t) : json(nullptr); };
  json j;
  j["threshold_m"] = c.thresholds.position_m;
  j["threshold_deg"] = c.thresholds.angle_deg;
  j["a"] = summary(c.a);
  j["b"] = summary(c.b);
  json bodies = json::array();
  for (const BodyDifference& d : c.bodies) {
    json e;
    e["body"] = d.body;
    e["cycles"] = d.cycles;
    e["max_position_m"] = d.max_position_m;
    e["max_position_t_s"] = d.max_position_t_s;
    e["max_angle_deg"] = d.max_angle_deg;
    e["max_angle_t_s"] = d.max_angle_t_s;
    e["first_position_over_t_s"] = when(d.position_crossed, d.first_position_t_s);
    e["first_angle_over_t_s"] = when(d.angle_crossed, d.first_angle_t_s);
    if (d.at_t0) {
      e["t0_dp_m"] = {d.dp_t0.x(), d.dp_t0.y(), d.dp_t0.z()};
      e["t0_angle_deg"] = d.angle_t0_deg;
    }
    bodies.push_back(e);
  }
  j["bodies"] = bodies;
  j["only_in_a"] = c.only_in_a;
  j["only_in_b"] = c.only_in_b;
  return j;
}

}  // namespace sim
