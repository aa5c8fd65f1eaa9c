// The exact path check: closed-form segment distances against a dense-sampling
// oracle, and the verdicts of check_path().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "homotopath/generators.hpp"
#include "homotopath/path_check.hpp"

namespace homotopath {
namespace {

// Minimum of point_distance over many points of the segment: an upper bound of
// the true minimum that converges to it.
double sampled_segment_distance(Vec2d a, Vec2d b, const Obstacle& o) {
  double best = std::numeric_limits<double>::infinity();
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    best = std::min(best, point_distance({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, o));
  }
  return best;
}

// A circle, two rotated rectangles and an axis-aligned square.
const Obstacle kShapes[] = {Obstacle::circle({0.5, 0.5}, 0.2),
                            Obstacle::rectangle({0.5, 0.5}, {0.4, 0.1}, 30),
                            Obstacle::rectangle({0.4, 0.6}, {0.2, 0.3}, -72),
                            Obstacle::rectangle({0.5, 0.5}, {0.3, 0.3}, 0)};

TEST(PathCheck, SegmentDistancesMatchDenseSampling) {
  SplitMix64 rng(11);
  for (const Obstacle& o : kShapes) {
    for (int k = 0; k < 300; ++k) {
      const Vec2d a{rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2)};
      const Vec2d b{rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2)};
      const double exact = segment_distance(a, b, o);
      const double sampled = sampled_segment_distance(a, b, o);
      // Sampling can only overestimate, by at most half a sample spacing.
      EXPECT_LE(exact, sampled + 1e-12);
      EXPECT_GE(exact, sampled - 1e-4) << "shape " << to_string(o.shape) << " k " << k;
    }
  }
}

TEST(PathCheck, RectangleCornerClipIsSeen) {
  // A segment that cuts only the corner of a rotated rectangle; the vertices are free.
  const Obstacle r = Obstacle::rectangle({0, 0}, {2, 2}, 45);  // corners at distance sqrt(2)
  EXPECT_GT(point_distance({-0.5, 1.35}, r), 0);
  EXPECT_GT(point_distance({0.5, 1.35}, r), 0);
  EXPECT_LT(segment_distance({-0.5, 1.35}, {0.5, 1.35}, r), 0);
  EXPECT_NEAR(segment_distance({-0.5, 1.35}, {0.5, 1.35}, r),
              -(std::sqrt(2.0) - 1.35) / std::sqrt(2.0), 1e-12);
}

TEST(PathCheck, TouchingIsCollisionFreeAndCrossingIsNot) {
  Problem p;
  p.start = {0, 0};
  p.goal = {2, 0};
  p.obstacles = {Obstacle::circle({1, 1}, 1)};
  const PathCheck touch = check_path(p, {{0, 0}, {2, 0}});
  EXPECT_TRUE(touch.ok) << touch.message;
  EXPECT_NEAR(touch.min_clearance, 0, 1e-15);
  p.robot_radius = 0.01;
  const PathCheck cut = check_path(p, {{0, 0}, {2, 0}});
  EXPECT_FALSE(cut.ok);
  EXPECT_FALSE(cut.collision_free);
  EXPECT_NEAR(cut.min_clearance, -0.01, 1e-15);
  EXPECT_EQ(cut.closest_obstacle, 0);
  EXPECT_NE(cut.message.find("obstacle 0"), std::string::npos) << cut.message;
}

TEST(PathCheck, EndpointsAndBounds) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  EXPECT_TRUE(check_path(p, {{0, 0}, {1, 1}}).ok);
  EXPECT_FALSE(check_path(p, {{0, 0}, {0.5, 0.5}}).ends_at_goal);
  EXPECT_FALSE(check_path(p, {{0.1, 0}, {1, 1}}).starts_at_start);
  const PathCheck out = check_path(p, {{0, 0}, {1.2, 0.5}, {1, 1}});
  EXPECT_FALSE(out.inside_bounds);
  EXPECT_FALSE(out.ok);
  EXPECT_FALSE(check_path(p, {}).ok);
  EXPECT_FALSE(check_path(p, {{0, 0}, {std::nan(""), 0.5}, {1, 1}}).ok);
}

TEST(PathCheck, GroupedPruningGivesTheSameMinimumAsBruteForce) {
  RandomCirclesOptions o;
  o.count = 200;
  o.seed = 5;
  const Problem p = random_circles(o);
  // A zig-zag polyline of 100 segments.
  std::vector<Vec2d> path;
  for (int i = 0; i <= 100; ++i) path.push_back({i / 100.0, (i % 2) * 0.05 + i / 110.0});
  double brute = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    for (const Obstacle& c : p.obstacles)
      brute = std::min(brute, segment_distance(path[i], path[i + 1], c));
  EXPECT_DOUBLE_EQ(check_path(p, path).min_clearance, brute);
}

// segment_within() skips the distance where it can; its verdicts are the distance's,
// on segments that miss, graze (within the corner arcs) and cross the rectangles.
TEST(PathCheck, SegmentWithinAgreesWithTheDistance) {
  SplitMix64 rng(21);
  int near = 0, far = 0;
  for (const Obstacle& o : kShapes) {
    const PreparedObstacle po(o);
    for (int k = 0; k < 2000; ++k) {
      const Vec2d a{rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2)};
      const Vec2d b{a.x + rng.uniform(-0.3, 0.3), a.y + rng.uniform(-0.3, 0.3)};
      const double d = segment_distance(a, b, po);
      for (const double within : {-0.05, 0.0, 0.02, 0.1, 0.3}) {
        EXPECT_EQ(segment_within(a, b, po, within), d < within)
            << "shape " << to_string(o.shape) << " k " << k << " distance " << d << " within "
            << within;
        (d < within ? near : far) += 1;
      }
    }
  }
  EXPECT_GT(near, 5000);
  EXPECT_GT(far, 5000);
}

// path_is_clear() must give check_path()'s verdict (the endpoints aside) on paths that
// pass close to obstacles and cut some: random zig-zags through 200 circles and 30
// rotated rectangles, with and without a robot radius.
TEST(PathCheck, PathIsClearAgreesWithCheckPath) {
  RandomCirclesOptions o;
  o.count = 200;
  o.seed = 9;
  Problem p = random_circles(o);
  SplitMix64 rng(3);
  for (int k = 0; k < 30; ++k)
    p.obstacles.push_back(Obstacle::rectangle({rng.uniform(0, 1), rng.uniform(0, 1)},
                                              {rng.uniform(0.002, 0.05), rng.uniform(0.002, 0.05)},
                                              rng.uniform(-90, 90)));
  int clear = 0, blocked = 0;
  for (const double radius : {0.0, 0.003}) {
    p.robot_radius = radius;
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<Vec2d> path;
      Vec2d at{rng.uniform(0, 1), rng.uniform(0, 1)};
      const int points = 2 + trial % 40;
      for (int i = 0; i < points; ++i) {
        path.push_back(at);
        at = {std::clamp(at.x + rng.uniform(-0.01, 0.01), 0.0, 1.0),
              std::clamp(at.y + rng.uniform(-0.01, 0.01), 0.0, 1.0)};
      }
      p.start = path.front();
      p.goal = path.back();
      const bool expected = check_path(p, path).ok;
      EXPECT_EQ(path_is_clear(p, path), expected) << "radius " << radius << " trial " << trial;
      (expected ? clear : blocked) += 1;
    }
  }
  // Both verdicts occur often enough for the comparison to mean something.
  EXPECT_GT(clear, 100);
  EXPECT_GT(blocked, 100);
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles.clear();
  EXPECT_TRUE(path_is_clear(p, {{0.5, 0.5}, {1, 1}}));
  EXPECT_FALSE(path_is_clear(p, {{0.5, 0.5}, {1.01, 1}}));
  EXPECT_FALSE(path_is_clear(p, {{0.5, 0.5}, {std::nan(""), 1}}));
  EXPECT_FALSE(path_is_clear(p, {}));
}

TEST(PathCheck, Length) {
  EXPECT_DOUBLE_EQ(path_length({{0, 0}, {3, 4}, {3, 5}}), 6);
  EXPECT_DOUBLE_EQ(path_length({{1, 1}}), 0);
}

}  // namespace
}  // namespace homotopath
