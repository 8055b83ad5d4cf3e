#include "sim/server_kicks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/csv_reader.h"

namespace sim {

std::vector<ServerKick> ReadServerUtKicks(const std::string& path) {
  const CsvTable t = CsvTable::Read(
      path, {"run", "dx", "dy", "dyaw", "kickRange", "kickOffset", "t_contact", "zmax",
             "launch_speed", "launch_elev_deg", "launch_heading_deg", "contact_steps",
             "launch_end_speed", "launch_end_elev_deg", "launch_end_heading_deg", "fell_before",
             "fell_after", "torso_zmin"});
  std::vector<ServerKick> out;
  for (int r = 0; r < t.Rows(); ++r) {
    ServerKick k;
    k.placement = {t.Number(r, 1), t.Number(r, 2), t.Number(r, 3)};
    k.kick_range_m = t.Number(r, 4);
    k.kick_offset_m = t.Number(r, 5);
    k.contact_s = t.Number(r, 6);
    k.max_ball_z_m = t.Number(r, 7);
    k.launch_speed_m_s = t.Number(r, 8);
    k.has_elevation = true;
    k.launch_elevation_deg = t.Number(r, 9);
    out.push_back(k);
  }
  return out;
}

std::vector<ServerKick> ReadServerBestKicks(const std::string& path) {
  const CsvTable t = CsvTable::Read(
      path, {"run", "dx_m", "dy_m", "dyaw_deg", "kick_range_m", "kick_offset_m", "fell",
             "t_contact_s", "zmax_m", "v0_m_s"});
  std::vector<ServerKick> out;
  for (int r = 0; r < t.Rows(); ++r) {
    ServerKick k;
    k.placement = {t.Number(r, 1), t.Number(r, 2), t.Number(r, 3)};
    k.kick_range_m = t.Number(r, 4);
    k.kick_offset_m = t.Number(r, 5);
    k.contact_s = t.Number(r, 7);
    k.max_ball_z_m = t.Number(r, 8);
    k.launch_speed_m_s = t.Number(r, 9);
    out.push_back(k);
  }
  return out;
}

std::vector<ServerStandKicks> ReadServerStandKicks(const std::string& path) {
  const CsvTable t = CsvTable::Read(path, {"radius_m", "offset_m", "dx_m", "dy_m", "dyaw_deg",
                                           "kick_range_m", "kick_offset_m"});
  std::vector<ServerStandKicks> out;
  for (int r = 0; r < t.Rows(); ++r) {
    const double radius = t.Number(r, 0), offset = t.Number(r, 1);
    auto it = std::find_if(out.begin(), out.end(), [&](const ServerStandKicks& s) {
      return s.radius_m == radius && s.offset_m == offset;
    });
    if (it == out.end()) it = out.insert(out.end(), ServerStandKicks{radius, offset, {}});
    ServerKick k;
    k.placement = {t.Number(r, 2), t.Number(r, 3), t.Number(r, 4)};
    k.kick_range_m = t.Number(r, 5);
    k.kick_offset_m = t.Number(r, 6);
    it->kicks.push_back(k);
  }
  return out;
}

KickFigures FiguresOf(const std::vector<ServerKick>& kicks) {
  std::vector<double> range, z, speed, elev, contact, wr, we, ws;
  KickFigures f;
  for (const ServerKick& k : kicks) {
    range.push_back(k.kick_range_m);
    z.push_back(k.max_ball_z_m);
    speed.push_back(k.launch_speed_m_s);
    if (k.has_elevation) elev.push_back(k.launch_elevation_deg);
    contact.push_back(k.contact_s);
    if (k.kick_range_m < kWeakBelowM) {
      ++f.weak;
      wr.push_back(k.kick_range_m);
      ws.push_back(k.launch_speed_m_s);
      if (k.has_elevation) we.push_back(k.launch_elevation_deg);
    }
  }
  f.range_m = core::Summarize(range);
  f.max_ball_z_m = core::Summarize(z);
  f.launch_speed_m_s = core::Summarize(speed);
  f.launch_elevation_deg = core::Summarize(elev);
  f.contact_s = core::Summarize(contact);
  f.weak_range_m = core::Summarize(wr);
  f.weak_elevation_deg = core::Summarize(we);
  f.weak_speed_m_s = core::Summarize(ws);
  return f;
}

ServerKick AsServerKick(const KickOutcome& o, const Placement& p, double ball_radius_m) {
  ServerKick k;
  k.placement = p;
  k.kick_range_m = o.kick_range_m;
  k.kick_offset_m = o.kick_offset_m;
  k.max_ball_z_m = o.max_ball_height_m + ball_radius_m;
  const Eigen::Vector3d& v = o.launch_velocity_W;
  k.launch_speed_m_s = v.norm();
  k.has_elevation = true;
  k.launch_elevation_deg = std::atan2(v.z(), v.head<2>().norm()) * 180.0 / 3.14159265358979323846;
  k.contact_s = o.ball_moved_s;
  return k;
}

PairedFigures Paired(const std::vector<ServerKick>& s, const std::vector<ServerKick>& k) {
  if (s.size() != k.size()) throw std::logic_error("paired kick figures: lists differ in length");
  PairedFigures f;
  std::vector<double> diff, a, b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    diff.push_back(k[i].kick_range_m - s[i].kick_range_m);
    a.push_back(s[i].kick_range_m);
    b.push_back(k[i].kick_range_m);
    const bool ws = s[i].kick_range_m < kWeakBelowM, wk = k[i].kick_range_m < kWeakBelowM;
    f.weak_both += ws && wk;
    f.weak_only_server += ws && !wk;
    f.weak_only_kicklab += wk && !ws;
  }
  f.range_difference_m = core::Summarize(diff);
  const core::Summary sa = core::Summarize(a), sb = core::Summarize(b);
  double cov = 0;
  for (std::size_t i = 0; i < a.size(); ++i) cov += (a[i] - sa.mean) * (b[i] - sb.mean);
  cov /= static_cast<double>(a.size()) - 1.0;
  f.range_correlation = cov / (sa.sd * sb.sd);
  return f;
}

}  // namespace sim
