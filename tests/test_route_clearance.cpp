// widen_route(): auto mode's route gets room where the free space has it, keeps
// its clearance where it has none, and stays collision-free.
#include <gtest/gtest.h>

#include <algorithm>

#include "homotopath/path_check.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"
#include "planner/auto_mode/route_clearance.hpp"

namespace homotopath {
namespace {

double smallest_clearance(const Problem& p, const std::vector<Vec2d>& line) {
  double c = 1e300;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) c = std::min(c, robot_clearance(p, line[i]));
  return c;
}

TEST(WidenRoute, MovesAHuggingRouteOutToTheTarget) {
  Problem p;
  p.start = {0, 0};
  p.goal = {4, 0};
  p.obstacles = {Obstacle::circle({2, 0}, 1)};
  const ShortestPath sp = shortest_path(p);
  ASSERT_TRUE(sp.exists);
  EXPECT_LT(smallest_clearance(p, sp.polyline), 1e-6);  // the exact path touches the circle
  const std::vector<Vec2d> wide = widen_route(p, sp.polyline, 0.1);
  ASSERT_EQ(wide.size(), sp.polyline.size());
  EXPECT_EQ(wide.front().x, p.start.x);
  EXPECT_EQ(wide.back().x, p.goal.x);
  for (std::size_t i = 1; i + 1 < wide.size(); ++i)
    EXPECT_NEAR(robot_clearance(p, wide[i]), 0.1, 1e-3) << "point " << i;
  EXPECT_TRUE(check_path(p, wide).ok);
}

TEST(WidenRoute, KeepsTheClearanceOfANarrowGap) {
  // Two circles 0.2 apart: the midpoint of the gap cannot get 0.5 of room.
  Problem p;
  p.start = {-3, 0};
  p.goal = {3, 0};
  p.obstacles = {Obstacle::circle({0, 1.1}, 1), Obstacle::circle({0, -1.1}, 1)};
  const std::vector<Vec2d> route{{-3, 0}, {0, 0}, {3, 0}};
  const std::vector<Vec2d> wide = widen_route(p, route, 0.5);
  EXPECT_NEAR(wide[1].x, 0, 1e-9);
  EXPECT_NEAR(wide[1].y, 0, 1e-9);  // the gap's middle is the best there is
  EXPECT_NEAR(robot_clearance(p, wide[1]), 0.1, 1e-9);
}

TEST(WidenRoute, EveryWidenedSuiteRouteIsCollisionFreeAndNeverCloser) {
  for (const char* suite : {"paper-random", "dense-overlap", "rooms", "corridors", "mixed"})
    for (std::size_t i = 0; i < 40; i += 5) {
      const SuiteMap m = suite_map(suite, i);
      SCOPED_TRACE(m.name);
      const ShortestPath sp = shortest_path(m.problem);
      if (!sp.exists) continue;
      const double target = 0.01 * std::max(m.problem.bounds->max.x - m.problem.bounds->min.x,
                                            m.problem.bounds->max.y - m.problem.bounds->min.y);
      const std::vector<Vec2d> wide = widen_route(m.problem, sp.polyline, target);
      const PathCheck c = check_path(m.problem, wide);
      EXPECT_TRUE(c.ok) << c.message;
      for (std::size_t k = 1; k + 1 < wide.size(); ++k)
        EXPECT_GE(robot_clearance(m.problem, wide[k]),
                  std::min(target, robot_clearance(m.problem, sp.polyline[k])) * 0.999 - 1e-12);
    }
}

}  // namespace
}  // namespace homotopath
