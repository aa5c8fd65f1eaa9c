#include "homotopath/generators.hpp"

#include <cmath>
#include <string>

namespace homotopath {

RandomCirclesOptions RandomCirclesOptions::at_density_of_200(int count, std::uint64_t seed) {
  RandomCirclesOptions o;
  o.count = count;
  o.seed = seed;
  const double s = std::sqrt(200.0 / count);
  o.r_min = 0.002 * s;
  o.r_max = 0.05 * s;
  o.endpoint_clearance = 0.01 * s;
  return o;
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

Problem random_circles(const RandomCirclesOptions& o) {
  if (o.count < 0) throw InvalidInput("count", "must be >= 0");
  if (!(o.r_min > 0)) throw InvalidInput("rmin", "must be > 0");
  if (!(o.r_max >= o.r_min)) throw InvalidInput("rmax", "must be >= rmin");
  Problem p;
  p.name = "random-circles-" + std::to_string(o.count) + "-seed-" + std::to_string(o.seed);
  p.start = o.start;
  p.goal = o.goal;
  p.robot_radius = o.robot_radius;
  p.bounds = o.bounds;
  SplitMix64 rng(o.seed);
  const auto far_enough = [&](Vec2d c, double r, Vec2d q) {
    return std::hypot(c.x - q.x, c.y - q.y) >= r + o.robot_radius + o.endpoint_clearance;
  };
  // Redraws are rare on sensible options; a bound keeps impossible ones (circles
  // that cannot avoid start and goal) from looping for ever.
  const long max_draws = 1000L * o.count + 1000;
  for (long draws = 0; static_cast<int>(p.obstacles.size()) < o.count; ++draws) {
    if (draws >= max_draws)
      throw InvalidInput("rmin", "circles this large cannot be placed away from start and goal");
    const Vec2d c{rng.uniform(o.bounds.min.x, o.bounds.max.x),
                  rng.uniform(o.bounds.min.y, o.bounds.max.y)};
    const double r = rng.uniform(o.r_min, o.r_max);
    if (far_enough(c, r, o.start) && far_enough(c, r, o.goal))
      p.obstacles.push_back(Obstacle::circle(c, r));
  }
  return p;
}

}  // namespace homotopath
