#pragma once
// Static descriptions of SimSpark's world (spec: docs/spec/simspark-world.md, copied facts cited
// per field). Plain data, built once, validated, shared read-only by every World.
#include <string>

namespace sim {

// §2 field. Lines at x = ±half_length, y = ±half_width. Goals at x = ±half_length.
struct FieldSpec {
  double length_m = 30.0;         // FieldLength
  double width_m = 20.0;          // FieldWidth
  double goal_width_m = 2.1;      // mouth, y in ±1.05
  double goal_depth_m = 0.6;      // behind the line
  double goal_height_m = 0.8;
  double post_thickness_m = 0.04; // side walls 0.6 × 0.04 × 0.8 at y = ±1.07
  double penalty_depth_m = 1.8;   // x from ±13.2 to ±15
  double penalty_width_m = 6.0;   // y in ±3.0
  double centre_circle_radius_m = 2.0;
  bool goal_roof = true;          // 0.7.2+ rectangular goals (back wall at ±15.58, roof at z 0.82)
  double HalfLength() const { return length_m / 2; }
  double HalfWidth() const { return width_m / 2; }
};

// §3 ball
struct BallSpec {
  double radius_m = 0.042;
  double mass_kg = 0.026;
  double linear_drag = 0.01;      // N per m/s, force = -k·v, added every step (dragcontroller.cpp)
  double angular_drag = 0.00005;  // N·m per rad/s
};

// goal rule variants (§2): SimSpark fires at the ball centre crossing the line
enum class GoalRule { kCentreOverLine, kWholeBallOverLine };

// §9 SimSpark 0.7.2+'s self-collision rule (sim/self_collision.h; naosoccersim.rb)
struct SelfCollisionSpec {
  bool enabled = true;        // FoulOnSelfCollisions
  double tolerance_m = 0.04;  // SelfCollisionsTolerance
  int frozen_cycles = 50;     // SelfCollisionJointFrozenTime 1.0 s
  int thaw_cycles = 100;      // SelfCollisionJointThawTime 2.0 s: immune after thawing
};

// §4, §5 stepping and contacts
struct PhysicsSpec {
  double step_s = 0.02;           // one dWorldStep per 20 ms agent cycle (main.cpp)
  double gravity_z = -9.81;
  double world_cfm = 1e-5;
  double world_erp = 0.2;         // ODE default; SimSpark leaves it unset
  double surface_layer_m = 0.001;
  int max_contacts_per_pair = 4;
  bool auto_disable = true;       // ODE defaults: 0.01 lin / 0.01 ang, 10 steps, time 0
  double body_linear_drag = 0.01;   // every robot body's DragController, N·s/m
  double body_angular_drag = 0.01;  // N·m·s
  GoalRule goal_rule = GoalRule::kCentreOverLine;
  SelfCollisionSpec self_collision;
};

}  // namespace sim
