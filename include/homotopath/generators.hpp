// Seeded map generators. The random stream is the project's own (SplitMix64), so a
// seed gives the same map on every platform and compiler.
#pragma once

#include <cstdint>

#include "homotopath/problem.hpp"

namespace homotopath {

/// SplitMix64: a small, portable, seedable generator.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);

 private:
  std::uint64_t state_;
};

struct RandomCirclesOptions {
  int count = 200;
  std::uint64_t seed = 1;
  double r_min = 0.002;  ///< the paper's protocol, Section VII-D
  double r_max = 0.05;
  /// Start, goal and bounds of the map; circles have centres inside the bounds.
  Vec2d start{0, 0};
  Vec2d goal{1, 1};
  Bounds bounds{{0, 0}, {1, 1}};
  double robot_radius = 0;
  /// A circle is redrawn when it comes closer than this to the start or goal.
  double endpoint_clearance = 0.01;

  /// `count` circles at the density of maps/random-circles-200.json: the radii and the
  /// endpoint clearance scaled by sqrt(200 / count), so that the circles' total area is
  /// the same at every count (the large-map benchmarks and tests).
  static RandomCirclesOptions at_density_of_200(int count, std::uint64_t seed);
};

/// `count` circles with centres uniform in the bounds and radii uniform in
/// [r_min, r_max]; overlaps are allowed, as in the paper. Throws InvalidInput
/// for count < 0, r_min <= 0 or r_max < r_min, and when the circles cannot be
/// placed away from start and goal (after 1000 draws per circle).
Problem random_circles(const RandomCirclesOptions& options);

}  // namespace homotopath
