// Auto mode: no hand-set parameters. Every success passes the independent verifier
// (tests/independent/); an
// unsolvable map is reported as no_path_exists; the budget is honoured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "homotopath/generators.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

PlanOptions generous() {
  PlanOptions o;
  o.time_limit_s = 60;  // sanitizer builds are slow; the budget itself is tested below
  return o;
}

class AutoModeRandomCircles : public ::testing::TestWithParam<int> {};

TEST_P(AutoModeRandomCircles, SolvesThePapersProtocol) {
  RandomCirclesOptions g;
  g.count = GetParam();
  g.seed = 1000 + static_cast<std::uint64_t>(GetParam());
  const Problem p = random_circles(g);
  const ShortestPath optimum = shortest_path(p);
  ASSERT_TRUE(optimum.exists);
  const PlanResult r = plan(p, PlannerParameters{}, generous());
  ASSERT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
  EXPECT_TRUE(independent::independently_valid(p, r.path));
  EXPECT_GE(r.length, optimum.length * (1 - 1e-9));
  EXPECT_LT(r.length, optimum.length * 1.5);
  EXPECT_GE(r.legs, 1);
  EXPECT_FALSE(r.attempts.empty());
  EXPECT_EQ(r.path.size(), r.lambda.size());
}

INSTANTIATE_TEST_SUITE_P(Counts, AutoModeRandomCircles, ::testing::Values(10, 50, 100, 150, 200));

TEST(AutoMode, EnclosedGoalHasNoPath) {
  Problem p;
  p.start = {0.1, 0.1};
  p.goal = {0.5, 0.5};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  // A ring of overlapping circles around the goal.
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 24;
    p.obstacles.push_back(
        Obstacle::circle({0.5 + 0.2 * std::cos(a), 0.5 + 0.2 * std::sin(a)}, 0.04));
  }
  const PlanResult r = plan(p);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::no_path_exists) << r.detail;
}

TEST(AutoMode, StraightLineWhenNothingIsInTheWay) {
  Problem p;
  p.start = {1, 2};
  p.goal = {7, 3};
  p.obstacles = {Obstacle::circle({4, 6}, 1)};
  const PlanResult r = plan(p);
  ASSERT_TRUE(r.success()) << r.detail;
  EXPECT_TRUE(independent::independently_valid(p, r.path));
  EXPECT_NEAR(r.length, std::hypot(6.0, 1.0), 1e-3 * std::hypot(6.0, 1.0));
}

TEST(AutoMode, RoomWithWallsAndRobotRadius) {
  Problem p;
  p.start = {6, 2};
  p.goal = {19, 13};
  p.robot_radius = 0.25;
  p.bounds = Bounds{{0, 0}, {20, 20}};
  p.obstacles = {
      Obstacle::rectangle({10, 0.1}, {20, 0.2}),  Obstacle::rectangle({10, 19.9}, {20, 0.2}),
      Obstacle::rectangle({0.1, 10}, {0.2, 20}),  Obstacle::rectangle({19.9, 10}, {0.2, 20}),
      Obstacle::rectangle({10, 7}, {4, 1.6}, 35), Obstacle::circle({15, 10}, 0.9),
      Obstacle::rectangle({8, 10}, {12, 0.2})};
  const PlanResult r = plan(p, PlannerParameters{}, generous());
  ASSERT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
  EXPECT_TRUE(independent::independently_valid(p, r.path));
}

TEST(AutoMode, TimeLimitIsHonoured) {
  RandomCirclesOptions g;
  g.count = 200;
  g.seed = 1019;
  const Problem p = random_circles(g);
  PlanOptions o;
  o.time_limit_s = 1e-6;
  const PlanResult r = plan(p, PlannerParameters{}, o);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::time_limit) << r.detail;
}

// Legs meet at their intermediate targets (lambda = 1 there) with a blend, not a corner:
// on maps of several legs, the path turns at a join no more than 10 degrees (without the
// blends, a suite map's largest join turn was 23.6 degrees at the median, up to 91).
TEST(AutoMode, LegsJoinWithoutCorners) {
  for (const auto& [suite, index] : {std::pair<const char*, std::size_t>{"corridors", 10},
                                     {"paper-random", 99},
                                     {"rooms", 2},
                                     {"mixed", 29}}) {
    const SuiteMap m = suite_map(suite, index);
    const PlanResult r = plan(m.problem, PlannerParameters{}, generous());
    ASSERT_TRUE(r.success()) << m.name << ": " << r.detail;
    EXPECT_TRUE(independent::independently_valid(m.problem, r.path)) << m.name;
    ASSERT_GT(r.legs, 1) << m.name;
    long joins = 0;
    for (std::size_t k = 1; k + 1 < r.path.size(); ++k) {
      if (r.lambda[k] != 1.0) continue;
      ++joins;
      const Vec2d u = r.path[k] - r.path[k - 1], v = r.path[k + 1] - r.path[k];
      const double cosine = dot(u, v) / (norm(u) * norm(v));
      const double turn = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / 3.14159265358979323846;
      EXPECT_LE(turn, 10.0) << m.name << " at path point " << k;
    }
    EXPECT_EQ(joins, r.legs - 1) << m.name;
  }
}

// A leg whose route is more than 1.5 times as long as its chord is split before it is
// traced. On corridors-010 the route's first half at depth 1 is 1.55 times its chord;
// traced, its curve hit a wall after 13 steps and the leg was split anyway, so the
// first attempt was "leg 0 depth 1" (collision) before the rule.
TEST(AutoMode, LegOfARouteFarLongerThanItsChordIsSplitUntraced) {
  const SuiteMap m = suite_map("corridors", 10);
  const PlanResult r = plan(m.problem, PlannerParameters{}, generous());
  ASSERT_TRUE(r.success()) << r.detail;
  EXPECT_TRUE(independent::independently_valid(m.problem, r.path));
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_NE(r.attempts.front().what.find("leg 0 depth 2"), std::string::npos)
      << r.attempts.front().what;
  for (const PlanAttempt& a : r.attempts)
    EXPECT_EQ(a.what.find("depth 1"), std::string::npos) << a.what;
}

// The tracker's turn limit (15 degrees in auto mode) holds along the whole path: before
// the chord-tangent test a long chord could be followed by a millimetre one turning
// 76-85 degrees on these maps, and before the last chord to a leg's target obeyed the
// limit, such a chord turned 74 degrees on rooms-050.
TEST(AutoMode, PathTurnsNoMoreThanTheLimit) {
  for (const std::size_t index : {26, 46, 50}) {
    const SuiteMap m = suite_map("rooms", index);
    const PlanResult r = plan(m.problem, PlannerParameters{}, generous());
    ASSERT_TRUE(r.success()) << m.name << ": " << r.detail;
    EXPECT_TRUE(independent::independently_valid(m.problem, r.path)) << m.name;
    for (std::size_t k = 1; k + 1 < r.path.size(); ++k) {
      const Vec2d u = r.path[k] - r.path[k - 1], v = r.path[k + 1] - r.path[k];
      if (!(norm(u) > 0) || !(norm(v) > 0)) continue;
      const double cosine = dot(u, v) / (norm(u) * norm(v));
      const double turn = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / 3.14159265358979323846;
      EXPECT_LE(turn, 15.5) << m.name << " at path point " << k;
    }
  }
}

// No false success at any scale: a map of one obstacle on the diagonal, scaled from
// 1e-150 to 1e299 (the map then reaches 1e300, the supported range), in both modes;
// where a plan succeeds its path passes the independent verifier, which squares no
// world coordinate.
TEST(AutoMode, NoFalseSuccessAtAnyScale) {
  int successes = 0;
  for (const double unit : {1e-150, 1e-20, 1.0, 1e20, 1e100, 1e153, 1e154, 1e160, 1e200, 1e299})
    for (const bool rectangle : {false, true})
      for (const bool paper : {false, true}) {
        Problem p;
        p.start = {0, 0};
        p.goal = {10 * unit, 10 * unit};
        p.obstacles.push_back(rectangle
                                  ? Obstacle::rectangle({5 * unit, 5 * unit}, {unit, unit}, 30)
                                  : Obstacle::circle({5 * unit, 5 * unit}, unit));
        const PlanResult r =
            plan(p, paper ? PlannerParameters::paper_mode() : PlannerParameters{}, generous());
        if (!r.success()) continue;
        ++successes;
        EXPECT_TRUE(independent::independently_valid(p, r.path))
            << "scale " << unit << (rectangle ? " rectangle" : " circle")
            << (paper ? " paper" : " auto");
      }
  EXPECT_GE(successes, 20);
}

// Auto mode's answer does not depend on the map's scale: it plans in a frame where the
// map is about 1 wide (src/map_frame.hpp).
TEST(AutoMode, ScaleDoesNotChangeTheAnswer) {
  for (const double unit : {1e-150, 1e-100, 1e-20, 1.0, 1e20, 1e80, 1e100, 1e154, 1e200})
    for (const bool rectangle : {false, true}) {
      Problem p;
      p.start = {0, 0};
      p.goal = {10 * unit, 10 * unit};
      p.obstacles.push_back(rectangle ? Obstacle::rectangle({5 * unit, 5 * unit}, {unit, unit}, 30)
                                      : Obstacle::circle({5 * unit, 5 * unit}, unit));
      const PlanResult r = plan(p, PlannerParameters{}, generous());
      EXPECT_TRUE(r.success()) << "scale " << unit << (rectangle ? " rectangle: " : " circle: ")
                               << to_string(r.reason);
      if (r.success()) {
        EXPECT_TRUE(independent::independently_valid(p, r.path));
      }
    }
}

}  // namespace
}  // namespace homotopath
