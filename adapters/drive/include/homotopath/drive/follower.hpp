// Path followers for a differential-drive robot: the paper's rotate-then-drive mode
// (Section VII-F, eqs. 58-59) and a smooth mode that keeps within the clearance the
// planner verified. Both respect RobotLimits in speed and acceleration, in v and omega.
// reset() may allocate; update() does not (it runs every control tick).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "homotopath/drive/limits.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::drive {

/// How a path is followed.
enum class FollowMode {
  /// The paper's mode: at each vertex turn in place to the next segment's heading, then
  /// drive straight along it; trapezoidal profiles in omega and in v, stopping at every
  /// vertex. Any polyline can be followed this way.
  rotate_then_drive,
  /// Turning while driving (a carrot on the path), with a speed cap that keeps the robot
  /// within a tube about the path (FollowerOptions::cross_track_bound, or a radius per
  /// segment) at every instant.
  smooth,
};
/// "rotate" and "smooth".
const char* to_string(FollowMode mode);

/// One segment's displacements, eqs. 58-59: d_lin = |P_i - P_{i-1}| and
/// d_ang = phi_i - phi_{i-1}, with phi_i = atan2(y_i - y_{i-1}, x_i - x_{i-1}) (the paper
/// writes arctan of the quotient; atan2 keeps the quadrant) and d_ang wrapped to
/// (-pi, pi], the shorter turn.
struct SegmentDisplacement {
  double d_lin = 0;
  double d_ang = 0;
  double heading = 0;         ///< phi_i, radians
  std::size_t to_vertex = 0;  ///< i: the segment runs from vertex i - 1 to vertex i
};

/// The displacements of every segment of the path, the first turn measured from
/// `initial_heading`. Segments shorter than 1e-12 of the path's size (repeated points)
/// have no heading and are left out. Throws InvalidInput ("path") for fewer than two
/// points or a non-finite coordinate, ("initial_heading") for a non-finite heading.
std::vector<SegmentDisplacement> segment_displacements(const std::vector<Vec2d>& path,
                                                       double initial_heading);

/// Options shared by the followers.
struct FollowerOptions {
  /// The follower is done when the robot is within this of the goal and at rest, m.
  double goal_tolerance = 0.01;
  /// Rotate-then-drive: a turn is complete within this of its heading, rad.
  double heading_tolerance = 1e-6;
  /// Smooth: the tube's radius, the largest distance the robot's centre may be from the
  /// path, m; > 0. The follower's speed cap keeps every point of the driven trajectory
  /// within it (see SmoothFollower). SmoothFollower::reset(path, tubes) gives each segment
  /// its own instead; drive() does, from each segment's exact clearance.
  double cross_track_bound = 0.1;
  /// Smooth, in drive(): no segment's tube is wider than this, m (> 0), however far the
  /// obstacles are.
  double max_tube = 2.0;
  /// Smooth: the carrot's distance ahead along the path, between these, m.
  double lookahead_min = 0.05;
  double lookahead_max = 1.0;
};

/// The smooth follower's tube radius from a verified clearance (of the path, or of one
/// segment, for a disc of the plan's robot radius): that clearance plus that radius less
/// the robot's own, less a safety margin, max(margin_fraction * that clearance,
/// margin_min). A robot centre within the tube of a path point keeps its disc at least the
/// margin from every obstacle (triangle inequality). Returns <= 0 when no tube fits (the
/// clearance is too small for the robot).
double smooth_cross_track_bound(double path_min_clearance, double planned_robot_radius,
                                double robot_radius, double margin_fraction = 0.25,
                                double margin_min = 0.005);

/// A path follower: reset() with a path, then update() every tick with the robot's pose
/// until done().
class PathFollower {
 public:
  virtual ~PathFollower() = default;
  /// Starts following `path` (world units) from rest. Throws InvalidInput ("path") for
  /// fewer than two points or a non-finite coordinate.
  virtual void reset(const std::vector<Vec2d>& path) = 0;
  /// The command for the next `dt` seconds from the pose now: within the limits and within
  /// one tick's acceleration of the previous command. No allocation. dt > 0 and finite
  /// (InvalidInput "dt"); a non-finite pose gives InvalidInput ("pose").
  virtual VelocityCommand update(const Pose& pose, double dt) = 0;
  /// The robot is at the goal (FollowerOptions::goal_tolerance) and the last command was
  /// zero.
  virtual bool done() const = 0;
  /// The command update() returned last (zero after reset()).
  virtual VelocityCommand last_command() const = 0;
  virtual FollowMode mode() const = 0;
};

/// The paper's rotate-then-drive follower: for each segment of segment_displacements(),
/// turn in place by d_ang with a trapezoidal omega profile (peak max_angular_speed, ramps at
/// max_angular_acceleration), then drive d_lin with a trapezoidal v profile, stopping at the
/// vertex. While driving, a small heading correction toward the segment keeps the robot on
/// it (zero when the robot is on it, as without noise).
class RotateThenDriveFollower final : public PathFollower {
 public:
  /// Throws InvalidInput for invalid limits (validate_limits) or options.
  RotateThenDriveFollower(const RobotLimits& limits, const FollowerOptions& options = {});
  void reset(const std::vector<Vec2d>& path) override;
  VelocityCommand update(const Pose& pose, double dt) override;
  bool done() const override { return done_; }
  VelocityCommand last_command() const override { return last_; }
  FollowMode mode() const override { return FollowMode::rotate_then_drive; }
  /// The segments being followed (eqs. 58-59, the first turn measured from the heading of
  /// the first update()'s pose) and the one being followed now.
  const std::vector<SegmentDisplacement>& segments() const { return segments_; }
  std::size_t current_segment() const { return segment_; }

 private:
  RobotLimits limits_;
  FollowerOptions options_;
  std::vector<Vec2d> path_;
  std::vector<SegmentDisplacement> segments_;
  std::size_t segment_ = 0;
  bool turning_ = true;
  bool started_ = false;
  bool done_ = false;
  VelocityCommand last_{};
};

/// The smooth follower. The rule that keeps the robot in its tube: segment j of the path
/// has a tube radius b_j, and the robot at q has room
///   g(q) = max_j (b_j - distance(q, segment j)),
/// g(q) >= 0 being inside the tube (the union of the discs of radius b_j about the points of
/// segment j). g changes at most as fast as the robot moves (it is a maximum of 1-Lipschitz
/// functions), so the follower never commands a speed v with
///   v * dt + v^2 / (2 * max_linear_acceleration) > g(q):
/// whatever it does with omega, the robot can always brake to a stop inside the tube, and
/// every point of the driven trajectory, between ticks too, stays in it. The cap can always
/// be obeyed by braking at max_linear_acceleration (braking lowers the left side by at least
/// the distance driven). Near the tube's edge v goes to 0 and the robot turns in place toward
/// the nearest point of the segment that gives the room, which brings it back in.
/// Steering: omega turns the heading toward a carrot on the path, lookahead ahead of the
/// robot's progress (lookahead = clamp(3 b, lookahead_min, lookahead_max), b the tube there,
/// nearer, down to the distance from the path, as the robot goes from a quarter to three
/// quarters of the tube, and beyond that the nearest point), with a braking profile in
/// omega; v also slows when the carrot is off the heading (none beyond 60 degrees, and at
/// most 2 rad/s * room / (2 sin(off-heading angle)), so the sideways drift while the
/// heading settles fits in half the room), near the goal (braking distance) and where the
/// carrot's arc needs more than max_angular_speed. These steering rules only serve
/// progress; the tube rests on the speed cap alone.
class SmoothFollower final : public PathFollower {
 public:
  /// Throws InvalidInput for invalid limits (validate_limits) or options
  /// ("options.cross_track_bound" <= 0, lookaheads not 0 < min <= max).
  SmoothFollower(const RobotLimits& limits, const FollowerOptions& options);
  /// Every segment with the tube options.cross_track_bound.
  void reset(const std::vector<Vec2d>& path) override;
  /// Segment j (path[j], path[j + 1]) with the tube segment_tubes[j] (finite, > 0):
  /// InvalidInput ("segment_tubes") otherwise, or for a size other than path.size() - 1.
  void reset(const std::vector<Vec2d>& path, const std::vector<double>& segment_tubes);
  VelocityCommand update(const Pose& pose, double dt) override;
  bool done() const override { return done_; }
  VelocityCommand last_command() const override { return last_; }
  FollowMode mode() const override { return FollowMode::smooth; }
  /// The robot's distance from the path at the last update().
  double cross_track_error() const { return cross_track_; }
  /// The room g(q) at the last update() (>= 0: inside the tube).
  double tube_room() const { return room_; }

 private:
  RobotLimits limits_;
  FollowerOptions options_;
  std::vector<Vec2d> path_;
  std::vector<double> arc_length_;  // along the path to each vertex
  std::vector<double> tube_;        // per segment
  double progress_ = 0;             // arc length of the robot's projection
  std::size_t progress_segment_ = 0;
  double cross_track_ = 0;
  double room_ = 0;
  bool done_ = false;
  VelocityCommand last_{};
};

/// The follower of a mode. Throws as the constructors do.
std::unique_ptr<PathFollower> make_follower(FollowMode mode, const RobotLimits& limits,
                                            const FollowerOptions& options = {});

}  // namespace homotopath::drive
