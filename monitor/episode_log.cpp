#include "monitor/episode_log.h"

#include <cmath>

#include "core/error.h"

namespace monitor {

EpisodeLog::EpisodeLog(const robot_models::RobotModel& model, const sim::FieldSpec& field,
                       const sim::BallSpec& ball, EpisodeLogOptions options)
    : options_(std::move(options)),
      field_(field),
      ball_(ball),
      writer_(BuildServerScene(model, field, ball, options_.robots),
              LogHeader{field, ball, options_.team_left, options_.team_right}) {
  if (options_.stride < 1) throw core::InputError("monitor log: stride must be >= 1");
}

void EpisodeLog::AddEpisode(const std::vector<Frame>& frames) {
  const int n = static_cast<int>(frames.size());
  for (int k = 0; k < n; ++k)
    if (k % options_.stride == 0 || k == n - 1) writer_.Add(frames[k], k == 0);
}

KickEnd KickEndOf(const sim::KickOutcome& o, const sim::FieldSpec& field, const sim::BallSpec& ball) {
  KickEnd end;
  switch (o.terminal) {
    case sim::KickTerminal::kGoal:
      end.play_mode = kGoalLeft;  // the striker's team (left) scored in the right goal
      end.goals_left = 1;
      return end;
    case sim::KickTerminal::kOwnGoal:
      end.play_mode = kGoalRight;
      end.goals_right = 1;
      return end;
    case sim::KickTerminal::kOut: {
      const bool left_touched_last = !o.goalie_touched;
      const Eigen::Vector3d& p = o.ball_final;
      // out over a touch line if it is beyond one; else over a goal line
      if (std::abs(p.y()) > field.HalfWidth() + ball.radius_m) {
        end.play_mode = left_touched_last ? kKickInRight : kKickInLeft;
      } else if (p.x() > 0) {  // behind the right team's goal line
        end.play_mode = left_touched_last ? kGoalKickRight : kCornerKickLeft;
      } else {
        end.play_mode = left_touched_last ? kCornerKickRight : kGoalKickLeft;
      }
      return end;
    }
    default:
      return end;  // the ball is still in play
  }
}

void EpisodeLog::AddKick(const sim::KickOutcome& o) {
  const std::size_t n = o.ball_path.size();
  const std::size_t robots = options_.robots.size();
  if (n == 0 || o.ball_orientation.size() != n || o.striker_poses.size() != n)
    throw core::InputError("monitor log: the kick was not recorded (expected "
                                   "KickScenario::record = true)");
  if (robots < 1 || robots > 2 || (robots == 2) != !o.goalie_poses.empty() ||
      (robots == 2 && o.goalie_poses.size() != n))
    throw core::InputError("monitor log: the kick's robots (" +
                                   std::string(o.goalie_poses.empty() ? "striker" : "striker and goalie") +
                                   ") do not match the log's " + std::to_string(robots));
  const KickEnd end = KickEndOf(o, field_, ball_);
  std::vector<Frame> frames(n);
  for (std::size_t c = 0; c < n; ++c) {
    Frame& f = frames[c];
    // the recording holds the state after cycle c, i.e. after c + 1 steps
    f.time_s = time_s_ + (c + 1) * options_.cycle_s;
    f.ball = Eigen::Isometry3d::Identity();
    f.ball.linear() = o.ball_orientation[c].toRotationMatrix();
    f.ball.translation() = o.ball_path[c];
    f.robots.push_back(o.striker_poses[c]);
    if (robots == 2) f.robots.push_back(o.goalie_poses[c]);
    f.score_left = score_left_;
    f.score_right = score_right_;
  }
  frames.back().play_mode = end.play_mode;
  frames.back().score_left += end.goals_left;
  frames.back().score_right += end.goals_right;
  AddEpisode(frames);
  score_left_ += end.goals_left;
  score_right_ += end.goals_right;
  time_s_ += n * options_.cycle_s;
}

void EpisodeLog::AddDive(const sim::DiveTrialResult& r) {
  const std::size_t n = r.trace.size();
  if (n == 0 || r.trace.front().t_s != 0)
    throw core::InputError("monitor log: the dive was not recorded from its placement "
                                   "(expected DiveTrialOptions::trace_cycles_before = "
                                   "kFromPlacement)");
  if (options_.robots.size() != 1)
    throw core::InputError("monitor log: a dive log holds one robot, not " +
                                   std::to_string(options_.robots.size()));
  std::vector<Frame> frames(n);
  for (std::size_t c = 0; c < n; ++c) {
    // entry c is the state after c steps from the placement
    const sim::TraceFrame& t = r.trace[c];
    frames[c].time_s = time_s_ + c * options_.cycle_s;
    frames[c].ball.linear() = t.ball_q_WB.toRotationMatrix();
    frames[c].ball.translation() = t.ball_p_W;
    frames[c].robots.push_back(t.X_WB);
    frames[c].score_left = score_left_;
    frames[c].score_right = score_right_;
  }
  AddEpisode(frames);
  time_s_ += n * options_.cycle_s;
}

}  // namespace monitor
