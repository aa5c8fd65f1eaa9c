// GoogleTest assertions on the independent verifier's verdict (independent_check.hpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "independent_check.hpp"

namespace homotopath::independent {

/// Success only when the independent verifier finds the path valid: it begins at the
/// start and ends at the goal exactly, every vertex is finite and inside the bounds, and
/// every segment certainly clears every inflated obstacle (a pair too close to call
/// within the stated error bound fails too).
inline ::testing::AssertionResult independently_valid(const Problem& problem,
                                                      const std::vector<Vec2d>& path) {
  const PathVerdict v = verify_path(problem, path);
  if (v.valid()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "independent verifier: " << v.message << " (obstacles " << to_string(v.obstacles)
         << ", smallest margin " << static_cast<double>(v.min_margin) << " at segment "
         << v.worst_segment << ", obstacle " << v.worst_obstacle << ")";
}

/// The true smallest margin (distance minus robot radius) over the whole path, by the
/// independent verifier with no culling; +infinity without obstacles.
inline long double independent_min_margin(const Problem& problem, const std::vector<Vec2d>& path) {
  VerifyOptions all;
  all.cull = false;
  return verify_path(problem, path, all).min_margin;
}

/// A length scale of the problem for comparing computed distances: its largest
/// coordinate, robot radius or obstacle size (at least 1).
inline double problem_scale(const Problem& p) {
  double s = std::max({1.0, std::fabs(p.start.x), std::fabs(p.start.y), std::fabs(p.goal.x),
                       std::fabs(p.goal.y), p.robot_radius});
  for (const Obstacle& o : p.obstacles)
    s = std::max({s, std::fabs(o.center.x), std::fabs(o.center.y), o.radius, o.size.x, o.size.y});
  return s;
}

}  // namespace homotopath::independent
