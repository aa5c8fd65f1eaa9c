#include "homotopath/generators.hpp"

#include <cmath>
#include <string>

namespace homotopath {

RandomCirclesOptions RandomCirclesOptions::at_density_of_200(int count, std::uint64_t seed) {
  RandomCirclesOptions options;
  options.count = count;
  options.seed = seed;
  const double s = std::sqrt(200.0 / count);
  options.r_min = 0.002 * s;
  options.r_max = 0.05 * s;
  options.endpoint_clearance = 0.01 * s;
  return options;
}

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix64::uniform(double lo, double hi) {
  // 53 random bits give a double in [0, 1).
  const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

Problem random_circles(const RandomCirclesOptions& options) {
  if (options.count < 0) throw InvalidInput("count", "must be >= 0");
  if (!(options.r_min > 0)) throw InvalidInput("rmin", "must be > 0");
  if (!(options.r_max >= options.r_min)) throw InvalidInput("rmax", "must be >= rmin");
  Problem problem;
  problem.name =
      "random-circles-" + std::to_string(options.count) + "-seed-" + std::to_string(options.seed);
  problem.start = options.start;
  problem.goal = options.goal;
  problem.robot_radius = options.robot_radius;
  problem.bounds = options.bounds;
  SplitMix64 rng(options.seed);
  const auto far_enough = [&](Vec2d c, double r, Vec2d q) {
    return std::hypot(c.x - q.x, c.y - q.y) >=
           r + options.robot_radius + options.endpoint_clearance;
  };
  // Redraws are rare on sensible options; a bound keeps impossible ones (circles
  // that cannot avoid start and goal) from looping for ever.
  const long max_draws = 1000L * options.count + 1000;
  for (long draws = 0; static_cast<int>(problem.obstacles.size()) < options.count; ++draws) {
    if (draws >= max_draws)
      throw InvalidInput("rmin", "circles this large cannot be placed away from start and goal");
    const Vec2d c{rng.uniform(options.bounds.min.x, options.bounds.max.x),
                  rng.uniform(options.bounds.min.y, options.bounds.max.y)};
    const double r = rng.uniform(options.r_min, options.r_max);
    if (far_enough(c, r, options.start) && far_enough(c, r, options.goal))
      problem.obstacles.push_back(Obstacle::circle(c, r));
  }
  return problem;
}

}  // namespace homotopath
