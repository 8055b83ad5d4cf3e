#include "sim/kick_stats.h"

#include <cmath>

namespace sim {

double KickFitness(const KickOutcome& o, const FitnessWeights& w) {
  if (o.fell || !o.touched || o.terminal == KickTerminal::kInvalid) return 0.0;
  return w.alpha * o.kick_range_m - w.beta * std::abs(o.kick_offset_m);
}

KickStats SummarizeKicks(const std::vector<KickOutcome>& outcomes, const FitnessWeights& w) {
  KickStats s;
  std::vector<double> range, offset, fitness, contact, height;
  for (const auto& o : outcomes) {
    range.push_back(o.kick_range_m);
    offset.push_back(o.kick_offset_m);
    fitness.push_back(KickFitness(o, w));
    if (o.touched) contact.push_back(o.time_to_contact_s);
    s.falls += o.fell ? 1 : 0;
    s.misses += o.touched ? 0 : 1;
    height.push_back(o.max_ball_height_m);
    ++s.terminals[KickTerminalName(o.terminal)];
    s.goalie_touched += o.goalie_touched ? 1 : 0;
    s.goalie_dived += o.goalie_dived ? 1 : 0;
  }
  s.trials = static_cast<int>(outcomes.size());
  s.kick_range_m = core::Summarize(range);
  s.kick_offset_m = core::Summarize(offset);
  s.fitness = core::Summarize(fitness);
  s.time_to_contact_s = core::Summarize(contact);
  s.max_ball_height_m = core::Summarize(height);
  return s;
}

nlohmann::json KickStatsJson(const KickStats& s) {
  return {{"trials", s.trials},
          {"kick_range_m", core::SummaryToJson(s.kick_range_m)},
          {"kick_offset_m", core::SummaryToJson(s.kick_offset_m)},
          {"fitness", core::SummaryToJson(s.fitness)},
          {"falls", s.falls},
          {"misses", s.misses},
          {"time_to_contact_s", core::SummaryToJson(s.time_to_contact_s)},
          {"max_ball_height_m", core::SummaryToJson(s.max_ball_height_m)},
          {"terminals", s.terminals},
          {"goalie_touched", s.goalie_touched},
          {"goalie_dived", s.goalie_dived}};
}

nlohmann::json KickTrialJson(const KickOutcome& o, const Placement& p,
                                     double ball_radius_m) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  const Eigen::Vector3d& v = o.launch_velocity_W;
  nlohmann::json j;
  j["dx_m"] = p.dx_m;
  j["dy_m"] = p.dy_m;
  j["dyaw_deg"] = p.dyaw_deg;
  j["kick_range_m"] = o.kick_range_m;
  j["kick_offset_m"] = o.kick_offset_m;
  j["max_ball_height_m"] = o.max_ball_height_m;
  j["max_ball_centre_z_m"] = o.max_ball_height_m + ball_radius_m;
  if (o.ball_moved) {
    j["launch_speed_m_s"] = v.norm();
    j["launch_elevation_deg"] = std::atan2(v.z(), v.head<2>().norm()) * kDeg;
    j["launch_heading_deg"] = std::atan2(v.y(), v.x()) * kDeg;
    j["ball_moved_s"] = o.ball_moved_s;
  } else {
    j["launch_speed_m_s"] = nullptr;
    j["launch_elevation_deg"] = nullptr;
    j["launch_heading_deg"] = nullptr;
    j["ball_moved_s"] = nullptr;
  }
  j["time_to_contact_s"] = o.touched ? nlohmann::json(o.time_to_contact_s) : nullptr;
  j["touched"] = o.touched;
  j["fell"] = o.fell;
  j["terminal"] = KickTerminalName(o.terminal);
  return j;
}

}  // namespace sim
