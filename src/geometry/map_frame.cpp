#include "geometry/map_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace homotopath::detail {

void FrameBox::include(Vec2d p) {
  if (empty()) {
    lo = hi = p;
    return;
  }
  lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
  hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
}

void FrameBox::include(const FrameBox& other) {
  if (other.empty()) return;
  include(other.lo);
  include(other.hi);
}

namespace {

// An obstacle's width grown by the robot: a circle's diameter, a rectangle's shorter side.
double inflated_width(const Obstacle& obstacle, double robot_radius) {
  return (obstacle.shape == ObstacleShape::circle ? 2 * obstacle.radius
                                                  : std::min(obstacle.size.x, obstacle.size.y)) +
         2 * robot_radius;
}

}  // namespace

MapExtent map_extent(const Problem& problem) {
  MapExtent extent;
  extent.smallest_length = extent.thinnest_obstacle = std::numeric_limits<double>::infinity();
  if (problem.robot_radius > 0) extent.smallest_length = problem.robot_radius;
  if (problem.bounds) {
    extent.box.include(problem.bounds->min);
    extent.box.include(problem.bounds->max);
  }
  for (const Obstacle& obstacle : problem.obstacles) {
    const bool circle = obstacle.shape == ObstacleShape::circle;
    // A rectangle's half-diagonal is at most (w + h) / 2: no root, no overflow.
    const double reach = (circle ? obstacle.radius : 0.5 * (obstacle.size.x + obstacle.size.y)) +
                         problem.robot_radius;
    extent.box.include(Vec2d{obstacle.center.x - reach, obstacle.center.y - reach});
    extent.box.include(Vec2d{obstacle.center.x + reach, obstacle.center.y + reach});
    extent.smallest_length =
        std::min(extent.smallest_length,
                 circle ? obstacle.radius : std::min(obstacle.size.x, obstacle.size.y));
    extent.thinnest_obstacle =
        std::min(extent.thinnest_obstacle, inflated_width(obstacle, problem.robot_radius));
  }
  return extent;
}

FrameBox box_with_endpoints(const MapExtent& extent, const Problem& problem) {
  FrameBox box = extent.box;
  box.include(problem.start);
  box.include(problem.goal);
  return box;
}

namespace {

// Whether the box is near the origin (no coordinate beyond 16 of its sizes) and of a
// comfortable size: the identity frame.
bool comfortable(const FrameBox& box, double size) {
  constexpr double kSmallest = 0x1p-20, kLargest = 0x1p20;
  if (!(size >= kSmallest && size <= kLargest)) return false;
  const double reach = std::max(
      {std::fabs(box.lo.x), std::fabs(box.lo.y), std::fabs(box.hi.x), std::fabs(box.hi.y)});
  return reach <= 16 * size;
}

}  // namespace

MapFrame frame_for(const FrameBox& box) {
  MapFrame frame;
  if (box.empty()) return frame;
  const double size = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  if (!(size > 0) || comfortable(box, size)) return frame;
  int k = 0;
  std::frexp(size, &k);  // size < 2^k
  const double unit = std::ldexp(1.0, k);
  frame.identity = false;
  frame.scale = std::ldexp(1.0, -k);
  // Multiples of 2^k: the shift is exact for the box's coordinates.
  frame.offset = {std::floor(box.lo.x / unit) * unit, std::floor(box.lo.y / unit) * unit};
  return frame;
}

MapFrame frame_for(const Problem& problem) {
  return frame_for(box_with_endpoints(map_extent(problem), problem));
}

Problem to_frame(const Problem& problem, const MapFrame& frame) {
  if (frame.identity) return problem;
  Problem in_frame = problem;
  in_frame.start = frame.to_frame(problem.start);
  in_frame.goal = frame.to_frame(problem.goal);
  in_frame.robot_radius = problem.robot_radius * frame.scale;
  if (problem.bounds)
    in_frame.bounds =
        Bounds{frame.to_frame(problem.bounds->min), frame.to_frame(problem.bounds->max)};
  for (Obstacle& obstacle : in_frame.obstacles) {
    obstacle.center = frame.to_frame(obstacle.center);
    obstacle.radius *= frame.scale;
    obstacle.size = obstacle.size * frame.scale;
  }
  return in_frame;
}

std::vector<Vec2d> to_frame(const std::vector<Vec2d>& path, const MapFrame& frame) {
  if (frame.identity) return path;
  std::vector<Vec2d> out;
  out.reserve(path.size());
  for (const Vec2d& v : path) out.push_back(frame.to_frame(v));
  return out;
}

namespace {

double size_of(const FrameBox& box) {
  return box.empty() ? 0 : std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
}

void require_coordinate(double v, const std::string& field) {
  if (!(std::fabs(v) <= kLargestMagnitude))
    throw InvalidInput(field, "lies beyond the supported range of +-1e300");
}

void require_point(Vec2d v, const std::string& field) {
  require_coordinate(v.x, field + "[0]");
  require_coordinate(v.y, field + "[1]");
}

// A positive length at most kLargestMagnitude and at least kSmallestRelativeLength of
// `size`; 0 passes (where the field allows it, the robot radius).
bool length_ok(double v, double size) {
  return v == 0 || (v <= kLargestMagnitude && v >= kSmallestRelativeLength * size);
}

void require_length(double v, double size, const std::string& field) {
  if (length_ok(v, size)) return;
  require_coordinate(v, field);
  throw InvalidInput(field, "is smaller than 1e-150 of the map's size, the supported resolution");
}

}  // namespace

MapExtent require_supported_range(const Problem& problem) {
  if (problem.bounds) {
    require_point(problem.bounds->min, "bounds.min");
    require_point(problem.bounds->max, "bounds.max");
  }
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const Obstacle& obstacle = problem.obstacles[i];
    if (!(std::fabs(obstacle.center.x) <= kLargestMagnitude &&
          std::fabs(obstacle.center.y) <= kLargestMagnitude))
      require_point(obstacle.center, "obstacles[" + std::to_string(i) + "].center");
  }
  const MapExtent extent = map_extent(problem);
  const double size = size_of(extent.box);
  require_length(problem.robot_radius, size, "robot_radius");
  if (problem.bounds)
    require_length(std::min(problem.bounds->max.x - problem.bounds->min.x,
                            problem.bounds->max.y - problem.bounds->min.y),
                   size, "bounds");
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const Obstacle& obstacle = problem.obstacles[i];
    // The field names are made only for an obstacle that fails: a valid map makes no
    // strings.
    const auto name = [i](const char* part) {
      return "obstacles[" + std::to_string(i) + "]." + part;
    };
    if (obstacle.shape == ObstacleShape::circle) {
      if (!length_ok(obstacle.radius, size)) require_length(obstacle.radius, size, name("radius"));
    } else {
      if (!length_ok(obstacle.size.x, size)) require_length(obstacle.size.x, size, name("size[0]"));
      if (!length_ok(obstacle.size.y, size)) require_length(obstacle.size.y, size, name("size[1]"));
    }
    if (!(inflated_width(obstacle, problem.robot_radius) >= kThinnestRelativeObstacle * size))
      throw InvalidInput(name(obstacle.shape == ObstacleShape::circle ? "radius"
                              : obstacle.size.x <= obstacle.size.y    ? "size[0]"
                                                                      : "size[1]"),
                         "the obstacle, inflated by the robot radius, is thinner than 1e-7 of "
                         "the map's size, the planner's resolution");
  }
  return extent;
}

FrameBox require_supported_query(const Problem& problem, const MapExtent& extent) {
  require_point(problem.start, "start");
  require_point(problem.goal, "goal");
  const FrameBox box = box_with_endpoints(extent, problem);
  const double size = size_of(box);
  const double apart = std::max(std::fabs(problem.goal.x - problem.start.x),
                                std::fabs(problem.goal.y - problem.start.y));
  if (!(apart >= kSmallestRelativeLength * size))
    throw InvalidInput("goal",
                       "lies closer to the start than 1e-150 of the map's size, the "
                       "supported resolution");
  if (!(extent.smallest_length >= kSmallestRelativeLength * size))
    throw InvalidInput("start",
                       "lies so far from the map that its smallest obstacle is below "
                       "1e-150 of the map's size, the supported resolution");
  if (!(extent.thinnest_obstacle >= kThinnestRelativeObstacle * size))
    throw InvalidInput("start",
                       "lies so far from the map that its thinnest obstacle is below 1e-7 of "
                       "the map's size, the planner's resolution");
  return box;
}

}  // namespace homotopath::detail
