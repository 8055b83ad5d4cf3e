#include "sim/input_bounds.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace sim {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

// NaN fails every comparison, so !(lo <= v && v <= hi) refuses it too
void InRange(const std::string& what, double v, double lo, double hi, bool lo_open,
             const std::string& unit, const std::string& why = "") {
  const bool ok = (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok)
    throw core::InputError(what + ": " + Num(v) + ": expected a number in " +
                                   (lo_open ? "(" : "[") + Num(lo) + ", " + Num(hi) + "] " + unit +
                                   (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace

void CheckRadius(const std::string& what, double radius_m) {
  InRange(what, radius_m, kMinRadiusM, kMaxRadiusM, false, "m",
          "the torso centre behind the ball along the kick");
}

void CheckOffset(const std::string& what, double offset_m) {
  InRange(what, offset_m, -kMaxAbsOffsetM, kMaxAbsOffsetM, false, "m",
          "the torso centre to the side of the ball");
}

void CheckKickAngle(const std::string& what, double angle_rad) {
  InRange(what, angle_rad, -std::numbers::pi, std::numbers::pi, false, "rad");
}

void CheckBallOnField(const std::string& what, double x_m, double y_m) {
  if (!(std::abs(x_m) <= kMaxAbsBallXM && std::abs(y_m) <= kMaxAbsBallYM))
    throw core::InputError(what + ": " + Num(x_m) + "," + Num(y_m) +
                                   ": expected a ball on the field, |x| <= " + Num(kMaxAbsBallXM) +
                                   " m and |y| <= " + Num(kMaxAbsBallYM) + " m");
}

void CheckBallSpeed(const std::string& what, double vx, double vy, double vz) {
  const double speed = std::sqrt(vx * vx + vy * vy + vz * vz);
  if (!(std::isfinite(vx) && std::isfinite(vy) && std::isfinite(vz) && speed <= kMaxBallSpeedMps))
    throw core::InputError(what + ": " + Num(vx) + "," + Num(vy) + "," + Num(vz) +
                                   ": expected a speed of at most " + Num(kMaxBallSpeedMps) + " m/s");
}

void CheckRollSeconds(const std::string& what, double seconds) {
  InRange(what, seconds, 0.0, kMaxRollSeconds, true, "s");
}

void CheckRestSpeed(const std::string& what, double speed_mps) {
  InRange(what, speed_mps, 0.0, kMaxRestSpeedMps, true, "m/s");
}

}  // namespace sim
