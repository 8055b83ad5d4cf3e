#pragma once
// `kicklab render kick`'s pictures of one recorded kick: the still of the whole kick and frames
// through it, each through one KickCamera with a caption, the overlays' legend and a close-up of
// the striker.
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/renderer.h"
#include "robot_models/robot_model.h"
#include "sim/kick_episode.h"
#include "sim/specs.h"

namespace render {

class KickPictures {
 public:
  // `kick` recorded (sim::KickScenario::record), aimed at kick_angle_rad, recorded every cycle_s;
  // camera one of CameraNames(); the references must outlive this
  KickPictures(const sim::KickOutcome& kick, const robot_models::RobotModel& model,
               const sim::FieldSpec& field, double kick_angle_rad, double cycle_s,
               const std::string& camera, int w, int h);
  // the whole kick: the robots at contact, the ball where it stopped; captioned with its range,
  // offset and end_name, sim::KickTerminalName of how it ended (render links no sim code)
  Image Still(const std::string& end_name) const;
  // frame i of n (0 <= i < n), evenly spaced from the first to the last recorded cycle; captioned
  // with its time
  Image Frame(int i, int n) const;

 private:
  const sim::KickOutcome& kick_;
  const robot_models::RobotModel& model_;
  const sim::FieldSpec& field_;
  double angle_, cycle_s_;
  int w_, h_;
  Camera camera_;
  Renderer renderer_;
};

}  // namespace render
