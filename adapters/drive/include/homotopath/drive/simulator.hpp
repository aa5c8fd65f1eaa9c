// Kinematic differential-drive simulators, stepped by the caller: set a command, advance
// by dt, read the pose and the odometry. Two models behind one interface:
//  - SimulatorKind::mrpt wraps MRPT's mrpt::kinematics::CVehicleSimul_DiffDriven (built
//    only when MRPT's kinematics library was found: simulator_available());
//  - SimulatorKind::kinematic integrates the unicycle in closed form (each tick an exact
//    arc at constant v and omega), with no dependency.
// Neither enforces limits: the followers' limit_command() does. advance() allocates
// nothing.
#pragma once

#include <cstdint>
#include <memory>

#include "homotopath/drive/limits.hpp"

namespace homotopath::drive {

enum class SimulatorKind {
  kinematic,  ///< closed-form arcs, no dependency
  mrpt,       ///< MRPT's CVehicleSimul_DiffDriven
};
/// "kinematic" and "mrpt".
const char* to_string(SimulatorKind kind);
/// Whether this build has the simulator (kinematic always; mrpt when MRPT was found).
bool simulator_available(SimulatorKind kind);
/// mrpt when available, kinematic otherwise.
SimulatorKind default_simulator();

struct SimulatorOptions {
  /// Wheel-speed noise: each tick, each wheel's rim speed is multiplied by (1 + n), n drawn
  /// from a normal distribution of this standard deviation (0: none), from a generator
  /// seeded with `seed` (std::mt19937_64; the same seed gives the same run). The robot
  /// moves with the noisy speeds; odometry() integrates the commanded ones, as encoders
  /// that do not see slip would.
  double wheel_noise = 0;
  std::uint64_t seed = 1;
  RobotLimits limits;  ///< wheel_track for the noise; nothing else is read
  /// mrpt: the period of MRPT's inner integration (its "firmware control period");
  /// advance(dt) runs round(dt / period) of them, at least one.
  double mrpt_period = 0.0005;
};

/// What the robot did during one advance().
struct StepMotion {
  double dt = 0;      ///< the time advanced, s
  double length = 0;  ///< length of the path driven, m
  /// The largest distance of the driven path from the chord between the poses before and
  /// after the step, m: the arc's sagitta (kinematic) or the largest distance of MRPT's
  /// inner integration points from the chord (mrpt, whose path between them is straight).
  double chord_deviation = 0;
};

class DiffDriveSimulator {
 public:
  virtual ~DiffDriveSimulator() = default;
  /// Puts the robot at `pose` at rest, time 0, odometry = pose. Throws InvalidInput
  /// ("pose") for a non-finite pose.
  virtual void reset(const Pose& pose) = 0;
  /// The command held from now on (until the next set_command()). Throws InvalidInput
  /// ("command") for a non-finite command.
  virtual void set_command(const VelocityCommand& command) = 0;
  /// Simulates dt seconds (> 0, finite: InvalidInput "dt") under the command.
  virtual StepMotion advance(double dt) = 0;
  /// The true pose (with the noise).
  virtual Pose pose() const = 0;
  /// The pose the robot believes from its wheel encoders (equals pose() without noise).
  virtual Pose odometry() const = 0;
  /// The velocity the robot moved with during the last step (with the noise).
  virtual VelocityCommand velocity() const = 0;
  /// Simulated time since reset(), s.
  virtual double time() const = 0;
  virtual SimulatorKind kind() const = 0;
};

/// A simulator of the kind. Throws InvalidInput ("simulator") when the kind is not
/// available in this build, ("options.wheel_noise") for noise < 0 or not finite,
/// ("options.mrpt_period") for a period not > 0, and validates options.limits' wheel_track
/// when wheel_noise > 0.
std::unique_ptr<DiffDriveSimulator> make_simulator(SimulatorKind kind,
                                                   const SimulatorOptions& options = {});

/// The largest distance of a circular arc of length `length` turning by `turn` radians
/// from its chord: R (1 - cos(|turn| / 2)) with R = length / |turn| (0 for a straight
/// segment); for |turn| > pi, length / 2 (every point of a curve is within half its length
/// of one of its ends, which lie on the chord).
double arc_sagitta(double length, double turn);

}  // namespace homotopath::drive
