// The frame in which the planner, validation and the exact check compute: a value type
// that PreparedWorld keeps. The functions that make and apply frames are internal
// (src/map_frame.hpp), which says what a frame is and why.
#pragma once

#include "homotopath/point.hpp"

namespace homotopath {

using Vec2d = Vec2<double>;

namespace detail {

/// The largest magnitude of a coordinate or length that the library accepts, and the
/// smallest positive length relative to the map's size (the box of the bounds, the
/// obstacles, the start and the goal). Within them every square of a difference that
/// decides a verdict is a normal double in the frame: no overflow, no underflow.
constexpr double kLargestMagnitude = 1e300;
constexpr double kSmallestRelativeLength = 1e-150;
/// The thinnest obstacle, inflated by the robot radius (a circle's diameter, a
/// rectangle's shorter side, plus twice the radius), relative to the map's size: the
/// route search resolves touching within 1e-9 of it and must see every wall.
constexpr double kThinnestRelativeObstacle = 1e-7;

/// An axis-aligned box, empty until a point is included.
struct FrameBox {
  Vec2d lo{1, 1}, hi{-1, -1};
  bool empty() const { return lo.x > hi.x; }
  void include(Vec2d p);
  void include(const FrameBox& b);
};

/// What the frame and the supported range need of a map (not its start or goal), found
/// in one pass over it: its box (the bounds and every obstacle's reach), its smallest
/// positive length (robot radius, circle radius, rectangle side) and its thinnest
/// obstacle inflated by the robot radius (+infinity without obstacles).
struct MapExtent {
  FrameBox box;
  double smallest_length = 0;
  double thinnest_obstacle = 0;
};

struct MapFrame {
  Vec2d offset{};
  double scale = 1;  ///< a power of two
  bool identity = true;

  Vec2d to_frame(Vec2d p) const {
    return identity ? p : Vec2d{(p.x - offset.x) * scale, (p.y - offset.y) * scale};
  }
  Vec2d to_world(Vec2d q) const {
    return identity ? q : Vec2d{q.x / scale + offset.x, q.y / scale + offset.y};
  }
  bool operator==(const MapFrame& o) const {
    return identity == o.identity && scale == o.scale && offset.x == o.offset.x &&
           offset.y == o.offset.y;
  }
};

}  // namespace detail
}  // namespace homotopath
