// Driving a planned path with a simulated differential-drive robot, and the checks of
// what it drove: tracking error, and the clearance of the robot's disc along the curved
// trajectory, checked exactly against the true obstacle shapes. Also the path's
// curvature and whether the limits can follow it (the paper's future work 2).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "homotopath/drive/follower.hpp"
#include "homotopath/drive/limits.hpp"
#include "homotopath/drive/simulator.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::drive {

/// One sample of the driven trajectory: the true pose at time t and the velocity the robot
/// moved with during the step that ends there (0 at t = 0).
struct TrajectorySample {
  double t = 0;
  double x = 0, y = 0, theta = 0;
  double v = 0, omega = 0;
  /// The commanded velocity for the step that starts here (what the follower sent).
  double command_v = 0, command_omega = 0;
};

struct DriveOptions {
  double dt = 0.05;             ///< control period, s (> 0)
  double timeout_s = 3600;      ///< simulated time after which the drive gives up (> 0)
  double goal_tolerance = 0.1;  ///< DriveResult::reached: final position within this, m
  /// The robot's initial heading; empty: along the path's first segment.
  std::optional<double> start_heading;
  SimulatorKind simulator = default_simulator();
  SimulatorOptions simulator_options;  ///< its limits are set from drive()'s limits
  /// Smooth: drive() gives each segment the tube smooth_cross_track_bound() of its own
  /// exact clearance (check_path on the segment, and on the grid with one), at most
  /// follower.max_tube; cross_track_bound is not used.
  FollowerOptions follower;
  /// When set, the trajectory is also checked against the grid's blocked cells
  /// (check_path_on_grid), and DriveResult reports the smaller of the two clearances.
  /// Not owned.
  const GridModel* grid = nullptr;
};

/// The exact check of a driven trajectory (check_trajectory()).
struct TrajectoryCheck {
  /// The smallest clearance of the robot's disc along the continuous trajectory: a lower
  /// bound, exact up to the chords' deviations: the chord polyline's distance to the true
  /// obstacles (check_path, exact) less robot_radius and less the largest deviation of the
  /// driven path from its chords.
  double min_clearance = std::numeric_limits<double>::infinity();
  bool collision_free = false;  ///< min_clearance > 0 (a touch counts as a collision)
  double max_chord_deviation = 0;
  std::size_t closest_chord = 0;
  long closest_obstacle = -1;  ///< -1: none, or a grid's cell (see the message)
  std::string message;
};

/// Checks the chord polyline `points` (the sampled positions) with a disc of radius
/// robot_radius + max(chord_deviation) against the world's true obstacles (check_path,
/// closed-form distances, no sampling) and, with a grid, its blocked cells
/// (check_path_on_grid). `chord_deviation[k]` bounds the driven path's distance from
/// chord k (points[k], points[k+1]); so the check is conservative: every point of the
/// driven path is within that deviation of its chord. Throws InvalidInput ("trajectory")
/// for fewer than one point, mismatched sizes or non-finite values.
TrajectoryCheck check_trajectory(const Problem& world, const std::vector<Vec2d>& points,
                                 const std::vector<double>& chord_deviation, double robot_radius,
                                 const GridModel* grid = nullptr);

/// Largest distance from the path (the whole polyline) of any point of the segment [a, b]:
/// an upper bound, min over the path's segments S of max(d(a, S), d(b, S)) (each d(., S) is
/// convex along [a, b]), exact when a and b are nearest to the same segment.
double segment_cross_track_bound(const std::vector<Vec2d>& path, Vec2d a, Vec2d b);
/// Distance from a point to the path (the whole polyline).
double cross_track_distance(const std::vector<Vec2d>& path, Vec2d p);

struct DriveResult {
  std::vector<TrajectorySample> trajectory;
  FollowMode mode = FollowMode::rotate_then_drive;
  SimulatorKind simulator = SimulatorKind::kinematic;
  bool reached = false;     ///< the robot stopped within goal_tolerance of the goal
  bool timed_out = false;   ///< timeout_s passed first
  double time_to_goal = 0;  ///< the time of the last sample (s), reached or not
  double final_distance_to_goal = 0;
  double driven_length = 0;  ///< sum of the steps' path lengths, m
  /// Upper bound on the largest distance of the driven trajectory, between samples too,
  /// from the planned polyline: segment_cross_track_bound() of each chord plus its
  /// deviation.
  double max_cross_track_error = 0;
  /// Smooth: the narrowest and the widest segment tube; rotate-then-drive: infinity (no
  /// tube is used).
  double cross_track_bound = std::numeric_limits<double>::infinity();
  double widest_tube = std::numeric_limits<double>::infinity();
  /// Smooth: a lower bound on the room g (SmoothFollower) along the whole driven
  /// trajectory, between samples too: for each chord, max over the segments j of
  /// b_j - max(distance of either end from segment j), less the chord's deviation. >= 0:
  /// the robot never left its tube. Rotate-then-drive: infinity.
  double min_tube_room = std::numeric_limits<double>::infinity();
  TrajectoryCheck check;  ///< the disc's clearance along the trajectory
  /// The largest |v|, |omega|, |dv/dt|, |domega/dt| of the driven velocities (between
  /// consecutive steps, divided by dt).
  double peak_v = 0, peak_omega = 0, peak_linear_acceleration = 0, peak_angular_acceleration = 0;
  std::string detail;  ///< why it did not reach the goal, if it did not
};

/// Drives `path` (from its first point, at rest) with the follower of `mode` on the
/// simulator of options.simulator until the follower is done or timeout_s passes, then
/// checks the trajectory (check_trajectory with limits.robot_radius). `path_min_clearance`
/// is the path's verified clearance for a disc of world.robot_radius
/// (PlanResult::min_clearance); smooth mode needs smooth_cross_track_bound() of it > 0, and
/// gives each segment the tube of its own clearance (DriveOptions::follower). Throws InvalidInput
/// for an invalid path ("path"), limits
/// ("limits.*"), options ("options.dt", "options.timeout_s", ...), or, in smooth mode, a
/// path whose clearance leaves no tube ("path_min_clearance").
DriveResult drive(const Problem& world, const std::vector<Vec2d>& path, double path_min_clearance,
                  const RobotLimits& limits, FollowMode mode, const DriveOptions& options = {});
/// The same for a successful plan of `world` (InvalidInput "plan" otherwise).
DriveResult drive(const Problem& world, const PlanResult& plan, const RobotLimits& limits,
                  FollowMode mode, const DriveOptions& options = {});

/// The path's curvature and what the limits make of it.
struct PathFeasibility {
  /// The largest vertex curvature: at interior vertex i, the turning angle |phi_{i+1} -
  /// phi_i| divided by the shorter of its two segments (for points sampled from a circle of
  /// radius R this tends to 1 / R). 0 for a straight path.
  double max_curvature = 0;
  std::size_t max_curvature_vertex = 0;
  double max_turning_angle = 0;  ///< the largest turning angle at a vertex, rad
  /// Rotate-then-drive follows any polyline: a differential drive turns in place.
  bool rotate_then_drive = true;
  /// Smooth mode can round every corner inside the tube at a positive speed (always true
  /// with a tube > 0 and no reversal, turning angle < pi); where it cannot it slows to a
  /// turn in place.
  bool smooth = false;
  /// The speed at which the tightest corner can be rounded on a fillet arc inside the tube
  /// without exceeding max_angular_speed: min over vertices of
  /// min(max_linear_speed, max_angular_speed * R_i), R_i the largest fillet radius whose arc
  /// stays within the tube (R (1 - cos(turn / 2)) <= tube) and fits the shorter half-segments.
  /// The angular acceleration's ramp into the arc is not counted.
  double smooth_corner_speed = 0;
  /// max_linear_speed / max_angular_speed: the smallest turn radius at full speed, m.
  double min_radius_at_full_speed = 0;
};

/// Throws InvalidInput ("path") for fewer than two points or non-finite values, and for
/// invalid limits; `tube` is the smooth follower's cross-track bound (> 0 for smooth to be
/// feasible).
PathFeasibility path_feasibility(const std::vector<Vec2d>& path, const RobotLimits& limits,
                                 double tube);

}  // namespace homotopath::drive
