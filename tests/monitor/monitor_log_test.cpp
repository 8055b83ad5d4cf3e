// The monitor-log writer against rcssserver3d 0.7.3's own logs (tests/data/reference): the server's
// logs parse with the reader in monitor_log_reader.h, kicklab's logs of the same setups parse too and
// have the server's scene tree, and the poses read back from kicklab's logs are the world's states
// within the server's 0.005 change rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unistd.h>

#include "core/atomic_file.h"
#include "monitor/episode_log.h"
#include "core/error.h"
#include "sim/kick_context.h"
#include "sim/kick_trace.h"
#include "sim/scenarios.h"
#include "tests/monitor/monitor_log_reader.h"

namespace {

using monitor_test::Line;
using monitor_test::Node;

const std::string kRef = std::string(KICKLAB_TEST_DATA) + "/reference/";

std::vector<Line> ReadLog(const std::string& path) {
  return monitor_test::ParseLog(monitor::ReadMonitorLog(path));
}

std::vector<std::string> Outline(const std::vector<Node>& nodes) {
  std::vector<std::string> out;
  monitor_test::Outline(nodes, 0, out);
  return out;
}

std::vector<int> FullLines(const std::vector<Line>& lines) {
  std::vector<int> full;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].full) full.push_back(static_cast<int>(i) + 1);
  return full;
}

// every transform's matrix, in tree order
void Matrices(const std::vector<Node>& nodes, std::vector<std::array<double, 16>>& out) {
  for (const Node& n : nodes) {
    if (n.kind == "TRF") out.push_back(n.matrix);
    Matrices(n.children, out);
  }
}

double MaxDiff(const std::array<double, 16>& a, const Eigen::Matrix4d& b) {
  double d = 0;
  for (int i = 0; i < 16; ++i) d = std::max(d, std::abs(a[i] - b(i % 4, i / 4)));
  return d;
}

// the ball's transform's number in tree order: after every transform of the roots before it
std::size_t BallTransform(const Line& full) {
  std::size_t n = 0;
  for (const Node& root : full.nodes) {
    if (!root.children.empty() && !root.children[0].attributes.empty() &&
        root.children[0].attributes[1] == "(load models/soccerball.obj)")
      return n;
    std::vector<std::array<double, 16>> m;
    Matrices({root}, m);
    n += m.size();
  }
  throw std::runtime_error("no ball in the scene");
}

// the nominal `ut` kick of the reference logs: the paper's stand, ball at the centre, no placement
// error, a standing goalie of the other team at (14.5, 0); recorded every cycle
struct NominalKick {
  std::unique_ptr<sim::KickContext> ctx;
  sim::KickOutcome outcome;
};
const NominalKick& Nominal() {
  static const NominalKick k = [] {
    NominalKick n;
    sim::KickContextOptions o;
    o.skill = "ut";
    o.goalie = sim::GoalieMode::kStanding;
    n.ctx = std::make_unique<sim::KickContext>(o);
    sim::KickScenario s;
    s.noise = {0, 0};
    s.record = true;
    n.outcome = n.ctx->Run(s);
    return n;
  }();
  return k;
}

monitor::EpisodeLogOptions KickLogOptions(int stride) {
  monitor::EpisodeLogOptions o;
  o.robots = {{true, 1}, {false, 1}};
  o.team_left = "A";  // the server's logs name the teams A and B
  o.team_right = "B";
  o.stride = stride;
  return o;
}

std::string NominalLog(int stride) {
  const NominalKick& k = Nominal();
  sim::World& w = k.ctx->GetWorld();
  monitor::EpisodeLog log(w.Model(), w.Field(), w.Ball(), KickLogOptions(stride));
  log.AddKick(k.outcome);
  return log.Writer().Text();
}

// ---- the server's own logs ----

TEST(ReferenceMonitorLogs, ParseWithTheirMeasuredShape) {
  const auto kick = ReadLog(kRef + "simspark_monitor_kick.log.gz");
  ASSERT_EQ(kick.size(), 32u);
  EXPECT_EQ(FullLines(kick), (std::vector<int>{1, 2, 18}));
  EXPECT_EQ(monitor_test::CountNodes(kick[0].nodes), 116);  // the striker only
  for (std::size_t i = 1; i < kick.size(); ++i) EXPECT_EQ(monitor_test::CountNodes(kick[i].nodes), 171);
  EXPECT_EQ(kick[0].Predicate("FieldLength"), std::vector<std::string>{"30"});
  EXPECT_EQ(kick[1].Predicate("team_right"), std::vector<std::string>{"B"});
  for (const Line& l : kick)
    if (!l.full) {
      EXPECT_EQ(l.predicates.size(), 1u);  // time only
    }

  const auto kick02 = ReadLog(kRef + "simspark_monitor_kick_step0.02.log.gz");
  ASSERT_EQ(kick02.size(), 310u);
  EXPECT_EQ(FullLines(kick02), (std::vector<int>{1, 2, 3, 6, 12, 13, 16, 167}));
  const auto dive = ReadLog(kRef + "simspark_monitor_dive_step0.02.log.gz");
  ASSERT_EQ(dive.size(), 160u);
  EXPECT_EQ(FullLines(dive), (std::vector<int>{1, 2, 3, 6, 157}));
  // in steady play a diff repeats the full state's tree: 150 diffs between two full states
  std::vector<std::array<double, 16>> m;
  for (int i = 5; i < 160; ++i) {
    std::size_t k = 0;
    monitor_test::Track(dive[5].nodes, dive[i].nodes, m, k);
  }
}

TEST(ReferenceMonitorLogs, RobotSubtreeIsTheNodeTreeFile) {
  // the node tree file: two spaces per level, "TRF (SLT ..16..)" or a mesh with its attributes
  std::ifstream in(kRef + "simspark_monitor_robot_node_tree.txt");
  std::vector<std::string> expected;
  std::string text;
  while (std::getline(in, text)) {
    if (text.empty() || text[0] == '#') continue;
    const std::size_t indent = text.find_first_not_of(' ');
    std::string body = text.substr(indent);
    if (body.rfind("TRF", 0) == 0) body = "TRF";
    // the reader's canonical text: "kind (a b) (c d)"
    std::string canon;
    for (std::size_t i = 0; i < body.size(); ++i) {
      if (body[i] == '(' && i > 0 && body[i - 1] != ' ') canon += ' ';
      canon += body[i];
    }
    expected.push_back(std::to_string(indent / 2) + " " + canon);
  }
  ASSERT_EQ(expected.size(), 55u);
  const auto kick = ReadLog(kRef + "simspark_monitor_kick.log.gz");
  const Node& striker = kick[0].nodes.back();
  EXPECT_EQ(Outline({striker}), expected);
}

// ---- kicklab's logs of the same setups ----

TEST(MonitorLog, KickSceneHasTheServersTreeAndStaticMatrices) {
  const auto ours = monitor_test::ParseLog(NominalLog(10));
  const auto server = ReadLog(kRef + "simspark_monitor_kick.log.gz");
  const Line& a = ours[0];
  const Line& b = server[17];  // the server's last full state: both robots, in play
  ASSERT_TRUE(a.full);
  EXPECT_EQ(Outline(a.nodes), Outline(b.nodes));  // node order, kinds, mesh names, materials
  // the same predicates in the same order, with the same field and rule values
  ASSERT_EQ(a.predicates.size(), b.predicates.size());
  for (std::size_t i = 0; i < a.predicates.size(); ++i) {
    EXPECT_EQ(a.predicates[i].items[0].atom, b.predicates[i].items[0].atom);
    if (a.predicates[i].items[0].atom != "time") {
      EXPECT_EQ(a.predicates[i].Text(), b.predicates[i].Text());
    }
  }
  // every transform outside the ball and the robots, and the fixed mesh transforms inside the
  // robots, equal the server's up to its float rounding
  const std::size_t roots = a.nodes.size();
  ASSERT_EQ(roots, b.nodes.size());
  std::vector<std::array<double, 16>> ma, mb;
  Matrices(std::vector<Node>(a.nodes.begin(), a.nodes.end() - 3), ma);
  Matrices(std::vector<Node>(b.nodes.begin(), b.nodes.end() - 3), mb);
  for (std::size_t r = roots - 2; r < roots; ++r) {
    for (int body : {0, 2}) {  // torso, head: their mesh turn; the torso's selection ring
      const Node& na = a.nodes[r].children[body];
      const Node& nb = b.nodes[r].children[body];
      for (std::size_t c = 0; c < na.children.size(); ++c)
        if (na.children[c].kind == "TRF") {
          ma.push_back(na.children[c].matrix);
          mb.push_back(nb.children[c].matrix);
        }
    }
  }
  ASSERT_EQ(ma.size(), mb.size());
  ASSERT_GT(ma.size(), 40u);
  for (std::size_t i = 0; i < ma.size(); ++i)
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(ma[i][k], mb[i][k], 1e-6) << "transform " << i << " entry " << k;
  // the next lines have the server's kinds: diffs with the time only, a full state every 3.2 s
  for (std::size_t i = 1; i < ours.size() - 1; ++i) {
    if (ours[i].full) continue;
    EXPECT_EQ(ours[i].predicates.size(), 1u) << "line " << i + 1;
  }
  EXPECT_FALSE(ours[1].full);
  EXPECT_TRUE(ours[16].full);
}

TEST(MonitorLog, BodyFramesMatchTheServersAtTheZeroPose) {
  // the server's first full state shows the striker as `init` left it, every joint at zero, torso
  // at (-14.2, 9.2, 0.376474) facing +x; kicklab's beam to the same pose must print the same
  // matrices for all 25 bodies
  const auto server = ReadLog(kRef + "simspark_monitor_kick.log.gz");
  auto world = sim::MakeDefaultWorld(1);
  world->PlaceRobot(0, -14.2, 9.2, 0.0, 0.376474);
  monitor::MonitorLogWriter writer(
      monitor::BuildServerScene(world->Model(), world->Field(), world->Ball(), {{true, 1}}),
      {world->Field(), world->Ball(), "A", ""});
  monitor::Frame f;
  f.robots.push_back(world->BodyPoses(0));
  f.ball.translation() = world->BallPosition();
  writer.Add(f);
  const auto ours = monitor_test::ParseLog(writer.Text());
  const Node& a = ours[0].nodes.back();
  const Node& b = server[0].nodes.back();
  ASSERT_EQ(a.children.size(), 25u);
  ASSERT_EQ(b.children.size(), 25u);
  for (std::size_t i = 0; i < 25; ++i) {
    Eigen::Matrix4d mb;
    for (int k = 0; k < 16; ++k) mb(k % 4, k / 4) = b.children[i].matrix[k];
    // float rounding at |x| = 14: ~1e-6; the server's tiny off-axis terms: < 1e-5
    EXPECT_LT(MaxDiff(a.children[i].matrix, mb), 2e-5) << monitor::ServerBodyOrder()[i];
  }
}

TEST(MonitorLog, PosesReadBackAreTheWorldsWithinTheChangeRule) {
  const NominalKick& k = Nominal();
  const sim::KickOutcome& o = k.outcome;
  const auto& model = k.ctx->GetWorld().Model();
  for (int stride : {1, 10}) {
    const auto lines = monitor_test::ParseLog(NominalLog(stride));
    std::vector<std::array<double, 16>> current;
    std::size_t tree_line = 0;
    double worst = 0;
    for (std::size_t li = 0; li < lines.size(); ++li) {
      if (lines[li].full) tree_line = li;
      const auto before = current;
      std::size_t t = 0;
      monitor_test::Track(lines[tree_line].nodes, lines[li].nodes, current, t);
      if (!lines[li].full) {
        // a diff resends exactly the matrices that moved more than 0.005 since last sent
        int printed = 0, moved = 0;
        std::function<void(const std::vector<Node>&)> count = [&](const std::vector<Node>& ns) {
          for (const Node& n : ns) {
            printed += n.has_matrix ? 1 : 0;
            count(n.children);
          }
        };
        count(lines[li].nodes);
        for (std::size_t i = 0; i < current.size(); ++i) {
          double d = 0;
          for (int e = 0; e < 16; ++e) d = std::max(d, std::abs(current[i][e] - before[i][e]));
          if (d > 0) {
            ++moved;
            EXPECT_GT(d, 0.005 - 5e-5) << "line " << li + 1 << " transform " << i;
          }
        }
        EXPECT_EQ(printed, moved) << "line " << li + 1;
      }
      const double time = std::stod(lines[li].Predicate("time")[0]);
      const int c = static_cast<int>(std::lround(time / 0.02)) - 1;
      ASSERT_GE(c, 0);
      ASSERT_LT(c, static_cast<int>(o.ball_path.size()));
      // the transforms in tree order: the static ones (lights .. landmarks), the ball, then per
      // robot its top transform and bodies (the torso's and head's fixed children among them)
      std::size_t ti = BallTransform(lines[0]);
      Eigen::Isometry3d X_ball = Eigen::Isometry3d::Identity();
      X_ball.linear() = o.ball_orientation[c].toRotationMatrix();
      X_ball.translation() = o.ball_path[c];
      worst = std::max(worst, MaxDiff(current[ti++], X_ball.matrix()));
      for (const auto* poses : {&o.striker_poses[c], &o.goalie_poses[c]}) {
        ++ti;  // the robot's top transform
        for (const std::string& name : monitor::ServerBodyOrder()) {
          const int b = model.FindBody(name);
          worst = std::max(worst, MaxDiff(current[ti], monitor::ServerBodyMatrix((*poses)[b])));
          ++ti;
          if (name == "torso") ti += 2;
          if (name == "head") ti += 1;
        }
      }
      ASSERT_EQ(ti, current.size());
    }
    // 6 significant digits round values near |x| = 14.5 (the goalie) to 5e-5
    EXPECT_LE(worst, 0.005 + 5e-5) << "stride " << stride;
    std::printf("stride %d: %zu lines, largest matrix entry error %.6f\n", stride, lines.size(), worst);
  }
}

TEST(MonitorLog, BallPathReadBackWithin5mmOfTheRecordedPath) {
  // the recorded path (KickOutcome::ball_path) over every cycle; the next test holds the log to the
  // server-format trace that `kicklab kick --trace` writes
  const NominalKick& k = Nominal();
  const auto lines = monitor_test::ParseLog(NominalLog(1));
  ASSERT_EQ(lines.size(), k.outcome.ball_path.size());
  std::vector<std::array<double, 16>> current;
  std::size_t tree_line = 0;
  double worst_axis = 0, worst_dist = 0;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    if (lines[li].full) tree_line = li;
    std::size_t t = 0;
    monitor_test::Track(lines[tree_line].nodes, lines[li].nodes, current, t);
    const auto& m = current[BallTransform(lines[0])];
    const Eigen::Vector3d p(m[12], m[13], m[14]);
    const Eigen::Vector3d e = p - k.outcome.ball_path[li];
    worst_axis = std::max(worst_axis, e.cwiseAbs().maxCoeff());
    worst_dist = std::max(worst_dist, e.norm());
  }
  std::printf("ball path from the log: largest error %.2e m per axis, %.2e m in distance, over %zu "
              "cycles (kick range %.3f m)\n", worst_axis, worst_dist, lines.size(),
              k.outcome.kick_range_m);
  EXPECT_GT(k.outcome.kick_range_m, 3.0);  // it was a kick, not a ball at rest
  EXPECT_LE(worst_dist, 0.005);
}

TEST(MonitorLog, BallPathReadBackWithin5mmOfTheKickTrace) {
  // `kicklab kick --trace` writes sim::KickTrace of the recorded kick; its ball rows and the log's
  // lines are matched by time (both the state after the step, t = 0 at the placement)
  const NominalKick& k = Nominal();
  const sim::World& w = k.ctx->GetWorld();
  const sim::Trace trace = sim::KickTrace(k.outcome, w.Model(), k.ctx->Setup().skill->StartCycle(),
                                          w.Physics().step_s);
  const auto lines = monitor_test::ParseLog(NominalLog(1));
  std::vector<std::array<double, 16>> current;
  std::vector<Eigen::Vector3d> logged;
  std::vector<double> logged_t;
  std::size_t tree_line = 0;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    if (lines[li].full) tree_line = li;
    std::size_t t = 0;
    monitor_test::Track(lines[tree_line].nodes, lines[li].nodes, current, t);
    const auto& m = current[BallTransform(lines[0])];
    logged.emplace_back(m[12], m[13], m[14]);
    logged_t.push_back(std::stod(lines[li].Predicate("time")[0]));
  }
  int matched = 0;
  double worst = 0;
  for (const sim::TraceRow& row : trace.rows) {
    if (row.body != "ball") continue;
    for (std::size_t li = 0; li < logged.size(); ++li) {
      if (std::abs(logged_t[li] - row.t_s) > 1e-6) continue;
      worst = std::max(worst, (logged[li] - row.p_W).norm());
      ++matched;
    }
  }
  // the trace runs from 10 cycles before the first kick frame to 60 after the ball moved
  EXPECT_GT(matched, 100);
  EXPECT_LE(worst, 0.005);
}

TEST(MonitorLog, FullStatesComeEveryThreeSecondsAndTheLastCycleIsLogged) {
  const std::size_t n = Nominal().outcome.ball_path.size();
  ASSERT_GT(n, 400u);  // long enough for two full states
  const auto every = monitor_test::ParseLog(NominalLog(1));
  ASSERT_EQ(every.size(), n);
  std::vector<int> expected;
  for (std::size_t i = 1; i <= n; i += 151) expected.push_back(static_cast<int>(i));
  EXPECT_EQ(FullLines(every), expected);  // 150 diffs between, as the server at 0.02 s
  const auto tenth = monitor_test::ParseLog(NominalLog(10));
  EXPECT_EQ(tenth.size(), (n - 1) / 10 + 1 + ((n - 1) % 10 != 0 ? 1 : 0));
  expected.clear();
  for (std::size_t i = 1; i <= tenth.size(); i += 16) expected.push_back(static_cast<int>(i));
  EXPECT_EQ(FullLines(tenth), expected);  // 15 diffs between, as the server at 0.2 s
  char last[32];
  std::snprintf(last, sizeof last, "%g", static_cast<float>(n * 0.02));
  EXPECT_EQ(tenth.back().Predicate("time")[0], last);
}

TEST(MonitorLog, KickEndsInTheServersPlayModes) {
  const sim::FieldSpec f;
  const sim::BallSpec b;
  auto end = [&](sim::KickTerminal t, Eigen::Vector3d p, bool goalie) {
    sim::KickOutcome o;
    o.terminal = t;
    o.ball_final = p;
    o.goalie_touched = goalie;
    return monitor::KickEndOf(o, f, b);
  };
  EXPECT_EQ(end(sim::KickTerminal::kGoal, {15.1, 0, 0.04}, false).play_mode, monitor::kGoalLeft);
  EXPECT_EQ(end(sim::KickTerminal::kGoal, {15.1, 0, 0.04}, false).goals_left, 1);
  EXPECT_EQ(end(sim::KickTerminal::kOwnGoal, {-15.1, 0, 0.04}, false).play_mode, monitor::kGoalRight);
  EXPECT_EQ(end(sim::KickTerminal::kOwnGoal, {-15.1, 0, 0.04}, false).goals_right, 1);
  EXPECT_EQ(end(sim::KickTerminal::kOut, {3, 10.05, 0.04}, false).play_mode, monitor::kKickInRight);
  EXPECT_EQ(end(sim::KickTerminal::kOut, {3, -10.05, 0.04}, true).play_mode, monitor::kKickInLeft);
  EXPECT_EQ(end(sim::KickTerminal::kOut, {15.05, 3, 0.04}, false).play_mode, monitor::kGoalKickRight);
  EXPECT_EQ(end(sim::KickTerminal::kOut, {15.05, 3, 0.04}, true).play_mode, monitor::kCornerKickLeft);
  EXPECT_EQ(end(sim::KickTerminal::kOut, {-15.05, 3, 0.04}, false).play_mode, monitor::kCornerKickRight);
  for (auto t : {sim::KickTerminal::kRest, sim::KickTerminal::kGoalie, sim::KickTerminal::kTimeLimit}) {
    EXPECT_EQ(end(t, {5, 0, 0.04}, false).play_mode, monitor::kPlayOn);
    EXPECT_EQ(end(t, {5, 0, 0.04}, false).goals_left, 0);
  }
  EXPECT_EQ(monitor::PlayModeNames()[monitor::kGoalLeft], "Goal_Left");
  EXPECT_EQ(monitor::PlayModeNames()[monitor::kGoalKickRight], "goal_kick_right");
}

TEST(MonitorLog, AGoalEndsTheEpisodeWithScoreAndPlayModeThenTheNextStartsInPlayOn) {
  const NominalKick& k = Nominal();
  sim::KickOutcome goal = k.outcome;
  goal.terminal = sim::KickTerminal::kGoal;
  sim::World& w = k.ctx->GetWorld();
  monitor::EpisodeLog log(w.Model(), w.Field(), w.Ball(), KickLogOptions(10));
  log.AddKick(goal);
  log.AddKick(k.outcome);
  const auto lines = monitor_test::ParseLog(log.Writer().Text());
  const std::size_t per = (goal.ball_path.size() - 1) / 10 + 1 + ((goal.ball_path.size() - 1) % 10 ? 1 : 0);
  ASSERT_EQ(lines.size(), 2 * per);
  const Line& end = lines[per - 1];
  ASSERT_FALSE(end.full);
  ASSERT_EQ(end.predicates.size(), 3u);  // time, score_left, play_mode: the server's order
  EXPECT_EQ(end.predicates[1].Text(), "(score_left 1)");
  EXPECT_EQ(end.predicates[2].Text(), "(play_mode 13)");
  const Line& next = lines[per];
  EXPECT_TRUE(next.full);  // robots placed anew
  EXPECT_EQ(next.Predicate("play_mode"), std::vector<std::string>{"3"});
  EXPECT_EQ(next.Predicate("score_left"), std::vector<std::string>{"1"});
  // one clock: the second episode starts a cycle after the first ended
  EXPECT_GT(std::stod(next.Predicate("time")[0]), std::stod(end.Predicate("time")[0]));
}

TEST(MonitorLog, DiveSceneHasTheServersTree) {
  auto world = sim::MakeDefaultWorld(1);
  const sim::GoalieSkills skills = sim::LoadGoalieSkills(world->Model());
  sim::DiveTrialOptions opts;
  opts.trace_cycles_before = sim::DiveTrialOptions::kFromPlacement;
  opts.duration_s = 0.4;
  opts.reach_times_s = {0.2};
  const sim::DiveTrialResult r = sim::RunDiveTrial(*world, 0, skills, opts);
  monitor::EpisodeLogOptions o;
  o.robots = {{true, 1}};
  o.team_left = "A";
  monitor::EpisodeLog log(world->Model(), world->Field(), world->Ball(), o);
  log.AddDive(r);
  const auto ours = monitor_test::ParseLog(log.Writer().Text());
  ASSERT_EQ(ours.size(), r.trace.size());
  const auto server = ReadLog(kRef + "simspark_monitor_dive_step0.02.log.gz");
  EXPECT_EQ(Outline(ours[0].nodes), Outline(server[156].nodes));
  EXPECT_TRUE(ours[0].Predicate("team_right").empty());
  // the placed robot at t = 0 of the log stands where the trial put it
  const Node& torso = ours[0].nodes.back().children[0];
  EXPECT_NEAR(torso.matrix[12], opts.x_m, 1e-5);
  EXPECT_NEAR(torso.matrix[13], opts.y_m, 1e-5);
}

TEST(MonitorLog, StrideMustBeAWholeNumberOfCycles) {
  EXPECT_EQ(monitor::LogStride("--log-step", 0.02, 0.02), 1);
  EXPECT_EQ(monitor::LogStride("--log-step", 0.2, 0.02), 10);
  for (double bad : {0.0, -0.02, 0.03, 0.01, std::nan(""), HUGE_VAL}) {
    try {
      monitor::LogStride("--log-step", bad, 0.02);
      ADD_FAILURE() << bad;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--log-step"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("multiple of the 0.02 s cycle"), std::string::npos);
    }
  }
}

TEST(MonitorLog, GzipWhenTheNameEndsSoAndReadsBack) {
  const std::string text = NominalLog(10);
  const auto dir = std::filesystem::temp_directory_path() / ("kicklab_monitor_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string gz = (dir / "kick.log.gz").string(), plain = (dir / "kick.log").string();
  monitor::WriteMonitorLog(gz, text);
  monitor::WriteMonitorLog(plain, text);
  const std::string gz_bytes = core::ReadFile(gz);
  ASSERT_GE(gz_bytes.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz_bytes[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(gz_bytes[1]), 0x8b);
  EXPECT_LT(gz_bytes.size(), text.size() / 4);
  EXPECT_EQ(core::ReadFile(plain), text);
  EXPECT_EQ(monitor::ReadMonitorLog(gz), text);
  // the same text gives the same bytes (no time stamp in the gzip header)
  monitor::WriteMonitorLog(gz, text);
  EXPECT_EQ(core::ReadFile(gz), gz_bytes);
  std::filesystem::remove_all(dir);
}

}  // namespace
