// The closed-form kinematic simulator, the factory of simulators and the arc's sagitta.
#include "homotopath/drive/simulator.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "simulator_common.hpp"

#ifdef HOMOTOPATH_DRIVE_HAVE_MRPT
#include "mrpt_simulator.hpp"
#endif

namespace homotopath::drive {

namespace {

// Each tick an exact arc at the (noisy) velocity.
class KinematicSimulator final : public DiffDriveSimulator {
 public:
  explicit KinematicSimulator(const SimulatorOptions& options)
      : seed_(options.seed), noise_(options) {}

  void reset(const Pose& pose) override {
    if (!detail::finite_pose(pose)) throw InvalidInput("pose", "must be finite");
    pose_ = odometry_ = pose;
    command_ = velocity_ = {};
    time_ = 0;
    noise_.reseed(seed_);
  }
  void set_command(const VelocityCommand& command) override {
    detail::check_command(command);
    command_ = command;
  }
  StepMotion advance(double dt) override {
    detail::check_dt(dt);
    velocity_ = noise_.apply(command_);
    pose_ = detail::unicycle_step(pose_, velocity_, dt);
    odometry_ = detail::unicycle_step(odometry_, command_, dt);
    time_ += dt;
    StepMotion motion;
    motion.dt = dt;
    motion.length = std::abs(velocity_.v) * dt;
    motion.chord_deviation = arc_sagitta(motion.length, velocity_.omega * dt);
    return motion;
  }
  Pose pose() const override { return pose_; }
  Pose odometry() const override { return odometry_; }
  VelocityCommand velocity() const override { return velocity_; }
  double time() const override { return time_; }
  SimulatorKind kind() const override { return SimulatorKind::kinematic; }

 private:
  std::uint64_t seed_;
  detail::WheelNoise noise_;
  Pose pose_{}, odometry_{};
  VelocityCommand command_{}, velocity_{};
  double time_ = 0;
};

}  // namespace

const char* to_string(SimulatorKind kind) {
  return kind == SimulatorKind::mrpt ? "mrpt" : "kinematic";
}

bool simulator_available(SimulatorKind kind) {
#ifdef HOMOTOPATH_DRIVE_HAVE_MRPT
  (void)kind;
  return true;
#else
  return kind == SimulatorKind::kinematic;
#endif
}

SimulatorKind default_simulator() {
  return simulator_available(SimulatorKind::mrpt) ? SimulatorKind::mrpt : SimulatorKind::kinematic;
}

std::unique_ptr<DiffDriveSimulator> make_simulator(SimulatorKind kind,
                                                   const SimulatorOptions& options) {
  if (!std::isfinite(options.wheel_noise) || !(options.wheel_noise >= 0))
    throw InvalidInput("options.wheel_noise", "must be a finite number >= 0");
  if (!std::isfinite(options.mrpt_period) || !(options.mrpt_period > 0))
    throw InvalidInput("options.mrpt_period", "must be a finite number > 0");
  if (options.wheel_noise > 0 &&
      (!std::isfinite(options.limits.wheel_track) || !(options.limits.wheel_track > 0)))
    throw InvalidInput("options.limits.wheel_track", "must be a finite number > 0 with noise");
  if (!simulator_available(kind))
    throw InvalidInput("simulator", std::string(to_string(kind)) +
                                        " is not available: homotopath was built without MRPT");
#ifdef HOMOTOPATH_DRIVE_HAVE_MRPT
  if (kind == SimulatorKind::mrpt) return detail::make_mrpt_simulator(options);
#endif
  return std::make_unique<KinematicSimulator>(options);
}

double arc_sagitta(double length, double turn) {
  const double a = std::abs(turn);
  if (!(length > 0) || a == 0) return 0;
  if (a > kPi) return 0.5 * length;
  // R (1 - cos(a / 2)) = R 2 sin^2(a / 4), without the cancellation for small a.
  const double s = std::sin(0.25 * a);
  return length / a * 2 * s * s;
}

}  // namespace homotopath::drive
