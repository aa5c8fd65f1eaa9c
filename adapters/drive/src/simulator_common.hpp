// Private to the simulators: the seeded wheel noise and the closed-form unicycle step that
// both models share.
#pragma once

#include <cmath>
#include <random>

#include "homotopath/drive/limits.hpp"
#include "homotopath/drive/simulator.hpp"

namespace homotopath::drive::detail {

/// The seeded wheel-speed noise of SimulatorOptions::wheel_noise.
class WheelNoise {
 public:
  explicit WheelNoise(const SimulatorOptions& options)
      : sigma_(options.wheel_noise), track_(options.limits.wheel_track), generator_(options.seed) {}
  void reseed(std::uint64_t seed) { generator_.seed(seed); }
  /// The velocity the wheels give for a command, each rim speed scaled by (1 + n).
  VelocityCommand apply(const VelocityCommand& command) {
    if (sigma_ == 0) return command;
    const double half = 0.5 * track_;
    const double left = (command.v - command.omega * half) * (1 + sigma_ * normal_(generator_));
    const double right = (command.v + command.omega * half) * (1 + sigma_ * normal_(generator_));
    return {0.5 * (left + right), (right - left) / track_};
  }

 private:
  double sigma_;
  double track_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// The pose after dt at constant (v, omega) from `pose`: an exact arc, moved along its chord
/// (length v dt sinc(omega dt / 2), direction theta + omega dt / 2), which needs no case
/// for omega = 0.
inline Pose unicycle_step(const Pose& pose, const VelocityCommand& velocity, double dt) {
  const double half_turn = 0.5 * velocity.omega * dt;
  const double sinc =
      std::abs(half_turn) < 1e-8 ? 1 - half_turn * half_turn / 6 : std::sin(half_turn) / half_turn;
  const double chord = velocity.v * dt * sinc;
  const double direction = pose.theta + half_turn;
  return {pose.x + chord * std::cos(direction), pose.y + chord * std::sin(direction),
          wrap_angle(pose.theta + velocity.omega * dt)};
}

inline bool finite_pose(const Pose& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta);
}

inline void check_dt(double dt) {
  if (!std::isfinite(dt) || !(dt > 0)) throw InvalidInput("dt", "must be a finite number > 0");
}

inline void check_command(const VelocityCommand& command) {
  if (!std::isfinite(command.v) || !std::isfinite(command.omega))
    throw InvalidInput("command", "must be finite");
}

}  // namespace homotopath::drive::detail
