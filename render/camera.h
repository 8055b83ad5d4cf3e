#pragma once
// Camera presets for kick scenes and the projection shared by the renderer and tests, so a test can
// compute where a world point lands in the image.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace render {

// axis-aligned box on the ground for the top view, m
struct ZoomBox {
  double x_min = -16, x_max = 16, y_min = -11, y_max = 11;
};

struct Camera {
  std::string name;
  Eigen::Vector3d eye = Eigen::Vector3d(0, -10, 5), target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  bool orthographic = false;
  double fov_y_rad = 0.8;  // perspective: vertical field of view, (0, π)
  // orthographic: half extents of the view box around target along the camera's right and up axes;
  // the box grows along one axis to match the image aspect, so all of it stays visible
  double ortho_half_width_m = 16, ortho_half_height_m = 11;
  double near_m = 0.05, far_m = 200;  // 0 < near < far
};

// the preset names, in the order MakeCamera lists them
std::vector<std::string> CameraNames();

// presets: "side" (from the right of the kick, looking across it), "behind" (from behind the striker
// along the kick direction), "top" (orthographic, the whole field or `zoom`), "goal" (from behind the
// goal at x = +half length, looking back toward −x at the focus). `focus_W` is usually the ball;
// kick_angle_rad is the kick direction (0 = +x, positive toward +y). `zoom` is used by "top" only.
// Throws core::InputError on an unknown name (listing the valid ones) or an empty zoom box.
Camera MakeCamera(const std::string& name, const Eigen::Vector3d& focus_W, double kick_angle_rad,
                  const std::optional<ZoomBox>& zoom = std::nullopt, double field_half_length_m = 15.0);

// the OpenGL-style clip-from-world matrix for an image of w×h pixels
Eigen::Matrix4d ViewProjection(const Camera& camera, int w, int h);
Eigen::Matrix4d ViewMatrix(const Camera& camera);
Eigen::Matrix4d ProjectionMatrix(const Camera& camera, int w, int h);

// pixel position of p_W: x to the right, y down, (0,0) the top-left corner of the top-left pixel (so
// pixel (i, j) covers [i, i+1) × [j, j+1)). Points behind a perspective camera give NaN.
Eigen::Vector2d Project(const Camera& camera, int w, int h, const Eigen::Vector3d& p_W);

// world size of one output pixel at p_W (for constant-screen-size lines and markers)
double PixelSizeAt(const Camera& camera, int w, int h, const Eigen::Vector3d& p_W);

// throws core::InputError if the camera cannot be used (eye = target, up parallel to the view
// direction, bad fov, near/far or ortho box)
void CheckCamera(const Camera& camera);

}  // namespace render
