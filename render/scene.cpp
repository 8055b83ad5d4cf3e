#include "render/scene.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "robot_models/primitive_meshes.h"
#include "sim/goal_boxes.h"

namespace render {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using core::InputError;
using robot_models::TriangleMesh;

void CheckFinite(const Vector3d& p, const std::string& what) {
  if (!p.allFinite()) throw InputError(what + ": point is not finite (expected finite world coordinates, m)");
}

void CheckPositive(double v, const std::string& what) {
  if (!(v > 0) || !std::isfinite(v)) throw InputError(what + " = " + std::to_string(v) + " (expected > 0)");
}

// not robot_models::UnitBox() (the OBJ file's box): its faces come in another order (+x before -x)
// and its -x, -y, -z quads are cut along the other diagonal, and either difference alone changes
// the kick pictures (the translucent goal walls, for one, are blended in drawing order)
std::shared_ptr<const TriangleMesh> BuildBox() {
  auto mesh = std::make_shared<TriangleMesh>();
  // one face per axis direction; four corners each, counter-clockwise seen from outside
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vector3f n = Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const Vector3f u = Vector3f::Unit((axis + 1) % 3) * static_cast<float>(sign);
      const Vector3f v = n.cross(u);
      const unsigned base = static_cast<unsigned>(mesh->positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        mesh->positions.push_back(0.5f * (n + c[0] * u + c[1] * v));
        mesh->normals.push_back(n);
      }
      for (unsigned i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(base + i);
    }
  }
  return mesh;
}

}  // namespace

std::shared_ptr<const TriangleMesh> UnitBoxMesh() {
  static const std::shared_ptr<const TriangleMesh> box = BuildBox();
  return box;
}

std::shared_ptr<const TriangleMesh> UnitSphereMesh() {
  // the ball as the pictures have always drawn it: 16 stacks x 24 slices, cut kBD
  static const std::shared_ptr<const TriangleMesh> sphere = std::make_shared<const TriangleMesh>(
      robot_models::ToTriangleMesh(robot_models::UnitSphere(16, 24, robot_models::QuadSplit::kBD)));
  return sphere;
}

void AddQuad(Scene& scene, const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d,
             const Eigen::Vector4f& rgba) {
  for (const Vector3d* p : {&a, &b, &c, &d}) CheckFinite(*p, "scene quad");
  scene.flats.push_back({{a, b, c, d}, rgba});
}

void AddRect(Scene& scene, double x_min, double x_max, double y_min, double y_max, double z,
             const Eigen::Vector4f& rgba) {
  AddQuad(scene, {x_min, y_min, z}, {x_max, y_min, z}, {x_max, y_max, z}, {x_min, y_max, z}, rgba);
}

void AddDisc(Scene& scene, const Vector3d& centre_W, double outer_radius_m, double inner_radius_m,
             const Eigen::Vector4f& rgba, int segments) {
  CheckFinite(centre_W, "scene disc");
  CheckPositive(outer_radius_m, "scene disc outer radius");
  if (!(inner_radius_m >= 0 && inner_radius_m < outer_radius_m))
    throw InputError("scene disc inner radius = " + std::to_string(inner_radius_m) +
                     " (expected 0 <= inner < outer radius)");
  if (segments < 3) throw InputError("scene disc segments = " + std::to_string(segments) + " (expected >= 3)");
  auto at = [&](double r, int k) {
    const double a = 2 * M_PI * k / segments;
    return Vector3d(centre_W.x() + r * std::cos(a), centre_W.y() + r * std::sin(a), centre_W.z());
  };
  if (inner_radius_m == 0) {
    FlatPolygon disc{{}, rgba};
    for (int k = 0; k < segments; ++k) disc.points_W.push_back(at(outer_radius_m, k));
    scene.flats.push_back(std::move(disc));
    return;
  }
  // a ring is not convex: one quad per segment
  for (int k = 0; k < segments; ++k)
    scene.flats.push_back({{at(inner_radius_m, k), at(outer_radius_m, k), at(outer_radius_m, k + 1),
                            at(inner_radius_m, k + 1)},
                           rgba});
}

void AddBox(Scene& scene, const Eigen::Isometry3d& X_WBox, const Vector3d& size_m, const Eigen::Vector4f& rgba) {
  for (int i = 0; i < 3; ++i) CheckPositive(size_m[i], "scene box size");
  scene.meshes.push_back({UnitBoxMesh(), X_WBox, size_m, rgba});
}

void AddPolyline(Scene& scene, std::vector<Vector3d> points_W, const Eigen::Vector4f& rgba, double width_px) {
  CheckPositive(width_px, "scene polyline width_px");
  for (const Vector3d& p : points_W) CheckFinite(p, "scene polyline");
  scene.polylines.push_back({std::move(points_W), rgba, width_px});
}

void AddMarker(Scene& scene, const Vector3d& p_W, const Eigen::Vector4f& rgba, double size_px) {
  CheckFinite(p_W, "scene marker");
  CheckPositive(size_px, "scene marker size_px");
  scene.markers.push_back({p_W, size_px, rgba});
}

void AddArrow(Scene& scene, const Vector3d& from_W, double angle_rad, double length_m, double width_m,
              const Eigen::Vector4f& rgba) {
  CheckFinite(from_W, "scene arrow");
  CheckPositive(length_m, "scene arrow length_m");
  CheckPositive(width_m, "scene arrow width_m");
  if (!std::isfinite(angle_rad)) throw InputError("scene arrow angle_rad is not finite (expected radians)");
  const Vector3d d(std::cos(angle_rad), std::sin(angle_rad), 0), n(-d.y(), d.x(), 0);
  const double head_len = std::min(0.4 * length_m, 3.0 * width_m), head_half = 1.25 * width_m;
  const Vector3d neck = from_W + d * (length_m - head_len);
  const double hw = width_m / 2;
  AddQuad(scene, from_W - n * hw, neck - n * hw, neck + n * hw, from_W + n * hw, rgba);
  scene.flats.push_back({{neck - n * head_half, from_W + d * length_m, neck + n * head_half}, rgba});
}

void AddField(Scene& scene, const sim::FieldSpec& field) {
  const double L = field.HalfLength(), W = field.HalfWidth();
  const double gw = field.goal_width_m / 2, gd = field.goal_depth_m, gh = field.goal_height_m;
  const double t = field.post_thickness_m;
  const double lw = 0.05, h = lw / 2;  // line width, m
  // grass reaches past the goals and the touch lines
  AddRect(scene, -(L + gd + 1.0), L + gd + 1.0, -(W + 1.0), W + 1.0, 0, kGrassColour);
  // touch lines, goal lines, halfway line
  for (double s : {-1.0, 1.0}) {
    AddRect(scene, -L - h, L + h, s * W - h, s * W + h, 0, kLineColour);
    AddRect(scene, s * L - h, s * L + h, -W - h, W + h, 0, kLineColour);
  }
  AddRect(scene, -h, h, -W, W, 0, kLineColour);
  AddDisc(scene, Vector3d::Zero(), field.centre_circle_radius_m + h, field.centre_circle_radius_m - h, kLineColour, 96);
  // penalty areas: the line parallel to the goal line and the two sides
  const double pw = field.penalty_width_m / 2, px = L - field.penalty_depth_m;
  for (double s : {-1.0, 1.0}) {
    AddRect(scene, std::min(s * px - h, s * px + h), std::max(s * px - h, s * px + h), -pw - h, pw + h, 0,
            kLineColour);
    for (double sy : {-1.0, 1.0})
      AddRect(scene, std::min(s * px, s * L), std::max(s * px, s * L), sy * pw - h, sy * pw + h, 0, kLineColour);
  }
  // goals (SimSpark goal.rsg, spec §2): posts and crossbar opaque at the mouth; walls and roof see-through
  const Eigen::Vector4f post{0.98f, 0.98f, 0.98f, 1.0f}, wall{0.92f, 0.92f, 0.95f, 0.30f};
  const Eigen::Vector4f net{0.85f, 0.85f, 0.88f, 1.0f};
  auto at = [](double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); };
  // the solid boxes as the physics has them (sim/goal_boxes.h), drawn in the order posts and walls
  // have always been drawn (the walls are see-through, so the order shows in the pixels)
  const std::vector<sim::GoalBox> boxes = sim::GoalBoxes(field);
  const auto add_goal_boxes = [&](double s, bool side_walls, double sy) {
    for (const sim::GoalBox& b : boxes) {
      if (b.centre.x() * s < 0 || (b.part == sim::GoalBox::Part::kSideWall) != side_walls) continue;
      if (side_walls && b.centre.y() * sy < 0) continue;
      Eigen::Isometry3d X = at(b.centre.x(), b.centre.y(), b.centre.z());
      if (b.tilt_y_rad != 0) X.rotate(Eigen::AngleAxisd(b.tilt_y_rad, Vector3d::UnitY()));
      AddBox(scene, X, b.size, wall);
    }
  };
  for (double s : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      AddBox(scene, at(s * (L + t / 2), sy * (gw + t / 2), gh / 2), {t, t, gh}, post);
      add_goal_boxes(s, true, sy);
    }
    AddBox(scene, at(s * (L + t / 2), 0, gh + t / 2), {t, 2 * gw + 2 * t, t}, post);
    add_goal_boxes(s, false, 0);
    const double xb = s * (L + gd);
    AddPolyline(scene, {{s * L, gw, gh}, {xb, gw, gh}, {xb, -gw, gh}, {s * L, -gw, gh}}, net, 1.0);
    AddPolyline(scene, {{s * L, gw, 0}, {xb, gw, 0}, {xb, -gw, 0}, {s * L, -gw, 0}}, net, 1.0);
    for (double sy : {-1.0, 1.0}) AddPolyline(scene, {{xb, sy * gw, 0}, {xb, sy * gw, gh}}, net, 1.0);
  }
}

void AddBall(Scene& scene, const Vector3d& p_WBall, double radius_m, const Eigen::Vector4f& rgba) {
  CheckFinite(p_WBall, "scene ball");
  CheckPositive(radius_m, "scene ball radius_m");
  scene.meshes.push_back({UnitSphereMesh(), Eigen::Isometry3d(Eigen::Translation3d(p_WBall)),
                          Vector3d::Constant(radius_m), rgba});
}

void AddRobot(Scene& scene, const robot_models::RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WB,
              const Eigen::Vector4f& tint) {
  if (X_WB.size() != model.bodies.size())
    throw InputError("render robot '" + model.name + "': " + std::to_string(X_WB.size()) +
                     " body poses (expected one per body, " + std::to_string(model.bodies.size()) + ")");
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const robot_models::Body& body = model.bodies[i];
    if (!X_WB[i].matrix().allFinite())
      throw InputError("render robot '" + model.name + "': pose of body '" + body.name + "' is not finite");
    for (const robot_models::Visual& visual : body.visuals) {
      if (!visual.mesh)
        throw InputError("render robot '" + model.name + "': body '" + body.name + "' visual '" + visual.mesh_path +
                         "' has no loaded mesh");
      scene.meshes.push_back({visual.mesh, X_WB[i] * visual.X_BV, visual.scale, visual.rgba.cwiseProduct(tint)});
    }
  }
}

void AddTrajectory(Scene& scene, std::vector<Vector3d> points_W, const Eigen::Vector4f& rgba, double width_px) {
  // 10 samples of 0.02 s between markers = one marker per 0.2 s
  constexpr size_t kMarkerEvery = 10;
  for (size_t i = 0; i < points_W.size(); i += kMarkerEvery) AddMarker(scene, points_W[i], rgba, 3 * width_px + 2);
  AddPolyline(scene, std::move(points_W), rgba, width_px);
}

}  // namespace render
