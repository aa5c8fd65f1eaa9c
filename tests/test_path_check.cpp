// The exact path check: closed-form segment distances and the verdicts of check_path()
// and path_is_clear() against the independent verifier (tests/independent/), and
// rotated rectangles against hand-computed distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "homotopath/generators.hpp"
#include "homotopath/path_check.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

// A circle and rotated rectangles at angles that are not symmetric, and an axis-aligned
// square.
const Obstacle kShapes[] = {Obstacle::circle({0.5, 0.5}, 0.2),
                            Obstacle::rectangle({0.5, 0.5}, {0.4, 0.1}, 30),
                            Obstacle::rectangle({0.4, 0.6}, {0.2, 0.3}, -72),
                            Obstacle::rectangle({0.5, 0.45}, {0.5, 0.2}, 100),
                            Obstacle::rectangle({0.5, 0.5}, {0.3, 0.3}, 0)};

// The closed forms (both overloads) against the independent verifier's signed
// distances, on segments that miss, graze and cross the shapes, and single points.
TEST(PathCheck, SegmentDistancesMatchTheIndependentVerifier) {
  SplitMix64 rng(11);
  int apart = 0, inside = 0;
  for (const Obstacle& o : kShapes) {
    const PreparedObstacle po(o);
    for (int k = 0; k < 1000; ++k) {
      const Vec2d a{rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2)};
      const Vec2d b{rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2)};
      const double expected =
          static_cast<double>(independent::segment_margin(a, b, o, 0).signed_distance);
      EXPECT_NEAR(segment_distance(a, b, o), expected, 1e-12)
          << "shape " << to_string(o.shape) << " k " << k;
      EXPECT_NEAR(segment_distance(a, b, po), expected, 1e-12)
          << "shape " << to_string(o.shape) << " k " << k;
      const double at_a =
          static_cast<double>(independent::segment_margin(a, a, o, 0).signed_distance);
      EXPECT_NEAR(point_distance(a, o), at_a, 1e-12) << "shape " << to_string(o.shape);
      EXPECT_NEAR(point_distance(a, po), at_a, 1e-12) << "shape " << to_string(o.shape);
      (expected > 0 ? apart : inside) += 1;
    }
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(inside, 1000);
}

// Rotation is counter-clockwise: hand-computed distances at 30 and 100 degrees, where
// the rectangle turned the other way would give other values (it would contain the
// segment).
TEST(PathCheck, RectangleRotationMatchesHandComputedCases) {
  // 4 x 1 at (3, 2), 30 degrees; the segment from 1.2 to 1.8 along -30 degrees from
  // the centre: 1.2 sin 60 - 0.5 from the long side.
  const Vec2d a{4.039230484541326, 1.4}, b{4.55884572681199, 1.1};
  EXPECT_NEAR(segment_distance(a, b, Obstacle::rectangle({3, 2}, {4, 1}, 30)), 0.5392304845413263,
              1e-14);
  EXPECT_NEAR(segment_distance(a, b, Obstacle::rectangle({3, 2}, {4, 1}, -30)), -0.5, 1e-14);
  EXPECT_NEAR(point_distance(b, Obstacle::rectangle({3, 2}, {4, 1}, 30)),
              1.8 * 0.8660254037844386 - 0.5, 1e-14);
  // 2 x 0.4 at the origin, 100 degrees; 0.7 to 0.9 along -100 degrees: 0.7 sin 20 - 0.2.
  const Vec2d c{-0.1215537243668512, -0.6893654271085455};
  const Vec2d d{-0.15628335990023728, -0.8863269777109872};
  EXPECT_NEAR(segment_distance(c, d, Obstacle::rectangle({0, 0}, {2, 0.4}, 100)),
              0.03941410032796808, 1e-14);
  EXPECT_NEAR(segment_distance(c, d, Obstacle::rectangle({0, 0}, {2, 0.4}, -100)), -0.2, 1e-14);
  EXPECT_NEAR(point_distance(d, Obstacle::rectangle({0, 0}, {2, 0.4}, 100)),
              0.9 * 0.3420201433256687 - 0.2, 1e-14);
  // Prepared, the same.
  EXPECT_NEAR(segment_distance(c, d, PreparedObstacle(Obstacle::rectangle({0, 0}, {2, 0.4}, 100))),
              0.03941410032796808, 1e-14);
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

// check_path()'s grouped pruning gives the minimum of every segment against every
// obstacle, here 200 circles and 40 rotated rectangles, as the independent verifier
// finds it without culling.
TEST(PathCheck, GroupedPruningGivesTheIndependentMinimum) {
  RandomCirclesOptions o;
  o.count = 200;
  o.seed = 5;
  Problem p = random_circles(o);
  SplitMix64 rng(17);
  for (int k = 0; k < 40; ++k)
    p.obstacles.push_back(Obstacle::rectangle({rng.uniform(0, 1), rng.uniform(0, 1)},
                                              {rng.uniform(0.005, 0.08), rng.uniform(0.005, 0.08)},
                                              rng.uniform(-180, 180)));
  // A zig-zag polyline of 100 segments.
  std::vector<Vec2d> path;
  for (int i = 0; i <= 100; ++i) path.push_back({i / 100.0, (i % 2) * 0.05 + i / 110.0});
  p.start = path.front();
  p.goal = path.back();
  for (const double radius : {0.0, 0.004}) {
    p.robot_radius = radius;
    EXPECT_NEAR(check_path(p, path).min_clearance,
                static_cast<double>(independent::independent_min_margin(p, path)), 1e-12);
    // And along a path that keeps off every obstacle: the same minimum, positive.
    std::vector<Vec2d> corner{{-0.2, -0.2}, {-0.2, 1.3}, {1.3, 1.3}};
    Problem q = p;
    q.start = corner.front();
    q.goal = corner.back();
    const double m = static_cast<double>(independent::independent_min_margin(q, corner));
    EXPECT_GT(m, 0);
    EXPECT_NEAR(check_path(q, corner).min_clearance, m, 1e-12);
  }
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

// path_is_clear() and check_path() must give the independent verifier's verdict on paths
// that pass close to obstacles and cut some: random zig-zags through 200 circles and 30
// rotated rectangles, with and without a robot radius.
TEST(PathCheck, PathIsClearAndCheckPathAgreeWithTheIndependentVerifier) {
  RandomCirclesOptions o;
  o.count = 200;
  o.seed = 9;
  Problem p = random_circles(o);
  SplitMix64 rng(3);
  for (int k = 0; k < 30; ++k)
    p.obstacles.push_back(Obstacle::rectangle({rng.uniform(0, 1), rng.uniform(0, 1)},
                                              {rng.uniform(0.002, 0.05), rng.uniform(0.002, 0.05)},
                                              rng.uniform(-90, 90)));
  int clear = 0, blocked = 0, undecided = 0;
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
      const independent::PathVerdict v = independent::verify_path(p, path);
      if (v.obstacles == independent::Verdict::too_close_to_call) {
        ++undecided;
        continue;
      }
      const bool expected = v.valid();
      EXPECT_EQ(path_is_clear(p, path), expected) << "radius " << radius << " trial " << trial;
      EXPECT_EQ(check_path(p, path).ok, expected) << "radius " << radius << " trial " << trial;
      (expected ? clear : blocked) += 1;
    }
  }
  // Both verdicts occur often enough for the comparison to mean something, and random
  // paths are almost never within the error bound of touching.
  EXPECT_GT(clear, 100);
  EXPECT_GT(blocked, 100);
  EXPECT_LE(undecided, 2);
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles.clear();
  EXPECT_TRUE(path_is_clear(p, {{0.5, 0.5}, {1, 1}}));
  EXPECT_FALSE(path_is_clear(p, {{0.5, 0.5}, {1.01, 1}}));
  EXPECT_FALSE(path_is_clear(p, {{0.5, 0.5}, {std::nan(""), 1}}));
  EXPECT_FALSE(path_is_clear(p, {}));
}

// At huge coordinates check_path() gives the independent verdict: it computes in a frame
// where the map is about 1 wide, so no square of a world coordinate overflows.
TEST(PathCheck, HugeCoordinatesAgreeWithTheIndependentVerifier) {
  for (const double unit : {1.0, 1e100, 1e153, 1e159, 1e200, 1e299}) {
    SCOPED_TRACE(unit);
    Problem p;
    p.start = {0, 0};
    p.goal = {10 * unit, 10 * unit};
    const std::vector<Vec2d> line{p.start, p.goal};
    for (const Obstacle& o : {Obstacle::circle({5 * unit, 5 * unit}, unit),
                              Obstacle::circle({5 * unit, 7 * unit}, unit),
                              Obstacle::rectangle({5 * unit, 5 * unit}, {unit, unit}, 30),
                              Obstacle::rectangle({5 * unit, 7 * unit}, {unit, unit}, 30)}) {
      p.obstacles = {o};
      const bool expected = independent::verify_path(p, line).valid();
      EXPECT_EQ(check_path(p, line).ok, expected) << to_string(o.shape);
      EXPECT_EQ(path_is_clear(p, line), expected) << to_string(o.shape);
    }
  }
}

TEST(PathCheck, Length) {
  EXPECT_DOUBLE_EQ(path_length({{0, 0}, {3, 4}, {3, 5}}), 6);
  EXPECT_DOUBLE_EQ(path_length({{1, 1}}), 0);
}

}  // namespace
}  // namespace homotopath
