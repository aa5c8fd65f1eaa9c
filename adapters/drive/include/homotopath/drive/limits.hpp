// A differential-drive robot's limits and the small value types the followers and the
// simulators exchange: poses, velocity commands, wheel speeds. No I/O, no allocation.
#pragma once

#include "homotopath/problem.hpp"

namespace homotopath::drive {

/// A robot's pose in the map frame: position (world units, metres) and heading (radians,
/// counter-clockwise from the x axis).
struct Pose {
  double x = 0;
  double y = 0;
  double theta = 0;
};

/// A differential drive's command: forward speed v (m/s) and turn rate omega (rad/s,
/// counter-clockwise positive), as geometry_msgs/Twist's linear.x and angular.z.
struct VelocityCommand {
  double v = 0;
  double omega = 0;
};

/// The rim speeds of the two wheels (m/s) for a command.
struct WheelSpeeds {
  double left = 0;
  double right = 0;
};

/// What a differential-drive robot can do. Every speed and acceleration limit applies to
/// the magnitude, forwards and backwards, speeding up and slowing down alike.
struct RobotLimits {
  double max_linear_speed = 0;          ///< |v| bound, m/s (> 0)
  double max_angular_speed = 0;         ///< |omega| bound, rad/s (> 0)
  double max_linear_acceleration = 0;   ///< |dv/dt| bound, m/s^2 (> 0)
  double max_angular_acceleration = 0;  ///< |domega/dt| bound, rad/s^2 (> 0)
  double robot_radius = 0;              ///< radius of the disc that holds the robot, m (>= 0)
  double wheel_track = 0;               ///< distance between the wheels' contact points, m (> 0)
  double wheel_radius = 0;              ///< wheel radius, m (> 0); for wheel angular speeds only
};

/// The Pioneer 3-DX, the paper's robot (Section VII-F). The paper lists its features in
/// Table VIII, which the text available to this project does not contain, so the numbers
/// come from elsewhere:
///   max_linear_speed 1.2 m/s, max_angular_speed 300 deg/s: the public Pioneer 3-DX
///     specification (maximum translation and rotation speeds);
///   max_linear_acceleration 0.3 m/s^2, max_angular_acceleration 100 deg/s^2: ARIA's
///     parameter file for the p3dx leaves TransAccel and RotAccel to the robot's firmware
///     (0 in p3dx.p); these are conservative values of the order of the firmware's
///     defaults, not a measured or published figure;
///   robot_radius 0.25 m: ARIA's RobotRadius (250 mm) for the p3dx, the radius the
///     project's indoor map uses;
///   wheel_track 0.33 m and wheel_radius 0.0975 m: the public specification's 195 mm
///     wheels, and the commonly used distance between the wheels.
RobotLimits p3dx();

/// Throws InvalidInput naming the field ("limits.max_linear_speed", ...) for a limit that
/// is not finite or not > 0 (robot_radius: not >= 0).
void validate_limits(const RobotLimits& limits);

/// The wheels' rim speeds for a command: v -+ omega * wheel_track / 2.
WheelSpeeds wheel_speeds(const VelocityCommand& command, const RobotLimits& limits);

/// The command the robot can actually take next: `desired` clamped to the speed limits,
/// then to within max_*_acceleration * dt of `previous` in v and in omega. With a
/// `previous` inside the speed limits the result is inside both. dt > 0.
VelocityCommand limit_command(const VelocityCommand& desired, const VelocityCommand& previous,
                              const RobotLimits& limits, double dt);

/// The angle wrapped to (-pi, pi].
double wrap_angle(double angle);

}  // namespace homotopath::drive
