// Exact distances between points, segments and the true obstacle shapes (circles and
// rotated rectangles): closed forms, no sampling. The path check, the route search,
// Bug2, auto mode and the map generators measure with these.
#pragma once

#include <algorithm>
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

}  // namespace homotopath
