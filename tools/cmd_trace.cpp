// kicklab trace compare A.csv B.csv: two server-format traces (a kick or a dive from kicklab or
// the real server) compared cycle by cycle (sim/trace_compare.h).
#include <cstdio>

#include "sim/trace_compare.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct CompareOptions {
  std::string a, b;
  sim::TraceThresholds thresholds;
  bool json = false;
};

void PrintSummary(const char* name, const std::string& path, const sim::TraceSummary& s) {
  std::printf("%s %s\n", name, path.c_str());
  if (s.torso.found)
    std::printf("  torso at t_rel 0: (%.4f, %.4f, %.4f) m, pitch %.2f deg\n", s.torso.p_W.x(),
                s.torso.p_W.y(), s.torso.p_W.z(), s.torso.pitch_deg);
  if (s.launch.moved)
    std::printf("  ball launch at t_rel %.2f s: %.3f m/s, elevation %.2f deg, heading %.2f deg; "
                "highest centre z %.4f m\n",
                s.launch.t_rel_s, s.launch.speed_m_s, s.launch.elevation_deg,
                s.launch.heading_deg, s.max_ball_z_m);
  else
    std::printf("  the ball does not move\n");
}

void Compare(const CompareOptions& o) {
  RequireFinite("--threshold", o.thresholds.position_m);
  RequireFinite("--threshold-deg", o.thresholds.angle_deg);
  const sim::Trace a = sim::ReadTrace(o.a), b = sim::ReadTrace(o.b);
  const sim::TraceComparison c = sim::CompareTraces(a, b, o.thresholds);
  if (o.json) {
    std::printf("%s\n", sim::TraceComparisonJson(c).dump().c_str());
    return;
  }
  PrintSummary("a", o.a, c.a);
  PrintSummary("b", o.b, c.b);
  std::printf("per body (b - a), thresholds %.4g m and %.4g deg:\n", o.thresholds.position_m,
              o.thresholds.angle_deg);
  std::printf("  %-10s %6s %10s %7s %9s %7s %10s %10s\n", "body", "cycles", "max_pos_m", "at_s",
              "max_deg", "at_s", "pos_over_s", "deg_over_s");
  for (const sim::BodyDifference& d : c.bodies) {
    char pos[16] = "-", ang[16] = "-";
    if (d.position_crossed) std::snprintf(pos, sizeof pos, "%.2f", d.first_position_t_s);
    if (d.angle_crossed) std::snprintf(ang, sizeof ang, "%.2f", d.first_angle_t_s);
    std::printf("  %-10s %6d %10.5f %7.2f %9.3f %7.2f %10s %10s\n", d.body.c_str(), d.cycles,
                d.max_position_m, d.max_position_t_s, d.max_angle_deg, d.max_angle_t_s, pos, ang);
  }
  for (const auto& n : c.only_in_a) std::printf("  %s only in a\n", n.c_str());
  for (const auto& n : c.only_in_b) std::printf("  %s only in b\n", n.c_str());
}

}  // namespace

void AddTraceCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("trace", "server-format per-cycle traces");
  cmd->require_subcommand(1);
  auto o = std::make_shared<CompareOptions>();
  auto* cmp = cmd->add_subcommand(
      "compare", "compare two traces cycle by cycle: per body the largest position and "
                 "orientation difference and the first cycle over a threshold, the ball's launch");
  cmp->add_option("a", o->a, "first trace CSV")->required();
  cmp->add_option("b", o->b, "second trace CSV")->required();
  cmp->add_option("--threshold", o->thresholds.position_m,
                  "position difference, m (default 0.002)")->check(CLI::PositiveNumber);
  cmp->add_option("--threshold-deg", o->thresholds.angle_deg,
                  "orientation difference, deg (default 1)")->check(CLI::PositiveNumber);
  cmp->add_flag("--json", o->json, "print one JSON object");
  cmp->callback([o] { Compare(*o); });
}

}  // namespace tools
