#pragma once
// Scenes and cameras for a recorded kick (sim::KickScenario::record = true), shared by
// `kicklab render kick` and `kicklab bench render`, and that bench's frame rate.
#include <string>

#include "render/camera.h"
#include "render/scene.h"
#include "robot_models/robot_model.h"
#include "sim/kick_episode.h"
#include "sim/specs.h"

namespace render {

// overlay colours (also used by the legend of `kicklab render kick`)
inline const Eigen::Vector4f kTrajectoryColour{1.0f, 0.88f, 0.10f, 1.0f};
inline const Eigen::Vector4f kFootPathColour{0.15f, 0.85f, 1.0f, 1.0f};
inline const Eigen::Vector4f kStandColour{1.0f, 0.20f, 0.85f, 1.0f};
inline const Eigen::Vector4f kAimColour{1.0f, 0.20f, 0.85f, 0.85f};
inline const Eigen::Vector4f kGoalieTint{1.0f, 0.55f, 0.50f, 1.0f};

// the first recorded cycle in which the ball has moved more than 5 mm from its start (the
// striker's contact); for a kick that never moved the ball, the cycle of the kicking foot's closest
// approach to it. Throws core::InputError if the outcome holds no recording.
int ContactCycle(const sim::KickOutcome& outcome);

// the standard kick scene: field, striker (and goalie, if recorded) posed at `cycle`, the ball and
// its trajectory (polyline, a marker every 0.2 s) from the contact on. cycle = -1 is the still of
// the whole kick: robots at ContactCycle, the ball where it stopped, the whole trajectory; a cycle
// in [0, recorded cycles) shows everything as of that cycle, with the trajectory so far. The ball
// radius is its start height (it starts at rest on the ground). The 0.2 s markers within 4 ball radii
// of the shown ball are dropped, since they would hide it. Throws core::InputError on
// a missing or inconsistent recording or a cycle out of range.
Scene KickScene(const sim::KickOutcome& outcome, const robot_models::RobotModel& model,
                        const sim::FieldSpec& field, int cycle = -1);

// the kick's overlays: the kicking foot's path (up to `cycle`; all of it for -1), the stand point P
// (torso centre as placed, with the placement error) and the aim: a ground arrow from the ball's
// start along kick_angle_rad (0 = +x, positive toward +y)
void AddKickOverlays(Scene& scene, const sim::KickOutcome& outcome, double kick_angle_rad,
                     int cycle = -1);

// a camera preset (CameraNames()) aimed at the midpoint of the ball's start and end and
// fitted so that the ball's whole path and both robots (every recorded pose) fit a w×h image:
// "side" and "behind" keep their view direction and move the eye along it, "goal" keeps its eye
// and sets the field of view, "top" zooms to the box around them (at least 3 m × 2 m). Throws
// core::InputError on an unknown name or a missing recording.
Camera KickCamera(const std::string& name, const sim::KickOutcome& outcome,
                          double kick_angle_rad, const sim::FieldSpec& field, int w, int h);

// a close-up of the striker at `cycle` (-1: ContactCycle) and the ball's start for a w×h inset:
// the view direction of `main` (a perspective camera moved in, or a top view zoomed in)
Camera StrikerCamera(const Camera& main, const sim::KickOutcome& outcome, int cycle,
                             const sim::FieldSpec& field, int w, int h);

// frames per second rendering the kick's KickScene through its "side" KickCamera at w×h, after
// one untimed frame (the lazy OSMesa load and context creation); `kicklab bench render`
double BenchKickSceneFps(const sim::KickOutcome& outcome, const robot_models::RobotModel& model,
                         const sim::FieldSpec& field, int w, int h, int frames);

}  // namespace render
