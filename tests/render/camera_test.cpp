#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace render {
namespace {

TEST(CameraTest, UnknownNameListsValidNames) {
  try {
    MakeCamera("sideways", Eigen::Vector3d::Zero(), 0);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("sideways"), std::string::npos) << msg;
    for (const std::string& name : CameraNames()) EXPECT_NE(msg.find(name), std::string::npos) << msg;
  }
}

TEST(CameraTest, EveryPresetIsUsable) {
  for (const std::string& name : CameraNames()) {
    const Camera c = MakeCamera(name, {10, 1, 0.042}, 0.4);
    EXPECT_EQ(c.name, name);
    EXPECT_NO_THROW(CheckCamera(c)) << name;
  }
  EXPECT_TRUE(MakeCamera("top", Eigen::Vector3d::Zero(), 0).orthographic);
  EXPECT_FALSE(MakeCamera("side", Eigen::Vector3d::Zero(), 0).orthographic);
}

TEST(CameraTest, TargetProjectsToImageCentre) {
  for (const std::string& name : CameraNames()) {
    const Camera c = MakeCamera(name, {5, -2, 0.042}, 1.0);
    const Eigen::Vector2d px = Project(c, 160, 120, c.target);
    EXPECT_NEAR(px.x(), 80, 1e-6) << name;
    EXPECT_NEAR(px.y(), 60, 1e-6) << name;
  }
}

TEST(CameraTest, TopViewMapsZoomBoxToImage) {
  // a 4:3 box in a 4:3 image fills it exactly: +x right, +y up
  const Camera c = MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{0, 8, -3, 3});
  const Eigen::Vector2d top_left = Project(c, 160, 120, {0, 3, 0});
  const Eigen::Vector2d bottom_right = Project(c, 160, 120, {8, -3, 0});
  EXPECT_NEAR(top_left.x(), 0, 1e-6);
  EXPECT_NEAR(top_left.y(), 0, 1e-6);
  EXPECT_NEAR(bottom_right.x(), 160, 1e-6);
  EXPECT_NEAR(bottom_right.y(), 120, 1e-6);
  // a wider image keeps the whole box visible, growing the view sideways
  const Eigen::Vector2d wide = Project(c, 320, 120, {0, 3, 0});
  EXPECT_NEAR(wide.y(), 0, 1e-6);
  EXPECT_NEAR(wide.x(), 80, 1e-6);
  EXPECT_NEAR(PixelSizeAt(c, 160, 120, {1, 1, 0}), 0.05, 1e-12);
}

TEST(CameraTest, SideViewShowsKickGoingRight) {
  const Camera c = MakeCamera("side", {0, 0, 0.042}, 0.0);
  const Eigen::Vector2d a = Project(c, 160, 120, {0, 0, 0.042}), b = Project(c, 160, 120, {2, 0, 0.042});
  EXPECT_GT(b.x(), a.x() + 10);
  // behind: a point ahead along the kick is above (farther) in the image
  const Camera behind = MakeCamera("behind", {0, 0, 0.042}, M_PI / 2);
  EXPECT_LT(Project(behind, 160, 120, {0, 3, 0}).y(), Project(behind, 160, 120, {0, 0, 0}).y());
  // behind the eye: not on the image
  EXPECT_TRUE(std::isnan(Project(behind, 160, 120, {0, -10, 1}).x()));
}

TEST(CameraTest, BadZoomBoxAndCameraAreInputErrors) {
  EXPECT_THROW(MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{1, 1, 0, 1}), core::InputError);
  Camera c = MakeCamera("side", Eigen::Vector3d::Zero(), 0);
  c.target = c.eye;
  EXPECT_THROW(CheckCamera(c), core::InputError);
  c = MakeCamera("side", Eigen::Vector3d::Zero(), 0);
  c.fov_y_rad = 0;
  EXPECT_THROW(CheckCamera(c), core::InputError);
}

}  // namespace
}  // namespace render
