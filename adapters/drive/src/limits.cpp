// RobotLimits: the Pioneer 3-DX's values, their checks, and the limiter every follower
// sends its commands through.
#include "homotopath/drive/limits.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace homotopath::drive {

namespace {

constexpr double kDegree = kPi / 180;

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || !(value > 0))
    throw InvalidInput(std::string("limits.") + field, "must be a finite number > 0");
}

}  // namespace

RobotLimits p3dx() {
  RobotLimits limits;
  limits.max_linear_speed = 1.2;                    // specification: 1.2 m/s
  limits.max_angular_speed = 300 * kDegree;         // specification: 300 deg/s
  limits.max_linear_acceleration = 0.3;             // conservative, see the header
  limits.max_angular_acceleration = 100 * kDegree;  // conservative, see the header
  limits.robot_radius = 0.25;                       // ARIA p3dx.p RobotRadius 250 mm
  limits.wheel_track = 0.33;
  limits.wheel_radius = 0.0975;  // 195 mm wheels
  return limits;
}

void validate_limits(const RobotLimits& limits) {
  require_positive(limits.max_linear_speed, "max_linear_speed");
  require_positive(limits.max_angular_speed, "max_angular_speed");
  require_positive(limits.max_linear_acceleration, "max_linear_acceleration");
  require_positive(limits.max_angular_acceleration, "max_angular_acceleration");
  if (!std::isfinite(limits.robot_radius) || !(limits.robot_radius >= 0))
    throw InvalidInput("limits.robot_radius", "must be a finite number >= 0");
  require_positive(limits.wheel_track, "wheel_track");
  require_positive(limits.wheel_radius, "wheel_radius");
}

WheelSpeeds wheel_speeds(const VelocityCommand& command, const RobotLimits& limits) {
  const double half_track = 0.5 * limits.wheel_track;
  return {command.v - command.omega * half_track, command.v + command.omega * half_track};
}

VelocityCommand limit_command(const VelocityCommand& desired, const VelocityCommand& previous,
                              const RobotLimits& limits, double dt) {
  const double dv = limits.max_linear_acceleration * dt;
  const double dw = limits.max_angular_acceleration * dt;
  VelocityCommand out;
  out.v = std::clamp(desired.v, -limits.max_linear_speed, limits.max_linear_speed);
  out.v = std::clamp(out.v, previous.v - dv, previous.v + dv);
  out.omega = std::clamp(desired.omega, -limits.max_angular_speed, limits.max_angular_speed);
  out.omega = std::clamp(out.omega, previous.omega - dw, previous.omega + dw);
  return out;
}

double wrap_angle(double angle) {
  double wrapped = std::remainder(angle, 2 * kPi);  // [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2 * kPi;
  return wrapped;
}

}  // namespace homotopath::drive
