// Exact verification of a polyline against the true obstacle shapes: closed-form
// segment-circle and segment-rectangle distances, no sampling.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "homotopath/problem.hpp"

namespace homotopath {

/// An obstacle with its rectangle's frame (cos and sin of its angle) worked out once,
/// for code that asks for many distances to the same obstacles: the overloads below
/// that take one give the same results as those taking the Obstacle, without the
/// trigonometry on every call.
struct PreparedObstacle {
  PreparedObstacle() = default;
  explicit PreparedObstacle(const Obstacle& obstacle);

  bool circle = true;
  Vec2d center{};
  double radius = 0;                    ///< circles
  double cos_angle = 1, sin_angle = 0;  ///< rectangles: the width's direction
  double half_width = 0, half_height = 0;
  /// Half the sides of the axis-aligned box around `center` that holds the shape
  /// (with a rounding margin for rotated rectangles).
  Vec2d extent{};
};

/// The obstacles of a list, prepared.
std::vector<PreparedObstacle> prepare_obstacles(const std::vector<Obstacle>& obstacles);

/// Distance from the point p to the segment [a, b] (to a when a == b).
inline double point_segment_distance(Vec2d p, Vec2d a, Vec2d b) {
  const Vec2d ab = b - a, ap = p - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(ap, ab) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(Vec2d{ap.x - t * ab.x, ap.y - t * ab.y});
}

/// Distance from segment [a, b] to the obstacle's true shape; 0 when they touch
/// or intersect. For a segment that enters the shape, the result is minus the
/// depth of the deepest point (a convex minimisation along the segment).
double segment_distance(Vec2d a, Vec2d b, const Obstacle& obstacle);

/// Distance from a point to the obstacle's true shape, negative inside (signed).
double point_distance(Vec2d p, const Obstacle& obstacle);

double segment_distance(Vec2d a, Vec2d b, const PreparedObstacle& obstacle);
/// segment_distance(a, b, obstacle) < distance, without working out the distance
/// when the segment is far from a rectangle or meets it.
bool segment_within(Vec2d a, Vec2d b, const PreparedObstacle& obstacle, double distance);
double point_distance(Vec2d p, const PreparedObstacle& obstacle);

struct PathCheck {
  bool ok = false;  ///< all of the conditions below hold
  bool starts_at_start = false;
  bool ends_at_goal = false;
  bool collision_free = false;  ///< min_clearance >= 0
  bool inside_bounds = false;   ///< every vertex inside the bounds (or no bounds)
  /// Smallest distance from the polyline to any true obstacle minus the robot
  /// radius; +infinity without obstacles.
  double min_clearance = 0;
  std::size_t closest_segment = 0;  ///< segment index (vertex index if one point)
  long closest_obstacle = -1;       ///< obstacle index, -1 without obstacles
  std::string message;              ///< what failed, naming segment and obstacle
};

/// Checks a path: endpoints equal to start and goal (within `endpoint_tolerance`,
/// world units, or 1e-9 of the map's size where that is less), clearance >= 0 along
/// every segment, vertices inside the bounds. Exact at every position and size: the
/// check computes in a frame where the map is about 1 wide (src/map_frame.hpp). A
/// vertex beyond +-1e300 fails unchecked.
PathCheck check_path(const Problem& problem, const std::vector<Vec2d>& path,
                     double endpoint_tolerance = 1e-9);

/// check_path()'s verdict without the endpoint tests: every vertex finite, within
/// +-1e300 and inside the bounds, every segment at least robot_radius from every true
/// obstacle. It stops
/// at the first failure and works out no clearance, so it is faster.
bool path_is_clear(const Problem& problem, const std::vector<Vec2d>& path);

/// Sum of segment lengths.
double path_length(const std::vector<Vec2d>& path);

}  // namespace homotopath
