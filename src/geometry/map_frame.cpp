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

void FrameBox::include(const FrameBox& b) {
  if (b.empty()) return;
  include(b.lo);
  include(b.hi);
}

namespace {

// An obstacle's width grown by the robot: a circle's diameter, a rectangle's shorter side.
double inflated_width(const Obstacle& o, double robot_radius) {
  return (o.shape == ObstacleShape::circle ? 2 * o.radius : std::min(o.size.x, o.size.y)) +
         2 * robot_radius;
}

}  // namespace

MapExtent map_extent(const Problem& p) {
  MapExtent e;
  e.smallest_length = e.thinnest_obstacle = std::numeric_limits<double>::infinity();
  if (p.robot_radius > 0) e.smallest_length = p.robot_radius;
  if (p.bounds) {
    e.box.include(p.bounds->min);
    e.box.include(p.bounds->max);
  }
  for (const Obstacle& o : p.obstacles) {
    const bool circle = o.shape == ObstacleShape::circle;
    // A rectangle's half-diagonal is at most (w + h) / 2: no root, no overflow.
    const double reach = (circle ? o.radius : 0.5 * (o.size.x + o.size.y)) + p.robot_radius;
    e.box.include(Vec2d{o.center.x - reach, o.center.y - reach});
    e.box.include(Vec2d{o.center.x + reach, o.center.y + reach});
    e.smallest_length =
        std::min(e.smallest_length, circle ? o.radius : std::min(o.size.x, o.size.y));
    e.thinnest_obstacle = std::min(e.thinnest_obstacle, inflated_width(o, p.robot_radius));
  }
  return e;
}

FrameBox box_with_endpoints(const MapExtent& extent, const Problem& p) {
  FrameBox box = extent.box;
  box.include(p.start);
  box.include(p.goal);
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
  MapFrame f;
  if (box.empty()) return f;
  const double size = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  if (!(size > 0) || comfortable(box, size)) return f;
  int k = 0;
  std::frexp(size, &k);  // size < 2^k
  const double unit = std::ldexp(1.0, k);
  f.identity = false;
  f.scale = std::ldexp(1.0, -k);
  // Multiples of 2^k: the shift is exact for the box's coordinates.
  f.offset = {std::floor(box.lo.x / unit) * unit, std::floor(box.lo.y / unit) * unit};
  return f;
}

MapFrame frame_for(const Problem& p) {
  return frame_for(box_with_endpoints(map_extent(p), p));
}

Problem to_frame(const Problem& p, const MapFrame& f) {
  if (f.identity) return p;
  Problem q = p;
  q.start = f.to_frame(p.start);
  q.goal = f.to_frame(p.goal);
  q.robot_radius = p.robot_radius * f.scale;
  if (p.bounds) q.bounds = Bounds{f.to_frame(p.bounds->min), f.to_frame(p.bounds->max)};
  for (Obstacle& o : q.obstacles) {
    o.center = f.to_frame(o.center);
    o.radius *= f.scale;
    o.size = o.size * f.scale;
  }
  return q;
}

std::vector<Vec2d> to_frame(const std::vector<Vec2d>& path, const MapFrame& f) {
  if (f.identity) return path;
  std::vector<Vec2d> out;
  out.reserve(path.size());
  for (const Vec2d& v : path) out.push_back(f.to_frame(v));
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

MapExtent require_supported_range(const Problem& p) {
  if (p.bounds) {
    require_point(p.bounds->min, "bounds.min");
    require_point(p.bounds->max, "bounds.max");
  }
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    if (!(std::fabs(o.center.x) <= kLargestMagnitude && std::fabs(o.center.y) <= kLargestMagnitude))
      require_point(o.center, "obstacles[" + std::to_string(i) + "].center");
  }
  const MapExtent extent = map_extent(p);
  const double size = size_of(extent.box);
  require_length(p.robot_radius, size, "robot_radius");
  if (p.bounds)
    require_length(std::min(p.bounds->max.x - p.bounds->min.x, p.bounds->max.y - p.bounds->min.y),
                   size, "bounds");
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    // The field names are made only for an obstacle that fails: a valid map makes no
    // strings.
    const auto name = [i](const char* part) {
      return "obstacles[" + std::to_string(i) + "]." + part;
    };
    if (o.shape == ObstacleShape::circle) {
      if (!length_ok(o.radius, size)) require_length(o.radius, size, name("radius"));
    } else {
      if (!length_ok(o.size.x, size)) require_length(o.size.x, size, name("size[0]"));
      if (!length_ok(o.size.y, size)) require_length(o.size.y, size, name("size[1]"));
    }
    if (!(inflated_width(o, p.robot_radius) >= kThinnestRelativeObstacle * size))
      throw InvalidInput(name(o.shape == ObstacleShape::circle ? "radius"
                              : o.size.x <= o.size.y           ? "size[0]"
                                                               : "size[1]"),
                         "the obstacle, inflated by the robot radius, is thinner than 1e-7 of "
                         "the map's size, the planner's resolution");
  }
  return extent;
}

FrameBox require_supported_query(const Problem& p, const MapExtent& extent) {
  require_point(p.start, "start");
  require_point(p.goal, "goal");
  const FrameBox box = box_with_endpoints(extent, p);
  const double size = size_of(box);
  const double apart = std::max(std::fabs(p.goal.x - p.start.x), std::fabs(p.goal.y - p.start.y));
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
