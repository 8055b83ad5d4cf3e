#include "learning/protocols/phase2.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "learning/protocols/chains.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/stand.h"
#include "tests/learning/protocols/protocols_fixture.h"

namespace protocols {
namespace {

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(std::ifstream(path)); }

Phase2Options GoldenOptions() {
  Phase2Options o;  // scripts/make_golden.sh's phase 2
  o.blocks = "12,0;12,2";
  o.episodes = 8;
  o.learner.batch_size = 4;
  o.eval_kicks = 4;
  o.seed = 7;
  o.jobs = 2;
  return o;
}

TEST(Phase2Test, ReproducesTheGoldenPolicy) {
  KickMdp mdp(testing::CachedContext(sim::GoalieMode::kStanding),
              ReadStand(testing::Golden("kick_stand.json")));
  const Phase2Result r = RunPhase2(mdp, GoldenOptions());
  EXPECT_EQ(r.learner.EpisodesCompleted(), 8);
  ASSERT_EQ(r.evaluated.size(), 2u);
  const std::string out = testing::TempDir("phase2") + "/policy.json";
  const nlohmann::json golden = ReadJson(testing::Golden("policy.json"));
  WritePhase2Policy(out, r, mdp, 7, golden["created_by"]["command_line"]);
  const nlohmann::json now = ReadJson(out);
  EXPECT_EQ(now["created_by"], golden["created_by"]);
  auto payload = now["payload"], golden_payload = golden["payload"];
  // the sidecar's name is the hash of its bytes: the same name is the same Q-table
  EXPECT_EQ(payload, golden_payload);
  const Policy back = ReadPolicy(out);
  const Policy gold = ReadPolicy(testing::Golden("policy.json"));
  EXPECT_EQ(back.table.Values(), gold.table.Values());
  EXPECT_EQ(back.start_blocks, r.start_blocks);
}

// 4 episodes of at most 2 kicks from one block, one worker
Phase2Options SmallRun(const std::string& blocks) {
  Phase2Options o;
  o.blocks = blocks;
  o.episodes = 4;
  o.learner.batch_size = 2;
  o.learner.max_kicks_per_episode = 2;
  o.eval_kicks = 1;
  o.jobs = 1;
  return o;
}

// SmallRun with a checkpoint every `every` episodes in a fresh folder
Phase2Options CheckpointedRun(const std::string& blocks, const std::string& folder, int every) {
  Phase2Options o = SmallRun(blocks);
  o.checkpoint = testing::TempDir(folder) + "/p.json.checkpoint.json";
  o.checkpoint_every = every;
  return o;
}

TEST(Phase2Test, ResumesOnlyTheRunThatWroteTheCheckpoint) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Phase2Options o = CheckpointedRun("12,0", "phase2_resume", 2);
  const Phase2Result straight = RunPhase2(mdp, o);
  ASSERT_TRUE(std::filesystem::exists(o.checkpoint));
  o.resume = true;
  const Phase2Result resumed = RunPhase2(mdp, o);  // the checkpoint holds the finished run
  EXPECT_EQ(resumed.learner.EpisodesCompleted(), straight.learner.EpisodesCompleted());
  EXPECT_EQ(resumed.learner.Table().Values(), straight.learner.Table().Values());
  EXPECT_EQ(resumed.learner.Kicks(), straight.learner.Kicks());
  o.episodes = 6;  // the episode count is part of the run
  try {
    RunPhase2(mdp, o);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("episodes: checkpoint 4, this run 6"), std::string::npos) << e.what();
  }
  o.episodes = 4;
  o.seed = 8;
  EXPECT_THROW(RunPhase2(mdp, o), core::InputError);
}

TEST(Phase2Test, TheGoalFrameIsRecordedReadBackAndPartOfTheRun) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Phase2Options o = SmallRun("12,2");
  o.learner.aim = learning::AimFrame::kGoal;
  const std::string dir = testing::TempDir("phase2_aim");
  o.checkpoint = dir + "/p.json.checkpoint.json";
  o.checkpoint_every = 2;
  const Phase2Result r = RunPhase2(mdp, o);
  EXPECT_EQ(r.config.at("aim"), "goal");
  WritePhase2Policy(dir + "/p.json", r, mdp, o.seed, "test");
  const Policy back = ReadPolicy(dir + "/p.json");
  EXPECT_EQ(back.aim, learning::AimFrame::kGoal);
  for (const auto& g : back.payload.at("greedy"))  // the direction from the block centre
    EXPECT_EQ(g.at("angle_rad").get<double>(),
              learning::KickAngle(learning::AimFrame::kGoal, g.at("action"), g.at("x"), g.at("y")));
  // the paper's frame writes no field, so older tables keep their meaning
  EXPECT_FALSE(Phase2Config(Phase2Options{}, mdp).contains("aim"));
  o.learner.aim = learning::AimFrame::kField;
  o.resume = true;
  try {
    RunPhase2(mdp, o);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("aim: checkpoint \"goal\", this run (none)"), std::string::npos)
        << e.what();
  }
  nlohmann::json config = r.config;
  config["aim"] = "sideways";
  try {
    AimOfConfig("p.json", config);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: field created_by.config.aim: expected \"goal\""),
              std::string::npos) << e.what();
  }
}

// the gap kick and Eq. 4's phi (both beyond the paper's defaults)
TEST(Phase2Test, TheGapActionIsRecordedReadBackAndPartOfTheRun) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Phase2Options o = SmallRun("12,2");
  o.learner.aim = learning::AimFrame::kGoal;
  o.learner.gap_action = true;
  o.learner.reward.phi = 0.0;  // every goal earns lambda
  const std::string dir = testing::TempDir("phase2_gap");
  o.checkpoint = dir + "/p.json.checkpoint.json";
  o.checkpoint_every = 2;
  const Phase2Result r = RunPhase2(mdp, o);
  EXPECT_EQ(r.config.at("gap_action"), true);
  EXPECT_EQ(r.config.at("actions"), learning::kNumActions + 1);
  EXPECT_EQ(r.learner.Table().NumActions(), learning::kNumActions + 1);
  EXPECT_EQ(r.config.at("reward_phi"), 0.0);
  EXPECT_EQ(ReadLearnerCheckpoint(o.checkpoint, r.config, o.seed, StrikersGoalieY(mdp.Context()))
                .Config().reward.phi, 0.0);
  WritePhase2Policy(dir + "/p.json", r, mdp, o.seed, "test");
  const Policy back = ReadPolicy(dir + "/p.json");
  EXPECT_TRUE(back.gap_action);
  EXPECT_EQ(back.table.Values(), r.learner.Table().Values());
  const learning::KickActions actions = ActionsFor(back.aim, back.gap_action, mdp.Context());
  for (const auto& g : back.payload.at("greedy"))
    EXPECT_EQ(g.at("angle_rad").get<double>(), actions.Angle(g.at("action"), g.at("x"), g.at("y")));
  // resumed with the gap kick: the same table; without it: refused, naming the field
  o.resume = true;
  EXPECT_EQ(RunPhase2(mdp, o).learner.Table().Values(), r.learner.Table().Values());
  o.learner.gap_action = false;
  try {
    RunPhase2(mdp, o);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gap_action: checkpoint true, this run (none)"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(Phase2Config(Phase2Options{}, mdp).contains("gap_action"));
  EXPECT_FALSE(Phase2Config(Phase2Options{}, mdp).contains("reward_phi"));
  EXPECT_EQ(Phase2Config(Phase2Options{}, mdp).at("actions"), learning::kNumActions);
  nlohmann::json config = r.config;
  config["gap_action"] = "yes";
  EXPECT_THROW(GapActionOfConfig("p.json", config), core::InputError);
  config["gap_action"] = false;
  try {
    GapActionOfConfig("p.json", config);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: field created_by.config.gap_action: expected true"),
              std::string::npos) << e.what();
  }
}

// the Monte Carlo confirmation (beyond the paper): after training, recorded, only in start blocks
TEST(Phase2Test, TheConfirmationRunsAfterTrainingAndIsRecorded) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Phase2Options o = CheckpointedRun("13,0", "phase2_confirm", 4);
  const Phase2Result plain = RunPhase2(mdp, o);
  o.confirm.chains = 2;
  o.confirm.top = 1;
  const Phase2Result r = RunPhase2(mdp, o);
  // the checkpoint holds the training only: the finished run, resumed with --confirm, is confirmed
  o.resume = true;
  EXPECT_EQ(RunPhase2(mdp, o).learner.Table().Values(), r.learner.Table().Values());
  o.resume = false;
  EXPECT_EQ(r.config.at("confirm_chains"), 2);
  EXPECT_EQ(r.config.at("confirm_top"), 1);
  EXPECT_FALSE(plain.config.contains("confirm_chains"));
  EXPECT_GE(r.confirmed.chains, 2);
  // the same episodes; the table differs only in the start block's row
  EXPECT_EQ(r.learner.Kicks(), plain.learner.Kicks());
  const int start = r.start_blocks.at(0);
  const learning::QTable &a = r.learner.Table(), &b = plain.learner.Table();
  int changed_rows = 0;
  for (int s = 0; s < a.NumStates(); ++s) {
    bool same = true;
    for (int act = 0; act < a.NumActions(); ++act) same = same && a.Value(s, act) == b.Value(s, act);
    if (!same) changed_rows += s == start ? 1 : 100;
  }
  EXPECT_EQ(changed_rows, 1);
  EXPECT_GE(a.Visits(start, a.GreedyAction(start)), 2u);
  o.confirm.chains = -1;
  EXPECT_THROW(RunPhase2(mdp, o), core::InputError);
}

TEST(Phase2Test, BadSettingsFailBeforeAnyKick) {
  KickMdp mdp(testing::CachedContext(), Stand{});
  Phase2Options o;
  o.learner.epsilon = 2;
  EXPECT_THROW(RunPhase2(mdp, o), core::InputError);
  o = Phase2Options{};
  o.blocks = "99,0";
  EXPECT_THROW(RunPhase2(mdp, o), core::InputError);
}

}  // namespace
}  // namespace protocols
