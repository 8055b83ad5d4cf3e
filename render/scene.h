#pragma once
// Scene: a plain draw list (no GL) built from world state, trajectories and charts. The renderer
// draws it in layers: flat ground shapes first (in list order, painter-style, for field markings at
// z ≈ 0), then opaque meshes, then polylines and markers, then translucent meshes (alpha < 1).
// Colours are RGBA in [0,1] (alpha < 1 blends). All positions are in the world frame W (z up, metres).
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "robot_models/robot_model.h"
#include "sim/specs.h"

namespace render {

struct MeshInstance {
  std::shared_ptr<const robot_models::TriangleMesh> mesh;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  // mesh frame M in world
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();         // applied in M before the pose
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

// a polyline drawn as a camera-facing ribbon of constant screen width
struct Polyline {
  std::vector<Eigen::Vector3d> points_W;
  Eigen::Vector4f rgba{1, 1, 1, 1};
  double width_px = 2.0;  // in output pixels, > 0
};

// a round camera-facing dot of constant screen size
struct PointMarker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double size_px = 6.0;  // diameter in output pixels, > 0
  Eigen::Vector4f rgba{1, 1, 1, 1};
};

// a convex flat polygon (quads, triangles, disc and ring pieces) on or near the ground, unlit
struct FlatPolygon {
  std::vector<Eigen::Vector3d> points_W;  // >= 3, convex, in order around the boundary
  Eigen::Vector4f rgba{1, 1, 1, 1};
};

struct Scene {
  std::vector<FlatPolygon> flats;
  std::vector<MeshInstance> meshes;
  std::vector<Polyline> polylines;
  std::vector<PointMarker> markers;
  Eigen::Vector4f background{0.62f, 0.72f, 0.82f, 1.0f};
};

// shared unit meshes: a box with full extents 1×1×1 and a sphere of radius 1, both centred at the
// origin (flat normals on the box, smooth on the sphere)
std::shared_ptr<const robot_models::TriangleMesh> UnitBoxMesh();
std::shared_ptr<const robot_models::TriangleMesh> UnitSphereMesh();

// colours used by the builders
inline const Eigen::Vector4f kGrassColour{0.20f, 0.55f, 0.24f, 1.0f};
inline const Eigen::Vector4f kLineColour{0.97f, 0.97f, 0.97f, 1.0f};
inline const Eigen::Vector4f kBallColour{0.96f, 0.45f, 0.05f, 1.0f};

// primitives
void AddQuad(Scene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
             const Eigen::Vector3d& d, const Eigen::Vector4f& rgba);
// horizontal axis-aligned rectangle at height z
void AddRect(Scene& scene, double x_min, double x_max, double y_min, double y_max, double z,
             const Eigen::Vector4f& rgba);
// horizontal disc (inner_radius_m = 0) or ring at centre_W.z, split into `segments` pieces
void AddDisc(Scene& scene, const Eigen::Vector3d& centre_W, double outer_radius_m, double inner_radius_m,
             const Eigen::Vector4f& rgba, int segments = 64);
// box with full extents `size_m`, posed by X_WBox (centre and orientation)
void AddBox(Scene& scene, const Eigen::Isometry3d& X_WBox, const Eigen::Vector3d& size_m, const Eigen::Vector4f& rgba);
void AddPolyline(Scene& scene, std::vector<Eigen::Vector3d> points_W, const Eigen::Vector4f& rgba,
                 double width_px = 2.0);
void AddMarker(Scene& scene, const Eigen::Vector3d& p_W, const Eigen::Vector4f& rgba, double size_px = 8.0);
// flat arrow on the ground (at from_W.z) from `from_W` along angle_rad (0 = +x, positive toward +y)
void AddArrow(Scene& scene, const Eigen::Vector3d& from_W, double angle_rad, double length_m, double width_m,
              const Eigen::Vector4f& rgba);

// the SimSpark field (sim::FieldSpec): grass slightly larger than the field, white lines ~0.05 m wide
// (touch lines, goal lines, halfway line, centre circle, penalty areas) and both goals (opaque
// front posts and crossbar, translucent side walls, back wall and roof, and a net outline)
void AddField(Scene& scene, const sim::FieldSpec& field);
void AddBall(Scene& scene, const Eigen::Vector3d& p_WBall, double radius_m,
             const Eigen::Vector4f& rgba = kBallColour);
// every Visual of every body: X_WB[i] is the pose of body i's frame B in world. The visual's colour
// is multiplied component-wise by `tint`. Throws core::InputError if X_WB has the wrong size or
// a visual has no mesh.
void AddRobot(Scene& scene, const robot_models::RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WB,
              const Eigen::Vector4f& tint = Eigen::Vector4f::Ones());
// trajectory sampled every 0.02 s: the polyline plus a marker every 0.2 s (every 10th point, from 0)
void AddTrajectory(Scene& scene, std::vector<Eigen::Vector3d> points_W, const Eigen::Vector4f& rgba,
                   double width_px = 2.0);

}  // namespace render
