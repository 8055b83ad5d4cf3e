#include "sim/contact_surfaces.h"

namespace sim {

Surface SideSurface(SurfaceKind kind) {
  Surface s;
  switch (kind) {
    case SurfaceKind::kGround:
      // soccer.rsg: soft ERP 0.2, slip 5e-3; its 2-argument slip and bool CFM calls are rejected by
      // the parser, so the plane keeps the stored slip with soft CFM off (spec §4)
      s.soft_erp_on = true;
      s.soft_erp = 0.2;
      s.slip_on = true;
      s.slip = 5e-3;
      break;
    case SurfaceKind::kRobot:
      // contactjointhandler.rsg; feet and toes use the touch perceptor handler with the same numbers
      s.soft_erp_on = true;
      s.soft_erp = 0.6;
      s.soft_cfm_on = true;
      s.soft_cfm = 1e-4;
      s.slip_on = true;
      s.slip = 5e-3;
      break;
    case SurfaceKind::kBall:
      // ball.rsg
      s.bounce_on = true;
      s.bounce = 0.8;
      s.bounce_vel = 0.8;
      s.soft_erp_on = true;
      s.soft_erp = 0.5;
      s.soft_cfm_on = true;
      s.soft_cfm = 0.05;
      s.slip_on = true;
      s.slip = 0.6;
      break;
    case SurfaceKind::kStatic:
      // the default handler SimSpark adds to posts, goal walls and outer walls: bounce only
      s.bounce_on = true;
      s.bounce = 0.8;
      s.bounce_vel = 2.0;
      break;
  }
  return s;
}

namespace {
void Combine(bool a_on, double a, bool b_on, double b, bool* on, double* value) {
  *on = a_on || b_on;
  *value = a_on && b_on ? (a + b) / 2 : a_on ? a : b_on ? b : 0.0;
}
}  // namespace

Surface CombineSurfaces(const Surface& a, const Surface& b) {
  Surface s;
  Combine(a.bounce_on, a.bounce, b.bounce_on, b.bounce, &s.bounce_on, &s.bounce);
  Combine(a.bounce_on, a.bounce_vel, b.bounce_on, b.bounce_vel, &s.bounce_on, &s.bounce_vel);
  Combine(a.soft_erp_on, a.soft_erp, b.soft_erp_on, b.soft_erp, &s.soft_erp_on, &s.soft_erp);
  Combine(a.soft_cfm_on, a.soft_cfm, b.soft_cfm_on, b.soft_cfm, &s.soft_cfm_on, &s.soft_cfm);
  Combine(a.slip_on, a.slip, b.slip_on, b.slip, &s.slip_on, &s.slip);
  return s;
}

}  // namespace sim
