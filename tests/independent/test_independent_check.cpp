// The independent verifier against hand-computed cases: rotated rectangles at angles
// that are not symmetric (a segment that clears the rectangle and would cut it were the
// rotation turned the other way), corner clips, huge and tiny coordinates, touching
// (too close to call), and a dense sampling of a point distance written another way.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "independent_check.hpp"

namespace homotopath::independent {
namespace {

// Cases with several roundings: the hand values carry 16 digits.
constexpr double kHand = 1e-14;

TEST(IndependentCheck, RectangleAt30DegreesCounterClockwise) {
  // Size 4 x 1 at (3, 2), turned 30 degrees. The segment runs from 1.2 to 1.8 along the
  // direction at -30 degrees from the centre: in the rectangle's frame that direction is
  // at -60 degrees, so the nearest point is 1.2 sin 60 - 0.5 from the long side.
  const Obstacle r = Obstacle::rectangle({3, 2}, {4, 1}, 30);
  const Vec2d a{4.039230484541326, 1.4}, b{4.55884572681199, 1.1};
  const SegmentMargin m = segment_margin(a, b, r, 0.5);
  EXPECT_NEAR(static_cast<double>(m.signed_distance), 0.5392304845413263, kHand);
  EXPECT_NEAR(static_cast<double>(m.margin), 0.0392304845413263, kHand);
  EXPECT_EQ(m.verdict, Verdict::clear);
  // Turned the other way the segment lies on the long axis, 0.5 deep.
  const SegmentMargin turned = segment_margin(a, b, Obstacle::rectangle({3, 2}, {4, 1}, -30), 0);
  EXPECT_EQ(turned.verdict, Verdict::collides);
  EXPECT_NEAR(static_cast<double>(turned.signed_distance), -0.5, kHand);
}

TEST(IndependentCheck, RectangleAt100Degrees) {
  // Size 2 x 0.4 at the origin, turned 100 degrees. Points 0.7 to 0.9 along -100 degrees
  // are at 160 degrees in its frame: 0.7 sin 20 - 0.2 beyond the long side.
  const Obstacle r = Obstacle::rectangle({0, 0}, {2, 0.4}, 100);
  const Vec2d a{-0.1215537243668512, -0.6893654271085455};
  const Vec2d b{-0.15628335990023728, -0.8863269777109872};
  const SegmentMargin m = segment_margin(a, b, r, 0);
  EXPECT_NEAR(static_cast<double>(m.signed_distance), 0.03941410032796808, kHand);
  EXPECT_EQ(m.verdict, Verdict::clear);
  EXPECT_EQ(segment_margin(a, b, r, 0.05).verdict, Verdict::collides);
  const SegmentMargin turned = segment_margin(a, b, Obstacle::rectangle({0, 0}, {2, 0.4}, -100), 0);
  EXPECT_EQ(turned.verdict, Verdict::collides);
  EXPECT_NEAR(static_cast<double>(turned.signed_distance), -0.2, kHand);
  // A single point (a == b) 0.9 along -100 degrees: 0.9 sin 20 - 0.2.
  EXPECT_NEAR(static_cast<double>(segment_margin(b, b, r, 0).signed_distance),
              0.9 * 0.3420201433256687 - 0.2, kHand);
}

TEST(IndependentCheck, RectangleAtMinus70Degrees) {
  // Size 3 x 1 at (1, -1), turned -70 degrees.
  const Obstacle r = Obstacle::rectangle({1, -1}, {3, 1}, -70);
  // 0.8 to 1.2 along +70 degrees: at 140 degrees in its frame, 0.8 sin 140 - 0.5 away.
  const Vec2d a{1.2736161146605351, -0.24824590337127328};
  const Vec2d b{1.4104241719908026, 0.12763114494309002};
  const SegmentMargin m = segment_margin(a, b, r, 0);
  EXPECT_NEAR(static_cast<double>(m.signed_distance), 0.014230087749231624, kHand);
  EXPECT_EQ(m.verdict, Verdict::clear);
  EXPECT_EQ(segment_margin(a, b, Obstacle::rectangle({1, -1}, {3, 1}, 70), 0).verdict,
            Verdict::collides);
  // Local (1.6, -2) to (1.6, 2): parallel to the short side, 0.1 beyond it.
  EXPECT_NEAR(static_cast<double>(segment_margin({-0.33215301225074656, -3.187548479908791},
                                                 {3.4266174708928867, -1.819467906606116}, r, 0)
                                      .signed_distance),
              0.1, kHand);
  // Local (1.2, 0.7) to (1.7, 0.2): both ends 0.2 from the rectangle, the middle cuts
  // its corner (1.5, 0.5) 0.05 deep.
  const Vec2d c{2.0682090065409384, -1.8882170446151219},
      d{1.7693727678108186, -2.5290734266709105};
  EXPECT_EQ(segment_margin(c, c, r, 0.1).verdict, Verdict::clear);
  EXPECT_EQ(segment_margin(d, d, r, 0.1).verdict, Verdict::clear);
  const SegmentMargin clip = segment_margin(c, d, r, 0);
  EXPECT_EQ(clip.verdict, Verdict::collides);
  EXPECT_NEAR(static_cast<double>(clip.signed_distance), -0.05, kHand);
}

TEST(IndependentCheck, HugeCoordinatesDoNotOverflow) {
  for (const double unit : {1e153, 1e159, 1e300}) {
    SCOPED_TRACE(unit);
    Problem p;
    p.start = {0, 0};
    p.goal = {10 * unit, 10 * unit};
    // The centre lies on the path: certainly a collision.
    p.obstacles = {Obstacle::circle({5 * unit, 5 * unit}, unit)};
    const PathVerdict through = verify_path(p, {p.start, p.goal});
    EXPECT_FALSE(through.valid());
    EXPECT_EQ(through.obstacles, Verdict::collides) << through.message;
    EXPECT_NEAR(static_cast<double>(through.min_margin / unit), -1, 1e-15);
    // 2 units off the diagonal in y: sqrt(2) - 1 units clear.
    p.obstacles = {Obstacle::circle({5 * unit, 7 * unit}, unit)};
    const PathVerdict beside = verify_path(p, {p.start, p.goal});
    EXPECT_TRUE(beside.valid()) << beside.message;
    EXPECT_NEAR(static_cast<double>(beside.min_margin / unit), std::sqrt(2.0) - 1, 1e-15);
    // A rotated square on the path.
    p.obstacles = {Obstacle::rectangle({5 * unit, 5 * unit}, {0.1 * unit, 0.1 * unit}, 30)};
    EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::collides);
  }
  // The case from the review, verbatim.
  Problem p;
  p.start = {0, 0};
  p.goal = {1e154, 1e154};
  p.obstacles = {Obstacle::circle({5e153, 5e153}, 1e153)};
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::collides);
  p.goal = {1e160, 1e160};
  p.obstacles = {Obstacle::circle({5e159, 5e159}, 1e159)};
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::collides);
}

TEST(IndependentCheck, TinyCoordinatesDoNotUnderflow) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1e-160, 1e-160};
  p.obstacles = {Obstacle::circle({5e-161, 5e-161}, 1e-161)};
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::collides);
  p.obstacles = {Obstacle::circle({5e-161, 7e-161}, 1e-161)};
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::clear);
}

TEST(IndependentCheck, TouchingIsTooCloseToCall) {
  Problem p;
  p.start = {0, 0};
  p.goal = {2, 0};
  p.obstacles = {Obstacle::circle({1, 1}, 1)};
  const PathVerdict touch = verify_path(p, {p.start, p.goal});
  EXPECT_EQ(touch.obstacles, Verdict::too_close_to_call);
  EXPECT_FALSE(touch.valid());
  p.robot_radius = 0.01;
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::collides);
  p.robot_radius = 0;
  p.obstacles = {Obstacle::circle({1, 1}, 0.99)};
  EXPECT_TRUE(verify_path(p, {p.start, p.goal}).valid());
  // A rectangle's side touched by the segment.
  p.obstacles = {Obstacle::rectangle({1, 0.5}, {1, 1}, 0)};
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::too_close_to_call);
  // At 90 degrees (exact cos and sin) a 2 x 1 rectangle at (1, 1) stands upright and
  // touches the segment; a 1 x 2 one lies flat, 0.5 above it.
  p.obstacles = {Obstacle::rectangle({1, 1}, {2, 1}, 90)};
  EXPECT_EQ(verify_path(p, {p.start, p.goal}).obstacles, Verdict::too_close_to_call);
  p.obstacles = {Obstacle::rectangle({1, 1}, {1, 2}, 90)};
  const PathVerdict flat = verify_path(p, {p.start, p.goal});
  EXPECT_EQ(flat.obstacles, Verdict::clear);
  EXPECT_EQ(flat.min_margin, 0.5L);
}

TEST(IndependentCheck, EndpointsBoundsAndFiniteness) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  EXPECT_TRUE(verify_path(p, {{0, 0}, {1, 1}}).valid());
  EXPECT_FALSE(verify_path(p, {}).valid());
  EXPECT_FALSE(verify_path(p, {{0, 0}, {0.5, 0.5}}).ends_at_goal);
  EXPECT_FALSE(verify_path(p, {{1e-12, 0}, {1, 1}}).starts_at_start);
  VerifyOptions loose;
  loose.endpoint_tolerance = 1e-9;
  EXPECT_TRUE(verify_path(p, {{1e-12, 0}, {1, 1}}, loose).valid());
  const PathVerdict out = verify_path(p, {{0, 0}, {1.2, 0.5}, {1, 1}});
  EXPECT_FALSE(out.inside_bounds);
  EXPECT_FALSE(out.valid());
  EXPECT_FALSE(verify_path(p, {{0, 0}, {std::nan(""), 0.5}, {1, 1}}).valid());
  EXPECT_FALSE(
      verify_path(p, {{0, 0}, {std::numeric_limits<double>::infinity(), 0.5}, {1, 1}}).valid());
  // Without obstacles the margin is +infinity.
  EXPECT_TRUE(std::isinf(verify_path(p, {{0, 0}, {1, 1}}).min_margin));
}

// A signed point distance written another way (complex rotation; inside: the largest
// of the side excesses), sampled densely along segments: it bounds the segment's signed
// distance from above and comes within the sample spacing of it.
long double sampled_point_distance(std::complex<long double> q, const Obstacle& o) {
  const std::complex<long double> c(o.center.x, o.center.y);
  if (o.shape == ObstacleShape::circle) return std::abs(q - c) - o.radius;
  const long double pi = 3.141592653589793238462643383279502884L;
  const std::complex<long double> local =
      (q - c) * std::polar(1.0L, -static_cast<long double>(o.angle_deg) * pi / 180);
  const long double ex = std::fabs(local.real()) - o.size.x / 2.0L;
  const long double ey = std::fabs(local.imag()) - o.size.y / 2.0L;
  if (ex <= 0 && ey <= 0) return std::max(ex, ey);
  return std::hypot(std::max(ex, 0.0L), std::max(ey, 0.0L));
}

TEST(IndependentCheck, SegmentDistanceMatchesDenseSamplingOfAPointDistance) {
  const Obstacle shapes[] = {Obstacle::circle({0.5, 0.5}, 0.2),
                             Obstacle::rectangle({0.5, 0.5}, {0.4, 0.1}, 30),
                             Obstacle::rectangle({0.4, 0.6}, {0.2, 0.3}, -72),
                             Obstacle::rectangle({0.5, 0.45}, {0.5, 0.2}, 100)};
  // A small linear congruential generator of its own: nothing from the core.
  unsigned long long state = 12345;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const int n = 4000;
  int apart = 0, inside = 0;
  for (const Obstacle& o : shapes)
    for (int k = 0; k < 150; ++k) {
      const Vec2d a{uniform(-0.2, 1.2), uniform(-0.2, 1.2)};
      const Vec2d b{uniform(-0.2, 1.2), uniform(-0.2, 1.2)};
      const long double exact = segment_margin(a, b, o, 0).signed_distance;
      long double sampled = std::numeric_limits<long double>::infinity();
      for (int i = 0; i <= n; ++i) {
        const long double t = static_cast<long double>(i) / n;
        sampled = std::min(
            sampled, sampled_point_distance({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, o));
      }
      const double spacing = std::hypot(b.x - a.x, b.y - a.y) / n;
      EXPECT_LE(static_cast<double>(exact), static_cast<double>(sampled) + 1e-15);
      EXPECT_GE(static_cast<double>(exact), static_cast<double>(sampled) - spacing)
          << "shape " << (o.shape == ObstacleShape::circle ? "circle" : "rectangle") << " k " << k;
      (exact > 0 ? apart : inside) += 1;
    }
  EXPECT_GT(apart, 100);
  EXPECT_GT(inside, 100);
}

// Culling skips only pairs that are certainly clear: with and without it the verdicts
// are the same, on random walks among circles and rotated rectangles of mixed sizes,
// and the culled run computes far fewer pairs.
TEST(IndependentCheck, CullingKeepsTheVerdict) {
  unsigned long long state = 99;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  Problem p;
  for (int k = 0; k < 60; ++k)
    p.obstacles.push_back(Obstacle::circle({uniform(0, 1), uniform(0, 1)}, uniform(0.002, 0.04)));
  for (int k = 0; k < 30; ++k)
    p.obstacles.push_back(Obstacle::rectangle({uniform(0, 1), uniform(0, 1)},
                                              {uniform(0.002, 0.1), uniform(0.002, 0.02)},
                                              uniform(-180, 180)));
  VerifyOptions all;
  all.cull = false;
  int valid = 0, invalid = 0;
  std::size_t culled_pairs = 0, all_pairs = 0;
  for (const double radius : {0.0, 0.004})
    for (int trial = 0; trial < 200; ++trial) {
      p.robot_radius = radius;
      std::vector<Vec2d> path{{uniform(0, 1), uniform(0, 1)}};
      for (int i = 0; i < 1 + trial % 30; ++i)
        path.push_back(
            {path.back().x + uniform(-0.02, 0.02), path.back().y + uniform(-0.02, 0.02)});
      p.start = path.front();
      p.goal = path.back();
      const PathVerdict culled = verify_path(p, path), full = verify_path(p, path, all);
      EXPECT_EQ(culled.obstacles, full.obstacles) << "trial " << trial;
      EXPECT_EQ(culled.valid(), full.valid()) << "trial " << trial;
      if (full.obstacles != Verdict::clear) {
        EXPECT_EQ(culled.min_margin, full.min_margin) << "trial " << trial;
      }
      (full.valid() ? valid : invalid) += 1;
      culled_pairs += culled.pairs_checked;
      all_pairs += full.pairs_checked;
    }
  EXPECT_GT(valid, 50);
  EXPECT_GT(invalid, 50);
  EXPECT_LT(culled_pairs * 5, all_pairs);
}

}  // namespace
}  // namespace homotopath::independent
