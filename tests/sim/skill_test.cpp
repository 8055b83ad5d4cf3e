#include "sim/skill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace sim {
namespace {

using core::InputError;
using robot_models::RobotModel;

constexpr double kRad = std::numbers::pi / 180.0;
const std::string kData = std::string(KICKLAB_TEST_DATA) + "/skills/";

void AddJoint(RobotModel& model, const std::string& name, double lower_deg, double upper_deg,
              Eigen::Vector3d axis_M) {
  robot_models::Joint joint;
  joint.name = name;
  joint.lower_rad = lower_deg * kRad;
  joint.upper_rad = upper_deg * kRad;
  joint.max_speed_rad_s = 6.1395;
  joint.max_torque_nm = 10;
  joint.axis_M = axis_M;
  model.joints.push_back(joint);
}

// the Nao type-4 joints in URDF order with the limits of simspark-world.md §6.2/§7 and the axes of
// robot_models/nao_type4.urdf (model frame: x forward, y left, z up)
RobotModel NaoJoints() {
  RobotModel model;
  model.name = "nao_joints_for_test";
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d pitch = -Eigen::Vector3d::UnitY();
  AddJoint(model, "hj1", -120, 120, z);
  AddJoint(model, "hj2", -45, 45, pitch);
  AddJoint(model, "laj1", -120, 120, pitch);
  AddJoint(model, "laj2", -1, 95, z);
  AddJoint(model, "laj3", -120, 120, x);
  AddJoint(model, "laj4", -90, 1, z);
  AddJoint(model, "raj1", -120, 120, pitch);
  AddJoint(model, "raj2", -95, 1, z);
  AddJoint(model, "raj3", -120, 120, x);
  AddJoint(model, "raj4", -1, 90, z);
  const double h = std::sqrt(0.5);
  for (char side : {'l', 'r'}) {
    const std::string leg = std::string(1, side) + "lj";
    const bool left = side == 'l';
    AddJoint(model, leg + "1", -90, 1, Eigen::Vector3d(0, h, left ? -h : h));
    AddJoint(model, leg + "2", left ? -25 : -45, left ? 45 : 25, x);
    AddJoint(model, leg + "3", -25, 100, pitch);
    AddJoint(model, leg + "4", -130, 1, pitch);
    AddJoint(model, leg + "5", -45, 75, pitch);
    AddJoint(model, leg + "6", left ? -45 : -25, left ? 25 : 45, x);
    AddJoint(model, leg + "7", -1, 70, pitch);
  }
  return model;
}

// four joints, enough for the format tests in tests/data/skills/*.skl
RobotModel SmallModel() {
  RobotModel model;
  model.name = "small";
  AddJoint(model, "llj2", -25, 45, Eigen::Vector3d::UnitX());
  AddJoint(model, "llj3", -25, 100, -Eigen::Vector3d::UnitY());
  AddJoint(model, "rlj2", -45, 25, Eigen::Vector3d::UnitX());
  AddJoint(model, "rlj3", -25, 100, -Eigen::Vector3d::UnitY());
  return model;
}

double Target(const Skill& skill, const std::string& frame, const std::string& joint) {
  int f = skill.FindFrame(frame), j = skill.FindJoint(joint);
  EXPECT_GE(f, 0) << frame;
  EXPECT_GE(j, 0) << joint;
  return skill.frames.at(f).targets_rad.at(j) / kRad;
}

double Scale(const Skill& skill, const std::string& frame, const std::string& joint) {
  return skill.frames.at(skill.FindFrame(frame)).scales.at(skill.FindJoint(joint));
}

// rows of a markdown table: cells trimmed, the unicode minus turned into '-'
std::vector<std::vector<std::string>> ReadTable(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<std::vector<std::string>> rows;
  std::string raw;
  while (std::getline(in, raw)) {
    if (raw.rfind("|", 0) != 0 || raw.rfind("|---", 0) == 0) continue;
    std::string line;
    for (size_t i = 0; i < raw.size();) {
      if (raw.compare(i, 3, "\u2212") == 0) {
        line += '-';
        i += 3;
      } else {
        line += raw[i++];
      }
    }
    std::vector<std::string> cells;
    std::stringstream cells_in(line.substr(1));
    std::string cell;
    while (std::getline(cells_in, cell, '|')) {
      size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(SkillTest, UtHasTheSpecsShape) {
  const RobotModel model = NaoJoints();
  const Skill ut = ResolveSkill("ut", model);
  EXPECT_EQ(ut.name, "ut");
  EXPECT_EQ(ut.kicking_foot, Side::kLeft);
  ASSERT_EQ(ut.frames.size(), 2u + 17u);  // idle, pre-stance, kick frames 0-16
  EXPECT_TRUE(ut.frames[0].zero_velocity);
  EXPECT_EQ(ut.frames[0].cycles, 2);
  EXPECT_TRUE(ut.frames[0].targets_rad.empty());
  EXPECT_EQ(ut.frames[1].name, "pre-stance");
  EXPECT_EQ(ut.frames[1].cycles, 50);
  EXPECT_EQ(ut.first_kick_frame, 2);
  EXPECT_EQ(ut.frames[2].name, "crouch");
  EXPECT_EQ(ut.StartCycle(), 52);
  // 15 + 4*5 + 4*3 + 20 + 3*10 + 2*25 + 5 + 40 = 192 kick cycles (3.84 s, "about 3.8 s")
  EXPECT_EQ(ut.TotalCycles(), 52 + 192);
  // strike begins 122 cycles after the first kick frame; the server saw contact 8-9 cycles in
  EXPECT_EQ(ut.FrameStartCycle(ut.FindFrame("strike")) - ut.StartCycle(), 122);
}

TEST(SkillTest, UtMatchesTheSpecTableExactly) {
  const RobotModel model = NaoJoints();
  const Skill ut = ResolveSkill("ut", model);
  const auto rows = ReadTable(kData + "ut_program.md");
  ASSERT_EQ(rows.size(), 1u + 18u);
  const auto& header = rows[0];
  std::vector<double> scales(model.joints.size(), 1.0);
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const SkillFrame& frame = ut.frames.at(r);  // table row 1 = pre-stance = frames[1]
    SCOPED_TRACE(frame.name);
    EXPECT_EQ(frame.cycles, std::stoi(row[2]));
    EXPECT_FALSE(frame.zero_velocity);
    for (size_t c = 3; c < 15; ++c) {
      const int j = ut.FindJoint(header[c]);
      ASSERT_GE(j, 0) << header[c];
      EXPECT_NEAR(frame.targets_rad[j], std::stod(row[c]) * kRad, 1e-12) << header[c];
    }
    // scales: "llj3 ×12.80, llj4 ×7.42, ..." or "all back to 1"; they persist otherwise
    const std::string& s = row[15];
    if (s == "all back to 1") scales.assign(scales.size(), 1.0);
    std::stringstream in(s);
    for (std::string joint, factor; in >> joint >> factor && s != "all back to 1";) {
      factor = factor.substr(factor.find("\u00d7") + 2);
      if (!factor.empty() && factor.back() == ',') factor.pop_back();
      scales[ut.FindJoint(joint)] = std::stod(factor);
    }
    EXPECT_EQ(frame.scales, scales);
  }
  EXPECT_DOUBLE_EQ(Scale(ut, "strike", "llj3"), 12.80);
  EXPECT_DOUBLE_EQ(Scale(ut, "strike", "llj4"), 7.42);
  EXPECT_DOUBLE_EQ(Scale(ut, "strike", "llj5"), 9.55);
  EXPECT_DOUBLE_EQ(Scale(ut, "strike", "rlj3"), 1.0);
  EXPECT_DOUBLE_EQ(Scale(ut, "retract", "llj3"), 1.0);
}

TEST(SkillTest, UtHoldsArmsHeadAndToes) {
  const RobotModel model = NaoJoints();
  const Skill ut = ResolveSkill("ut", model);
  const std::map<std::string, double> held = {{"hj1", 0},    {"hj2", 0},  {"llj7", 0}, {"rlj7", 0},
                                              {"laj1", -90}, {"laj2", 0}, {"laj3", 0}, {"laj4", 0},
                                              {"raj1", -90}, {"raj2", 0}, {"raj3", 0}, {"raj4", 0}};
  for (const auto& frame : ut.frames) {
    if (frame.zero_velocity) continue;
    for (const auto& [joint, deg] : held) EXPECT_EQ(Target(ut, frame.name, joint), deg) << joint;
  }
  // llj4 -130 and llj3 100 sit on the limits: kept, clamped onto the limit value exactly
  EXPECT_EQ(ut.frames[ut.FindFrame("wind-up")].targets_rad[ut.FindJoint("llj4")],
            model.joints[model.FindJoint("llj4")].lower_rad);
  EXPECT_EQ(ut.frames[ut.FindFrame("strike")].targets_rad[ut.FindJoint("llj3")],
            model.joints[model.FindJoint("llj3")].upper_rad);
}

TEST(SkillTest, GoalieDiveMatchesTheSpecTable) {
  const RobotModel model = NaoJoints();
  const Skill dive = ResolveSkill("goalie_dive", model);
  const Skill ut = ResolveSkill("ut", model);
  ASSERT_EQ(dive.frames.size(), 5u);
  EXPECT_TRUE(dive.frames[0].zero_velocity);
  EXPECT_EQ(dive.frames[0].cycles, 2);
  EXPECT_EQ(dive.frames[1].cycles, 50);
  EXPECT_EQ(dive.frames[1].targets_rad, ut.frames[1].targets_rad);  // ut's pre-stance
  EXPECT_EQ(dive.first_kick_frame, 2);
  EXPECT_EQ(dive.StartCycle(), 52);
  EXPECT_EQ(dive.TotalCycles(), 52 + 14 + 9 + 16);
  EXPECT_EQ(dive.frames[1].scales, std::vector<double>(model.joints.size(), 1.0));
  for (int f = 2; f < 5; ++f) {
    EXPECT_EQ(dive.frames[f].scales, std::vector<double>(model.joints.size(), 5.0));
  }
  const auto rows = ReadTable(kData + "goalie_dive_program.md");
  ASSERT_EQ(rows.size(), 4u);
  const auto& header = rows[0];
  for (int slot = 1; slot <= 3; ++slot) {
    const auto& row = rows[slot];
    const SkillFrame& frame = dive.frames[1 + slot];
    SCOPED_TRACE(frame.name);
    EXPECT_EQ(frame.cycles, std::stoi(row[1]));  // "16, then held" reads as 16
    if (row[2] == "as slot 1") {
      EXPECT_EQ(frame.targets_rad, dive.frames[2].targets_rad);
      continue;
    }
    for (size_t c = 2; c < header.size(); ++c) {
      std::stringstream names(header[c]);
      for (std::string joint; std::getline(names, joint, ',');) {
        joint.erase(0, joint.find_first_not_of(' '));
        const int j = dive.FindJoint(joint);
        ASSERT_GE(j, 0) << joint;
        EXPECT_NEAR(frame.targets_rad[j], std::stod(row[c]) * kRad, 1e-12) << joint;
      }
    }
    for (const std::string joint : {"hj1", "hj2", "llj7", "rlj7"}) {
      EXPECT_EQ(Target(dive, frame.name, joint), 0.0);
    }
  }
}

TEST(SkillTest, PlayerGivesEachCyclesTargetsAndScales) {
  const RobotModel model = NaoJoints();
  const SkillPlayer player(ResolveSkill("ut", model));
  const Skill& ut = player.GetSkill();
  const int llj3 = ut.FindJoint("llj3"), llj4 = ut.FindJoint("llj4"), llj5 = ut.FindJoint("llj5");
  EXPECT_EQ(player.TotalCycles(), 244);
  EXPECT_EQ(player.StartCycle(), 52);
  for (int k : {0, 1}) {
    SkillCycle c = player.At(k);
    EXPECT_TRUE(c.zero_velocity);
    EXPECT_EQ(c.frame, 0);
    ASSERT_EQ(c.targets_rad.size(), model.joints.size());
    for (double t : c.targets_rad) EXPECT_TRUE(std::isnan(t));
  }
  EXPECT_FALSE(player.At(2).zero_velocity);
  EXPECT_NEAR(player.At(2).targets_rad[llj3], 37 * kRad, 1e-12);  // pre-stance from cycle 2
  EXPECT_NEAR(player.At(51).targets_rad[llj3], 37 * kRad, 1e-12);
  EXPECT_EQ(player.At(52).frame, ut.FindFrame("crouch"));  // the frame's targets apply from 52
  EXPECT_NEAR(player.At(52).targets_rad[llj3], 18 * kRad, 1e-12);
  const int strike = 52 + 122;
  EXPECT_EQ(player.At(strike - 1).frame, ut.FindFrame("wind-up"));
  EXPECT_EQ(player.At(strike - 1).scales[llj3], 1.0);
  for (int k : {strike, strike + 8, strike + 24}) {
    SkillCycle c = player.At(k);
    EXPECT_EQ(c.frame, ut.FindFrame("strike")) << k;
    EXPECT_EQ(c.scales[llj3], 12.80);
    EXPECT_EQ(c.scales[llj4], 7.42);
    EXPECT_EQ(c.scales[llj5], 9.55);
    EXPECT_NEAR(c.targets_rad[llj5], 58.59 * kRad, 1e-12);
  }
  SkillCycle retract = player.At(strike + 25);
  EXPECT_EQ(retract.frame, ut.FindFrame("retract"));
  for (double s : retract.scales) EXPECT_EQ(s, 1.0);
  // after the last frame its targets are held forever
  SkillCycle last = player.At(243), after = player.At(244), later = player.At(100000);
  EXPECT_FALSE(last.past_end);
  EXPECT_TRUE(after.past_end);
  EXPECT_TRUE(later.past_end);
  EXPECT_EQ(after.frame, ut.FindFrame("reset"));
  EXPECT_FALSE(later.zero_velocity);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    EXPECT_EQ(later.targets_rad[j], last.targets_rad[j]);
    EXPECT_EQ(later.scales[j], last.scales[j]);
  }
}

TEST(SkillTest, ScalesPersistUntilChangedAndTargetsCarryOver) {
  const RobotModel model = SmallModel();
  const Skill s = ParseSkill(
      "skill t\nkicking_foot right\n"
      "frame a 1 start\n  llj2 1 llj3 2 rlj2 3 rlj3 4\n  scale llj3 2\n"
      "frame b 1\n  scale all 3\n  scale rlj3 0.5\n  llj3 10\n"
      "frame c 1\n  rlj2 -4\n"
      "frame d 1\n  scale-reset\n  scale llj2 7\n",
      "inline", model);
  EXPECT_EQ(s.kicking_foot, Side::kRight);
  EXPECT_EQ(s.frames[0].scales, (std::vector<double>{1, 2, 1, 1}));
  EXPECT_EQ(s.frames[1].scales, (std::vector<double>{3, 3, 3, 0.5}));
  EXPECT_EQ(s.frames[2].scales, (std::vector<double>{3, 3, 3, 0.5}));
  EXPECT_EQ(s.frames[3].scales, (std::vector<double>{7, 1, 1, 1}));
  EXPECT_NEAR(Target(s, "c", "llj3"), 10, 1e-12);  // not mentioned in c: kept from b
  EXPECT_NEAR(Target(s, "c", "rlj2"), -4, 1e-12);
  EXPECT_NEAR(Target(s, "d", "llj2"), 1, 1e-12);
}

TEST(SkillTest, LimitsAreInclusive) {
  const RobotModel model = SmallModel();
  const std::string head = "skill t\nkicking_foot left\nframe a 1 start\n  llj2 1 rlj2 3 rlj3 4 ";
  EXPECT_NO_THROW(ParseSkill(head + "llj3 100\n", "inline", model));
  EXPECT_NO_THROW(ParseSkill(head + "llj3 -25\n", "inline", model));
  EXPECT_NO_THROW(ParseSkill(head + "llj3 +99.5\n", "inline", model));
  EXPECT_THROW(ParseSkill(head + "llj3 100.001\n", "inline", model), InputError);
  EXPECT_THROW(ParseSkill(head + "llj3 -25.001\n", "inline", model), InputError);
  EXPECT_THROW(ParseSkill(head + "llj3 nan\n", "inline", model), InputError);
  EXPECT_THROW(ParseSkill(head + "llj3 inf\n", "inline", model), InputError);
}

TEST(SkillTest, ValidSmallFileLoads) {
  const Skill s = LoadSkill(kData + "valid_small.skl", SmallModel());
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.source, kData + "valid_small.skl");
  ASSERT_EQ(s.frames.size(), 4u);
  EXPECT_EQ(s.first_kick_frame, 2);
  EXPECT_EQ(s.StartCycle(), 4);
  EXPECT_EQ(s.TotalCycles(), 7);
  EXPECT_EQ(s.frames[1].line, 6);
  EXPECT_NEAR(Target(s, "stand", "rlj2"), -6, 1e-12);  // held
  EXPECT_NEAR(Target(s, "relax", "rlj2"), -6, 1e-12);
  EXPECT_NEAR(Target(s, "relax", "llj3"), -25, 1e-12);
  EXPECT_EQ(Scale(s, "kick", "llj3"), 4);
  EXPECT_EQ(Scale(s, "relax", "llj3"), 1);
}

struct BrokenCase {
  std::string file;
  int line;          // 0: the message names the file without a line
  std::string what;  // a piece of the explanation
};

TEST(SkillTest, BrokenFilesNameFileLineAndWhatWasExpected) {
  const std::vector<BrokenCase> cases = {
      {"unknown_joint.skl", 4, "unknown joint 'llj9'"},
      {"target_out_of_range.skl", 6, "outside its limits [-25, 100]"},
      {"negative_length.skl", 3, "frame length -3 must be at least 1 cycle"},
      {"zero_length.skl", 4, "frame length 0 must be at least 1 cycle"},
      {"fractional_length.skl", 3, "not a whole number"},
      {"malformed_number.skl", 4, "malformed number '3.7.1'"},
      {"unknown_keyword.skl", 5, "unknown keyword 'fram'"},
      {"missing_header.skl", 2, "expected the 'skill <name>' header"},
      {"duplicate_joint.skl", 5, "llj3 appears twice in frame 'stand' (first on line 4)"},
      {"held_joint_in_frame.skl", 7, "rlj2 is held (line 3)"},
      {"missing_target.skl", 4, "no target yet: rlj2, rlj3"},
      {"no_start.skl", 0, "marks no frame as 'start'"},
      {"two_starts.skl", 5, "second 'start' frame (the first is on line 3)"},
      {"bad_scale.skl", 4, "gain scale -2 for llj3 must be > 0"},
      {"zero_velocity_targets.skl", 4, "zero-velocity and takes no targets"},
      {"duplicate_frame_name.skl", 5, "second frame named 'stand' (first on line 3)"},
      {"missing_value.skl", 4, "'rlj3' has no value"},
      {"missing_kicking_foot.skl", 2, "expected a 'kicking_foot left|right' line"},
      {"targets_outside_frame.skl", 3, "outside a frame"},
      {"unknown_frame_flag.skl", 3, "unexpected 'begin'"},
  };
  const RobotModel model = SmallModel();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = kData + c.file;
    const std::string where = c.line > 0 ? path + ":" + std::to_string(c.line) + ": " : path + ": ";
    try {
      LoadSkill(path, model);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(where, 0), 0u) << msg;
      EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
    }
  }
}

TEST(SkillTest, MissingFileAndUnknownNames) {
  const RobotModel model = SmallModel();
  try {
    LoadSkill(kData + "no_such_file.skl", model);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_file.skl: cannot open"), std::string::npos);
  }
  try {
    ResolveSkill("bogus", model);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ut, fast, goalie_dive"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseSkill("", "empty.skl", model), InputError);
  EXPECT_THROW(ParseSkill("skill a\nkicking_foot left\n", "noframes.skl", model), InputError);
  EXPECT_THROW(
      ParseSkill("skill a\nkicking_foot left\nframe i 2 zero-velocity start\n", "z.skl", model),
      InputError);
  EXPECT_EQ(SkillPath("ut"), std::string(KICKLAB_SOURCE_DIR) + "/robot_models/skills/ut.skl");
  EXPECT_EQ(SkillPath("my.skl"), "my.skl");
  EXPECT_EQ(SkillPath("dir/name"), "dir/name");
  EXPECT_EQ(ResolveSkill(kData + "valid_small.skl", model).name, "small");
}

TEST(SkillTest, MirrorRule) {
  EXPECT_EQ(MirrorJointName("llj1"), "rlj1");
  EXPECT_EQ(MirrorJointName("rlj7"), "llj7");
  EXPECT_EQ(MirrorJointName("laj3"), "raj3");
  EXPECT_EQ(MirrorJointName("hj1"), "hj1");
  EXPECT_THROW(MirrorJointName("laj5"), InputError);
  EXPECT_THROW(MirrorJointName("knee"), InputError);
  const std::map<std::string, int> sign = {{"hj1", -1},  {"hj2", 1},   {"laj1", 1},  {"laj2", -1},
                                           {"laj3", -1}, {"laj4", -1}, {"llj1", 1},  {"llj2", -1},
                                           {"llj3", 1},  {"llj4", 1},  {"llj5", 1},  {"llj6", -1},
                                           {"llj7", 1},  {"rlj1", 1},  {"rlj2", -1}, {"raj3", -1}};
  for (const auto& [joint, s] : sign) EXPECT_EQ(MirrorSign(joint), s) << joint;
  // the rule agrees with the model's axes and limits
  EXPECT_NO_THROW(CheckMirrorSymmetric(NaoJoints()));
  RobotModel flipped = NaoJoints();
  flipped.joints[flipped.FindJoint("rlj1")].axis_M.z() *= -1;  // would need a sign change
  EXPECT_THROW(CheckMirrorSymmetric(flipped), InputError);
  RobotModel lopsided = NaoJoints();
  lopsided.joints[lopsided.FindJoint("rlj2")].upper_rad = 30 * kRad;
  EXPECT_THROW(CheckMirrorSymmetric(lopsided), InputError);
}

TEST(SkillTest, MirrorOfUtKicksWithTheRightFoot) {
  const RobotModel model = NaoJoints();
  const Skill ut = ResolveSkill("ut", model);
  const Skill right = Mirror(ut);
  EXPECT_EQ(right.kicking_foot, Side::kRight);
  EXPECT_NE(right, ut);
  EXPECT_EQ(Mirror(right), ut);
  EXPECT_EQ(right.first_kick_frame, ut.first_kick_frame);
  EXPECT_EQ(right.TotalCycles(), ut.TotalCycles());
  // the pre-stance is symmetric: it mirrors onto itself
  EXPECT_EQ(right.frames[1].targets_rad, ut.frames[1].targets_rad);
  EXPECT_NEAR(Target(right, "strike", "rlj3"), 100, 1e-12);
  EXPECT_NEAR(Target(right, "strike", "rlj5"), 58.59, 1e-12);
  EXPECT_NEAR(Target(right, "strike", "llj1"), -5, 1e-12);    // hip yaw-pitch keeps its sign
  EXPECT_NEAR(Target(right, "strike", "llj2"), 2.69, 1e-12);  // roll negated
  EXPECT_NEAR(Target(right, "strike", "rlj6"), 8.44, 1e-12);
  EXPECT_NEAR(Target(right, "strike", "laj1"), -90, 1e-12);
  EXPECT_EQ(Scale(right, "strike", "rlj3"), 12.80);
  EXPECT_EQ(Scale(right, "strike", "rlj4"), 7.42);
  EXPECT_EQ(Scale(right, "strike", "llj3"), 1.0);
  // every mirrored target lies within the mirrored joint's limits
  for (const auto& frame : right.frames) {
    for (size_t j = 0; j < frame.targets_rad.size(); ++j) {
      EXPECT_GE(frame.targets_rad[j], model.joints[j].lower_rad) << frame.name;
      EXPECT_LE(frame.targets_rad[j], model.joints[j].upper_rad) << frame.name;
    }
  }
}

TEST(SkillTest, MirrorOfTheDiveGoesToMinusY) {
  const RobotModel model = NaoJoints();
  const Skill dive = ResolveSkill("goalie_dive", model);
  const Skill right = Mirror(dive);
  EXPECT_EQ(right.kicking_foot, Side::kRight);
  EXPECT_EQ(Mirror(right), dive);
  EXPECT_NEAR(Target(right, "slot-1", "rlj2"), 25, 1e-12);   // on rlj2's upper limit
  EXPECT_NEAR(Target(right, "slot-1", "llj2"), 45, 1e-12);   // on llj2's upper limit
  EXPECT_NEAR(Target(right, "slot-1", "rlj6"), -25, 1e-12);  // on rlj6's lower limit
  EXPECT_NEAR(Target(right, "slot-1", "llj6"), -45, 1e-12);
  EXPECT_NEAR(Target(right, "slot-1", "rlj4"), -120, 1e-12);
  EXPECT_NEAR(Target(right, "slot-1", "raj3"), 90, 1e-12);
  EXPECT_NEAR(Target(right, "slot-1", "laj3"), -90, 1e-12);
  for (const auto& frame : right.frames) {
    for (size_t j = 0; j < frame.targets_rad.size(); ++j) {
      EXPECT_GE(frame.targets_rad[j], model.joints[j].lower_rad) << frame.name;
      EXPECT_LE(frame.targets_rad[j], model.joints[j].upper_rad) << frame.name;
    }
  }
}

TEST(SkillTest, ShippedSkillsLoadAgainstTheRepositoryUrdf) {
  const RobotModel urdf = robot_models::LoadRobotModel(robot_models::DefaultRobotPath());
  // the hand-built model above is the URDF's joints
  const RobotModel hand = NaoJoints();
  ASSERT_EQ(urdf.joints.size(), hand.joints.size());
  for (size_t j = 0; j < hand.joints.size(); ++j) {
    EXPECT_EQ(urdf.joints[j].name, hand.joints[j].name);
    EXPECT_NEAR(urdf.joints[j].lower_rad, hand.joints[j].lower_rad, 1e-12) << hand.joints[j].name;
    EXPECT_NEAR(urdf.joints[j].upper_rad, hand.joints[j].upper_rad, 1e-12) << hand.joints[j].name;
    EXPECT_LT((urdf.joints[j].axis_M - hand.joints[j].axis_M).norm(), 1e-4) << hand.joints[j].name;
  }
  EXPECT_NO_THROW(CheckMirrorSymmetric(urdf));
  for (const std::string name : {"ut", "goalie_dive"}) {
    const Skill s = ResolveSkill(name, urdf);
    EXPECT_EQ(s.model_name, urdf.name);
    EXPECT_EQ(Mirror(Mirror(s)), s) << name;
  }
  EXPECT_EQ(ResolveSkill("ut", urdf).TotalCycles(), 244);
  EXPECT_EQ(ResolveSkill("goalie_dive", urdf).TotalCycles(), 91);
}

TEST(SkillTest, MirrorRejectsTargetsOutsideThePartnersLimits) {
  Skill s = ResolveSkill("goalie_dive", NaoJoints());
  s.upper_rad[s.FindJoint("rlj2")] = 20 * kRad;  // llj2 -25 would become rlj2 +25
  try {
    Mirror(s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mirroring frame 'slot-1'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

// issue 14: what a skill may ask for is bounded, so a long or wild skill is refused, not a hang
const char* kSmallHead = "skill s\nkicking_foot left\nframe a 1\n  llj2 6 llj3 37 rlj2 0 rlj3 37\n";

std::string ParseError(const std::string& text) {
  try {
    ParseSkill(text, "inline.skl", SmallModel());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(parsed)";
}

TEST(SkillBounds, TotalLengthIsAtMost1500Cycles) {
  // a 10^6-cycle pre-stance passed the old per-frame cap and hung kick and phase1
  EXPECT_NE(ParseError(std::string(kSmallHead) + "frame pre 1000000\nframe k 1 start\n")
                .find("inline.skl:5: frame length 1000000 makes the skill too long: 1 cycles before this "
                      "frame; expected at most 1500 cycles"),
            std::string::npos)
      << ParseError(std::string(kSmallHead) + "frame pre 1000000\nframe k 1 start\n");
  // many frames each within the cap overflowed int in the total
  std::string many = kSmallHead;
  for (int f = 0; f < 3000; ++f) many += "frame f" + std::to_string(f) + " 1" + (f == 0 ? " start" : "") + "\n";
  EXPECT_NE(ParseError(many).find("expected at most 1500 cycles"), std::string::npos) << ParseError(many);
  // exactly 1500 is fine
  const Skill ok = ParseSkill(std::string(kSmallHead) + "frame k 1499 start\n", "inline.skl", SmallModel());
  EXPECT_EQ(ok.TotalCycles(), 1500);
  EXPECT_NE(ParseError(std::string(kSmallHead) + "frame k 99999999999999999999 start\n").find("at most 1500"),
            std::string::npos);
}

TEST(SkillBounds, GainScaleIsAtMost100) {
  const std::string msg = ParseError(std::string(kSmallHead) + "frame k 1 start\n  scale llj3 1e300\n");
  EXPECT_NE(msg.find("inline.skl:6: gain scale 1e300 for llj3 is too large; expected a factor in (0, 100]"),
            std::string::npos) << msg;
  EXPECT_NE(ParseError(std::string(kSmallHead) + "frame k 1 start\n  scale all 100.5\n").find("(0, 100]"),
            std::string::npos);
  EXPECT_EQ(ParseError(std::string(kSmallHead) + "frame k 1 start\n  scale all 100\n"), "(parsed)");
}

TEST(SkillBounds, AFolderOrADeviceIsNotASkillFile) {
  for (const std::string& path : std::vector<std::string>{kData, "/dev/zero"}) {
    try {
      LoadSkill(path, SmallModel());
      ADD_FAILURE() << path << " loaded";
    } catch (const InputError& e) {
      // was "empty skill file" for a folder; /dev/zero read forever
      EXPECT_NE(std::string(e.what()).find(path + ": not a regular file; expected a readable .skl file"),
                std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sim
