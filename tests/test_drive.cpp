// homotopath::drive: the limits, the two followers, the simulators, the exact check of a
// driven trajectory, curvature and feasibility, and the paper's Section VII-F scenarios
// (the 20 m room and the 200-circle field) driven in both modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "homotopath/drive/drive.hpp"

namespace homotopath::drive {
namespace {

template <class F>
std::string field_of(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "(no InvalidInput)";
}

// ---- limits -------------------------------------------------------------------------

TEST(DriveLimits, Pioneer3dxValues) {
  const RobotLimits p = p3dx();
  EXPECT_DOUBLE_EQ(p.max_linear_speed, 1.2);
  EXPECT_NEAR(p.max_angular_speed, 300 * kPi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(p.robot_radius, 0.25);
  EXPECT_NO_THROW(validate_limits(p));
  const WheelSpeeds w = wheel_speeds({0.5, 2.0}, p);
  EXPECT_NEAR(w.left, 0.5 - 2.0 * 0.165, 1e-12);
  EXPECT_NEAR(w.right, 0.5 + 2.0 * 0.165, 1e-12);
}

TEST(DriveLimits, BadLimitsNameTheirField) {
  RobotLimits l = p3dx();
  l.max_angular_acceleration = -1;
  EXPECT_EQ(field_of([&] { validate_limits(l); }), "limits.max_angular_acceleration");
  l = p3dx();
  l.max_linear_speed = std::nan("");
  EXPECT_EQ(field_of([&] { validate_limits(l); }), "limits.max_linear_speed");
  l = p3dx();
  l.robot_radius = -0.1;
  EXPECT_EQ(field_of([&] { validate_limits(l); }), "limits.robot_radius");
  l = p3dx();
  l.wheel_track = 0;
  EXPECT_EQ(field_of([&] { RotateThenDriveFollower f(l); }), "limits.wheel_track");
}

TEST(DriveLimits, LimitCommandClampsSpeedAndAcceleration) {
  const RobotLimits p = p3dx();
  const VelocityCommand c = limit_command({5, -50}, {0, 0}, p, 0.1);
  EXPECT_NEAR(c.v, 0.03, 1e-15);  // 0.3 m/s^2 for 0.1 s
  EXPECT_NEAR(c.omega, -p.max_angular_acceleration * 0.1, 1e-15);
  const VelocityCommand d = limit_command({5, -50}, {1.19, -5.2}, p, 0.1);
  EXPECT_DOUBLE_EQ(d.v, 1.2);
  EXPECT_DOUBLE_EQ(d.omega, -p.max_angular_speed);
}

// ---- eqs. 58-59 -----------------------------------------------------------------------

TEST(DriveRotate, DisplacementsAreEquations58And59) {
  // A known polyline: right 3, then (3, 4) up-right (length 5), a repeated point, then
  // back left, and down-left into the third quadrant.
  const std::vector<Vec2d> path{{0, 0}, {3, 0}, {6, 4}, {6, 4}, {2, 4}, {1, 3}};
  const std::vector<SegmentDisplacement> s = segment_displacements(path, kPi / 2);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0].d_lin, 3);
  EXPECT_DOUBLE_EQ(s[1].d_lin, 5);
  EXPECT_DOUBLE_EQ(s[2].d_lin, 4);
  EXPECT_NEAR(s[3].d_lin, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s[0].heading, 0, 1e-15);
  EXPECT_NEAR(s[1].heading, std::atan2(4.0, 3.0), 1e-15);
  EXPECT_NEAR(s[2].heading, kPi, 1e-15);
  EXPECT_NEAR(s[3].heading, -3 * kPi / 4, 1e-15);  // atan2 keeps the quadrant
  EXPECT_NEAR(s[0].d_ang, -kPi / 2, 1e-15);        // from the initial heading
  EXPECT_NEAR(s[1].d_ang, std::atan2(4.0, 3.0), 1e-15);
  EXPECT_NEAR(s[2].d_ang, kPi - std::atan2(4.0, 3.0), 1e-15);
  EXPECT_NEAR(s[3].d_ang, kPi / 4, 1e-15);  // pi -> -3 pi / 4: the shorter turn, + pi / 4
  EXPECT_EQ(s[2].to_vertex, 4u);            // the repeated point is skipped
}

// Drives `path` with the kinematic simulator and returns the result.
DriveResult drive_free(const std::vector<Vec2d>& path, FollowMode mode, double clearance = 10,
                       SimulatorKind kind = SimulatorKind::kinematic, double start_heading = 0) {
  Problem world;
  world.start = path.front();
  world.goal = path.back();
  world.robot_radius = p3dx().robot_radius;
  DriveOptions options;
  options.simulator = kind;
  // No obstacles: the smooth tube is the one the clearance gives, on every segment.
  options.follower.max_tube =
      std::max(1e-9, smooth_cross_track_bound(clearance, world.robot_radius, world.robot_radius));
  options.start_heading = start_heading;
  return drive(world, path, clearance, p3dx(), mode, options);
}

TEST(DriveRotate, TurnsInPlaceThenDrivesStraightThroughEveryVertex) {
  const std::vector<Vec2d> path{{0, 0}, {3, 0}, {6, 4}, {2, 4}, {1, 3}};
  const DriveResult r = drive_free(path, FollowMode::rotate_then_drive);
  ASSERT_TRUE(r.reached) << r.detail;
  // Straight lines between the vertices: the trajectory never leaves the polyline.
  EXPECT_LT(r.max_cross_track_error, 1e-6);
  // Turning and driving never overlap: v and omega are never both non-zero.
  for (const TrajectorySample& s : r.trajectory) EXPECT_TRUE(s.v == 0 || s.omega == 0) << s.t;
  // The robot stops at every vertex (passes within 1e-3 at rest).
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    bool stopped_there = false;
    for (const TrajectorySample& s : r.trajectory)
      stopped_there |= s.v == 0 && norm(Vec2d{s.x, s.y} - path[i]) < 1e-3;
    EXPECT_TRUE(stopped_there) << "vertex " << i;
  }
  // The total turn and distance are those of eqs. 58-59.
  double turned = 0, driven = 0;
  for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
    turned += r.trajectory[k].omega * (r.trajectory[k].t - r.trajectory[k - 1].t);
    driven += r.trajectory[k].v * (r.trajectory[k].t - r.trajectory[k - 1].t);
  }
  double expected_turn = 0, expected_length = 0;
  for (const SegmentDisplacement& s : segment_displacements(path, 0)) {
    expected_turn += s.d_ang;
    expected_length += s.d_lin;
  }
  EXPECT_NEAR(turned, expected_turn, 2e-3);
  EXPECT_NEAR(driven, expected_length, 1e-3);
}

// Every command within the limits and within one tick's acceleration of the previous one,
// and the driven velocities equal to the commands without noise.
void expect_limits_respected(const DriveResult& r, const RobotLimits& l, double dt) {
  const double slack = 1e-12;
  for (std::size_t k = 0; k + 1 < r.trajectory.size(); ++k) {
    const TrajectorySample& s = r.trajectory[k];
    ASSERT_LE(std::abs(s.command_v), l.max_linear_speed + slack) << k;
    ASSERT_LE(std::abs(s.command_omega), l.max_angular_speed + slack) << k;
    const double previous_v = k == 0 ? 0 : r.trajectory[k - 1].command_v;
    const double previous_omega = k == 0 ? 0 : r.trajectory[k - 1].command_omega;
    ASSERT_LE(std::abs(s.command_v - previous_v), l.max_linear_acceleration * dt + slack) << k;
    ASSERT_LE(std::abs(s.command_omega - previous_omega), l.max_angular_acceleration * dt + slack)
        << k;
    ASSERT_DOUBLE_EQ(r.trajectory[k + 1].v, s.command_v) << k;
    ASSERT_DOUBLE_EQ(r.trajectory[k + 1].omega, s.command_omega) << k;
  }
  EXPECT_LE(r.peak_linear_acceleration, l.max_linear_acceleration + 1e-9);
  EXPECT_LE(r.peak_angular_acceleration, l.max_angular_acceleration + 1e-9);
  // The robot ends at rest.
  EXPECT_EQ(r.trajectory.back().v, 0);
  EXPECT_EQ(r.trajectory.back().omega, 0);
}

TEST(DriveLimits, RespectedEveryTickInBothModes) {
  const std::vector<Vec2d> path{{0, 0}, {3, 0}, {6, 4}, {2, 4}, {1, 3}, {1, 0.5}};
  for (FollowMode mode : {FollowMode::rotate_then_drive, FollowMode::smooth}) {
    SCOPED_TRACE(to_string(mode));
    const DriveResult r = drive_free(path, mode, 0.4);
    ASSERT_TRUE(r.reached) << r.detail;
    expect_limits_respected(r, p3dx(), 0.05);
    // Rotate-then-drive reaches full speed on the 5 m segment; the smooth follower's speed
    // is capped by its tube of 0.3 m: v dt + v^2 / (2 a) <= 0.3.
    if (mode == FollowMode::rotate_then_drive) {
      EXPECT_NEAR(r.peak_v, 1.2, 1e-9);
    }
    if (mode == FollowMode::smooth) {
      EXPECT_GT(r.peak_v, 0.35);
      EXPECT_LE(r.peak_v, 0.3 * (std::sqrt(0.05 * 0.05 + 2 * 0.3 / 0.3) - 0.05) + 1e-12);
    }
  }
}

// ---- smooth ---------------------------------------------------------------------------

TEST(DriveSmooth, StaysInsideItsTubeOnSharpCorners) {
  // Zigzag with hairpin-like corners (turns of about 150 degrees), tube of a few cm.
  const std::vector<Vec2d> path{{0, 0}, {4, 0}, {0.5, 1}, {4, 2}, {0, 3}, {3, 6}};
  for (double clearance : {0.5, 0.1, 0.03}) {
    const DriveResult r = drive_free(path, FollowMode::smooth, clearance);
    ASSERT_TRUE(r.reached) << clearance << ": " << r.detail;
    EXPECT_GT(r.cross_track_bound, 0);
    EXPECT_LT(r.cross_track_bound, clearance);
    EXPECT_LE(r.max_cross_track_error, r.cross_track_bound) << clearance;
    EXPECT_GE(r.min_tube_room, 0) << clearance;
    // It does cut the corners (it is not rotate-then-drive): the error is a good part of
    // the tube.
    EXPECT_GT(r.max_cross_track_error, 0.2 * r.cross_track_bound) << clearance;
    std::cout << "[ drive    ] zigzag smooth, path clearance " << clearance << ": tube "
              << r.cross_track_bound << " m, max cross-track " << r.max_cross_track_error
              << " m, time " << r.time_to_goal << " s\n";
  }
}

TEST(DriveSmooth, RefusesAPathWithNoRoomForItsTube) {
  const std::vector<Vec2d> path{{0, 0}, {1, 0}};
  EXPECT_EQ(field_of([&] { drive_free(path, FollowMode::smooth, 0.004); }), "path_min_clearance");
  EXPECT_NO_THROW(drive_free(path, FollowMode::rotate_then_drive, 0.0));
}

// ---- simulators and the sagitta ---------------------------------------------------------

TEST(DriveSimulator, KinematicArcAndItsSagitta) {
  // v = 1 m/s, omega = 0.5 rad/s for 1 s: an arc of radius 2 turning 0.5 rad. By hand: end
  // (2 sin 0.5, 2 (1 - cos 0.5)) = (0.958851, 0.244835); chord 2 * 2 sin 0.25 = 0.989616;
  // sagitta 2 (1 - cos 0.25) = 2 * 0.0310876 = 0.0621752.
  EXPECT_NEAR(arc_sagitta(1.0, 0.5), 0.0621752, 1e-7);
  EXPECT_EQ(arc_sagitta(1.0, 0.0), 0);
  EXPECT_DOUBLE_EQ(arc_sagitta(1.0, 4.0), 0.5);
  auto sim = make_simulator(SimulatorKind::kinematic);
  sim->reset({0, 0, 0});
  sim->set_command({1, 0.5});
  const StepMotion m = sim->advance(1.0);
  EXPECT_NEAR(sim->pose().x, 0.958851, 1e-6);
  EXPECT_NEAR(sim->pose().y, 0.244835, 1e-6);
  EXPECT_NEAR(sim->pose().theta, 0.5, 1e-15);
  EXPECT_NEAR(m.length, 1.0, 1e-15);
  EXPECT_NEAR(m.chord_deviation, 0.0621752, 1e-7);
}

TEST(DriveSimulator, MrptFollowsTheSameArc) {
  if (!simulator_available(SimulatorKind::mrpt)) GTEST_SKIP() << "built without MRPT";
  auto sim = make_simulator(SimulatorKind::mrpt);
  sim->reset({0, 0, 0});
  sim->set_command({1, 0.5});
  StepMotion m{};
  for (int i = 0; i < 20; ++i) m = sim->advance(0.05);
  EXPECT_NEAR(sim->time(), 1.0, 1e-12);
  // Explicit Euler at MRPT's 0.5 ms inner period: within a millimetre of the arc.
  EXPECT_NEAR(sim->pose().x, 0.958851, 1e-3);
  EXPECT_NEAR(sim->pose().y, 0.244835, 1e-3);
  EXPECT_NEAR(sim->pose().theta, 0.5, 1e-3);
  // One step of 0.05 s turns 0.025 rad over 0.05 m: sagitta 0.05 * 0.025 / 8.
  EXPECT_NEAR(m.chord_deviation, arc_sagitta(0.05, 0.025), 2e-6);
  EXPECT_NEAR(m.length, 0.05, 1e-9);
  EXPECT_EQ(sim->odometry().x, sim->odometry().x);
}

TEST(DriveSimulator, SteppedUseForAnOutsideLoop) {
  for (SimulatorKind kind : {SimulatorKind::kinematic, SimulatorKind::mrpt}) {
    if (!simulator_available(kind)) continue;
    SCOPED_TRACE(to_string(kind));
    SimulatorOptions o;
    o.limits = p3dx();
    auto sim = make_simulator(kind, o);
    sim->reset({1, 2, kPi / 2});
    EXPECT_EQ(sim->pose().x, 1);
    sim->set_command({0.5, 0});
    for (int i = 0; i < 10; ++i) sim->advance(0.1);
    EXPECT_NEAR(sim->time(), 1.0, 1e-12);
    EXPECT_NEAR(sim->pose().x, 1, 1e-9);
    EXPECT_NEAR(sim->pose().y, 2.5, 1e-9);
    EXPECT_NEAR(sim->odometry().y, sim->pose().y, 1e-9);  // no noise
    EXPECT_DOUBLE_EQ(sim->velocity().v, 0.5);
    // Wheel noise: the pose drifts from the odometry, the same way for the same seed.
    o.wheel_noise = 0.05;
    o.seed = 42;
    auto noisy = make_simulator(kind, o);
    auto again = make_simulator(kind, o);
    for (auto* s : {noisy.get(), again.get()}) {
      s->reset({0, 0, 0});
      s->set_command({1, 1});
      for (int i = 0; i < 20; ++i) s->advance(0.05);
    }
    EXPECT_GT(
        norm(Vec2d{noisy->pose().x - noisy->odometry().x, noisy->pose().y - noisy->odometry().y}),
        1e-4);
    EXPECT_EQ(noisy->pose().x, again->pose().x);
    EXPECT_EQ(noisy->pose().theta, again->pose().theta);
  }
  EXPECT_EQ(field_of([] { make_simulator(SimulatorKind::kinematic)->advance(0); }), "dt");
  SimulatorOptions bad;
  bad.wheel_noise = -1;
  EXPECT_EQ(field_of([&] { make_simulator(SimulatorKind::kinematic, bad); }),
            "options.wheel_noise");
}

// ---- the exact check of a trajectory ----------------------------------------------------

TEST(DriveCheck, ChordsAreCheckedAtRadiusPlusTheirDeviation) {
  // A circle of radius 1 at (0, 2); chords along y = 0.7 pass at 0.3 from it. The robot's
  // radius 0.25 leaves 0.05: an arc bulging by 0.04 toward it still clears (0.01), one
  // bulging by 0.06 may touch, and the check says so.
  Problem world;
  world.obstacles.push_back(Obstacle::circle({0, 2}, 1));
  const std::vector<Vec2d> chords{{-2, 0.7}, {0, 0.7}, {2, 0.7}};
  const TrajectoryCheck near = check_trajectory(world, chords, {0.0, 0.04}, 0.25);
  EXPECT_TRUE(near.collision_free);
  EXPECT_NEAR(near.min_clearance, 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(near.max_chord_deviation, 0.04);
  const TrajectoryCheck far = check_trajectory(world, chords, {0.06, 0.0}, 0.25);
  EXPECT_FALSE(far.collision_free);
  EXPECT_NEAR(far.min_clearance, -0.01, 1e-12);
  EXPECT_EQ(far.closest_obstacle, 0);
  EXPECT_EQ(field_of([&] { check_trajectory(world, chords, {0.0}, 0.25); }), "trajectory");
  EXPECT_EQ(field_of([&] { check_trajectory(world, {}, {}, 0.25); }), "trajectory");
}

TEST(DriveCheck, CrossTrackBoundOfAChord) {
  const std::vector<Vec2d> path{{0, 0}, {10, 0}};
  EXPECT_DOUBLE_EQ(segment_cross_track_bound(path, {1, 1}, {2, 3}), 3);
  EXPECT_DOUBLE_EQ(cross_track_distance(path, {12, 0}), 2);
}

// ---- curvature and feasibility -----------------------------------------------------------

TEST(DriveFeasibility, CurvatureOfKnownPolylines) {
  const RobotLimits p = p3dx();
  // A right angle at (1, 0) with segments 1 and 0.5: turn pi / 2 over 0.5.
  const PathFeasibility corner = path_feasibility({{0, 0}, {1, 0}, {1, 0.5}}, p, 0.1);
  EXPECT_NEAR(corner.max_curvature, kPi, 1e-12);
  EXPECT_EQ(corner.max_curvature_vertex, 1u);
  EXPECT_NEAR(corner.max_turning_angle, kPi / 2, 1e-12);
  EXPECT_TRUE(corner.rotate_then_drive);
  EXPECT_TRUE(corner.smooth);
  // Fillet: R (1 - cos 45deg) <= 0.1 gives R = 0.3414; R tan 45deg <= 0.25 gives 0.25.
  EXPECT_NEAR(corner.smooth_corner_speed, std::min(1.2, p.max_angular_speed * 0.25), 1e-12);
  // Points on a circle of radius 2: curvature 1 / 2.
  std::vector<Vec2d> circle;
  for (int i = 0; i <= 100; ++i) circle.push_back({2 * std::cos(i * 0.01), 2 * std::sin(i * 0.01)});
  EXPECT_NEAR(path_feasibility(circle, p, 0.1).max_curvature, 0.5, 1e-4);
  EXPECT_DOUBLE_EQ(path_feasibility({{0, 0}, {1, 0}, {2, 0}}, p, 0.1).max_curvature, 0);
  // A reversal: only rotate-then-drive.
  const PathFeasibility back = path_feasibility({{0, 0}, {1, 0}, {0, 0}}, p, 0.1);
  EXPECT_TRUE(back.rotate_then_drive);
  EXPECT_FALSE(back.smooth);
}

// ---- bad input ---------------------------------------------------------------------------

TEST(DriveInput, BadInputThrowsInvalidInputNamingTheField) {
  Problem world;
  const RobotLimits p = p3dx();
  EXPECT_EQ(field_of([&] { drive(world, std::vector<Vec2d>{}, 1, p, FollowMode::smooth); }),
            "path");
  EXPECT_EQ(field_of([&] {
              drive(world, {{0, 0}, {std::nan(""), 1}}, 1, p, FollowMode::rotate_then_drive);
            }),
            "path[1]");
  RobotLimits negative = p;
  negative.max_linear_acceleration = -0.3;
  EXPECT_EQ(field_of([&] {
              drive(world, {{0, 0}, {1, 0}}, 1, negative, FollowMode::smooth);
            }),
            "limits.max_linear_acceleration");
  DriveOptions o;
  o.dt = 0;
  EXPECT_EQ(field_of([&] {
              drive(world, {{0, 0}, {1, 0}}, 1, p, FollowMode::smooth, o);
            }),
            "options.dt");
  o = {};
  o.timeout_s = std::nan("");
  EXPECT_EQ(field_of([&] {
              drive(world, {{0, 0}, {1, 0}}, 1, p, FollowMode::smooth, o);
            }),
            "options.timeout_s");
  EXPECT_EQ(field_of([&] { segment_displacements({{0, 0}}, 0); }), "path");
  EXPECT_EQ(field_of([&] {
              segment_displacements({{0, 0}, {1, 1}}, std::nan(""));
            }),
            "initial_heading");
  SmoothFollower follower(p, {});
  follower.reset({{0, 0}, {1, 0}});
  EXPECT_EQ(field_of([&] { follower.update({0, 0, 0}, -1); }), "dt");
  EXPECT_EQ(field_of([&] { follower.update({std::nan(""), 0, 0}, 0.05); }), "pose");
  FollowerOptions bad;
  bad.cross_track_bound = 0;
  EXPECT_EQ(field_of([&] { SmoothFollower f(p, bad); }), "options.cross_track_bound");
  PlanResult failed;
  EXPECT_EQ(field_of([&] { drive(world, failed, p, FollowMode::smooth); }), "plan");
}

}  // namespace
}  // namespace homotopath::drive
