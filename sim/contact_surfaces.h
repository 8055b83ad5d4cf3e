#pragma once
// SimSpark's contact surfaces (spec §4) and its rule for combining the two sides of a contact.
// Plain data, no ODE: sim/world.cpp turns a combined Surface into a dContact.
namespace sim {

// what a geom is, for choosing its surface
enum class SurfaceKind { kGround, kRobot, kBall, kStatic };

struct Surface {
  bool bounce_on = false;
  double bounce = 0;          // restitution
  double bounce_vel = 0;      // m/s, minimum incoming speed for a bounce
  bool soft_erp_on = false;
  double soft_erp = 0;
  bool soft_cfm_on = false;
  double soft_cfm = 0;
  bool slip_on = false;
  double slip = 0;            // force-dependent slip, (m/s)/N, in both friction directions
  // mu is never set in SimSpark, so it is always infinite: friction is limited only by slip
};

// the per-side surfaces as SimSpark configures them (contactjointhandler.rsg, ball.rsg, soccer.rsg)
Surface SideSurface(SurfaceKind kind);

// SimSpark's combination (odecontactjointhandler.cpp): a parameter is averaged when both sides enable
// it, copied from the side that enables it, and off when neither does
Surface CombineSurfaces(const Surface& a, const Surface& b);

inline Surface PairSurface(SurfaceKind a, SurfaceKind b) {
  return CombineSurfaces(SideSurface(a), SideSurface(b));
}

}  // namespace sim
