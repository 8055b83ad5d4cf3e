#include "render/kick_scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "render/renderer.h"

namespace render {
namespace {

using Eigen::Vector3d;
using core::InputError;

// ball farther than this from its start (in the ground plane) has been kicked
constexpr double kMovedM = 0.005;
// fitted cameras keep every point within this fraction of the image's half extents
constexpr double kMargin = 0.88;

int RecordedCycles(const sim::KickOutcome& o) {
  const size_t n = o.ball_path.size();
  if (n == 0)
    throw InputError("kick scene: the kick outcome has no recorded cycles (expected a kick run with "
                     "KickScenario::record = true)");
  if (o.foot_path.size() != n || o.striker_poses.size() != n ||
      (!o.goalie_poses.empty() && o.goalie_poses.size() != n))
    throw InputError("kick scene: recorded paths disagree in length (ball " + std::to_string(n) +
                     ", foot " + std::to_string(o.foot_path.size()) + ", striker " +
                     std::to_string(o.striker_poses.size()) + ", goalie " +
                     std::to_string(o.goalie_poses.size()) + " cycles)");
  return static_cast<int>(n);
}

void CheckCycle(int cycle, int n) {
  if (cycle < -1 || cycle >= n)
    throw InputError("kick scene: cycle " + std::to_string(cycle) + " (expected -1 or 0.." +
                     std::to_string(n - 1) + ")");
}

// the points the camera must show: the ball's path and every recorded body origin, padded upward
// and downward since body origins sit inside the meshes
std::vector<Vector3d> PointsOfInterest(const sim::KickOutcome& o) {
  std::vector<Vector3d> pts = {o.ball_start, o.ball_final};
  for (const Vector3d& p : o.ball_path) pts.push_back(p);
  auto add_pose = [&pts](const std::vector<Eigen::Isometry3d>& bodies) {
    for (const Eigen::Isometry3d& X : bodies) {
      pts.push_back(X.translation() + Vector3d(0, 0, 0.1));
      pts.push_back(X.translation() - Vector3d(0, 0, 0.05));
    }
  };
  auto add_robot = [&add_pose](const std::vector<std::vector<Eigen::Isometry3d>>& poses) {
    // every 5th cycle and the last are plenty: robots move little in 0.1 s
    for (size_t c = 0; c < poses.size(); c += 5) add_pose(poses[c]);
    if (!poses.empty()) add_pose(poses.back());
  };
  add_robot(o.striker_poses);
  add_robot(o.goalie_poses);
  return pts;
}

}  // namespace

int ContactCycle(const sim::KickOutcome& o) {
  const int n = RecordedCycles(o);
  for (int c = 0; c < n; ++c)
    if ((o.ball_path[c] - o.ball_start).head<2>().norm() > kMovedM) return c;
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int c = 0; c < n; ++c) {
    const double d = (o.foot_path[c] - o.ball_start).norm();
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

Scene KickScene(const sim::KickOutcome& o, const robot_models::RobotModel& model,
                        const sim::FieldSpec& field, int cycle) {
  const int n = RecordedCycles(o);
  CheckCycle(cycle, n);
  const double ball_radius = o.ball_start.z();
  if (!(ball_radius > 0) || !std::isfinite(ball_radius))
    throw InputError("kick scene: ball start height " + std::to_string(ball_radius) +
                     " m (expected the ball at rest on the ground, height = radius > 0)");
  const int contact = ContactCycle(o);
  const int pose_cycle = cycle < 0 ? contact : cycle;
  const int last = cycle < 0 ? n - 1 : cycle;

  Scene scene;
  AddField(scene, field);
  AddRobot(scene, model, o.striker_poses[pose_cycle]);
  if (!o.goalie_poses.empty()) AddRobot(scene, model, o.goalie_poses[pose_cycle], kGoalieTint);
  AddBall(scene, cycle < 0 ? o.ball_final : o.ball_path[cycle], ball_radius);
  // from the last cycle at rest, so the line starts at the ball's start
  const int first = std::max(0, contact - 1);
  if (last > first) {
    std::vector<Vector3d> traj(o.ball_path.begin() + first, o.ball_path.begin() + last + 1);
    const size_t before = scene.markers.size();
    AddTrajectory(scene, std::move(traj), kTrajectoryColour, 2.5);
    // the 0.2 s dots of a slow or resting ball are larger than the ball and would hide it
    const Vector3d shown = cycle < 0 ? o.ball_final : o.ball_path[cycle];
    scene.markers.erase(std::remove_if(scene.markers.begin() + before, scene.markers.end(),
                                       [&](const PointMarker& m) {
                                         return (m.p_W - shown).norm() < 4 * ball_radius;
                                       }),
                        scene.markers.end());
  }
  return scene;
}

void AddKickOverlays(Scene& scene, const sim::KickOutcome& o, double kick_angle_rad, int cycle) {
  const int n = RecordedCycles(o);
  CheckCycle(cycle, n);
  if (!std::isfinite(kick_angle_rad)) throw InputError("kick overlays: kick angle is not finite");
  const int last = cycle < 0 ? n - 1 : cycle;
  if (last >= 1)
    AddPolyline(scene, std::vector<Vector3d>(o.foot_path.begin(), o.foot_path.begin() + last + 1),
                        kFootPathColour, 2.0);
  const Vector3d p(o.stand.p_W.x(), o.stand.p_W.y(), 0.005);
  AddMarker(scene, p, kStandColour, 9.0);
  // scaled with the kick so it reads at any zoom, but never shorter than 0.6 m
  const double travel = (o.ball_final - o.ball_start).head<2>().norm();
  const double len = std::clamp(0.35 * travel, 0.6, 3.0);
  const Vector3d from(o.ball_start.x(), o.ball_start.y(), 0.004);
  AddArrow(scene, from, kick_angle_rad, len, 0.05 * std::max(1.0, len / 1.5), kAimColour);
}

namespace {

// keeps the camera's view direction, puts its target on `target` and moves the eye back along the
// view direction until every point lies within kMargin of the image's half extents and at least
// min_depth_m in front of the eye
Camera Dolly(Camera cam, const Vector3d& target, const std::vector<Vector3d>& pts,
                     double aspect, double min_depth_m) {
  const Vector3d f = (cam.target - cam.eye).normalized();
  const Vector3d r = f.cross(cam.up).normalized();
  const Vector3d u = r.cross(f);
  const double ky = kMargin * std::tan(cam.fov_y_rad / 2), kx = ky * aspect;
  double dist = min_depth_m;
  for (const Vector3d& p : pts) {
    const Vector3d q = p - target;
    const double dz = q.dot(f);  // depth beyond the target
    dist = std::max({dist, std::abs(q.dot(r)) / kx - dz, std::abs(q.dot(u)) / ky - dz, min_depth_m - dz});
  }
  cam.target = target;
  cam.eye = target - dist * f;
  cam.far_m = std::max(cam.far_m, dist + 100);
  return cam;
}

// the top view of the box around the points, padded, at least min_x × min_y
Camera TopView(const std::vector<Vector3d>& pts, double pad, double min_x, double min_y,
                       double field_half_length) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ZoomBox box{kInf, -kInf, kInf, -kInf};
  for (const Vector3d& p : pts) {
    box.x_min = std::min(box.x_min, p.x()), box.x_max = std::max(box.x_max, p.x());
    box.y_min = std::min(box.y_min, p.y()), box.y_max = std::max(box.y_max, p.y());
  }
  auto widen = [pad](double& lo, double& hi, double min_size) {
    const double c = (lo + hi) / 2, half = std::max((hi - lo) / 2 + pad, min_size / 2);
    lo = c - half, hi = c + half;
  };
  widen(box.x_min, box.x_max, min_x);
  widen(box.y_min, box.y_max, min_y);
  return MakeCamera("top", Vector3d(box.x_min, box.y_min, 0), 0, box, field_half_length);
}

}  // namespace

Camera KickCamera(const std::string& name, const sim::KickOutcome& o, double kick_angle_rad,
                          const sim::FieldSpec& field, int w, int h) {
  RecordedCycles(o);
  if (w < 1 || h < 1) throw InputError("kick camera: image size must be positive");
  const Vector3d mid = 0.5 * (o.ball_start + o.ball_final);
  const Vector3d focus(mid.x(), mid.y(), 0);
  const std::vector<Vector3d> pts = PointsOfInterest(o);
  const double aspect = static_cast<double>(w) / h;

  // validates the name and gives the preset's view direction
  Camera cam = MakeCamera(name, focus, kick_angle_rad, std::nullopt, field.HalfLength());
  if (name == "top") return TopView(pts, 0.5, 3.0, 2.0, field.HalfLength());
  if (name == "goal") {
    // the eye stays behind the goal; aim at the focus and open or narrow the view to fit
    cam.target = focus + Vector3d(0, 0, 0.2);
    const Vector3d f = (cam.target - cam.eye).normalized();
    const Vector3d r = f.cross(cam.up).normalized(), u = r.cross(f);
    double t = 0;  // tan of the half angle needed vertically
    for (const Vector3d& p : pts) {
      const Vector3d q = p - cam.eye;
      const double depth = q.dot(f);
      if (depth < 0.1) continue;
      t = std::max({t, std::abs(q.dot(u)) / depth, std::abs(q.dot(r)) / depth / aspect});
    }
    cam.fov_y_rad = std::clamp(2 * std::atan(t / kMargin), 10 * M_PI / 180, 90 * M_PI / 180);
    return cam;
  }
  // side, behind: the eye at least 2.5 m from everything, so "behind" does not sit in the striker's
  // back
  return Dolly(cam, focus + Vector3d(0, 0, 0.25), pts, aspect, 2.5);
}

Camera StrikerCamera(const Camera& main, const sim::KickOutcome& o, int cycle,
                             const sim::FieldSpec& field, int w, int h) {
  const int n = RecordedCycles(o);
  CheckCycle(cycle, n);
  if (w < 1 || h < 1) throw InputError("striker camera: image size must be positive");
  const int c = cycle < 0 ? ContactCycle(o) : cycle;
  std::vector<Vector3d> pts = {o.ball_start};
  Vector3d lo = o.ball_start, hi = o.ball_start;
  for (const Eigen::Isometry3d& X : o.striker_poses[c]) {
    pts.push_back(X.translation() + Vector3d(0, 0, 0.1));
    pts.push_back(X.translation() - Vector3d(0, 0, 0.05));
  }
  for (const Vector3d& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (main.orthographic) return TopView(pts, 0.15, 0.8, 0.6, field.HalfLength());
  return Dolly(main, 0.5 * (lo + hi), pts, static_cast<double>(w) / h, 0.5);
}

double BenchKickSceneFps(const sim::KickOutcome& outcome, const robot_models::RobotModel& model,
                         const sim::FieldSpec& field, int w, int h, int frames) {
  const Scene scene = KickScene(outcome, model, field);
  const Camera cam = KickCamera("side", outcome, 0.0, field, w, h);
  Renderer renderer;
  renderer.Render(scene, cam, w, h);  // context creation and first-frame setup not timed
  return BenchRenderFps(scene, cam, w, h, frames);
}

}  // namespace render
