#pragma once
// kicklab's recorded episodes as one monitor log: kicks (sim::KickScenario::record) and goalie dives
// (sim::DiveTrialOptions::record), one after another on one clock. Each episode opens with a full
// state (its robots were placed anew) in PlayOn and ends on its last cycle, with the play mode the
// server would switch to: Goal_Left / Goal_Right with the score, or the kick-in, corner or goal
// kick when the ball left the field; PlayOn otherwise (at rest, at the goalie, at the time limit).
#include <string>
#include <vector>

#include "monitor/monitor_log.h"
#include "sim/dive_trial.h"
#include "sim/kick_episode.h"

namespace monitor {

struct EpisodeLogOptions {
  std::vector<RobotEntry> robots;      // robot i of the recorded world
  std::string team_left, team_right;   // empty: that team is not sent
  double cycle_s = 0.02;               // the recording's cycle
  int stride = 1;                      // log every stride-th cycle (LogStride) and each episode's last
};

class EpisodeLog {
 public:
  EpisodeLog(const robot_models::RobotModel& model, const sim::FieldSpec& field,
             const sim::BallSpec& ball, EpisodeLogOptions options);
  // robot 0 the striker, robot 1 the goalie when the scene has two. Throws InputError if the kick
  // was not recorded or its recorded paths disagree with the scene.
  void AddKick(const sim::KickOutcome& kick);
  // the diving robot is robot 0
  void AddDive(const sim::DiveTrialResult& dive);
  const MonitorLogWriter& Writer() const { return writer_; }
  double EndTimeS() const { return time_s_; }

 private:
  void AddEpisode(const std::vector<Frame>& frames);
  EpisodeLogOptions options_;
  sim::FieldSpec field_;
  sim::BallSpec ball_;
  MonitorLogWriter writer_;
  double time_s_ = 0;  // the clock at the end of the last episode
  int score_left_ = 0, score_right_ = 0;
};

// the play mode the server switches to when a kick ends as `kick` did, and the change of score; the
// striker plays left, the goalie right; the last touch is the goalie's if it touched the ball
struct KickEnd {
  int play_mode = kPlayOn;
  int goals_left = 0, goals_right = 0;
};
KickEnd KickEndOf(const sim::KickOutcome& kick, const sim::FieldSpec& field, const sim::BallSpec& ball);

}  // namespace monitor
