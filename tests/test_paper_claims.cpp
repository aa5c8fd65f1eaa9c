// The paper's qualitative claims: the sign of a repulsion parameter picks the
// side on which the path passes (Fig. 15), and m1 > m2 gives the upper path,
// m2 > m1 the lower one (Fig. 18).
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "homotopath/planner.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

// The side on which a path from A to B passes the point c, from its winding: the
// signed angle the vector from c sweeps along the path. Passing above the diagonal (to
// the left of A -> B) it turns clockwise by pi, below counter-clockwise by pi. +1
// above, -1 below; 0 (and a test failure) when the path does not run from A to B
// round c by half a turn, so that no expectation can pass by default.
int side_of(const std::vector<Vec2d>& path, Vec2d c) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2d u = path[i - 1] - c, v = path[i] - c;
    // A segment through c (or ending on it) turns by +-pi either way: no side.
    if (!(norm(u) > 0) || !(norm(v) > 0) || (cross(u, v) == 0 && dot(u, v) <= 0)) {
      ADD_FAILURE() << "the path runs through the obstacle's centre";
      return 0;
    }
    total += std::atan2(cross(u, v), dot(u, v));
  }
  constexpr double kPi = 3.14159265358979323846;
  if (std::abs(total + kPi) < 1e-9) return +1;
  if (std::abs(total - kPi) < 1e-9) return -1;
  ADD_FAILURE() << "the path winds " << total << " rad round the obstacle, not +-pi";
  return 0;
}

// The side on which the planned path passes the circle at (0.5, 0.5): +1 above the
// diagonal y = x, -1 below, 0 (a test failure) when the plan fails or the side is
// undecidable.
int side_passed(double repulsion, double m1, double m2) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::circle({0.5, 0.5}, 0.1, repulsion)};
  PlannerParameters k = PlannerParameters::paper_mode();
  k.m1 = m1;
  k.m2 = m2;
  const PlanResult r = plan(p, k);
  if (!r.success()) {
    ADD_FAILURE() << "no path: " << to_string(r.reason) << ": " << r.detail;
    return 0;
  }
  EXPECT_TRUE(independent::independently_valid(p, r.path));
  // The whole path, not only its points near the obstacle, stays on one side of the
  // diagonal: it crosses it only at A and B.
  int above = 0, below = 0;
  for (const Vec2d& q : r.path) {
    if (q.y > q.x) ++above;
    if (q.y < q.x) ++below;
  }
  EXPECT_TRUE(above == 0 || below == 0) << "the path crosses the diagonal";
  return side_of(r.path, {0.5, 0.5});
}

// The winding rule itself on paths whose side is known.
TEST(PaperClaims, SideOfAPathIsItsWinding) {
  const Vec2d c{0.5, 0.5};
  EXPECT_EQ(side_of({{0, 0}, {0, 1}, {1, 1}}, c), +1);
  EXPECT_EQ(side_of({{0, 0}, {1, 0}, {1, 1}}, c), -1);
  EXPECT_EQ(side_of({{0, 0}, {0.2, 0.6}, {0.4, 0.8}, {1, 1}}, c), +1);
  EXPECT_EQ(side_of({{0, 0}, {0.6, 0.1}, {0.9, 0.3}, {1, 1}}, c), -1);
  // A path that does not pass c at all (both ends on one side of it) is undecidable.
  EXPECT_NONFATAL_FAILURE(side_of({{0, 0}, {0.1, 0.2}, {0.2, 0.1}}, {0.5, 0.5}), "not +-pi");
  EXPECT_NONFATAL_FAILURE(side_of({{0, 0}, {1, 1}}, {0.5, 0.5}), "centre");
}

TEST(PaperClaims, RepulsionSignFlipsTheSide) {
  for (double magnitude : {1e-4, 1e-3}) {
    EXPECT_EQ(side_passed(+magnitude, 4, 1), +1);
    EXPECT_EQ(side_passed(-magnitude, 4, 1), -1);
    EXPECT_EQ(side_passed(+magnitude, 1, 4), -1);
    EXPECT_EQ(side_passed(-magnitude, 1, 4), +1);
  }
}

// (m1, m2) = (1.1, 1) is left out: with m2 = 1, L2 is the line A-B itself and this
// symmetric map makes f2(A) = 0, a degenerate start for the lower line.
TEST(PaperClaims, SlopeOrderPicksUpperOrLowerPath) {
  for (auto [m1, m2] :
       {std::pair{4.0, 1.0}, std::pair{2.0, 1.0}, std::pair{4.0, 2.0}, std::pair{2.0, 0.5}})
    EXPECT_EQ(side_passed(1e-3, m1, m2), +1) << "m1 " << m1 << " m2 " << m2;
  for (auto [m1, m2] : {std::pair{1.0, 4.0}, std::pair{1.0, 2.0}, std::pair{2.0, 4.0},
                        std::pair{0.5, 2.0}, std::pair{1.0, 1.1}})
    EXPECT_EQ(side_passed(1e-3, m1, m2), -1) << "m1 " << m1 << " m2 " << m2;
}

TEST(PaperClaims, WithoutObstaclesThePathIsTheStraightSegment) {
  Problem p;
  p.start = {0.1, 0.2};
  p.goal = {0.9, 0.7};
  const PlanResult r = plan(p, PlannerParameters::paper_mode());
  ASSERT_TRUE(r.success()) << r.detail;
  EXPECT_TRUE(independent::independently_valid(p, r.path));
  for (const Vec2d& q : r.path) {
    // Distance to the line through start and goal.
    const double d = std::abs((q.x - 0.1) * 0.5 - (q.y - 0.2) * 0.8) / std::hypot(0.8, 0.5);
    EXPECT_LT(d, 1e-6);
  }
  EXPECT_NEAR(r.length, std::hypot(0.8, 0.5), 1e-9);
}

}  // namespace
}  // namespace homotopath
