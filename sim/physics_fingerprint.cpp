#include "sim/physics_fingerprint.h"

#include "core/fingerprint.h"
#include "sim/agent_link.h"
#include "sim/contact_surfaces.h"

namespace sim {
namespace {

void AddSkill(core::FingerprintBuilder& f, const std::string& prefix, const Skill& s) {
  f.Add(prefix + ".foot", static_cast<int>(s.kicking_foot));
  f.Add(prefix + ".start", s.first_kick_frame);
  for (const auto& frame : s.frames) {
    f.Add(prefix + ".frame.cycles", frame.cycles);
    f.Add(prefix + ".frame.zero", frame.zero_velocity);
    for (double t : frame.targets_rad) f.Add(prefix + ".t", t);
    for (double k : frame.scales) f.Add(prefix + ".k", k);
  }
}

void AddSurface(core::FingerprintBuilder& f, SurfaceKind kind) {
  const Surface s = SideSurface(kind);
  f.Add("surface.bounce", s.bounce_on ? s.bounce : -1.0);
  f.Add("surface.bounce_vel", s.bounce_vel);
  f.Add("surface.erp", s.soft_erp_on ? s.soft_erp : -1.0);
  f.Add("surface.cfm", s.soft_cfm_on ? s.soft_cfm : -1.0);
  f.Add("surface.slip", s.slip_on ? s.slip : -1.0);
}

}  // namespace

std::string PhysicsFingerprint(const KickContext& ctx) {
  core::FingerprintBuilder f;
  World& w = const_cast<KickContext&>(ctx).GetWorld();
  const FieldSpec& field = w.Field();
  for (double v : {field.length_m, field.width_m, field.goal_width_m, field.goal_depth_m,
                   field.goal_height_m, field.post_thickness_m})
    f.Add("field", v);
  f.Add("field.roof", field.goal_roof);
  const BallSpec& ball = w.Ball();
  for (double v : {ball.radius_m, ball.mass_kg, ball.linear_drag, ball.angular_drag}) f.Add("ball", v);
  const PhysicsSpec& p = w.Physics();
  for (double v : {p.step_s, p.gravity_z, p.world_cfm, p.world_erp, p.surface_layer_m,
                   p.body_linear_drag, p.body_angular_drag})
    f.Add("physics", v);
  f.Add("physics.contacts", p.max_contacts_per_pair);
  f.Add("physics.auto_disable", p.auto_disable);
  f.Add("physics.asleep_contacts", true);  // issue 12: contacts of asleep bodies are made
  // issue 12: placed as init's drop leaves a robot, and joint angles read with two decimals
  f.Add("physics.init_drop_steps", kInitDropSteps);
  f.Add("physics.init_torso_z", kInitTorsoZ);
  f.Add("physics.percept_decimals", 2);
  f.Add("physics.goal_rule", static_cast<int>(p.goal_rule));
  f.Add("physics.self_collision", p.self_collision.enabled);
  f.Add("physics.self_collision", p.self_collision.tolerance_m);
  f.Add("physics.self_collision", p.self_collision.frozen_cycles);
  f.Add("physics.self_collision", p.self_collision.thaw_cycles);
  for (SurfaceKind k : {SurfaceKind::kGround, SurfaceKind::kRobot, SurfaceKind::kBall,
                        SurfaceKind::kStatic})
    AddSurface(f, k);
  const auto& model = w.Model();
  for (const auto& b : model.bodies) {
    f.Add("body", b.name);
    f.Add("body.mass", b.mass_kg);
    for (int i = 0; i < 9; ++i) f.Add("body.I", b.inertia_B(i / 3, i % 3));
    for (int i = 0; i < 3; ++i) f.Add("body.p", b.X_MB.translation()[i]);
    for (const auto& c : b.collisions) {
      f.Add("shape", static_cast<int>(c.kind));
      for (int i = 0; i < 3; ++i) f.Add("shape.size", c.size[i]);
      for (int i = 0; i < 3; ++i) f.Add("shape.p", c.X_BS.translation()[i]);
    }
  }
  for (const auto& j : model.joints) {
    f.Add("joint", j.name);
    for (int i = 0; i < 3; ++i) f.Add("joint.axis", j.axis_M[i]);
    for (int i = 0; i < 3; ++i) f.Add("joint.anchor", j.anchor_M[i]);
    for (double v : {j.lower_rad, j.upper_rad, j.max_speed_rad_s, j.max_torque_nm})
      f.Add("joint.limit", v);
  }
  // the episode's conventions (issue 12, the server measurements' rules): rest at 4 mm over 1.2 s,
  // contact counted from the first kick frame's percept, touches before the kick ignored
  const KickScenario episode;
  f.Add("episode.rest", episode.rest_window_s);
  f.Add("episode.rest", episode.rest_distance_m);
  f.Add("episode.conventions", 2);
  f.Add("placement.skill_cycles", kSkillCyclesAtPlacement);
  const KickSetup& setup = ctx.Setup();
  AddSkill(f, "kick", setup.skill->GetSkill());
  f.Add("latency", setup.latency_cycles);
  if (setup.wind_up) f.Add("wind_up_cache", true);
  if (setup.goalie_settle) f.Add("goalie_settle_cache", true);
  f.Add("goalie", GoalieModeName(setup.goalie_mode));
  if (setup.goalie_mode != GoalieMode::kNone) {
    const GoalieSpec& g = setup.goalie_spec;
    for (double v : {g.distance_from_line_m, g.perception_noise_m, g.near_band_m, g.far_band_m,
                     g.max_crossing_height_m, g.min_approach_speed_m_s, g.max_time_to_line_s})
      f.Add("goalie.spec", v);
    f.Add("goalie.delay", g.perception_delay_cycles);
    f.Add("goalie.vision_period", g.vision_period_cycles);
    f.Add("goalie.fit_window", g.fit_window_s);
    AddSkill(f, "dive", setup.goalie_skills.dive_left->GetSkill());
  }
  return f.Hex();
}

}  // namespace sim
