// The exact shortest-path reference: closed forms, unsolvable maps, bounds, and a
// cross-check against a fine-grid planner on small random maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <queue>
#include <vector>

#include "homotopath/generators.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"

namespace homotopath {
namespace {

constexpr double kPi = 3.14159265358979323846;

double distance(Vec2d a, Vec2d b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// A path from p to q wrapping one circle (centre c, radius r) on one side: the two
// tangent lengths plus the arc. `sweep` is the angle at c from the direction of p to the
// direction of q, measured around the side the path passes.
double wrap_length(Vec2d p, Vec2d q, Vec2d c, double r, double sweep) {
  const double dp = distance(p, c), dq = distance(q, c);
  const double arc = sweep - std::acos(r / dp) - std::acos(r / dq);
  return std::sqrt(dp * dp - r * r) + std::sqrt(dq * dq - r * r) + r * arc;
}

// Asserts what every found path must satisfy.
void expect_valid(const Problem& p, const ShortestPath& sp) {
  ASSERT_TRUE(sp.exists);
  const PathCheck check = check_path(p, sp.polyline);
  EXPECT_TRUE(check.ok) << p.name << ": " << check.message;
  EXPECT_GE(sp.length, distance(p.start, p.goal) * (1 - 1e-12));
  // The polyline bulges outside the arcs, so it is a little longer than the exact path.
  EXPECT_GE(path_length(sp.polyline), sp.length * (1 - 1e-9));
  EXPECT_LE(path_length(sp.polyline), sp.length * 1.01 + 1e-9);
  ASSERT_GE(sp.vertices.size(), 2u);
  EXPECT_EQ(sp.vertices.front().x, p.start.x);
  EXPECT_EQ(sp.vertices.back().y, p.goal.y);
}

// A map moved far from the origin and shrunk: the search works in plan()'s frame, so it
// finds the path it finds at home. In its own coordinates it found none with the map
// 10^-3 wide at 10^5 and 10^6 from the origin. Up to 10^4 the polyline also passes the
// exact check; beyond, its margin is below the coordinates' rounding
// (shortest_path.hpp).
TEST(ShortestPath, MapsFarFromTheOriginAndSmallAreSearchedInTheirFrame) {
  Problem home = random_circles(RandomCirclesOptions::at_density_of_200(200, 3));
  home.robot_radius = 0.002;
  const ShortestPath at_home = shortest_path(home);
  ASSERT_TRUE(at_home.exists);
  const double scale = 1e-3;
  for (const double shift : {1e3, -1e4, 1e5, -1e6}) {
    SCOPED_TRACE(shift);
    Problem moved = home;
    const auto move = [&](Vec2d v) { return Vec2d{v.x * scale + shift, v.y * scale - shift}; };
    moved.start = move(home.start);
    moved.goal = move(home.goal);
    moved.robot_radius = home.robot_radius * scale;
    if (home.bounds) moved.bounds = Bounds{move(home.bounds->min), move(home.bounds->max)};
    for (Obstacle& o : moved.obstacles) {
      o.center = move(o.center);
      o.radius *= scale;
    }
    const ShortestPath far = shortest_path(moved);
    ASSERT_TRUE(far.exists);
    // The moved map is the map up to its coordinates' rounding (1e-7 of it at 10^6).
    EXPECT_NEAR(far.length / scale, at_home.length, 1e-6 * at_home.length);
    EXPECT_EQ(far.polyline.front().x, moved.start.x);
    EXPECT_EQ(far.polyline.back().y, moved.goal.y);
    if (std::fabs(shift) <= 1e4) expect_valid(moved, far);
  }
}

TEST(ShortestPath, EmptyMapIsTheStraightSegment) {
  Problem p;
  p.start = {0.1, 0.2};
  p.goal = {0.7, 0.9};
  const ShortestPath sp = shortest_path(p);
  expect_valid(p, sp);
  EXPECT_DOUBLE_EQ(sp.length, distance(p.start, p.goal));
  EXPECT_EQ(sp.polyline.size(), 2u);
}

TEST(ShortestPath, OneCircleMatchesTheClosedForm) {
  Problem p;
  p.start = {-1, 0};
  p.goal = {1, 0};
  p.robot_radius = 0.05;
  p.obstacles = {Obstacle::circle({0, 0}, 0.3)};
  const ShortestPath sp = shortest_path(p);
  expect_valid(p, sp);
  const double d = 1, r = 0.35;
  const double expected = 2 * std::sqrt(d * d - r * r) + r * (kPi - 2 * std::acos(r / d));
  EXPECT_NEAR(sp.length, expected, 1e-12);
  EXPECT_NEAR(sp.length, wrap_length(p.start, p.goal, {0, 0}, r, kPi), 1e-12);
  EXPECT_EQ(sp.vertices.size(), 4u);  // start, two tangent points, goal
  for (std::size_t i = 1; i + 1 < sp.vertices.size(); ++i)
    EXPECT_NEAR(distance(sp.vertices[i], {0, 0}), r, 1e-12);
}

TEST(ShortestPath, ExtraClearanceInflatesFurther) {
  Problem p;
  p.start = {-1, 0};
  p.goal = {1, 0};
  p.robot_radius = 0.05;
  p.obstacles = {Obstacle::circle({0, 0.01}, 0.3)};
  ShortestPathOptions o;
  o.extra_clearance = 0.1;
  const ShortestPath sp = shortest_path(p, o);
  expect_valid(p, sp);
  // Passes below, the shorter side: sweep pi minus twice the offset angle.
  const double r = 0.45, tilt = std::atan(0.01);
  EXPECT_NEAR(sp.length, wrap_length(p.start, p.goal, {0, 0.01}, r, kPi - 2 * tilt), 1e-12);
  EXPECT_GE(check_path(p, sp.polyline).min_clearance, 0.1 - 1e-9);
  o.extra_clearance = -1;
  EXPECT_THROW(shortest_path(p, o), InvalidInput);
}

TEST(ShortestPath, WallIsPassedAroundItsRoundedCorners) {
  // A wall 0.1 x 1 between start and goal; the robot goes over the top, around the
  // two corner circles of radius rr, along the top side.
  Problem p;
  p.start = {-1, 0.3};
  p.goal = {1, 0.3};
  p.robot_radius = 0.1;
  p.obstacles = {Obstacle::rectangle({0, 0}, {0.1, 1})};
  const ShortestPath sp = shortest_path(p);
  expect_valid(p, sp);
  const Vec2d left{-0.05, 0.5};
  const double r = 0.1, d = distance(p.start, left);
  const double towards_start = kPi + std::atan2(0.2, 0.95);  // angle of start seen from `left`
  const double tangent_angle = towards_start - std::acos(r / d);
  const double per_side = std::sqrt(d * d - r * r) + r * (tangent_angle - kPi / 2);
  EXPECT_NEAR(sp.length, 2 * per_side + 0.1, 1e-12);
  EXPECT_EQ(sp.vertices.size(), 6u);  // start, 2 x (tangent point, arc end), goal
}

TEST(ShortestPath, RotatedSquareCornerWithAndWithoutRobotRadius) {
  Problem p;
  p.start = {-1, 0};
  p.goal = {1, 0};
  p.obstacles = {Obstacle::rectangle({0, 0}, {0.5, 0.5}, 45)};
  const double h = 0.25 * std::sqrt(2.0);  // corners at (0, +-h), (+-h, 0)
  // A point robot turns at the corner itself.
  ShortestPath sp = shortest_path(p);
  expect_valid(p, sp);
  EXPECT_NEAR(sp.length, 2 * std::sqrt(1 + h * h), 1e-12);
  // A disc robot goes round the corner circle of radius rr; the sweep at the corner
  // from start to goal over the top is pi + 2 atan(h).
  p.robot_radius = 0.1;
  sp = shortest_path(p);
  expect_valid(p, sp);
  EXPECT_NEAR(sp.length, wrap_length(p.start, p.goal, {0, h}, 0.1, kPi + 2 * std::atan(h)), 1e-12);
}

TEST(ShortestPath, TwoOverlappingCirclesAreWrappedAsOneShape) {
  // Centres (+-a, 0), radius R: tangent to the left circle, its arc to the top, the top
  // bitangent of length 2a, and the mirror image.
  Problem p;
  p.start = {-1, 0};
  p.goal = {1, 0};
  const double a = 0.15, big_r = 0.25;
  p.obstacles = {Obstacle::circle({-a, 0}, big_r), Obstacle::circle({a, 0}, big_r)};
  const ShortestPath sp = shortest_path(p);
  expect_valid(p, sp);
  const double d = 1 - a;
  const double per_side =
      std::sqrt(d * d - big_r * big_r) + big_r * (kPi / 2 - std::acos(big_r / d));
  EXPECT_NEAR(sp.length, 2 * per_side + 2 * a, 1e-12);
}

Problem ring_around_goal(double gap, double robot_radius) {
  // 16 circles of radius rc on a ring of radius 0.3 around the goal, `gap` apart.
  Problem p;
  p.start = {0.05, 0.05};
  p.goal = {0.5, 0.5};
  p.robot_radius = robot_radius;
  p.bounds = Bounds{{0, 0}, {1, 1}};
  const int count = 16;
  const double chord = 2 * 0.3 * std::sin(kPi / count);
  const double rc = (chord - gap) / 2;
  for (int i = 0; i < count; ++i) {
    const double t = 2 * kPi * (i + 0.5) / count;
    p.obstacles.push_back(Obstacle::circle({0.5 + 0.3 * std::cos(t), 0.5 + 0.3 * std::sin(t)}, rc));
  }
  return p;
}

TEST(ShortestPath, GoalInsideARingOfOverlappingCirclesIsUnreachable) {
  const ShortestPath closed = shortest_path(ring_around_goal(-0.01, 0));
  EXPECT_FALSE(closed.exists);
  EXPECT_TRUE(std::isinf(closed.length));
  EXPECT_TRUE(closed.polyline.empty());
  // Gaps of 0.02 close for a robot of radius 0.011 and open for one of radius 0.009.
  EXPECT_FALSE(shortest_path(ring_around_goal(0.02, 0.011)).exists);
  const Problem open = ring_around_goal(0.02, 0.009);
  expect_valid(open, shortest_path(open));
}

TEST(ShortestPath, WallAcrossTheBoundsIsUnpassable) {
  Problem p;
  p.start = {0.1, 0.5};
  p.goal = {0.9, 0.5};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::rectangle({0.5, 0.5}, {0.05, 1.2}, 10)};
  EXPECT_FALSE(shortest_path(p).exists);
  // Without the bounds the robot walks round the ends.
  p.bounds.reset();
  expect_valid(p, shortest_path(p));
  // A wall 0.02 short of the top leaves a doorway for the centre of a robot of radius
  // below 0.02 only.
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::rectangle({0.5, 0.49}, {0.05, 0.98})};
  p.robot_radius = 0.021;
  EXPECT_FALSE(shortest_path(p).exists);
  p.robot_radius = 0.019;
  expect_valid(p, shortest_path(p));
}

TEST(ShortestPath, StartOrGoalInsideAnInflatedObstacleHasNoPath) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 0};
  p.obstacles = {Obstacle::circle({0, 0.2}, 0.1)};
  ShortestPathOptions o;
  o.extra_clearance = 0.15;
  EXPECT_FALSE(shortest_path(p, o).exists);
  p.bounds = Bounds{{0.1, -1}, {2, 1}};
  EXPECT_FALSE(shortest_path(p).exists);
}

TEST(ShortestPath, BoundsAreRespected) {
  // A big circle whose top leaves the bounds: without bounds the path goes over it, with
  // bounds it must go below.
  Problem p;
  p.start = {0.02, 0.8};
  p.goal = {0.98, 0.8};
  const Vec2d c{0.5, 0.56};
  const double r = 0.45;
  p.obstacles = {Obstacle::circle(c, r)};
  const ShortestPath free_sp = shortest_path(p);
  expect_valid(p, free_sp);
  EXPECT_GT(std::max_element(free_sp.polyline.begin(), free_sp.polyline.end(),
                             [](Vec2d a, Vec2d b) { return a.y < b.y; })
                ->y,
            1.0);
  p.bounds = Bounds{{0, 0}, {1, 1}};
  const ShortestPath bounded = shortest_path(p);
  expect_valid(p, bounded);
  for (const Vec2d& v : bounded.polyline) {
    EXPECT_GE(v.y, 0);
    EXPECT_LE(v.y, 1);
  }
  // Below: the sweep at c from start to goal through the bottom.
  const double towards_start = std::atan2(p.start.y - c.y, p.start.x - c.x);
  const double towards_goal = std::atan2(p.goal.y - c.y, p.goal.x - c.x);
  const double sweep = 2 * kPi - (towards_start - towards_goal);
  EXPECT_NEAR(bounded.length, wrap_length(p.start, p.goal, c, r, sweep), 1e-12);
  EXPECT_GT(bounded.length, free_sp.length);
}

// ---- Cross-check against a fine-grid planner --------------------------------------

bool segment_clear(const Problem& p, Vec2d a, Vec2d b) {
  for (const Obstacle& o : p.obstacles)
    if (segment_distance(a, b, o) < p.robot_radius) return false;
  return true;
}

// An 8-connected grid of cells of size 1/cells over the unit-square bounds, a cell free
// when its centre has 0.75 cells of margin (so moves between neighbour centres are free),
// Dijkstra, then greedy string pulling with exact segment checks. Returns a
// collision-free path, or an empty one. It can follow any path that keeps two cells of
// margin: its length lies between the optimum and about the optimum with that margin.
std::vector<Vec2d> grid_path(const Problem& p, int cells) {
  const double h = 1.0 / cells;
  const auto centre = [&](int i, int j) { return Vec2d{(i + 0.5) * h, (j + 0.5) * h}; };
  std::vector<char> free(static_cast<std::size_t>(cells * cells), 1);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i)
      for (const Obstacle& o : p.obstacles)
        if (point_distance(centre(i, j), o) < p.robot_radius + 0.75 * h) free[j * cells + i] = 0;
  const auto cell_of = [&](Vec2d q) {
    const int i = std::clamp(static_cast<int>(q.x / h), 0, cells - 1);
    const int j = std::clamp(static_cast<int>(q.y / h), 0, cells - 1);
    return j * cells + i;
  };
  const int source = cell_of(p.start), target = cell_of(p.goal);
  if (!free[source] || !free[target]) return {};
  if (!segment_clear(p, p.start, centre(source % cells, source / cells)) ||
      !segment_clear(p, p.goal, centre(target % cells, target / cells)))
    return {};
  std::vector<double> dist(free.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(free.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  dist[source] = 0;
  open.push({0, source});
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist[c]) continue;
    if (c == target) break;
    const int ci = c % cells, cj = c / cells;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ni = ci + di, nj = cj + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= cells || nj >= cells) continue;
        const int n = nj * cells + ni;
        if (!free[n]) continue;
        const double nd = d + h * std::hypot(di, dj);
        if (nd < dist[n]) {
          dist[n] = nd;
          parent[n] = c;
          open.push({nd, n});
        }
      }
  }
  if (!std::isfinite(dist[target])) return {};
  std::vector<Vec2d> raw = {p.goal};
  for (int c = target; c != -1; c = parent[c]) raw.push_back(centre(c % cells, c / cells));
  raw.push_back(p.start);
  std::reverse(raw.begin(), raw.end());
  // Greedy string pulling: from each kept vertex jump to the farthest visible one.
  std::vector<Vec2d> pulled = {raw.front()};
  std::size_t at = 0;
  while (at + 1 < raw.size()) {
    std::size_t best = at + 1;
    for (std::size_t j = raw.size() - 1; j > at + 1; --j)
      if (segment_clear(p, raw[at], raw[j])) {
        best = j;
        break;
      }
    pulled.push_back(raw[best]);
    at = best;
  }
  return pulled;
}

Problem small_random_map(std::uint64_t seed) {
  SplitMix64 rng(seed);
  Problem p;
  p.name = "small-random-" + std::to_string(seed);
  p.start = {0.05, 0.05};
  p.goal = {0.95, 0.95};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.robot_radius = rng.uniform(0, 0.03);
  const int circles = 4 + static_cast<int>(rng.next() % 10);
  const int rectangles = static_cast<int>(rng.next() % 4);
  while (static_cast<int>(p.obstacles.size()) < circles + rectangles) {
    const Vec2d c{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Obstacle o =
        static_cast<int>(p.obstacles.size()) < circles
            ? Obstacle::circle(c, rng.uniform(0.03, 0.15))
            : Obstacle::rectangle(c, {rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4)},
                                  rng.uniform(0, 180));
    if (point_distance(p.start, o) > p.robot_radius + 0.05 &&
        point_distance(p.goal, o) > p.robot_radius + 0.05)
      p.obstacles.push_back(o);
  }
  return p;
}

// The grid estimate G of a map: optimum <= G <= about the optimum with two cells of
// extra clearance (a few % for string pulling). Returns whether G was compared.
bool compare_with_grid(const Problem& p, const ShortestPath& sp, int cells, double& worst) {
  const std::vector<Vec2d> estimate = grid_path(p, cells);
  if (!sp.exists) {
    EXPECT_TRUE(estimate.empty()) << p.name << ": the grid found a path";
    return false;
  }
  expect_valid(p, sp);
  if (estimate.empty()) return false;
  EXPECT_TRUE(check_path(p, estimate).ok) << p.name;  // the estimate is a real path
  const double grid_length = path_length(estimate);
  EXPECT_GE(grid_length, sp.length * (1 - 1e-9)) << p.name;  // nothing beats the optimum
  ShortestPathOptions wide;
  wide.extra_clearance = 2.0 / cells;
  const ShortestPath with_margin = shortest_path(p, wide);
  if (!with_margin.exists) return false;
  EXPECT_GE(with_margin.length, sp.length) << p.name;
  EXPECT_LE(grid_length, with_margin.length * 1.03) << p.name;
  worst = std::max(worst, grid_length / with_margin.length);
  return true;
}

TEST(ShortestPath, AgreesWithAFineGridPlannerOnSmallRandomMaps) {
  int compared = 0;
  double worst_ratio = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Problem p = small_random_map(seed);
    if (compare_with_grid(p, shortest_path(p), 300, worst_ratio)) ++compared;
  }
  EXPECT_GE(compared, 20);
  RecordProperty("worst_grid_over_exact", std::to_string(worst_ratio));
}

TEST(ShortestPath, DenseOverlappingCirclesAgreeWithTheGridPlanner) {
  int compared = 0, unsolvable = 0;
  double worst_ratio = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SplitMix64 rng(seed * 7919);
    Problem p;
    p.name = "dense-" + std::to_string(seed);
    p.start = {0.02, 0.02};
    p.goal = {0.98, 0.98};
    p.bounds = Bounds{{0, 0}, {1, 1}};
    p.robot_radius = 0.002;
    const int count = 40 + static_cast<int>(rng.next() % 40);
    while (static_cast<int>(p.obstacles.size()) < count) {
      const Obstacle o =
          Obstacle::circle({rng.uniform(0, 1), rng.uniform(0, 1)}, rng.uniform(0.01, 0.08));
      if (point_distance(p.start, o) > 0.01 && point_distance(p.goal, o) > 0.01)
        p.obstacles.push_back(o);
    }
    const ShortestPath sp = shortest_path(p);
    if (!sp.exists) ++unsolvable;
    if (compare_with_grid(p, sp, 400, worst_ratio)) ++compared;
  }
  EXPECT_GE(compared, 6);
  RecordProperty("unsolvable", unsolvable);
  RecordProperty("worst_grid_over_exact", std::to_string(worst_ratio));
}

// Times belong in the benchmarks (homotopath_suite_bench); this checks the answers.
TEST(ShortestPath, PaperProtocolMapsGiveCheckedPaths) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RandomCirclesOptions o;
    o.count = 200;
    o.seed = seed;
    const Problem p = random_circles(o);
    const ShortestPath sp = shortest_path(p);
    if (!sp.exists) continue;
    expect_valid(p, sp);
    EXPECT_GT(sp.graph_nodes, 0u);
    EXPECT_GT(sp.graph_edges, sp.graph_nodes / 2);
  }
}

TEST(ShortestPath, FreeSpaceOfRoomsWithPointCorners) {
  // Walls with robot radius 0 turn at the rectangle corners themselves; two walls with
  // doorways at opposite ends force a zig-zag: start -> (0.35, 0.9) -> (0.65, 0.1) -> goal.
  Problem p;
  p.start = {0.1, 0.5};
  p.goal = {0.9, 0.5};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::rectangle({0.34, 0.425}, {0.02, 0.95}),
                 Obstacle::rectangle({0.66, 0.575}, {0.02, 0.95})};
  const ShortestPath sp = shortest_path(p);
  expect_valid(p, sp);
  const double expected = distance(p.start, {0.33, 0.9}) + distance({0.33, 0.9}, {0.35, 0.9}) +
                          distance({0.35, 0.9}, {0.65, 0.1}) + distance({0.65, 0.1}, {0.67, 0.1}) +
                          distance({0.67, 0.1}, p.goal);
  EXPECT_NEAR(sp.length, expected, 1e-12);
}

// The growing obstacle set (the default) against the graph over every obstacle: the
// same existence and length on maps of every suite, with and without extra clearance.
TEST(ShortestPath, IncrementalSearchEqualsTheFullGraph) {
  std::size_t maps = 0, several_rounds = 0;
  for (const char* suite : {"paper-random", "dense-overlap", "rooms", "corridors", "mixed"})
    for (std::size_t i = 0; i < 40; i += 5) {
      const SuiteMap m = suite_map(suite, i);
      for (const double clearance : {0.0, 0.01 * m.problem.robot_radius + 0.004}) {
        SCOPED_TRACE(m.name + " clearance " + std::to_string(clearance));
        ShortestPathOptions full, incremental;
        full.incremental = false;
        full.extra_clearance = incremental.extra_clearance = clearance;
        const ShortestPath a = shortest_path(m.problem, full);
        const ShortestPath b = shortest_path(m.problem, incremental);
        ASSERT_EQ(a.exists, b.exists);
        ++maps;
        if (!a.exists) continue;
        EXPECT_NEAR(b.length, a.length, 1e-9 * a.length);
        EXPECT_LE(b.obstacles_used, m.problem.obstacles.size());
        several_rounds += b.rounds > 1;
      }
    }
  EXPECT_EQ(maps, 2u * 5u * 8u);
  EXPECT_GT(several_rounds, 10u);  // the comparison exercised the rounds
}

// A weighted A* heuristic trades length for speed within its bound.
TEST(ShortestPath, WeightedHeuristicStaysWithinItsBound) {
  for (std::size_t i = 0; i < 100; i += 9) {
    const SuiteMap m = suite_map("paper-random", i);
    SCOPED_TRACE(m.name);
    const ShortestPath exact = shortest_path(m.problem);
    ShortestPathOptions o;
    o.heuristic_weight = 1.5;
    const ShortestPath weighted = shortest_path(m.problem, o);
    ASSERT_EQ(exact.exists, weighted.exists);
    if (!exact.exists) continue;
    EXPECT_GE(weighted.length, exact.length * (1 - 1e-9));
    EXPECT_LE(weighted.length, exact.length * 1.5);
    expect_valid(m.problem, weighted);
  }
}

}  // namespace
}  // namespace homotopath
