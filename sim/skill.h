#pragma once
// Keyframe skills (a kick, a goalie dive): read from the plain-text .skl format described in
// robot_models/skills/README.md, checked against a RobotModel, compiled to per-frame joint targets
// and gain scales, and played back cycle by cycle. Pure logic: no physics here.
#include <span>
#include <string>
#include <vector>

#include "robot_models/robot_model.h"

namespace sim {

enum class Side { kLeft, kRight };

struct SkillFrame {
  std::string name;
  int cycles = 1;              // 20 ms agent cycles, >= 1
  bool zero_velocity = false;  // every joint is sent 0 rad/s; no targets, no controller
  // per model joint, rad, already clamped to the joint's limits: the targets in force during this
  // frame (carried over from earlier frames and hold lines). Empty for a zero-velocity frame.
  std::vector<double> targets_rad;
  std::vector<double> scales;  // per model joint: PD gain scale in force during this frame, > 0
  int line = 0;                // source line of the frame header
  bool operator==(const SkillFrame&) const = default;
};

struct Skill {
  std::string name;
  std::string source;  // file path (or the name given to ParseSkill)
  // the kicking foot of a kick; for a dive, the side it dives to (left = the robot's +y)
  Side kicking_foot = Side::kLeft;
  // the model the skill was checked against: joint names and limits in model order, so the skill
  // can be mirrored and checked without the model
  std::string model_name;
  std::vector<std::string> joint_names;
  std::vector<double> lower_rad, upper_rad;
  std::vector<SkillFrame> frames;
  int first_kick_frame = 0;  // index of the `start` frame: kick timing is measured from it

  int TotalCycles() const;
  int FrameStartCycle(int frame) const;  // cycle (from 0) at which frames[frame] begins
  int StartCycle() const { return FrameStartCycle(first_kick_frame); }
  int FindFrame(const std::string& frame_name) const;  // -1 if absent
  int FindJoint(const std::string& joint_name) const;  // -1 if absent
  bool operator==(const Skill&) const = default;
};

// Parses .skl text. `source_name` names the text in error messages ("ut.skl:12: ..."). Throws
// core::InputError naming source:line and what was expected on: a missing `skill` header,
// an unknown keyword or joint, a malformed number, a frame length that is not an integer >= 1, a
// target outside the joint's limits, a gain scale <= 0, a joint twice in one frame or hold, a held
// joint set by a frame, a joint without a target at the first frame that drives joints, no or two
// `start` frames, duplicate frame names.
Skill ParseSkill(const std::string& text, const std::string& source_name,
                 const robot_models::RobotModel& model);
// reads the file and parses it; a missing or unreadable file is an InputError
Skill LoadSkill(const std::string& path, const robot_models::RobotModel& model);

// the skills shipped in robot_models/skills/: "ut", "fast", "goalie_dive"
const std::vector<std::string>& BuiltinSkillNames();
// "ut" → <source dir>/robot_models/skills/ut.skl; a name holding '/' or ending in ".skl" is a path
std::string SkillPath(const std::string& name_or_path);
Skill ResolveSkill(const std::string& name_or_path, const robot_models::RobotModel& model);

// Sagittal mirror (left ↔ right). The joint-name and sign rule and its reason are in
// robot_models/skills/README.md: l↔r swapped; lj2, lj6 (rolls), aj2, aj4, aj3 and hj1 negated;
// lj1, lj3, lj4, lj5, lj7, aj1, hj2 keep their sign.
std::string MirrorJointName(const std::string& joint_name);  // throws InputError if none
int MirrorSign(const std::string& joint_name);               // +1 or -1
// mirrors every frame's targets and scales and flips kicking_foot; throws InputError if a
// mirrored target falls outside the partner joint's limits. Mirror(Mirror(s)) == s.
Skill Mirror(const Skill& skill);
// checks that `model` is left/right symmetric the way Mirror assumes: every joint has a partner,
// and partner axes and limits match the sign rule (model frame M: x forward, y left, z up)
void CheckMirrorSymmetric(const robot_models::RobotModel& model);

// what the skill asks of every joint in one cycle
struct SkillCycle {
  int frame = 0;                        // index into Skill::frames
  bool zero_velocity = false;           // send 0 rad/s to every joint and do not run the controller
  bool past_end = false;                // after the last frame: its targets are held forever
  std::span<const double> targets_rad;  // per model joint; NaN = not commanded (zero velocity)
  std::span<const double> scales;       // per model joint PD gain scale
};

class SkillPlayer {
 public:
  explicit SkillPlayer(Skill skill);
  // cycle counts from 0 at the skill's first cycle (>= 0); the spans live as long as the player
  SkillCycle At(int cycle) const;
  int TotalCycles() const { return total_cycles_; }
  int StartCycle() const { return skill_.StartCycle(); }  // where the first kick frame begins
  const Skill& GetSkill() const { return skill_; }

 private:
  Skill skill_;
  std::vector<int> frame_start_;  // first cycle of each frame
  int total_cycles_ = 0;
  std::vector<double> not_commanded_;  // NaN per joint, for zero-velocity cycles
};

}  // namespace sim
