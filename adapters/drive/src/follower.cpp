// The path followers: the paper's rotate-then-drive (eqs. 58-59) and the smooth follower
// whose speed cap keeps it within a tube about the path. update() allocates nothing.
#include "homotopath/drive/follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "homotopath/distance.hpp"

namespace homotopath::drive {

namespace {

void check_path(const std::vector<Vec2d>& path) {
  if (path.size() < 2) throw InvalidInput("path", "needs at least two points");
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].x) || !std::isfinite(path[i].y))
      throw InvalidInput("path[" + std::to_string(i) + "]", "coordinates must be finite");
}

void check_tick(const Pose& pose, double dt) {
  if (!std::isfinite(dt) || !(dt > 0)) throw InvalidInput("dt", "must be a finite number > 0");
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    throw InvalidInput("pose", "must be finite");
}

void check_options(const FollowerOptions& options) {
  const auto positive = [](double value, const char* field) {
    if (!std::isfinite(value) || !(value > 0))
      throw InvalidInput(std::string("options.") + field, "must be a finite number > 0");
  };
  positive(options.goal_tolerance, "goal_tolerance");
  positive(options.heading_tolerance, "heading_tolerance");
  positive(options.cross_track_bound, "cross_track_bound");
  positive(options.lookahead_min, "lookahead_min");
  positive(options.lookahead_max, "lookahead_max");
  positive(options.max_tube, "max_tube");
  if (options.lookahead_max < options.lookahead_min)
    throw InvalidInput("options.lookahead_max", "must be >= lookahead_min");
}

// The largest speed w for the next tick from which braking at `rate` per second, one
// command per tick of dt, covers no more than `distance`, so that a profile that keeps to
// it stops exactly there. Braking from w = (m + f) rate dt (m whole, 0 <= f < 1) covers
// S(w) = dt * sum_j max(0, w - j rate dt) = rate dt^2 ((m + 1) f + m (m + 1) / 2); S grows
// with w, and S(w) = w dt + S(w - rate dt), so after a tick at w the rest can still be
// braked exactly.
double braking_speed(double distance, double rate, double dt) {
  if (!(distance > 0)) return 0;
  const double units = distance / (rate * dt * dt);
  const double m = std::floor(0.5 * (std::sqrt(1 + 8 * units) - 1));
  const double f = std::clamp((units - 0.5 * m * (m + 1)) / (m + 1), 0.0, 1.0);
  return (m + f) * rate * dt;
}

// Rotate-then-drive: a segment is driven when at most this is left of it, m (the braking
// profile lands on the vertex up to rounding).
constexpr double kArrived = 1e-6;
// Rotate-then-drive: within this of the segment's line (m) and heading_tolerance of its
// heading, the robot drives with omega = 0.
constexpr double kOnLine = 1e-6;

double path_scale(const std::vector<Vec2d>& path) {
  double scale = 0;
  for (const Vec2d& p : path) scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
  return std::max(scale, 1.0);
}

}  // namespace

const char* to_string(FollowMode mode) {
  return mode == FollowMode::smooth ? "smooth" : "rotate";
}

std::vector<SegmentDisplacement> segment_displacements(const std::vector<Vec2d>& path,
                                                       double initial_heading) {
  check_path(path);
  if (!std::isfinite(initial_heading)) throw InvalidInput("initial_heading", "must be finite");
  const double tiny = 1e-12 * path_scale(path);
  std::vector<SegmentDisplacement> segments;
  segments.reserve(path.size() - 1);
  double previous = initial_heading;
  std::size_t from = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2d d = path[i] - path[from];
    const double length = norm(d);  // eq. 58
    if (!(length > tiny)) continue;
    SegmentDisplacement segment;
    segment.d_lin = length;
    segment.heading = std::atan2(d.y, d.x);                  // phi_i of eq. 59
    segment.d_ang = wrap_angle(segment.heading - previous);  // eq. 59
    segment.to_vertex = i;
    segments.push_back(segment);
    previous = segment.heading;
    from = i;
  }
  return segments;
}

double smooth_cross_track_bound(double path_min_clearance, double planned_robot_radius,
                                double robot_radius, double margin_fraction, double margin_min) {
  const double clearance = path_min_clearance + planned_robot_radius - robot_radius;
  return clearance - std::max(margin_fraction * clearance, margin_min);
}

// ---- rotate-then-drive ----------------------------------------------------------------

RotateThenDriveFollower::RotateThenDriveFollower(const RobotLimits& limits,
                                                 const FollowerOptions& options)
    : limits_(limits), options_(options) {
  validate_limits(limits_);
  check_options(options_);
}

void RotateThenDriveFollower::reset(const std::vector<Vec2d>& path) {
  // The first turn is measured from heading 0 here and from the robot's heading at the
  // first update(), which changes only that segment's d_ang.
  segments_ = segment_displacements(path, 0);
  path_ = path;
  segment_ = 0;
  turning_ = true;
  started_ = false;
  done_ = segments_.empty();
  last_ = {};
}

VelocityCommand RotateThenDriveFollower::update(const Pose& pose, double dt) {
  check_tick(pose, dt);
  if (!started_) {
    started_ = true;
    if (!segments_.empty())
      segments_.front().d_ang = wrap_angle(segments_.front().heading - pose.theta);
  }
  const Vec2d position{pose.x, pose.y};
  while (!done_) {
    const SegmentDisplacement& segment = segments_[segment_];
    const Vec2d end = path_[segment.to_vertex];
    const Vec2d direction{std::cos(segment.heading), std::sin(segment.heading)};
    const double heading_error = wrap_angle(segment.heading - pose.theta);
    if (turning_) {
      // Turn in place toward phi_i: a trapezoidal omega profile, its descent the braking
      // speed for the angle left.
      const bool aligned = std::abs(heading_error) <= options_.heading_tolerance;
      VelocityCommand desired;
      if (!aligned)
        desired.omega = std::copysign(
            braking_speed(std::abs(heading_error), limits_.max_angular_acceleration, dt),
            heading_error);
      const VelocityCommand command = limit_command(desired, last_, limits_, dt);
      if (aligned && command.omega == 0 && command.v == 0) {
        turning_ = false;
        continue;  // start driving in this tick
      }
      return last_ = command;
    }
    // Drive straight to the vertex: a trapezoidal v profile; a small correction of heading
    // and lateral offset keeps the robot on the segment (both are 0 without noise).
    const double remaining = dot(end - position, direction);
    const bool arrived = remaining <= kArrived;
    VelocityCommand desired;
    if (!arrived) {
      const double lateral = cross(direction, position - end);
      desired.v = braking_speed(remaining, limits_.max_linear_acceleration, dt);
      if (std::abs(heading_error) > options_.heading_tolerance || std::abs(lateral) > kOnLine)
        desired.omega =
            std::clamp(1.5 * heading_error - 1.0 * lateral, -0.5 * limits_.max_angular_speed,
                       0.5 * limits_.max_angular_speed);
    }
    const VelocityCommand command = limit_command(desired, last_, limits_, dt);
    if (arrived && command.v == 0 && command.omega == 0) {
      if (segment_ + 1 < segments_.size()) {
        ++segment_;
        turning_ = true;
        continue;
      }
      done_ = true;
    }
    return last_ = command;
  }
  return last_ = limit_command({}, last_, limits_, dt);
}

// ---- smooth ---------------------------------------------------------------------------

SmoothFollower::SmoothFollower(const RobotLimits& limits, const FollowerOptions& options)
    : limits_(limits), options_(options) {
  validate_limits(limits_);
  check_options(options_);
}

void SmoothFollower::reset(const std::vector<Vec2d>& path) {
  check_path(path);
  reset(path, std::vector<double>(path.size() - 1, options_.cross_track_bound));
}

void SmoothFollower::reset(const std::vector<Vec2d>& path,
                           const std::vector<double>& segment_tubes) {
  check_path(path);
  if (segment_tubes.size() + 1 != path.size())
    throw InvalidInput("segment_tubes", "needs one radius per segment of the path");
  for (std::size_t j = 0; j < segment_tubes.size(); ++j)
    if (!std::isfinite(segment_tubes[j]) || !(segment_tubes[j] > 0))
      throw InvalidInput("segment_tubes[" + std::to_string(j) + "]", "must be a finite number > 0");
  path_ = path;
  tube_ = segment_tubes;
  arc_length_.assign(path.size(), 0);
  for (std::size_t i = 1; i < path.size(); ++i)
    arc_length_[i] = arc_length_[i - 1] + norm(path[i] - path[i - 1]);
  progress_ = 0;
  progress_segment_ = 0;
  cross_track_ = 0;
  room_ = 0;
  done_ = false;
  last_ = {};
}

namespace {

// The point at arc length s along the path (clamped to its ends); `hint` is a segment at
// or before it.
Vec2d point_at(const std::vector<Vec2d>& path, const std::vector<double>& arc, double s,
               std::size_t hint) {
  if (s >= arc.back()) return path.back();
  std::size_t j = std::min(hint, path.size() - 2);
  while (j + 2 < path.size() && arc[j + 1] < s) ++j;
  const double length = arc[j + 1] - arc[j];
  const double t = length > 0 ? std::clamp((s - arc[j]) / length, 0.0, 1.0) : 0;
  return path[j] + (path[j + 1] - path[j]) * t;
}

// Parameter of the point of [a, b] nearest to p.
double nearest_parameter(Vec2d p, Vec2d a, Vec2d b) {
  const Vec2d ab = b - a;
  const double l2 = dot(ab, ab);
  return l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0;
}

}  // namespace

VelocityCommand SmoothFollower::update(const Pose& pose, double dt) {
  check_tick(pose, dt);
  if (done_) return last_ = limit_command({}, last_, limits_, dt);
  const Vec2d q{pose.x, pose.y};
  const std::size_t segments = path_.size() - 1;

  // The distance from the whole path, and the room g(q) = max_j (b_j - d_j(q)) with the
  // segment that gives it and its nearest point.
  double e = std::numeric_limits<double>::infinity();
  double room = -std::numeric_limits<double>::infinity();
  double b = tube_.front(), e_room = 0;
  Vec2d nearest = path_.front();
  for (std::size_t j = 0; j < segments; ++j) {
    const double t = nearest_parameter(q, path_[j], path_[j + 1]);
    const Vec2d p = path_[j] + (path_[j + 1] - path_[j]) * t;
    const double d = norm(q - p);
    e = std::min(e, d);
    if (tube_[j] - d > room) {
      room = tube_[j] - d;
      b = tube_[j];
      e_room = d;
      nearest = p;
    }
  }
  cross_track_ = e;
  room_ = room;

  // Progress: the nearest point among the segments just ahead of the progress so far
  // (never backwards, so a path that passes near itself is followed in order).
  const double lookahead_full = std::clamp(2 * b, options_.lookahead_min, options_.lookahead_max);
  const double window = progress_ + lookahead_full + 2 * b + limits_.max_linear_speed * dt;
  double best = std::numeric_limits<double>::infinity();
  double best_s = progress_;
  std::size_t best_j = progress_segment_;
  for (std::size_t j = progress_segment_; j < segments && arc_length_[j] <= window; ++j) {
    const double t = nearest_parameter(q, path_[j], path_[j + 1]);
    const double d = norm(q - (path_[j] + (path_[j + 1] - path_[j]) * t));
    if (d < best) {
      best = d;
      best_s = arc_length_[j] + t * (arc_length_[j + 1] - arc_length_[j]);
      best_j = j;
    }
  }
  if (best_s > progress_) {
    progress_ = best_s;
    progress_segment_ = best_j;
  }

  const double total = arc_length_.back();
  const double to_goal = norm(path_.back() - q);
  if (to_goal <= options_.goal_tolerance && progress_ >= total - options_.goal_tolerance - b) {
    const VelocityCommand command = limit_command({}, last_, limits_, dt);
    done_ = command.v == 0 && command.omega == 0;
    return last_ = command;
  }

  // The carrot: lookahead ahead of the progress along the path, nearer (down to the
  // distance from the path) as the robot goes from a quarter to three quarters of the tube,
  // and beyond that the nearest point of the segment that gives the room, toward which the
  // room grows.
  const double shrink = std::clamp(1.5 - 2 * e_room / b, 0.0, 1.0);
  Vec2d carrot =
      e_room >= 0.75 * b
          ? nearest
          : point_at(path_, arc_length_, progress_ + std::max(lookahead_full * shrink, e_room),
                     progress_segment_);
  if (norm(carrot - q) < 1e-12) carrot = path_.back();
  const Vec2d to_carrot = carrot - q;
  const double carrot_distance = norm(to_carrot);
  const double alpha = wrap_angle(std::atan2(to_carrot.y, to_carrot.x) - pose.theta);
  const double sin_alpha = std::abs(std::sin(alpha));

  constexpr double kTurnGain = 2.0;  // rad/s per rad of heading error
  const double a = limits_.max_linear_acceleration;
  double v = limits_.max_linear_speed;
  // Stop at the goal: the braking speed for what is left.
  v = std::min(v, braking_speed(std::max(total - progress_, to_goal), a, dt));
  // Face the carrot before driving: full speed within 0, none beyond 60 degrees.
  constexpr double kStopCos = 0.5;
  v *= std::clamp((std::cos(alpha) - kStopCos) / (1 - kStopCos), 0.0, 1.0);
  // The carrot's arc (curvature 2 sin(alpha) / distance) within max_angular_speed.
  if (sin_alpha > 0) v = std::min(v, limits_.max_angular_speed * carrot_distance / (2 * sin_alpha));
  // While the heading settles (time constant 1 / kTurnGain), the robot drifts sideways by
  // about v sin(alpha) / kTurnGain: keep that within half the room.
  if (sin_alpha > 0) v = std::min(v, kTurnGain * 0.5 * std::max(0.0, room) / sin_alpha);
  // The tube: v dt + v^2 / (2 a) <= g(q), so that braking always stops inside it.
  v = std::min(v, a * (std::sqrt(dt * dt + 2 * std::max(0.0, room) / a) - dt));
  v = std::max(v, 0.0);

  // Turn toward the carrot: pure pursuit's rate at speed v, at least a proportional turn
  // when slow, within the braking profile of the angle left.
  double omega = std::max(2 * v * sin_alpha / carrot_distance, kTurnGain * std::abs(alpha));
  omega = std::min(omega, braking_speed(std::abs(alpha), limits_.max_angular_acceleration, dt));
  VelocityCommand desired{v, std::copysign(omega, alpha)};
  return last_ = limit_command(desired, last_, limits_, dt);
}

std::unique_ptr<PathFollower> make_follower(FollowMode mode, const RobotLimits& limits,
                                            const FollowerOptions& options) {
  if (mode == FollowMode::smooth) return std::make_unique<SmoothFollower>(limits, options);
  return std::make_unique<RotateThenDriveFollower>(limits, options);
}

}  // namespace homotopath::drive
