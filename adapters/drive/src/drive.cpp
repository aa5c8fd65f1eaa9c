// drive(): a follower on a simulator until the goal, then the exact checks of what was
// driven: the disc's clearance along the curved trajectory and the tracking error.
#include "homotopath/drive/drive.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "homotopath/distance.hpp"
#include "homotopath/path_check.hpp"

namespace homotopath::drive {

namespace {

bool finite(Vec2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void check_positive(double value, const char* field) {
  if (!std::isfinite(value) || !(value > 0))
    throw InvalidInput(std::string("options.") + field, "must be a finite number > 0");
}

// A sample count beyond which a drive is refused rather than allocated (timeout / dt).
constexpr double kMaxSamples = 1e8;

// Each segment's tube: smooth_cross_track_bound() of its exact clearance for a disc of the
// world's robot radius (check_path on the segment alone; with a grid, the smaller of that
// and check_path_on_grid), at most follower.max_tube.
std::vector<double> segment_tubes(const Problem& world, const std::vector<Vec2d>& path,
                                  const RobotLimits& limits, const DriveOptions& options) {
  std::vector<double> tubes(path.size() - 1);
  Problem segment_world = world;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const std::vector<Vec2d> segment{path[j], path[j + 1]};
    segment_world.start = path[j];
    segment_world.goal = path[j + 1];
    double clearance = check_path(segment_world, segment, 0).min_clearance;
    if (options.grid)
      clearance = std::min(
          clearance, check_path_on_grid(*options.grid, segment, world.robot_radius).min_clearance);
    const double tube =
        std::min(options.follower.max_tube,
                 smooth_cross_track_bound(clearance, world.robot_radius, limits.robot_radius));
    if (!(tube > 0))
      throw InvalidInput("path", "segment " + std::to_string(j) + "'s clearance " +
                                     std::to_string(clearance) +
                                     " leaves no room for the smooth follower's tube");
    tubes[j] = tube;
  }
  return tubes;
}

// A lower bound on the room g along the chord [a, b] (SmoothFollower): each d_j is convex
// along it, so b_j - d_j is at least b_j - max(d_j(a), d_j(b)) on the whole chord.
double chord_room(const std::vector<Vec2d>& path, const std::vector<double>& tubes, Vec2d a,
                  Vec2d b) {
  double room = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < path.size(); ++j)
    room = std::max(room, tubes[j] - std::max(point_segment_distance(a, path[j], path[j + 1]),
                                              point_segment_distance(b, path[j], path[j + 1])));
  return room;
}

}  // namespace

double cross_track_distance(const std::vector<Vec2d>& path, Vec2d p) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  if (path.size() == 1) return norm(p - path.front());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < path.size(); ++j)
    best = std::min(best, point_segment_distance(p, path[j], path[j + 1]));
  return best;
}

double segment_cross_track_bound(const std::vector<Vec2d>& path, Vec2d a, Vec2d b) {
  if (path.size() < 2)
    return std::max(cross_track_distance(path, a), cross_track_distance(path, b));
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < path.size(); ++j)
    best = std::min(best, std::max(point_segment_distance(a, path[j], path[j + 1]),
                                   point_segment_distance(b, path[j], path[j + 1])));
  return best;
}

TrajectoryCheck check_trajectory(const Problem& world, const std::vector<Vec2d>& points,
                                 const std::vector<double>& chord_deviation, double robot_radius,
                                 const GridModel* grid) {
  if (points.empty()) throw InvalidInput("trajectory", "has no points");
  if (chord_deviation.size() + 1 != points.size() &&
      !(points.size() == 1 && chord_deviation.empty()))
    throw InvalidInput("trajectory", "needs one chord deviation per pair of consecutive points");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i]))
      throw InvalidInput("trajectory[" + std::to_string(i) + "]", "must be finite");
  TrajectoryCheck check;
  for (std::size_t k = 0; k < chord_deviation.size(); ++k) {
    if (!std::isfinite(chord_deviation[k]) || chord_deviation[k] < 0)
      throw InvalidInput("trajectory.chord_deviation[" + std::to_string(k) + "]",
                         "must be a finite number >= 0");
    check.max_chord_deviation = std::max(check.max_chord_deviation, chord_deviation[k]);
  }
  if (!std::isfinite(robot_radius) || robot_radius < 0)
    throw InvalidInput("robot_radius", "must be a finite number >= 0");

  // Every point of the driven path lies within its chord's deviation of the chord: a disc
  // of robot_radius + the largest deviation swept along the chords holds the robot's disc
  // swept along the trajectory.
  const double radius = robot_radius + check.max_chord_deviation;
  Problem swept = world;
  swept.robot_radius = radius;
  swept.start = points.front();
  swept.goal = points.back();
  const PathCheck exact = check_path(swept, points, 0);
  check.min_clearance = exact.min_clearance;
  check.closest_chord = exact.closest_segment;
  check.closest_obstacle = exact.closest_obstacle;
  if (!exact.inside_bounds) check.message = "the trajectory leaves the map's bounds; ";
  if (grid) {
    const GridPathCheck cells = check_path_on_grid(*grid, points, radius);
    if (cells.min_clearance < check.min_clearance) {
      check.min_clearance = cells.min_clearance;
      check.closest_chord = cells.closest_segment;
      check.closest_obstacle = -1;
      check.message += cells.outside_closest ? "nearest: the grid's outside; "
                                             : "nearest: cell (" + std::to_string(cells.closest_x) +
                                                   ", " + std::to_string(cells.closest_y) + "); ";
    }
  }
  check.collision_free = check.min_clearance > 0;
  if (!check.collision_free)
    check.message += "the robot's disc comes within " + std::to_string(-check.min_clearance) +
                     " of an obstacle near chord " + std::to_string(check.closest_chord);
  return check;
}

DriveResult drive(const Problem& world, const std::vector<Vec2d>& path, double path_min_clearance,
                  const RobotLimits& limits, FollowMode mode, const DriveOptions& options) {
  if (path.size() < 2) throw InvalidInput("path", "needs at least two points");
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!finite(path[i]))
      throw InvalidInput("path[" + std::to_string(i) + "]", "coordinates must be finite");
  validate_limits(limits);
  check_positive(options.dt, "dt");
  check_positive(options.timeout_s, "timeout_s");
  check_positive(options.goal_tolerance, "goal_tolerance");
  if (options.timeout_s / options.dt > kMaxSamples)
    throw InvalidInput("options.timeout_s", "more than 1e8 ticks of dt");
  if (options.start_heading && !std::isfinite(*options.start_heading))
    throw InvalidInput("options.start_heading", "must be finite");

  DriveResult result;
  result.mode = mode;
  result.simulator = options.simulator;
  std::unique_ptr<PathFollower> follower = make_follower(mode, limits, options.follower);
  std::vector<double> tubes;
  if (mode == FollowMode::smooth) {
    if (!std::isfinite(path_min_clearance))
      throw InvalidInput("path_min_clearance", "must be finite in smooth mode");
    if (!(smooth_cross_track_bound(path_min_clearance, world.robot_radius, limits.robot_radius) >
          0))
      throw InvalidInput("path_min_clearance",
                         "the path's clearance " + std::to_string(path_min_clearance) +
                             " leaves no room for the smooth follower's tube (use rotate mode)");
    tubes = segment_tubes(world, path, limits, options);
    result.cross_track_bound = *std::min_element(tubes.begin(), tubes.end());
    result.widest_tube = *std::max_element(tubes.begin(), tubes.end());
    static_cast<SmoothFollower&>(*follower).reset(path, tubes);
  } else {
    follower->reset(path);
  }
  SimulatorOptions simulator_options = options.simulator_options;
  simulator_options.limits = limits;
  std::unique_ptr<DiffDriveSimulator> simulator =
      make_simulator(options.simulator, simulator_options);

  double heading = 0;
  if (options.start_heading) {
    heading = *options.start_heading;
  } else {
    const std::vector<SegmentDisplacement> first = segment_displacements(path, 0);
    if (!first.empty()) heading = first.front().heading;
  }
  simulator->reset({path.front().x, path.front().y, heading});

  const auto ticks = static_cast<std::size_t>(std::ceil(options.timeout_s / options.dt));
  result.trajectory.reserve(ticks + 1);
  std::vector<Vec2d> points;
  std::vector<double> deviations;
  points.reserve(ticks + 1);
  deviations.reserve(ticks);
  result.trajectory.push_back({0, path.front().x, path.front().y, heading, 0, 0, 0, 0});
  points.push_back(path.front());

  VelocityCommand previous{};
  for (std::size_t tick = 0; tick < ticks && !follower->done(); ++tick) {
    const VelocityCommand command = follower->update(simulator->pose(), options.dt);
    result.trajectory.back().command_v = command.v;
    result.trajectory.back().command_omega = command.omega;
    simulator->set_command(command);
    const StepMotion motion = simulator->advance(options.dt);
    const Pose pose = simulator->pose();
    const VelocityCommand moved = simulator->velocity();
    result.trajectory.push_back(
        {simulator->time(), pose.x, pose.y, pose.theta, moved.v, moved.omega, 0, 0});
    const Vec2d here{pose.x, pose.y};
    result.max_cross_track_error =
        std::max(result.max_cross_track_error,
                 segment_cross_track_bound(path, points.back(), here) + motion.chord_deviation);
    if (!tubes.empty())
      result.min_tube_room =
          std::min(result.min_tube_room,
                   chord_room(path, tubes, points.back(), here) - motion.chord_deviation);
    points.push_back(here);
    deviations.push_back(motion.chord_deviation);
    result.driven_length += motion.length;
    result.peak_v = std::max(result.peak_v, std::abs(command.v));
    result.peak_omega = std::max(result.peak_omega, std::abs(command.omega));
    result.peak_linear_acceleration =
        std::max(result.peak_linear_acceleration, std::abs(command.v - previous.v) / options.dt);
    result.peak_angular_acceleration = std::max(
        result.peak_angular_acceleration, std::abs(command.omega - previous.omega) / options.dt);
    previous = command;
  }
  const TrajectorySample& last = result.trajectory.back();
  result.time_to_goal = last.t;
  result.final_distance_to_goal = norm(path.back() - Vec2d{last.x, last.y});
  result.timed_out = !follower->done();
  result.reached = follower->done() && result.final_distance_to_goal <= options.goal_tolerance;
  if (result.timed_out)
    result.detail =
        "the follower did not finish within " + std::to_string(options.timeout_s) + " s";
  else if (!result.reached)
    result.detail =
        "the robot stopped " + std::to_string(result.final_distance_to_goal) + " from the goal";
  result.check = check_trajectory(world, points, deviations, limits.robot_radius, options.grid);
  return result;
}

DriveResult drive(const Problem& world, const PlanResult& plan, const RobotLimits& limits,
                  FollowMode mode, const DriveOptions& options) {
  if (!plan.success()) throw InvalidInput("plan", "is not a success: nothing to drive");
  return drive(world, plan.path, plan.min_clearance, limits, mode, options);
}

}  // namespace homotopath::drive
