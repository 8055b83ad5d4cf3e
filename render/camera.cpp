#include "render/camera.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace render {

using Eigen::Matrix4d;
using Eigen::Vector3d;
using core::InputError;

std::vector<std::string> CameraNames() { return {"side", "behind", "top", "goal"}; }

Camera MakeCamera(const std::string& name, const Vector3d& focus_W, double kick_angle_rad,
                  const std::optional<ZoomBox>& zoom, double field_half_length_m) {
  if (!focus_W.allFinite() || !std::isfinite(kick_angle_rad))
    throw InputError("camera '" + name + "': focus point or kick angle is not finite");
  const Vector3d d(std::cos(kick_angle_rad), std::sin(kick_angle_rad), 0);  // kick direction
  const Vector3d left(-d.y(), d.x(), 0);
  Camera cam;
  cam.name = name;
  if (name == "side") {
    // from the kick's right, so the ball travels left to right across the image
    cam.eye = focus_W - 5.0 * left + 2.0 * d + Vector3d(0, 0, 1.6);
    cam.target = focus_W + 2.0 * d + Vector3d(0, 0, 0.2);
    cam.fov_y_rad = 50 * M_PI / 180;
  } else if (name == "behind") {
    cam.eye = focus_W - 2.5 * d + Vector3d(0, 0, 1.3);
    cam.target = focus_W + 5.0 * d;
    cam.target.z() = 0;
    cam.fov_y_rad = 55 * M_PI / 180;
  } else if (name == "top") {
    const ZoomBox box = zoom.value_or(ZoomBox{});
    if (!(box.x_max > box.x_min) || !(box.y_max > box.y_min))
      throw InputError("camera 'top': zoom box x [" + std::to_string(box.x_min) + ", " + std::to_string(box.x_max) +
                       "], y [" + std::to_string(box.y_min) + ", " + std::to_string(box.y_max) +
                       "] (expected min < max)");
    cam.orthographic = true;
    cam.target = Vector3d((box.x_min + box.x_max) / 2, (box.y_min + box.y_max) / 2, 0);
    cam.eye = cam.target + Vector3d(0, 0, 50);
    cam.up = Vector3d::UnitY();  // +x right, +y up in the image
    cam.ortho_half_width_m = (box.x_max - box.x_min) / 2;
    cam.ortho_half_height_m = (box.y_max - box.y_min) / 2;
    cam.near_m = 1;
    cam.far_m = 100;
  } else if (name == "goal") {
    // high enough to look over the goal's roof rather than through it
    cam.eye = Vector3d(field_half_length_m + 5.0, 0, 3.0);
    cam.target = Vector3d(focus_W.x(), focus_W.y(), 0);
    cam.fov_y_rad = 40 * M_PI / 180;
  } else {
    std::string valid;
    for (const std::string& n : CameraNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("camera: unknown name '" + name + "' (expected one of: " + valid + ")");
  }
  return cam;
}

void CheckCamera(const Camera& c) {
  const Vector3d f = c.target - c.eye;
  if (!c.eye.allFinite() || !c.target.allFinite() || !c.up.allFinite() || f.norm() < 1e-9)
    throw InputError("camera '" + c.name + "': eye and target must be finite and distinct");
  if (c.up.norm() < 1e-9 || f.normalized().cross(c.up.normalized()).norm() < 1e-6)
    throw InputError("camera '" + c.name + "': up must not be parallel to the view direction");
  if (!(c.near_m > 0) || !(c.far_m > c.near_m) || !std::isfinite(c.far_m))
    throw InputError("camera '" + c.name + "': near/far (expected 0 < near < far)");
  if (c.orthographic) {
    if (!(c.ortho_half_width_m > 0) || !(c.ortho_half_height_m > 0))
      throw InputError("camera '" + c.name + "': ortho box (expected positive half extents)");
  } else if (!(c.fov_y_rad > 0 && c.fov_y_rad < M_PI)) {
    throw InputError("camera '" + c.name + "': fov_y_rad (expected 0 < fov < π)");
  }
}

Matrix4d ViewMatrix(const Camera& c) {
  // the usual look-at: camera looks down its −z, x right, y up
  const Vector3d f = (c.target - c.eye).normalized();
  const Vector3d r = f.cross(c.up).normalized();
  const Vector3d u = r.cross(f);
  Matrix4d v = Matrix4d::Identity();
  v.block<1, 3>(0, 0) = r.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -r.dot(c.eye);
  v(1, 3) = -u.dot(c.eye);
  v(2, 3) = f.dot(c.eye);
  return v;
}

namespace {

// half extents of the visible ortho box after fitting it to the image aspect
Eigen::Vector2d OrthoHalfExtents(const Camera& c, int w, int h) {
  const double aspect = static_cast<double>(w) / h;
  const double hw = std::max(c.ortho_half_width_m, c.ortho_half_height_m * aspect);
  return {hw, hw / aspect};
}

}  // namespace

Matrix4d ProjectionMatrix(const Camera& c, int w, int h) {
  const double n = c.near_m, f = c.far_m;
  Matrix4d p = Matrix4d::Zero();
  if (c.orthographic) {
    const Eigen::Vector2d e = OrthoHalfExtents(c, w, h);
    p(0, 0) = 1 / e.x();
    p(1, 1) = 1 / e.y();
    p(2, 2) = -2 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1;
  } else {
    const double t = 1 / std::tan(c.fov_y_rad / 2), aspect = static_cast<double>(w) / h;
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2 * f * n / (f - n);
    p(3, 2) = -1;
  }
  return p;
}

Matrix4d ViewProjection(const Camera& c, int w, int h) { return ProjectionMatrix(c, w, h) * ViewMatrix(c); }

Eigen::Vector2d Project(const Camera& c, int w, int h, const Vector3d& p_W) {
  const Eigen::Vector4d clip = ViewProjection(c, w, h) * p_W.homogeneous();
  if (!(clip.w() > 0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1) / 2 * w, (1 - y) / 2 * h};
}

double PixelSizeAt(const Camera& c, int w, int h, const Vector3d& p_W) {
  if (c.orthographic) return 2 * OrthoHalfExtents(c, w, h).y() / h;
  const double depth = (p_W - c.eye).dot((c.target - c.eye).normalized());
  return 2 * std::max(depth, c.near_m) * std::tan(c.fov_y_rad / 2) / h;
}

}  // namespace render
