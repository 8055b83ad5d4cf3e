#include "sim/fidelity.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim/dive_run.h"
#include "sim/kick_context.h"
#include "sim/kick_trace.h"

namespace sim {
namespace {

// the server's dive, from its trace (reference README), at FidelityDiveOptions' reach times
constexpr double kServerBelowS = 0.42;
constexpr double kServerReachM[] = {0.266, 0.556, 0.885, 0.970};

void Rows(FidelityReport& report, const std::vector<FidelityRow>& rows) {
  for (const FidelityRow& r : rows) report.Row(r);
}

void CompareKickTrace(FidelityReport& report, const std::string& title,
                      const std::string& server_path, const Placement& p, bool targets) {
  const Trace server = ReadTrace(server_path);
  KickContext ctx(KickContextOptions{});
  const Trace mine = RecordKick(ctx, WithPlacement(KickScenario{}, p)).trace;
  const TraceComparison c = CompareTraces(server, mine, {});
  report.Section(title);
  Rows(report, KickTraceRows(c, targets));
  report.Departures(c);
}

}  // namespace

std::vector<ServerKick> ReplayServerKicks(const std::string& skill, double radius_m, double offset_m,
                                          const std::vector<ServerKick>& server, int jobs) {
  KickContextOptions o;
  o.skill = skill;
  KickContext ctx(o);
  std::vector<KickScenario> scenarios;
  for (const ServerKick& k : server) {
    KickScenario s;
    s.radius_m = radius_m;
    s.offset_m = offset_m;
    scenarios.push_back(WithPlacement(s, k.placement));
  }
  const auto outcomes = RunKicks(ctx, scenarios, jobs);
  std::vector<ServerKick> out;
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    out.push_back(AsServerKick(outcomes[i], server[i].placement, ctx.GetWorld().Ball().radius_m));
  return out;
}

std::vector<FidelityRow> UtKickRows(const std::vector<ServerKick>& server,
                                    const std::vector<ServerKick>& kicklab) {
  const KickFigures fs = FiguresOf(server), fk = FiguresOf(kicklab);
  const PairedFigures p = Paired(server, kicklab);
  return {
      {"mean kickRange (m)", fs.range_m.mean, fk.range_m.mean, "within 0.1",
       std::abs(fk.range_m.mean - fs.range_m.mean) <= 0.1},
      {"sd kickRange (m)", fs.range_m.sd, fk.range_m.sd, "within 0.15",
       std::abs(fk.range_m.sd - fs.range_m.sd) <= 0.15},
      {"kicks below 4.5 m", static_cast<double>(fs.weak), static_cast<double>(fk.weak), "within 5",
       std::abs(fk.weak - fs.weak) <= 5},
      {"their mean range (m)", fs.weak_range_m.mean, fk.weak_range_m.mean, "within 0.3",
       std::abs(fk.weak_range_m.mean - fs.weak_range_m.mean) <= 0.3},
      {"their launch elevation (deg)", fs.weak_elevation_deg.mean, fk.weak_elevation_deg.mean, "-",
       true},
      {"their launch speed (m/s)", fs.weak_speed_m_s.mean, fk.weak_speed_m_s.mean, "-", true},
      {"mean launch speed (m/s)", fs.launch_speed_m_s.mean, fk.launch_speed_m_s.mean, "within 2 %",
       std::abs(fk.launch_speed_m_s.mean / fs.launch_speed_m_s.mean - 1) <= 0.02},
      {"mean launch elevation (deg)", fs.launch_elevation_deg.mean, fk.launch_elevation_deg.mean,
       "-", true},
      {"mean highest ball centre z (m)", fs.max_ball_z_m.mean, fk.max_ball_z_m.mean, "within 0.06",
       std::abs(fk.max_ball_z_m.mean - fs.max_ball_z_m.mean) <= 0.06},
      {"mean first-move time (s)", fs.contact_s.mean, fk.contact_s.mean, "-", true},
      {"range correlation, kick by kick", 1.0, p.range_correlation, ">= 0.9",
       p.range_correlation >= 0.9},
      {"paired range difference mean (m)", 0.0, p.range_difference_m.mean, "-", true},
      {"paired range difference sd (m)", 0.0, p.range_difference_m.sd, "-", true},
  };
}

std::vector<FidelityRow> BestKickRows(const std::vector<ServerKick>& server,
                                      const std::vector<ServerKick>& kicklab) {
  const KickFigures bs = FiguresOf(server), bk = FiguresOf(kicklab);
  const PairedFigures p = Paired(server, kicklab);
  return {
      {"mean kickRange (m)", bs.range_m.mean, bk.range_m.mean, "-", true},
      {"mean highest ball centre z (m)", bs.max_ball_z_m.mean, bk.max_ball_z_m.mean, "within 0.06",
       std::abs(bk.max_ball_z_m.mean - bs.max_ball_z_m.mean) <= 0.06},
      {"mean launch speed (m/s)", bs.launch_speed_m_s.mean, bk.launch_speed_m_s.mean, "within 2 %",
       std::abs(bk.launch_speed_m_s.mean / bs.launch_speed_m_s.mean - 1) <= 0.02},
      {"paired range difference (m)", 0.0, p.range_difference_m.mean, "within 0.1",
       std::abs(p.range_difference_m.mean) <= 0.1},
      {"range correlation, kick by kick", 1.0, p.range_correlation, "-", true},
  };
}

FidelityRow OtherStandRow(const ServerStandKicks& server, const std::vector<ServerKick>& kicklab) {
  const double s = FiguresOf(server.kicks).range_m.mean, k = FiguresOf(kicklab).range_m.mean;
  char figure[64];
  std::snprintf(figure, sizeof figure, "mean kickRange at (%.3f, %.3f) (m)", server.radius_m,
                server.offset_m);
  return {figure, s, k, "within 10 %", std::abs(k / s - 1) <= 0.10};
}

std::vector<FidelityRow> KickTraceRows(const TraceComparison& c, bool targets) {
  std::vector<FidelityRow> rows;
  const auto& ts = c.a.torso;
  const auto& tk = c.b.torso;
  const auto& ls = c.a.launch;
  const auto& lk = c.b.launch;
  auto target = [targets](const char* t) { return std::string(targets ? t : "-"); };
  if (ts.found && tk.found) {
    rows.push_back({"torso x at t_rel 0 (m)", ts.p_W.x(), tk.p_W.x(), target("within 0.002"),
                    std::abs(tk.p_W.x() - ts.p_W.x()) <= 0.002});
    rows.push_back({"torso z at t_rel 0 (m)", ts.p_W.z(), tk.p_W.z(), target("within 0.002"),
                    std::abs(tk.p_W.z() - ts.p_W.z()) <= 0.002});
    rows.push_back({"torso pitch at t_rel 0 (deg)", ts.pitch_deg, tk.pitch_deg,
                    target("within 0.5"), std::abs(tk.pitch_deg - ts.pitch_deg) <= 0.5});
  }
  if (ls.moved && lk.moved) {
    rows.push_back({"ball first moved (t_rel s)", ls.t_rel_s, lk.t_rel_s, "-",
                    std::abs(ls.t_rel_s - lk.t_rel_s) < 0.01});
    rows.push_back({"launch speed (m/s)", ls.speed_m_s, lk.speed_m_s, target("within 3 %"),
                    std::abs(lk.speed_m_s / ls.speed_m_s - 1) <= 0.03});
    rows.push_back({"launch elevation (deg)", ls.elevation_deg, lk.elevation_deg,
                    target("within 3"), std::abs(lk.elevation_deg - ls.elevation_deg) <= 3});
  }
  rows.push_back({"highest ball centre z (m)", c.a.max_ball_z_m, c.b.max_ball_z_m, "-", true});
  return rows;
}

DiveTrialOptions FidelityDiveOptions() {
  DiveTrialOptions d;
  d.trace_cycles_before = kDiveTraceCyclesBefore;
  d.reach_times_s = {0.2, 0.4, 0.6, 0.8};
  return d;
}

std::vector<FidelityRow> DiveRows(const DiveTrialResult& dive, const DiveTrialOptions& options) {
  std::vector<FidelityRow> rows;
  rows.push_back({"torso below 0.25 m (s)", kServerBelowS, dive.torso_below_s, "within 0.02",
                  dive.torso_below_s >= 0 &&
                      std::abs(dive.torso_below_s - kServerBelowS) <= 0.02 + 1e-9});
  for (int i = 0; i < 4; ++i) {
    char name[48];
    std::snprintf(name, sizeof name, "reach at %.1f s (m)", options.reach_times_s[i]);
    rows.push_back({name, kServerReachM[i], dive.reach_m[i], "within 0.03",
                    std::abs(dive.reach_m[i] - kServerReachM[i]) <= 0.03});
  }
  return rows;
}

namespace {
void OtherStands(FidelityReport& report, const std::string& title, const std::string& skill,
                 const std::string& path, int jobs) {
  const std::vector<ServerStandKicks> stands = ReadServerStandKicks(path);
  report.Section(title);
  for (const ServerStandKicks& stand : stands) {
    const auto mine = ReplayServerKicks(skill, stand.radius_m, stand.offset_m, stand.kicks, jobs);
    report.Row(OtherStandRow(stand, mine));
  }
}
}  // namespace

void RunFidelity(const std::string& reference_dir, int jobs, FidelityReport& report) {
  const std::string& R = reference_dir;
  // 1. ut at the paper's stand, the server's 100 placements
  const auto su = ReadServerUtKicks(R + "/simspark_ut_kicks100.csv");
  const auto ku = ReplayServerKicks("ut", 0.202, 0.053, su, jobs);
  report.Section("ut at (0.202, 0.053), the server's 100 placements");
  Rows(report, UtKickRows(su, ku));
  report.WeakKicks(Paired(su, ku));

  // 2. best at (0.188, 0.081), the 20 placements
  const auto sb = ReadServerBestKicks(R + "/simspark_best_R188_O081_runs.csv");
  const auto kb = ReplayServerKicks(R + "/simspark_best_kick.skl", 0.188, 0.081, sb, jobs);
  report.Section("best at (0.188, 0.081), the server's 20 placements");
  Rows(report, BestKickRows(sb, kb));

  // 3. traces: nominal (targets), run 8 (weak), run 73 (strong)
  CompareKickTrace(report, "ut nominal placement, trace",
                   R + "/simspark_trace_ut_kick_nominal.csv", {}, true);
  CompareKickTrace(report, "ut run 8 (weak on the server), trace",
                   R + "/simspark_trace_ut_kick_weak_run8.csv", su.at(8).placement, false);
  CompareKickTrace(report, "ut run 73 (strong on the server), trace",
                   R + "/simspark_trace_ut_kick_strong_run73.csv", su.at(73).placement, false);

  // 4. ut and best at stands the other measurements do not have
  OtherStands(report, "ut at three other stands, 15 placements each (oracle_ut_other_stands.csv)",
              "ut", R + "/oracle_ut_other_stands.csv", jobs);
  OtherStands(report,
              "best at two other stands, 15 placements each (oracle_best_other_stands.csv)",
              R + "/simspark_best_kick.skl", R + "/oracle_best_other_stands.csv", jobs);

  // 5. the dive; the server's figures are those of its trace
  const DiveTrialOptions d = FidelityDiveOptions();
  const DiveRun dive = RunDefaultDive(d);
  report.Section("goalie dive left (goalie-dive.md)");
  Rows(report, DiveRows(dive.result, d));
  const TraceComparison dc = CompareTraces(ReadTrace(R + "/simspark_trace_dive_nominal.csv"),
                                           DiveTrace(dive, kDiveTraceCyclesBefore), {});
  report.Departures(dc);
}

}  // namespace sim
