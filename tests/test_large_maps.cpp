// Large maps: the route search's shadow pruning and one-round search keep the exact
// answer, and the checks among the obstacles near a path give check_path()'s answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "geometry/path_check_near.hpp"
#include "homotopath/generators.hpp"
#include "homotopath/io/grid_file.hpp"
#include "homotopath/occupancy_grid.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

// Random circles at the density of maps/random-circles-200.json.
Problem circles(int count, std::uint64_t seed) {
  return random_circles(RandomCirclesOptions::at_density_of_200(count, seed));
}

// An empty map of the unit square, from (0, 0) to (1, 1).
Problem unit_square(double robot_radius) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.robot_radius = robot_radius;
  return p;
}

Problem rectangles(int count, std::uint64_t seed, double robot_radius) {
  Problem p = unit_square(robot_radius);
  SplitMix64 rng(seed);
  const double s = std::sqrt(200.0 / count);
  while (static_cast<int>(p.obstacles.size()) < count) {
    const Vec2d c{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Vec2d size{rng.uniform(0.02, 0.1) * s, rng.uniform(0.005, 0.03) * s};
    if (std::hypot(c.x, c.y) < 0.1 || std::hypot(c.x - 1, c.y - 1) < 0.1) continue;
    p.obstacles.push_back(Obstacle::rectangle(c, size, rng.uniform(0, 180)));
  }
  return p;
}

// The pruned search finds the length of the unpruned one with far fewer collision tests
// on maps of the one-round size (pruning applies above 1024 discs to pair with), of
// circles and of rectangles (shadows of stadiums along their axes).
TEST(LargeMaps, ShadowPruningKeepsTheShortestPath) {
  std::vector<Problem> maps{circles(5200, 1), rectangles(5200, 3, 0.0005)};
  std::size_t solved = 0;
  for (const Problem& p : maps) {
    SCOPED_TRACE(std::to_string(p.obstacles.size()) + " obstacles");
    ShortestPathOptions plain;
    plain.shadow_pruning = false;
    const ShortestPath a = shortest_path(p, plain);
    const ShortestPath b = shortest_path(p);
    ASSERT_EQ(a.exists, b.exists);
    if (!a.exists) continue;
    ++solved;
    EXPECT_NEAR(b.length, a.length, 1e-12 * a.length);
    EXPECT_EQ(b.graph_nodes, a.graph_nodes);  // the same graph
    EXPECT_LT(b.segments_checked, a.segments_checked / 2);
    EXPECT_TRUE(check_path(p, b.polyline).ok);
  }
  EXPECT_EQ(solved, maps.size());
}

// Long thin walls at any angle and axis-aligned, crossing and apart: their shadows are
// stadiums along the walls' axes, cut where an end is too near the viewer.
Problem walls(int count, std::uint64_t seed, double robot_radius) {
  Problem p = unit_square(robot_radius);
  SplitMix64 rng(seed);
  while (static_cast<int>(p.obstacles.size()) < count) {
    const Vec2d c{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Vec2d size{rng.uniform(0.03, 0.12), rng.uniform(0.001, 0.004)};
    const double angle =
        rng.uniform(0, 1) < 0.5 ? 90.0 * std::floor(rng.uniform(0, 2)) : rng.uniform(0, 180);
    if (std::hypot(c.x, c.y) < 0.15 || std::hypot(c.x - 1, c.y - 1) < 0.15) continue;
    p.obstacles.push_back(Obstacle::rectangle(c, size, angle));
  }
  return p;
}

// The same on maps of long walls, where a wall's discs are shadows in a few stadiums,
// and on the shipped maze grid (its walls merged into 306 rectangles) for every query.
TEST(LargeMaps, StadiumShadowsKeepTheShortestPath) {
  std::vector<Problem> maps{walls(400, 1, 0.002), walls(700, 2, 0.0005), walls(300, 3, 0)};
  const io::GridFile maze =
      io::read_grid_file(std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/grids/maze.yaml");
  const GridModel model = model_grid(maze.grid);
  for (const auto& [start, goal] :
       std::vector<std::pair<Vec2d, Vec2d>>{{{1.05, 1.05}, {39.05, 39.05}},
                                            {{39.05, 1.05}, {1.05, 39.05}},
                                            {{19.05, 19.05}, {1.05, 1.05}}})
    maps.push_back(grid_problem(model, start, goal, 0.25));
  std::size_t solved = 0;
  for (const Problem& p : maps) {
    SCOPED_TRACE(std::to_string(p.obstacles.size()) + " obstacles from (" +
                 std::to_string(p.start.x) + ", " + std::to_string(p.start.y) + ")");
    // Every obstacle at once, so that the discs to pair with are many enough to prune.
    ShortestPathOptions pruned;
    pruned.incremental = false;
    ShortestPathOptions plain = pruned;
    plain.shadow_pruning = false;
    const ShortestPath a = shortest_path(p, plain);
    const ShortestPath b = shortest_path(p, pruned);
    ASSERT_EQ(a.exists, b.exists);
    if (!a.exists) continue;
    ++solved;
    EXPECT_EQ(b.length, a.length);
    EXPECT_EQ(b.graph_nodes, a.graph_nodes);  // the same graph
    EXPECT_EQ(b.graph_edges, a.graph_edges);
    EXPECT_LT(b.segments_checked, a.segments_checked);
    EXPECT_TRUE(check_path(p, b.polyline).ok);
  }
  EXPECT_EQ(solved, maps.size());
}

// Above 5000 obstacles the search takes every obstacle in one round: a map of 5000
// circles (searched in rounds) and the same map with 1000 more far outside it (one
// round) have the same shortest path.
TEST(LargeMaps, OneRoundSearchEqualsTheRounds) {
  Problem small = circles(5000, 5);
  Problem large = small;
  // 1000 more circles far off the map: they change nothing but the map's size class.
  SplitMix64 rng(9);
  for (int i = 0; i < 1000; ++i)
    large.obstacles.push_back(
        Obstacle::circle({rng.uniform(5, 6), rng.uniform(5, 6)}, rng.uniform(0.001, 0.01)));
  large.bounds.reset();
  small.bounds.reset();
  const ShortestPath a = shortest_path(small), b = shortest_path(large);
  ASSERT_EQ(a.exists, b.exists);
  ASSERT_TRUE(a.exists);
  EXPECT_GT(a.rounds, 1u);
  EXPECT_EQ(b.rounds, 1u);
  EXPECT_NEAR(b.length, a.length, 1e-9 * a.length);
}

TEST(LargeMaps, NearPathChecksGiveTheWholeMapAnswers) {
  Problem p;
  ShortestPath sp;
  for (std::uint64_t seed = 1; seed < 20 && !sp.exists; ++seed) {
    p = circles(5000, seed);
    sp = shortest_path(p);
  }
  ASSERT_TRUE(sp.exists);
  const std::vector<std::vector<Vec2d>> paths{
      sp.polyline,                     // clear, touching circles
      {p.start, p.goal},               // cuts circles
      {p.start, {0.5, 0.02}, p.goal},  // another
      {{0.1, 0.1}, {0.1, 0.1000001}},  // a short piece away from the endpoints
  };
  detail::NearPathChecks near(p);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    SCOPED_TRACE("path " + std::to_string(i));
    const PathCheck whole = check_path(p, paths[i]), found = near.check_path(paths[i]);
    EXPECT_EQ(found.ok, whole.ok);
    EXPECT_EQ(found.min_clearance, whole.min_clearance);
    EXPECT_EQ(found.closest_obstacle, whole.closest_obstacle);
    EXPECT_EQ(found.closest_segment, whole.closest_segment);
    EXPECT_EQ(found.message, whole.message);
    EXPECT_EQ(near.path_is_clear(paths[i]), path_is_clear(p, paths[i]));
  }
}

// The exact check stops when asked (the plan's deadline): the check is then marked
// stopped and not ok; never asked to stop, it gives check_path()'s answer.
TEST(LargeMaps, TheExactCheckStopsWhenAsked) {
  const Problem p = circles(10000, 1);
  const ShortestPath route = shortest_path(p);
  ASSERT_TRUE(route.exists);
  const PathCheck whole = check_path(p, route.polyline);
  int asked = 0;
  const std::function<bool()> never = [&asked] {
    ++asked;
    return false;
  };
  detail::CheckStop keep_going;
  keep_going.asked = &never;
  const PathCheck kept = detail::check_path_near(p, route.polyline, keep_going);
  EXPECT_FALSE(keep_going.stopped);
  EXPECT_GT(asked, 0);
  EXPECT_EQ(kept.ok, whole.ok);
  EXPECT_EQ(kept.min_clearance, whole.min_clearance);
  const std::function<bool()> now = [] { return true; };
  for (const bool near : {true, false}) {
    detail::CheckStop stop;
    stop.asked = &now;
    const PathCheck cut = near ? detail::check_path_near(p, route.polyline, stop)
                               : detail::check_path(p, route.polyline, 1e-9, stop);
    EXPECT_TRUE(stop.stopped) << near;
    EXPECT_FALSE(cut.ok) << near;
  }
}

// A plan on a map of 10000 circles succeeds, passes the exact check (the legs take
// their obstacles from a grid there) and stays near the shortest path.
TEST(LargeMaps, PlanOnTenThousandCircles) {
  const Problem p = circles(10000, 1);
  PlanOptions o;
  o.time_limit_s = 60;
  const PlanResult r = plan(p, {}, o);
  ASSERT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
  EXPECT_TRUE(independent::independently_valid(p, r.path));
  // The route's room is capped on large maps: with the full room this path is 1.51
  // times the shortest.
  EXPECT_LE(r.length, 1.05 * shortest_path(p).length);
}

// On a large map auto mode searches its route with a weighted A*
// (PlannerParameters::large_map_route_weight): the route is within the weight of the
// shortest and needs a fraction of the graph; with weight 1 the plan searches the
// shortest. Both plans succeed, verified; the default's path stays near the optimum.
TEST(LargeMaps, LargeMapRouteWeightBoundsTheRoute) {
  const Problem p = circles(3000, 2);
  ASSERT_GT(p.obstacles.size(), kLargeMapObstacles);
  const ShortestPath shortest = shortest_path(p);
  ASSERT_TRUE(shortest.exists);
  ShortestPathOptions weighted_options;
  weighted_options.heuristic_weight = PlannerParameters{}.large_map_route_weight;
  const ShortestPath weighted = shortest_path(p, weighted_options);
  ASSERT_TRUE(weighted.exists);
  EXPECT_GE(weighted.length, shortest.length * (1 - 1e-9));
  EXPECT_LE(weighted.length, shortest.length * weighted_options.heuristic_weight);
  EXPECT_LT(weighted.graph_nodes, shortest.graph_nodes);
  for (const double weight : {PlannerParameters{}.large_map_route_weight, 1.0}) {
    SCOPED_TRACE(weight);
    PlannerParameters k;
    k.large_map_route_weight = weight;
    PlanOptions o;
    o.time_limit_s = 60;
    const PlanResult r = plan(p, k, o);
    ASSERT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
    EXPECT_EQ(r.parameters.large_map_route_weight, weight);
    EXPECT_TRUE(independent::independently_valid(p, r.path));
    if (weight > 1) {
      EXPECT_LE(r.length, 1.05 * shortest.length);
    }
  }
}

// The map moved, scaled, mirrored and run backwards: on a large map (the weighted route
// search, the capped room) every variant is solved, verified, near the shortest path.
TEST(LargeMaps, PlansHoldWhenTheMapIsMovedScaledMirroredOrReversed) {
  const Problem base = circles(3000, 1);
  const double shortest = shortest_path(base).length;
  struct Variant {
    double scale;
    Vec2d shift;
    bool mirror, reverse;
  };
  for (const Variant v :
       {Variant{1, {0, 0}, false, true}, Variant{1, {0, 0}, true, false},
        Variant{1e-3, {0, 0}, false, false}, Variant{1e3, {0, 0}, true, true},
        Variant{1, {1e6, -1e6}, false, false}, Variant{1e4, {3e7, 3e7}, true, true}}) {
    SCOPED_TRACE(testing::Message()
                 << "scale " << v.scale << " shift " << v.shift.x << ", " << v.shift.y << " mirror "
                 << v.mirror << " reverse " << v.reverse);
    const auto moved = [&](Vec2d p) {
      if (v.mirror) p.x = 1 - p.x;
      return Vec2d{p.x * v.scale + v.shift.x, p.y * v.scale + v.shift.y};
    };
    Problem q = base;
    q.start = moved(base.start);
    q.goal = moved(base.goal);
    if (v.reverse) std::swap(q.start, q.goal);
    const Vec2d a = moved(base.bounds->min), b = moved(base.bounds->max);
    q.bounds =
        Bounds{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    q.robot_radius = base.robot_radius * v.scale;
    for (Obstacle& o : q.obstacles) {
      o.center = moved(o.center);
      o.radius *= v.scale;
    }
    PlanOptions o;
    o.time_limit_s = 60;
    const PlanResult r = plan(q, {}, o);
    ASSERT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
    EXPECT_TRUE(independent::independently_valid(q, r.path));
    EXPECT_LE(r.length / v.scale, 1.05 * shortest);
  }
}

}  // namespace
}  // namespace homotopath
