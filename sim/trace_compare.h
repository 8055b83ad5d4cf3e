#pragma once
// Two server-format traces (sim/server_trace.h) compared cycle by cycle: per body, the largest
// position and orientation difference over the cycles both hold, and the first cycle a threshold
// is crossed; per trace, the torso at t_rel = 0 and the ball's launch (its velocity over the first
// step in which it moved more than 1 mm in xy, as the server measurements take it).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/server_trace.h"

namespace sim {

struct TraceThresholds {
  double position_m = 0.002;
  double angle_deg = 1.0;
};

struct BodyDifference {
  std::string body;
  int cycles = 0;  // cycles both traces hold
  double max_position_m = 0, max_position_t_s = 0;
  double max_angle_deg = 0, max_angle_t_s = 0;
  bool position_crossed = false, angle_crossed = false;
  double first_position_t_s = 0, first_angle_t_s = 0;  // first t_rel over the threshold
  bool at_t0 = false;                                   // both hold t_rel = 0
  Eigen::Vector3d dp_t0 = Eigen::Vector3d::Zero();      // b - a at t_rel = 0
  double angle_t0_deg = 0;
};

struct BallLaunch {
  bool moved = false;
  double t_rel_s = 0;  // the first moved sample
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  double speed_m_s = 0, elevation_deg = 0, heading_deg = 0;
};

struct TorsoAtStart {
  bool found = false;  // a torso row at t_rel = 0
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double pitch_deg = 0;  // forward lean: the forward axis below the horizontal
};

struct TraceSummary {
  BallLaunch launch;
  TorsoAtStart torso;
  double max_ball_z_m = 0;
};
TraceSummary SummarizeTrace(const Trace& trace);

struct TraceComparison {
  TraceThresholds thresholds;
  std::vector<BodyDifference> bodies;  // in a's body order, bodies both traces hold
  std::vector<std::string> only_in_a, only_in_b;
  TraceSummary a, b;
};
TraceComparison CompareTraces(const Trace& a, const Trace& b, const TraceThresholds& thresholds);

// the `kicklab trace compare --json` contract
nlohmann::ordered_json TraceComparisonJson(const TraceComparison& c);

}  // namespace sim
