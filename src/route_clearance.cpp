#include "route_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "homotopath/path_check.hpp"

namespace homotopath {

namespace {

double bounds_clearance(const Problem& problem, Vec2d p) {
  if (!problem.bounds) return std::numeric_limits<double>::infinity();
  const Bounds& b = *problem.bounds;
  return std::min({p.x - b.min.x, b.max.x - p.x, p.y - b.min.y, b.max.y - p.y});
}

// The clearance at p among a few obstacles (indices) and the bounds.
double clearance_among(const Problem& problem, const std::vector<std::size_t>& near, Vec2d p) {
  double c = bounds_clearance(problem, p);
  for (const std::size_t k : near)
    c = std::min(c, point_distance(p, problem.obstacles[k]) - problem.robot_radius);
  return c;
}

// The radius of a circle about the obstacle's centre that holds it.
double reach(const Obstacle& o) {
  return o.shape == ObstacleShape::circle ? o.radius : 0.5 * std::hypot(o.size.x, o.size.y);
}

bool segment_is_free(const Problem& problem, Vec2d a, Vec2d b) {
  // Obstacles whose holding circle stays beyond the robot radius from the segment's
  // holding circle need no exact test.
  const Vec2d mid = (a + b) * 0.5;
  const double half = 0.5 * norm(b - a) + problem.robot_radius;
  for (const Obstacle& o : problem.obstacles)
    if (norm(o.center - mid) - reach(o) < half && segment_distance(a, b, o) < problem.robot_radius)
      return false;
  return bounds_clearance(problem, a) >= 0 && bounds_clearance(problem, b) >= 0;
}

}  // namespace

double robot_clearance(const Problem& problem, Vec2d p) {
  double c = bounds_clearance(problem, p);
  for (const Obstacle& o : problem.obstacles)
    c = std::min(c, point_distance(p, o) - problem.robot_radius);
  return c;
}

std::vector<Vec2d> widen_route(const Problem& problem, const std::vector<Vec2d>& route,
                               double target) {
  std::vector<Vec2d> out = route;
  if (route.size() < 3 || !(target > 0)) return out;
  std::vector<std::size_t> near;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    Vec2d v = out[i];
    // A point moves at most `target`: obstacles farther than 3 target cannot become
    // the nearest one below `target`.
    near.clear();
    for (std::size_t k = 0; k < problem.obstacles.size(); ++k) {
      const Obstacle& o = problem.obstacles[k];
      if (norm(o.center - v) - reach(o) - problem.robot_radius < 3 * target) near.push_back(k);
    }
    double c = clearance_among(problem, near, v);
    // Up the clearance's gradient (forward differences), with halving steps.
    const double h = 1e-4 * target;
    for (int iteration = 0; iteration < 4 && c < target; ++iteration) {
      const Vec2d g{clearance_among(problem, near, {v.x + h, v.y}) - c,
                    clearance_among(problem, near, {v.x, v.y + h}) - c};
      const double gn = norm(g);
      if (!(gn > 0)) break;
      bool moved = false;
      for (double s = target - c; s > 1e-3 * target; s /= 2) {
        const Vec2d q = v + g * (s / gn);
        const double cq = clearance_among(problem, near, q);
        if (cq > c) {
          v = q;
          c = cq;
          moved = true;
          break;
        }
      }
      if (!moved) break;
    }
    out[i] = v;
  }
  // Keep the original points around any segment the moves made collide.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
      const bool moved = out[i].x != route[i].x || out[i].y != route[i].y ||
                         out[i + 1].x != route[i + 1].x || out[i + 1].y != route[i + 1].y;
      if (!moved || segment_is_free(problem, out[i], out[i + 1])) continue;
      for (const std::size_t j : {i, i + 1})
        if (out[j].x != route[j].x || out[j].y != route[j].y) {
          out[j] = route[j];
          changed = true;
        }
    }
  }
  return out;
}

}  // namespace homotopath
