#pragma once
// What a user may ask of a kick or a ball roll: the physical or useful range of every geometry
// value that enters the simulator from a flag or a table file. Each check throws
// core::InputError starting with `what` (a flag such as "--radius" or "<file>: field
// payload.radius_m"), naming the value and the range, so bad input never reaches ODE.
#include <string>

namespace sim {

// stand behind the ball: Radius in [0.05, 1] m (0 makes the stand formula asin(0/0); a negative
// Radius is the same kick as a positive one), Offset in [-0.5, 0.5] m
inline constexpr double kMinRadiusM = 0.05, kMaxRadiusM = 1.0, kMaxAbsOffsetM = 0.5;
// a ball on the field, its centre inside the 30 x 20 m lines (goal lines included)
inline constexpr double kMaxAbsBallXM = 15.0, kMaxAbsBallYM = 10.0;
// the fastest launch a ball roll may ask for (a Nao kicks at about 6 m/s)
inline constexpr double kMaxBallSpeedMps = 50.0;
// a ball roll's time limit and the speed below which it is at rest
inline constexpr double kMaxRollSeconds = 600.0, kMaxRestSpeedMps = 1.0;

void CheckRadius(const std::string& what, double radius_m);
void CheckOffset(const std::string& what, double offset_m);
void CheckKickAngle(const std::string& what, double angle_rad);  // [-pi, pi]
void CheckBallOnField(const std::string& what, double x_m, double y_m);
void CheckBallSpeed(const std::string& what, double vx, double vy, double vz);
void CheckRollSeconds(const std::string& what, double seconds);     // (0, 600]
void CheckRestSpeed(const std::string& what, double speed_mps);    // (0, 1]

}  // namespace sim
