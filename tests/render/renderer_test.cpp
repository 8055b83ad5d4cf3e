#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"

namespace render {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4f;

constexpr int kW = 160, kH = 120;

struct Rgb {
  int r, g, b;
};

Rgb PixelAt(const Image& im, const Eigen::Vector2d& px) {
  EXPECT_TRUE(px.allFinite());
  const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
  EXPECT_TRUE(x >= 0 && y >= 0 && x < im.w && y < im.h) << x << "," << y;
  if (x < 0 || y < 0 || x >= im.w || y >= im.h) return {-1, -1, -1};
  const uint8_t* p = im.At(x, y);
  return {p[0], p[1], p[2]};
}

bool Near(const Rgb& c, const Vector4f& want, int tol = 3) {
  return std::abs(c.r - ToByte(want[0])) <= tol && std::abs(c.g - ToByte(want[1])) <= tol &&
         std::abs(c.b - ToByte(want[2])) <= tol;
}

std::string Str(const Rgb& c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

// a small hand-built robot: torso box and head sphere
robot_models::RobotModel TwoBodyRobot() {
  robot_models::RobotModel m;
  m.name = "test_bot";
  robot_models::Body torso, head;
  torso.name = "torso";
  head.name = "head";
  robot_models::Visual box;
  box.mesh = UnitBoxMesh();
  box.scale = {0.1, 0.1, 0.18};
  box.rgba = {0.8f, 0.8f, 0.8f, 1};
  torso.visuals.push_back(box);
  robot_models::Visual ball;
  ball.mesh = UnitSphereMesh();
  ball.scale = Vector3d::Constant(0.065);
  ball.rgba = {0.9f, 0.9f, 0.9f, 1};
  head.visuals.push_back(ball);
  m.bodies = {torso, head};
  return m;
}

std::vector<Eigen::Isometry3d> StandingAt(const Vector3d& p) {
  return {Eigen::Isometry3d(Eigen::Translation3d(p + Vector3d(0, 0, 0.4))),
          Eigen::Isometry3d(Eigen::Translation3d(p + Vector3d(0, 0, 0.56)))};
}

std::vector<Vector3d> RollingBall(const Vector3d& from, const Vector3d& velocity, int samples) {
  std::vector<Vector3d> pts;
  for (int i = 0; i < samples; ++i) pts.push_back(from + velocity * (0.02 * i));  // every 0.02 s
  return pts;
}

Scene FixedScene() {
  Scene s;
  AddField(s, sim::FieldSpec{});
  AddRobot(s, TwoBodyRobot(), StandingAt({10.8, 0.1, 0}), {1, 0.3, 0.3, 1});
  AddRobot(s, TwoBodyRobot(), StandingAt({13.5, -0.4, 0}), {0.3, 0.3, 1, 1});
  AddBall(s, {11, 0, 0.042}, 0.042);
  AddTrajectory(s, RollingBall({11, 0, 0.042}, {3, 0.4, 0}, 80), {1, 0.9, 0.1, 1});
  AddArrow(s, {11, 0, 0}, 0.13, 1.5, 0.06, {0.2f, 0.3f, 1, 1});
  return s;
}

TEST(RendererTest, RenderIsDeterministic) {
  const Scene s = FixedScene();
  const Renderer r;
  for (const std::string& name : CameraNames()) {
    const Camera c = MakeCamera(name, {11, 0, 0.042}, 0.13);
    const Image a = r.Render(s, c, kW, kH);
    // another size in between reallocates the GL buffer
    r.Render(s, c, 97, 61);
    const Image b = Renderer().Render(s, c, kW, kH);
    ASSERT_EQ(a.w, kW);
    ASSERT_EQ(a.h, kH);
    EXPECT_EQ(a.rgba, b.rgba) << name;
    EXPECT_EQ(EncodePng(a), EncodePng(b)) << name;
  }
  // the renderer defaults the software rasteriser to one thread unless told otherwise
  EXPECT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
}

TEST(RendererTest, FieldIsGreenWhereTheFieldIs) {
  const Scene s = FixedScene();
  const Renderer r;
  // top view of the whole field: grass away from lines, white on the halfway line, sky outside
  const Camera top = MakeCamera("top", Eigen::Vector3d::Zero(), 0);
  const Image im = r.Render(s, top, kW, kH);
  for (const Vector3d& p : {Vector3d(5, 5, 0), Vector3d(-7, -4, 0), Vector3d(-12, 8, 0)})
    EXPECT_TRUE(Near(PixelAt(im, Project(top, kW, kH, p)), kGrassColour)) << p.transpose();
  // perspective: grass a few metres in front of the side camera
  const Camera side = MakeCamera("side", {11, 0, 0.042}, 0.13);
  const Image sv = r.Render(s, side, kW, kH);
  EXPECT_TRUE(Near(PixelAt(sv, Project(side, kW, kH, {12, -1.5, 0})), kGrassColour))
      << Str(PixelAt(sv, Project(side, kW, kH, {12, -1.5, 0})));
  // nothing is drawn outside the grass in the top view corners beyond the goals
  Scene empty;
  const Image bg = r.Render(empty, top, kW, kH);
  EXPECT_TRUE(Near(PixelAt(bg, {1, 1}), empty.background));
}

TEST(RendererTest, FieldLinesAreWhite) {
  Scene s;
  AddField(s, sim::FieldSpec{});
  const Camera c = MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{-2, 2, -1.5, 1.5});  // 40 px per metre
  const Image im = Renderer().Render(s, c, kW, kH);
  // halfway line at x = 0 (0.05 m = 2 px), the centre circle at r = 2 is outside this box
  EXPECT_TRUE(Near(PixelAt(im, Project(c, kW, kH, {0, 0.5, 0})), kLineColour, 8));
  EXPECT_TRUE(Near(PixelAt(im, Project(c, kW, kH, {0.5, 0.5, 0})), kGrassColour));
  const Camera circle = MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{1.5, 2.5, -0.375, 0.375});  // 160 px per metre
  const Image ci = Renderer().Render(s, circle, kW, kH);
  EXPECT_TRUE(Near(PixelAt(ci, Project(circle, kW, kH, {2, 0, 0})), kLineColour, 8));
  EXPECT_TRUE(Near(PixelAt(ci, Project(circle, kW, kH, {2.2, 0, 0})), kGrassColour));
}

// orange, lit or in the shade
bool LooksLikeBall(const Rgb& c) { return c.r > 100 && c.b < 60 && c.r > 1.6 * c.g; }

TEST(RendererTest, BallIsAtItsProjection) {
  const Vector3d p_ball(3, 2, 0.2);
  Scene s;
  AddField(s, sim::FieldSpec{});
  AddBall(s, p_ball, 0.2);
  const Renderer r;
  for (const std::string& name : CameraNames()) {
    const Camera c = MakeCamera(name, p_ball, 0.5);
    const Image im = r.Render(s, c, kW, kH);
    const Eigen::Vector2d px = Project(c, kW, kH, p_ball);
    EXPECT_TRUE(LooksLikeBall(PixelAt(im, px))) << name << " " << Str(PixelAt(im, px));
  }
  // a small ball seen from the top zoomed in: inside is ball, 3 radii to the side is grass
  const Vector3d small(-4, 1, 0.042);
  Scene t;
  AddField(t, sim::FieldSpec{});
  AddBall(t, small, 0.042);
  const Camera c = MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{-4.5, -3.5, 0.625, 1.375});
  const Image im = r.Render(t, c, kW, kH);
  EXPECT_TRUE(LooksLikeBall(PixelAt(im, Project(c, kW, kH, small))));
  EXPECT_TRUE(Near(PixelAt(im, Project(c, kW, kH, small + Vector3d(0.13, 0, 0))), kGrassColour));
  EXPECT_TRUE(Near(PixelAt(im, Project(c, kW, kH, small + Vector3d(0, -0.13, 0))), kGrassColour));
}

TEST(RendererTest, TrajectoryCrossesExpectedPixels) {
  const Vector4f magenta{1, 0, 1, 1};
  const auto pts = RollingBall({-4, -3, 0.05}, {4, 3, 0}, 101);  // 2 s, 0.02 s apart
  Scene s;
  AddRect(s, -20, 20, -20, 20, 0, kGrassColour);  // grass without lines
  AddTrajectory(s, pts, magenta, 3.0);
  ASSERT_EQ(s.markers.size(), 11u);  // every 10th sample
  const Renderer r;
  const Camera top = MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{-6, 6, -4.5, 4.5});
  const Image im = r.Render(s, top, kW, kH);
  for (size_t i = 5; i < pts.size(); i += 10) {  // between markers
    EXPECT_TRUE(Near(PixelAt(im, Project(top, kW, kH, pts[i])), magenta)) << i;
    // 8 px to the side of the line, perpendicular to it (direction (4,3)/5 → normal (-3,4)/5)
    const Eigen::Vector2d off = Project(top, kW, kH, pts[i]) + 8 * Eigen::Vector2d(-0.6, -0.8);
    EXPECT_TRUE(Near(PixelAt(im, off), kGrassColour)) << i;
  }
  // markers are bigger than the line: 5 px beside a marker is still magenta
  for (size_t i = 10; i + 10 < pts.size(); i += 10) {
    const Eigen::Vector2d beside = Project(top, kW, kH, pts[i]) + 3.5 * Eigen::Vector2d(-0.6, -0.8);
    EXPECT_TRUE(Near(PixelAt(im, beside), magenta, 40)) << i << " " << Str(PixelAt(im, beside));
  }
  // perspective: along the line in the side view
  const Camera side = MakeCamera("side", {-1, -1, 0}, 0.64);
  const Image sv = r.Render(s, side, kW, kH);
  for (size_t i = 25; i <= 75; i += 10)
    EXPECT_TRUE(Near(PixelAt(sv, Project(side, kW, kH, pts[i])), magenta, 10))
        << i << " " << Str(PixelAt(sv, Project(side, kW, kH, pts[i])));
}

TEST(RendererTest, SupersamplingSmoothsEdges) {
  Scene s;
  s.background = {0, 0, 0, 1};
  AddPolyline(s, {{-3, -2, 0}, {3, 2.2, 0}}, {1, 1, 1, 1}, 1.5);
  const Camera top = MakeCamera("top", Eigen::Vector3d::Zero(), 0, ZoomBox{-4, 4, -3, 3});
  auto grey_levels = [&](int ss) {
    RenderOptions o;
    o.supersample = ss;
    const Image im = Renderer(o).Render(s, top, kW, kH);
    int partial = 0;
    for (size_t i = 0; i < im.rgba.size(); i += 4) partial += im.rgba[i] > 20 && im.rgba[i] < 235;
    return partial;
  };
  EXPECT_EQ(grey_levels(1), 0);    // aliased: only line or background
  EXPECT_GT(grey_levels(2), 40);   // edge pixels get in-between values
}

TEST(RendererTest, RobotIsDrawnWithTint) {
  Scene s;
  AddField(s, sim::FieldSpec{});
  AddRobot(s, TwoBodyRobot(), StandingAt({0, 0, 0}), {1, 0.2f, 0.2f, 1});
  const Camera c = MakeCamera("side", {0, 0, 0}, 0.0);
  const Image im = Renderer().Render(s, c, kW, kH);
  const Rgb torso = PixelAt(im, Project(c, kW, kH, {0, 0, 0.4}));
  EXPECT_GT(torso.r, 2 * torso.g) << Str(torso);
  EXPECT_NEAR(torso.g, torso.b, 3) << Str(torso);
  // lit, not flat: the visible side of the torso is darker than the full colour
  EXPECT_LT(torso.r, 250);
  EXPECT_GT(torso.r, 80);
}

TEST(RendererTest, BadInputIsInputError) {
  Scene s;
  EXPECT_THROW(AddRobot(s, TwoBodyRobot(), {Eigen::Isometry3d::Identity()}, {1, 1, 1, 1}), core::InputError);
  robot_models::RobotModel no_mesh = TwoBodyRobot();
  no_mesh.bodies[0].visuals[0].mesh = nullptr;
  EXPECT_THROW(AddRobot(s, no_mesh, StandingAt({0, 0, 0})), core::InputError);
  EXPECT_THROW(AddPolyline(s, {{0, 0, 0}, {1, 1, 0}}, {1, 1, 1, 1}, 0), core::InputError);
  EXPECT_THROW(AddDisc(s, {0, 0, 0}, 1, 1, {1, 1, 1, 1}), core::InputError);
  const Camera c = MakeCamera("top", Eigen::Vector3d::Zero(), 0);
  const Renderer r;
  EXPECT_THROW(r.Render(s, c, 0, 10), core::InputError);
  EXPECT_THROW(r.Render(s, c, 10, 5000), core::InputError);
  auto broken = std::make_shared<robot_models::TriangleMesh>(*UnitBoxMesh());
  broken->indices.push_back(9999);
  broken->indices.push_back(0);
  broken->indices.push_back(1);
  s.meshes.push_back({broken, Eigen::Isometry3d::Identity(), Vector3d::Ones(), {1, 1, 1, 1}});
  EXPECT_THROW(r.Render(s, c, 10, 10), core::InputError);
  RenderOptions o;
  o.supersample = 5;
  EXPECT_THROW(Renderer{o}, core::InputError);
}

TEST(RendererTest, NaoModelRendersAndBenchReportsFps) {
  const robot_models::RobotModel nao = robot_models::LoadRobotModel(robot_models::DefaultRobotPath());
  // zero pose standing on the ground: the soles are 0.385 m below the torso centre
  auto pose = [&](const Vector3d& p, double yaw) {
    Eigen::Isometry3d X_WM = Eigen::Translation3d(p + Vector3d(0, 0, 0.385)) * Eigen::AngleAxisd(yaw, Vector3d::UnitZ());
    std::vector<Eigen::Isometry3d> X_WB;
    for (const robot_models::Body& b : nao.bodies) X_WB.push_back(X_WM * b.X_MB);
    return X_WB;
  };
  Scene s;
  AddField(s, sim::FieldSpec{});
  AddRobot(s, nao, pose({10.8, 0.1, 0}, 0.1), {1, 0.55f, 0.55f, 1});
  AddRobot(s, nao, pose({14.4, -0.2, 0}, M_PI), {0.55f, 0.65f, 1, 1});
  AddBall(s, {11, 0, 0.042}, 0.042);
  AddTrajectory(s, RollingBall({11, 0, 0.042}, {3, 0.4, 0}, 120), {1, 0.9, 0.1, 1});
  size_t triangles = 0;
  for (const MeshInstance& m : s.meshes) triangles += m.mesh->indices.size() / 3;

  const Camera c = MakeCamera("side", {11, 0, 0.042}, 0.13);
  const Image im = Renderer().Render(s, c, kW, kH);
  const Rgb torso = PixelAt(im, Project(c, kW, kH, pose({10.8, 0.1, 0}, 0.1)[0].translation()));
  EXPECT_FALSE(Near(torso, kGrassColour, 20)) << Str(torso);
  EXPECT_FALSE(Near(torso, s.background, 20)) << Str(torso);

  const double fps = BenchRenderFps(s, c, 640, 480, 20);
  std::printf("[ bench    ] 640x480, field + 2 Nao + ball + trajectory (%zu mesh triangles): %.1f renders/s\n",
              triangles, fps);
  EXPECT_GT(fps, 0);
}

}  // namespace
}  // namespace render
