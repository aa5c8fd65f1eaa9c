// The paper's qualitative claims: the sign of a repulsion parameter picks the
// side on which the path passes (Fig. 15), and m1 > m2 gives the upper path,
// m2 > m1 the lower one (Fig. 18).
#include <gtest/gtest.h>

#include <cmath>

#include "homotopath/planner.hpp"

namespace homotopath {
namespace {

// +1 when the path passes the obstacle above the diagonal y = x, -1 below.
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
  EXPECT_TRUE(r.success) << r.detail;
  int above = 0, below = 0;
  for (const Vec2d& q : r.path) {
    if (std::hypot(q.x - 0.5, q.y - 0.5) > 0.2) continue;  // near the obstacle only
    (q.y > q.x ? above : below)++;
  }
  EXPECT_TRUE(above == 0 || below == 0) << "the path crosses the diagonal next to the obstacle";
  return above > 0 ? 1 : -1;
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
  ASSERT_TRUE(r.success) << r.detail;
  for (const Vec2d& q : r.path) {
    // Distance to the line through start and goal.
    const double d = std::abs((q.x - 0.1) * 0.5 - (q.y - 0.2) * 0.8) / std::hypot(0.8, 0.5);
    EXPECT_LT(d, 1e-6);
  }
  EXPECT_NEAR(r.length, std::hypot(0.8, 0.5), 1e-9);
}

}  // namespace
}  // namespace homotopath
