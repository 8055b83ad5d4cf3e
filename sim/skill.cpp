#include "sim/skill.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string_view>

#include "core/data_path.h"
#include "core/error.h"

namespace sim {
namespace {

using core::InputError;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// a target this close beyond a limit is the limit itself (degree → radian rounding, e.g. llj4 -130)
constexpr double kLimitToleranceRad = 1e-9;
// a whole skill lasts at most 1500 cycles (30 s; ut lasts 244): every kick simulates its skill
// and the wind-up cache keeps a pose per cycle, so a longer one is a hang, not a kick; it also keeps
// cycle sums far from int overflow
constexpr int kMaxSkillCycles = 1500;
// PD gain scales above this make the controller's torque command meaningless (ut uses 12.8)
constexpr double kMaxGainScale = 100.0;
// a .skl file is a few KB; refuse what cannot be one before reading it all
constexpr std::uintmax_t kMaxSkillFileBytes = 1 << 20;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string FormatDeg(double rad) {
  std::ostringstream out;
  out << rad / kRadPerDeg;
  return out.str();
}

std::vector<std::string> SplitWords(std::string_view line) {
  if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<std::string> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

bool IsKeyword(const std::string& word) {
  return word == "skill" || word == "kicking_foot" || word == "hold" || word == "frame" ||
         word == "scale" || word == "scale-reset";
}

class Parser {
 public:
  Parser(const std::string& source, const robot_models::RobotModel& model)
      : source_(source), model_(model), n_(static_cast<int>(model.joints.size())) {
    targets_.assign(n_, kNaN);
    scales_.assign(n_, 1.0);
    held_line_.assign(n_, 0);
    skill_.source = source;
    skill_.model_name = model.name;
    for (const auto& joint : model.joints) {
      skill_.joint_names.push_back(joint.name);
      skill_.lower_rad.push_back(joint.lower_rad);
      skill_.upper_rad.push_back(joint.upper_rad);
    }
  }

  Skill Parse(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    while (std::getline(in, raw)) {
      ++line_;
      std::vector<std::string> words = SplitWords(raw);
      if (!words.empty()) ParseLine(words);
    }
    if (!have_name_) {
      throw InputError(source_ + ": empty skill file; expected a 'skill <name>' header line");
    }
    FinishFrame();
    return Finish();
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line_) + ": " + what);
  }

  double Number(const std::string& word, const std::string& what) const {
    std::string_view text = word;
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value)) {
      Fail("malformed number '" + word + "' for " + what + "; expected a decimal number");
    }
    return value;
  }

  int Joint(const std::string& word) const {
    int j = model_.FindJoint(word);
    if (j < 0) {
      std::string names;
      for (const auto& joint : model_.joints) names += (names.empty() ? "" : ", ") + joint.name;
      Fail("unknown joint '" + word + "'; expected a joint of model '" + model_.name + "' (" +
           names + ")");
    }
    return j;
  }

  // a target in degrees, checked against the joint's limits; within rounding of a limit → the limit
  double Target(int j, const std::string& word) const {
    const auto& joint = model_.joints[j];
    double rad = Number(word, "the target of " + joint.name + " (degrees)") * kRadPerDeg;
    if (rad < joint.lower_rad - kLimitToleranceRad || rad > joint.upper_rad + kLimitToleranceRad) {
      Fail("target " + word + " deg for " + joint.name + " is outside its limits [" +
           FormatDeg(joint.lower_rad) + ", " + FormatDeg(joint.upper_rad) + "] deg");
    }
    return std::min(std::max(rad, joint.lower_rad), joint.upper_rad);
  }

  void ExpectPairs(const std::vector<std::string>& words, size_t first, const std::string& what) {
    if (words.size() <= first) Fail("'" + words[0] + "' needs at least one " + what + " pair");
    if ((words.size() - first) % 2 != 0) {
      Fail("'" + words.back() + "' has no value; expected " + what + " pairs");
    }
  }

  void ParseLine(const std::vector<std::string>& words) {
    const std::string& key = words[0];
    if (!have_name_) {
      if (key != "skill") Fail("expected the 'skill <name>' header first, found '" + key + "'");
      if (words.size() != 2) Fail("expected 'skill <name>' with one name");
      skill_.name = words[1];
      have_name_ = true;
      name_line_ = line_;
      return;
    }
    if (key == "skill") {
      Fail("second 'skill' header (the first is on line " + std::to_string(name_line_) + ")");
    }
    if (key == "kicking_foot") return ParseKickingFoot(words);
    if (key == "hold") return ParseHold(words);
    if (key == "frame") return ParseFrameHeader(words);
    if (key == "scale" || key == "scale-reset" || model_.FindJoint(key) >= 0) {
      if (!in_frame_) {
        Fail("'" + key + "' outside a frame; expected a 'frame <name> <cycles>' line first");
      }
      if (frame_.zero_velocity) {
        Fail("frame '" + frame_.name + "' is zero-velocity and takes no targets or scales");
      }
      if (key == "scale") return ParseScale(words);
      if (key == "scale-reset") {
        if (words.size() != 1) Fail("'scale-reset' takes no arguments");
        scales_.assign(n_, 1.0);
        return;
      }
      return ParseTargets(words);
    }
    Fail("unknown keyword '" + key +
         "'; expected skill, kicking_foot, hold, frame, scale, scale-reset or a joint name");
  }

  void ParseKickingFoot(const std::vector<std::string>& words) {
    if (have_foot_) Fail("second 'kicking_foot' line");
    if (in_frame_ || !skill_.frames.empty()) Fail("'kicking_foot' belongs before the first frame");
    if (words.size() != 2 || (words[1] != "left" && words[1] != "right")) {
      Fail("expected 'kicking_foot left' or 'kicking_foot right'");
    }
    skill_.kicking_foot = words[1] == "left" ? Side::kLeft : Side::kRight;
    have_foot_ = true;
  }

  void ParseHold(const std::vector<std::string>& words) {
    if (in_frame_) Fail("'hold' belongs before the first frame");
    ExpectPairs(words, 1, "joint/degrees");
    for (size_t i = 1; i < words.size(); i += 2) {
      int j = Joint(words[i]);
      if (held_line_[j] != 0) {
        Fail("joint " + words[i] + " is held twice (first on line " +
             std::to_string(held_line_[j]) + ")");
      }
      held_line_[j] = line_;
      targets_[j] = Target(j, words[i + 1]);
    }
  }

  void ParseFrameHeader(const std::vector<std::string>& words) {
    FinishFrame();
    if (!have_foot_) Fail("expected a 'kicking_foot left|right' line before the first frame");
    if (words.size() < 3) Fail("expected 'frame <name> <cycles> [start] [zero-velocity]'");
    frame_ = SkillFrame{};
    frame_.name = words[1];
    frame_.line = line_;
    if (IsKeyword(frame_.name)) Fail("frame name '" + frame_.name + "' is a keyword");
    for (const auto& other : skill_.frames) {
      if (other.name == frame_.name) {
        Fail("second frame named '" + frame_.name + "' (first on line " +
             std::to_string(other.line) + ")");
      }
    }
    const std::string& length = words[2];
    int cycles = 0;
    auto [end, ec] = std::from_chars(length.data(), length.data() + length.size(), cycles);
    if (ec == std::errc::result_out_of_range) {
      cycles = length[0] == '-' ? 0 : kMaxSkillCycles + 1;
    } else if (ec != std::errc() || end != length.data() + length.size()) {
      Fail("frame length '" + length + "' is not a whole number; expected cycles, an integer >= 1");
    }
    if (cycles < 1) Fail("frame length " + length + " must be at least 1 cycle");
    int before = 0;
    for (const SkillFrame& f : skill_.frames) before += f.cycles;
    if (cycles > kMaxSkillCycles - before) {
      Fail("frame length " + length + " makes the skill too long: " + std::to_string(before) +
           " cycles before this frame; expected at most " + std::to_string(kMaxSkillCycles) +
           " cycles (30 s) in all");
    }
    frame_.cycles = cycles;
    bool start = false;
    for (size_t i = 3; i < words.size(); ++i) {
      if (words[i] == "start" && !start) {
        start = true;
      } else if (words[i] == "zero-velocity" && !frame_.zero_velocity) {
        frame_.zero_velocity = true;
      } else {
        Fail("unexpected '" + words[i] +
             "' after the frame length; expected start or zero-velocity, each at most once");
      }
    }
    if (start) {
      if (start_line_ != 0) {
        Fail("second 'start' frame (the first is on line " + std::to_string(start_line_) + ")");
      }
      start_line_ = line_;
      skill_.first_kick_frame = static_cast<int>(skill_.frames.size());
    }
    target_line_.assign(n_, 0);
    scale_line_.assign(n_, 0);
    in_frame_ = true;
  }

  void ParseScale(const std::vector<std::string>& words) {
    ExpectPairs(words, 1, "joint-or-all/factor");
    for (size_t i = 1; i < words.size(); i += 2) {
      bool all = words[i] == "all";
      int j = all ? -1 : Joint(words[i]);
      double factor = Number(words[i + 1], "the gain scale of " + words[i]);
      if (factor <= 0) Fail("gain scale " + words[i + 1] + " for " + words[i] + " must be > 0");
      if (factor > kMaxGainScale)
        Fail("gain scale " + words[i + 1] + " for " + words[i] + " is too large; expected a factor in (0, 100]");
      if (all) {
        scales_.assign(n_, factor);
        continue;
      }
      if (scale_line_[j] != 0) {
        Fail("joint " + words[i] + " is scaled twice in frame '" + frame_.name +
             "' (first on line " + std::to_string(scale_line_[j]) + ")");
      }
      scale_line_[j] = line_;
      scales_[j] = factor;
    }
  }

  void ParseTargets(const std::vector<std::string>& words) {
    ExpectPairs(words, 0, "joint/degrees");
    for (size_t i = 0; i < words.size(); i += 2) {
      int j = Joint(words[i]);
      if (held_line_[j] != 0) {
        Fail("joint " + words[i] + " is held (line " + std::to_string(held_line_[j]) +
             "); a frame may not set it");
      }
      if (target_line_[j] != 0) {
        Fail("joint " + words[i] + " appears twice in frame '" + frame_.name + "' (first on line " +
             std::to_string(target_line_[j]) + ")");
      }
      target_line_[j] = line_;
      targets_[j] = Target(j, words[i + 1]);
    }
  }

  void FinishFrame() {
    if (!in_frame_) return;
    in_frame_ = false;
    frame_.scales = scales_;
    if (!frame_.zero_velocity) {
      // the first frame that drives joints must give every joint a target: no silent default
      std::string missing;
      for (int j = 0; j < n_; ++j) {
        if (!std::isnan(targets_[j])) continue;
        missing += (missing.empty() ? "" : ", ") + model_.joints[j].name;
      }
      if (!missing.empty()) {
        throw InputError(source_ + ":" + std::to_string(frame_.line) + ": frame '" + frame_.name +
                         "' is the first to drive joints, but these have no target yet: " +
                         missing + "; set them in this frame or in a hold line");
      }
      frame_.targets_rad = targets_;
      have_commanded_ = true;
    }
    skill_.frames.push_back(frame_);
  }

  Skill Finish() {
    if (skill_.frames.empty()) {
      throw InputError(source_ + ": skill '" + skill_.name +
                       "' has no frames; expected at least one 'frame <name> <cycles>' line");
    }
    if (!have_commanded_) {
      throw InputError(source_ + ": skill '" + skill_.name +
                       "' has only zero-velocity frames; expected a frame with targets");
    }
    if (start_line_ == 0) {
      throw InputError(source_ + ": skill '" + skill_.name +
                       "' marks no frame as 'start'; expected one 'frame <name> <cycles> start' "
                       "(kick timing is measured from it)");
    }
    return skill_;
  }

  std::string source_;
  const robot_models::RobotModel& model_;
  int n_;
  int line_ = 0;
  Skill skill_;
  bool have_name_ = false, have_foot_ = false, have_commanded_ = false;
  int name_line_ = 0;
  int start_line_ = 0;
  bool in_frame_ = false;
  SkillFrame frame_;
  std::vector<double> targets_, scales_;       // in force at the current line
  std::vector<int> held_line_;                 // line of the hold, 0 = not held
  std::vector<int> target_line_, scale_line_;  // line in the current frame, 0 = not set there
};

}  // namespace

int Skill::TotalCycles() const { return FrameStartCycle(static_cast<int>(frames.size())); }

int Skill::FrameStartCycle(int frame) const {
  int cycle = 0;
  for (int f = 0; f < frame && f < static_cast<int>(frames.size()); ++f) cycle += frames[f].cycles;
  return cycle;
}

int Skill::FindFrame(const std::string& frame_name) const {
  for (size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].name == frame_name) return static_cast<int>(f);
  }
  return -1;
}

int Skill::FindJoint(const std::string& joint_name) const {
  for (size_t j = 0; j < joint_names.size(); ++j) {
    if (joint_names[j] == joint_name) return static_cast<int>(j);
  }
  return -1;
}

Skill ParseSkill(const std::string& text, const std::string& source_name,
                 const robot_models::RobotModel& model) {
  return Parser(source_name, model).Parse(text);
}

Skill LoadSkill(const std::string& path, const robot_models::RobotModel& model) {
  std::error_code ec;
  // a folder or a device would read as an empty or endless skill
  const bool regular = std::filesystem::is_regular_file(path, ec);
  if (!regular && std::filesystem::exists(path, ec))
    throw InputError(path + ": not a regular file; expected a readable .skl file");
  if (regular && std::filesystem::file_size(path, ec) > kMaxSkillFileBytes)
    throw InputError(path + ": skill file larger than " + std::to_string(kMaxSkillFileBytes) +
                     " bytes; expected a .skl file of a few KB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open skill file; expected a readable .skl file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return ParseSkill(text.str(), path, model);
}

const std::vector<std::string>& BuiltinSkillNames() {
  static const std::vector<std::string> kNames = {"ut", "fast", "goalie_dive"};
  return kNames;
}

std::string SkillPath(const std::string& name_or_path) {
  const std::string& s = name_or_path;
  bool is_path = s.find('/') != std::string::npos ||
                 (s.size() >= 4 && s.compare(s.size() - 4, 4, ".skl") == 0);
  if (is_path) return s;
  for (const auto& name : BuiltinSkillNames()) {
    if (name == s) return core::DataPath("robot_models/skills/" + s + ".skl");
  }
  std::string names;
  for (const auto& name : BuiltinSkillNames()) names += (names.empty() ? "" : ", ") + name;
  throw InputError("skill '" + s + "': unknown name; expected one of " + names +
                   " or a path to a .skl file");
}

Skill ResolveSkill(const std::string& name_or_path, const robot_models::RobotModel& model) {
  return LoadSkill(SkillPath(name_or_path), model);
}

std::string MirrorJointName(const std::string& joint_name) {
  const std::string& n = joint_name;
  if (n == "hj1" || n == "hj2") return n;
  bool limb = n.size() == 4 && (n[0] == 'l' || n[0] == 'r') && (n[1] == 'l' || n[1] == 'a') &&
              n[2] == 'j' && n[3] >= '1' && n[3] <= (n[1] == 'l' ? '7' : '4');
  if (!limb) {
    throw InputError("joint '" + n +
                     "': no mirror partner; expected hj1, hj2, laj1..4, raj1..4, "
                     "llj1..7 or rlj1..7");
  }
  std::string mirrored = n;
  mirrored[0] = n[0] == 'l' ? 'r' : 'l';
  return mirrored;
}

int MirrorSign(const std::string& joint_name) {
  MirrorJointName(joint_name);                                        // validates the name
  const std::string kind = joint_name.substr(joint_name.size() - 3);  // "lj2", "aj3", "hj1"
  // rolls and yaws flip under the sagittal mirror; pitches (and lj1, see README) do not
  if (kind == "lj2" || kind == "lj6" || kind == "aj2" || kind == "aj3" || kind == "aj4" ||
      kind == "hj1") {
    return -1;
  }
  return 1;
}

Skill Mirror(const Skill& skill) {
  const int n = static_cast<int>(skill.joint_names.size());
  std::vector<int> partner(n);
  std::vector<double> sign(n);
  for (int j = 0; j < n; ++j) {
    const std::string other = MirrorJointName(skill.joint_names[j]);
    partner[j] = skill.FindJoint(other);
    if (partner[j] < 0) {
      throw InputError(skill.source + ": skill '" + skill.name + "' cannot be mirrored: joint " +
                       skill.joint_names[j] + " has no partner " + other + " in model '" +
                       skill.model_name + "'");
    }
    sign[j] = MirrorSign(skill.joint_names[j]);
  }
  Skill mirrored = skill;
  mirrored.kicking_foot = skill.kicking_foot == Side::kLeft ? Side::kRight : Side::kLeft;
  for (size_t f = 0; f < skill.frames.size(); ++f) {
    const SkillFrame& from = skill.frames[f];
    SkillFrame& to = mirrored.frames[f];
    for (int j = 0; j < n; ++j) {
      const int p = partner[j];
      to.scales[p] = from.scales[j];
      if (from.targets_rad.empty()) continue;
      const double target = sign[j] * from.targets_rad[j];
      if (target < skill.lower_rad[p] - kLimitToleranceRad ||
          target > skill.upper_rad[p] + kLimitToleranceRad) {
        throw InputError(
            skill.source + ":" + std::to_string(from.line) + ": mirroring frame '" + from.name +
            "': " + skill.joint_names[j] + " " + FormatDeg(from.targets_rad[j]) + " deg becomes " +
            skill.joint_names[p] + " " + FormatDeg(target) + " deg, outside its limits [" +
            FormatDeg(skill.lower_rad[p]) + ", " + FormatDeg(skill.upper_rad[p]) + "] deg");
      }
      to.targets_rad[p] = target;
    }
  }
  return mirrored;
}

void CheckMirrorSymmetric(const robot_models::RobotModel& model) {
  const std::string where = "model '" + model.name + "' (" + model.source_path + ")";
  for (const auto& joint : model.joints) {
    const std::string other_name = MirrorJointName(joint.name);
    const int o = model.FindJoint(other_name);
    if (o < 0) throw InputError(where + ": joint " + joint.name + " has no partner " + other_name);
    const auto& other = model.joints[o];
    const int s = MirrorSign(joint.name);
    // reflection y → -y; a hinge axis is a pseudovector, so it maps to -R·a, and an angle θ about
    // -R·a equals -θ about R·a: same sign ⇔ the partner's axis is -R·a
    const Eigen::Vector3d reflected(joint.axis_M.x(), -joint.axis_M.y(), joint.axis_M.z());
    const Eigen::Vector3d expected = s > 0 ? Eigen::Vector3d(-reflected) : reflected;
    if ((other.axis_M - expected).norm() > 1e-6) {
      std::ostringstream msg;
      msg << where << ": joint " << other.name << " axis (" << other.axis_M.transpose()
          << ") is not the mirror of " << joint.name << " axis (" << joint.axis_M.transpose()
          << ") with sign " << s << "; expected (" << expected.transpose() << ")";
      throw InputError(msg.str());
    }
    const double lower = s > 0 ? joint.lower_rad : -joint.upper_rad;
    const double upper = s > 0 ? joint.upper_rad : -joint.lower_rad;
    if (std::abs(other.lower_rad - lower) > kLimitToleranceRad ||
        std::abs(other.upper_rad - upper) > kLimitToleranceRad) {
      throw InputError(where + ": joint " + other.name + " limits [" + FormatDeg(other.lower_rad) +
                       ", " + FormatDeg(other.upper_rad) + "] deg are not the mirror of " +
                       joint.name + "'s; expected [" + FormatDeg(lower) + ", " + FormatDeg(upper) +
                       "] deg");
    }
  }
}

SkillPlayer::SkillPlayer(Skill skill) : skill_(std::move(skill)) {
  for (const auto& frame : skill_.frames) {
    frame_start_.push_back(total_cycles_);
    total_cycles_ += frame.cycles;
  }
  not_commanded_.assign(skill_.joint_names.size(), kNaN);
}

SkillCycle SkillPlayer::At(int cycle) const {
  SkillCycle out;
  int f = static_cast<int>(skill_.frames.size()) - 1;
  out.past_end = cycle >= total_cycles_;
  if (!out.past_end) {
    while (f > 0 && frame_start_[f] > cycle) --f;
  }
  const SkillFrame& frame = skill_.frames[f];
  out.frame = f;
  out.zero_velocity = frame.zero_velocity;
  out.targets_rad = frame.zero_velocity ? std::span<const double>(not_commanded_)
                                        : std::span<const double>(frame.targets_rad);
  out.scales = frame.scales;
  return out;
}

}  // namespace sim
