// kicklab fidelity: issue 12's figures, kicklab beside the real server (rcssserver3d 0.7.3
// measurements in --reference): the `ut` kick at the server's 100 placements, `best` at its 20, the
// nominal, weak and strong kick traces and the dive trace, each with its target.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "sim/dive_trial.h"
#include "sim/kick_context.h"
#include "sim/kick_trace.h"
#include "sim/scenarios.h"
#include "sim/server_kicks.h"
#include "sim/trace_compare.h"
#include "tools/commands.h"

namespace tools {
namespace {

struct FidelityOptions {
  std::string reference = "tests/data/reference";
  int jobs = 0;
};

// "figure | server | kicklab | target | met"
void Row(const char* figure, double server, double kicklab, const char* target, bool met) {
  std::printf("  %-40s %10.3f %10.3f   %-22s %s\n", figure, server, kicklab, target,
              met ? "yes" : "NO");
}
void Header(const char* title) {
  std::printf("%s\n  %-40s %10s %10s   %-22s %s\n", title, "figure", "server", "kicklab", "target",
              "met");
}

std::vector<sim::ServerKick> Replay(const std::string& skill, double radius, double offset,
                                    const std::vector<sim::ServerKick>& server, int jobs) {
  sim::KickContextOptions o;
  o.skill = skill;
  sim::KickContext ctx(o);
  std::vector<sim::KickScenario> scenarios;
  for (const sim::ServerKick& k : server) {
    sim::KickScenario s;
    s.radius_m = radius;
    s.offset_m = offset;
    scenarios.push_back(sim::WithPlacement(s, k.placement));
  }
  const auto outcomes = sim::RunKicks(ctx, scenarios, jobs);
  std::vector<sim::ServerKick> out;
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    out.push_back(sim::AsServerKick(outcomes[i], server[i].placement, ctx.GetWorld().Ball().radius_m));
  return out;
}

// one recorded kick at a placement, as a trace
sim::Trace RecordedKick(const sim::Placement& p) {
  sim::KickContext ctx(sim::KickContextOptions{});
  sim::KickScenario s;
  s.record = true;
  const sim::KickOutcome o = ctx.Run(sim::WithPlacement(s, p));
  return sim::KickTrace(o, ctx.GetWorld().Model(), ctx.Setup().skill->StartCycle(),
                        ctx.GetWorld().Physics().step_s);
}

void Departures(const sim::TraceComparison& c) {
  std::printf("    first cycle over 2 mm / 1 deg (t_rel s):");
  for (const sim::BodyDifference& d : c.bodies) {
    std::printf(" %s ", d.body.c_str());
    if (d.position_crossed) std::printf("%.2f", d.first_position_t_s); else std::printf("-");
    std::printf("/");
    if (d.angle_crossed) std::printf("%.2f", d.first_angle_t_s); else std::printf("-");
  }
  std::printf("\n");
}

void CompareKickTrace(const char* title, const std::string& server_path, const sim::Placement& p,
                      bool targets) {
  const sim::Trace server = sim::ReadTrace(server_path);
  const sim::Trace mine = RecordedKick(p);
  const sim::TraceComparison c = sim::CompareTraces(server, mine, {});
  Header(title);
  const auto& ts = c.a.torso;
  const auto& tk = c.b.torso;
  const auto& ls = c.a.launch;
  const auto& lk = c.b.launch;
  if (ts.found && tk.found) {
    Row("torso x at t_rel 0 (m)", ts.p_W.x(), tk.p_W.x(), targets ? "within 0.002" : "-",
        std::abs(tk.p_W.x() - ts.p_W.x()) <= 0.002);
    Row("torso z at t_rel 0 (m)", ts.p_W.z(), tk.p_W.z(), targets ? "within 0.002" : "-",
        std::abs(tk.p_W.z() - ts.p_W.z()) <= 0.002);
    Row("torso pitch at t_rel 0 (deg)", ts.pitch_deg, tk.pitch_deg, targets ? "within 0.5" : "-",
        std::abs(tk.pitch_deg - ts.pitch_deg) <= 0.5);
  }
  if (ls.moved && lk.moved) {
    Row("ball first moved (t_rel s)", ls.t_rel_s, lk.t_rel_s, "-", std::abs(ls.t_rel_s - lk.t_rel_s) < 0.01);
    Row("launch speed (m/s)", ls.speed_m_s, lk.speed_m_s, targets ? "within 3 %" : "-",
        std::abs(lk.speed_m_s / ls.speed_m_s - 1) <= 0.03);
    Row("launch elevation (deg)", ls.elevation_deg, lk.elevation_deg, targets ? "within 3" : "-",
        std::abs(lk.elevation_deg - ls.elevation_deg) <= 3);
  }
  Row("highest ball centre z (m)", c.a.max_ball_z_m, c.b.max_ball_z_m, "-", true);
  Departures(c);
}

void Run(const FidelityOptions& o) {
  const std::string& R = o.reference;
  // 1. ut at the paper's stand, the server's 100 placements
  const auto su = sim::ReadServerUtKicks(R + "/simspark_ut_kicks100.csv");
  const auto ku = Replay("ut", 0.202, 0.053, su, o.jobs);
  const sim::KickFigures fs = sim::FiguresOf(su), fk = sim::FiguresOf(ku);
  const sim::PairedFigures pu = sim::Paired(su, ku);
  Header("ut at (0.202, 0.053), the server's 100 placements");
  Row("mean kickRange (m)", fs.range_m.mean, fk.range_m.mean, "within 0.1",
      std::abs(fk.range_m.mean - fs.range_m.mean) <= 0.1);
  Row("sd kickRange (m)", fs.range_m.sd, fk.range_m.sd, "within 0.15",
      std::abs(fk.range_m.sd - fs.range_m.sd) <= 0.15);
  Row("kicks below 4.5 m", fs.weak, fk.weak, "within 5", std::abs(fk.weak - fs.weak) <= 5);
  Row("their mean range (m)", fs.weak_range_m.mean, fk.weak_range_m.mean, "within 0.3",
      std::abs(fk.weak_range_m.mean - fs.weak_range_m.mean) <= 0.3);
  Row("their launch elevation (deg)", fs.weak_elevation_deg.mean, fk.weak_elevation_deg.mean, "-", true);
  Row("their launch speed (m/s)", fs.weak_speed_m_s.mean, fk.weak_speed_m_s.mean, "-", true);
  Row("mean launch speed (m/s)", fs.launch_speed_m_s.mean, fk.launch_speed_m_s.mean, "within 2 %",
      std::abs(fk.launch_speed_m_s.mean / fs.launch_speed_m_s.mean - 1) <= 0.02);
  Row("mean launch elevation (deg)", fs.launch_elevation_deg.mean, fk.launch_elevation_deg.mean, "-", true);
  Row("mean highest ball centre z (m)", fs.max_ball_z_m.mean, fk.max_ball_z_m.mean, "within 0.06",
      std::abs(fk.max_ball_z_m.mean - fs.max_ball_z_m.mean) <= 0.06);
  Row("mean first-move time (s)", fs.contact_s.mean, fk.contact_s.mean, "-", true);
  Row("range correlation, kick by kick", 1.0, pu.range_correlation, ">= 0.9",
      pu.range_correlation >= 0.9);
  Row("paired range difference mean (m)", 0.0, pu.range_difference_m.mean, "-", true);
  Row("paired range difference sd (m)", 0.0, pu.range_difference_m.sd, "-", true);
  std::printf("  weak on both %d, only on the server %d, only in kicklab %d\n", pu.weak_both,
              pu.weak_only_server, pu.weak_only_kicklab);

  // 2. best at (0.188, 0.081), the 20 placements
  const auto sb = sim::ReadServerBestKicks(R + "/simspark_best_R188_O081_runs.csv");
  const auto kb = Replay(R + "/simspark_best_kick.skl", 0.188, 0.081, sb, o.jobs);
  const sim::KickFigures bs = sim::FiguresOf(sb), bk = sim::FiguresOf(kb);
  const sim::PairedFigures pb = sim::Paired(sb, kb);
  Header("best at (0.188, 0.081), the server's 20 placements");
  Row("mean kickRange (m)", bs.range_m.mean, bk.range_m.mean, "-", true);
  Row("mean highest ball centre z (m)", bs.max_ball_z_m.mean, bk.max_ball_z_m.mean, "within 0.06",
      std::abs(bk.max_ball_z_m.mean - bs.max_ball_z_m.mean) <= 0.06);
  Row("mean launch speed (m/s)", bs.launch_speed_m_s.mean, bk.launch_speed_m_s.mean, "within 2 %",
      std::abs(bk.launch_speed_m_s.mean / bs.launch_speed_m_s.mean - 1) <= 0.02);
  Row("paired range difference (m)", 0.0, pb.range_difference_m.mean, "within 0.1",
      std::abs(pb.range_difference_m.mean) <= 0.1);
  Row("range correlation, kick by kick", 1.0, pb.range_correlation, "-", true);

  // 3. traces: nominal (targets), run 8 (weak), run 73 (strong)
  CompareKickTrace("ut nominal placement, trace", R + "/simspark_trace_ut_kick_nominal.csv", {}, true);
  CompareKickTrace("ut run 8 (weak on the server), trace", R + "/simspark_trace_ut_kick_weak_run8.csv",
                   su.at(8).placement, false);
  CompareKickTrace("ut run 73 (strong on the server), trace",
                   R + "/simspark_trace_ut_kick_strong_run73.csv", su.at(73).placement, false);

  // 4. the dive; the server's figures are those of its trace (reference README)
  auto world = sim::MakeDefaultWorld(1);
  sim::DiveTrialOptions d;
  d.trace_cycles_before = 5;
  d.reach_times_s = {0.2, 0.4, 0.6, 0.8};
  const sim::DiveTrialResult dr = sim::RunDiveTrial(*world, 0, sim::LoadGoalieSkills(world->Model()), d);
  Header("goalie dive left (goalie-dive.md)");
  Row("torso below 0.25 m (s)", 0.42, dr.torso_below_s, "within 0.02",
      dr.torso_below_s >= 0 && std::abs(dr.torso_below_s - 0.42) <= 0.02 + 1e-9);
  const double server_reach[] = {0.266, 0.556, 0.885, 0.970};
  for (int i = 0; i < 4; ++i) {
    char name[48];
    std::snprintf(name, sizeof name, "reach at %.1f s (m)", d.reach_times_s[i]);
    Row(name, server_reach[i], dr.reach_m[i], "within 0.03",
        std::abs(dr.reach_m[i] - server_reach[i]) <= 0.03);
  }
  const sim::Trace dive_mine =
      sim::TraceFromFrames(dr.trace, world->Model(), sim::DiveTraceBodies(), world->Physics().step_s);
  const sim::TraceComparison dc =
      sim::CompareTraces(sim::ReadTrace(R + "/simspark_trace_dive_nominal.csv"), dive_mine, {});
  Departures(dc);
}

}  // namespace

void AddFidelityCommand(CLI::App& app) {
  auto o = std::make_shared<FidelityOptions>();
  auto* cmd = app.add_subcommand(
      "fidelity", "replay the real server's kick placements, traces and dive; print every "
                  "figure of issue 12 beside the server's");
  cmd->add_option("--reference", o->reference,
                  "folder of the server measurements (default tests/data/reference)");
  cmd->add_option("--jobs", o->jobs, "worker processes (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->callback([o] { Run(*o); });
}

}  // namespace tools
