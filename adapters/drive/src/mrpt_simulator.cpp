// MRPT's differential-drive simulator behind DiffDriveSimulator. MRPT integrates the pose
// by explicit Euler steps of its "firmware control period"; advance(dt) runs a whole
// number of them, one call of simulateOneTimeStep() each, so that the simulated time is
// exactly dt and every inner pose is seen: the driven path between two samples is the
// polyline through them, and its largest distance from the chord is exact. MRPT's own
// velocity delay model is off (its time constants 0): the followers' limiter shapes the
// velocities, and each command acts from the first inner step of its tick.
#include "mrpt_simulator.hpp"

#include <mrpt/kinematics/CVehicleSimul_DiffDriven.h>
#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "homotopath/distance.hpp"
#include "simulator_common.hpp"

namespace homotopath::drive::detail {

namespace {

// The firmware period and the velocities are protected members: set them from a derived
// class.
class DiffDriven final : public mrpt::kinematics::CVehicleSimul_DiffDriven {
 public:
  void set_period(double period) { m_firmware_control_period = period; }
  // MRPT's step moves with the velocity the previous step worked out, so a command would
  // act one inner period late; set the velocities the command gives now, as its step does
  // (odometry frame first, then turned into the true pose's frame).
  void command_now(double v, double omega) {
    movementCommand(v, omega);
    setV(v);
    setW(omega);
    m_odometric_vel.vx = std::cos(m_odometry.phi) * v;
    m_odometric_vel.vy = std::sin(m_odometry.phi) * v;
    m_odometric_vel.omega = omega;
    m_GT_vel = getCurrentOdometricVelLocal();
    m_GT_vel.rotate(m_GT_pose.phi);
  }
};

class MrptSimulator final : public DiffDriveSimulator {
 public:
  explicit MrptSimulator(const SimulatorOptions& options)
      : period_(options.mrpt_period), seed_(options.seed), noise_(options) {
    for (DiffDriven* s : {&simulator_, &encoders_}) {
      s->setDelayModelParams(0, 0);
      s->setOdometryErrors(false);
    }
    inner_.reserve(256);
  }

  void reset(const Pose& pose) override {
    if (!finite_pose(pose)) throw InvalidInput("pose", "must be finite");
    for (DiffDriven* s : {&simulator_, &encoders_}) {
      s->resetStatus();
      s->resetTime();
      s->setCurrentGTPose(mrpt::math::TPose2D(pose.x, pose.y, pose.theta));
      s->setCurrentOdometricPose(mrpt::math::TPose2D(pose.x, pose.y, pose.theta));
    }
    command_ = velocity_ = {};
    time_ = 0;
    noise_.reseed(seed_);
  }
  void set_command(const VelocityCommand& command) override {
    check_command(command);
    command_ = command;
  }
  StepMotion advance(double dt) override {
    check_dt(dt);
    velocity_ = noise_.apply(command_);
    simulator_.command_now(velocity_.v, velocity_.omega);
    encoders_.command_now(command_.v, command_.omega);
    const double steps_real = std::max(1.0, std::round(dt / period_));
    const auto steps = static_cast<std::size_t>(steps_real);
    simulator_.set_period(dt / steps_real);
    encoders_.set_period(dt / steps_real);
    // The period in force reserves room once per dt; then no allocation.
    if (inner_.capacity() < steps + 1) inner_.reserve(steps + 1);
    inner_.clear();
    const Pose before = pose();
    inner_.push_back({before.x, before.y});
    double length = 0;
    for (std::size_t i = 0; i < steps; ++i) {
      // One inner step exactly: MRPT steps while its clock is <= the end time.
      simulator_.simulateOneTimeStep(0.5 * dt / steps_real);
      encoders_.simulateOneTimeStep(0.5 * dt / steps_real);
      const mrpt::math::TPose2D& now = simulator_.getCurrentGTPose();
      const Vec2d point{now.x, now.y};
      length += norm(point - inner_.back());
      inner_.push_back(point);
    }
    time_ += dt;
    const Vec2d a = inner_.front(), b = inner_.back();
    double deviation = 0;
    for (const Vec2d& point : inner_)
      deviation = std::max(deviation, point_segment_distance(point, a, b));
    return {dt, length, deviation};
  }
  Pose pose() const override {
    const mrpt::math::TPose2D& p = simulator_.getCurrentGTPose();
    return {p.x, p.y, p.phi};
  }
  // A second MRPT simulator driven by the commands without the noise: the encoders' view.
  Pose odometry() const override {
    const mrpt::math::TPose2D& p = encoders_.getCurrentGTPose();
    return {p.x, p.y, p.phi};
  }
  VelocityCommand velocity() const override { return velocity_; }
  double time() const override { return time_; }
  SimulatorKind kind() const override { return SimulatorKind::mrpt; }

 private:
  DiffDriven simulator_, encoders_;
  double period_;
  std::uint64_t seed_;
  WheelNoise noise_;
  std::vector<Vec2d> inner_;
  VelocityCommand command_{}, velocity_{};
  double time_ = 0;
};

}  // namespace

std::unique_ptr<DiffDriveSimulator> make_mrpt_simulator(const SimulatorOptions& options) {
  return std::make_unique<MrptSimulator>(options);
}

}  // namespace homotopath::drive::detail
