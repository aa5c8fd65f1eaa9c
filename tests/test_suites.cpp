// The seeded suites (suites.hpp): deterministic, the promised sizes, valid maps with unique
// names, rooms whose endpoints are far apart, the reference deciding solvability on a
// small sample of every suite (the whole suites run in homotopath_suite_bench), and the
// hardest maps found there as regressions of auto mode.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

bool same_obstacle(const Obstacle& a, const Obstacle& b) {
  return a.shape == b.shape && a.center.x == b.center.x && a.center.y == b.center.y &&
         a.radius == b.radius && a.size.x == b.size.x && a.size.y == b.size.y &&
         a.angle_deg == b.angle_deg && a.repulsion == b.repulsion;
}

bool same_map(const SuiteMap& a, const SuiteMap& b) {
  const Problem &p = a.problem, &q = b.problem;
  if (a.name != b.name || a.seed != b.seed || a.description != b.description) return false;
  if (p.start.x != q.start.x || p.start.y != q.start.y || p.goal.x != q.goal.x ||
      p.goal.y != q.goal.y || p.robot_radius != q.robot_radius ||
      p.bounds.has_value() != q.bounds.has_value() || p.obstacles.size() != q.obstacles.size())
    return false;
  if (p.bounds && (p.bounds->min.x != q.bounds->min.x || p.bounds->min.y != q.bounds->min.y ||
                   p.bounds->max.x != q.bounds->max.x || p.bounds->max.y != q.bounds->max.y))
    return false;
  for (std::size_t i = 0; i < p.obstacles.size(); ++i)
    if (!same_obstacle(p.obstacles[i], q.obstacles[i])) return false;
  return true;
}

TEST(Suites, NamesAndSizes) {
  const std::vector<std::string> names = suite_names();
  ASSERT_EQ(names, (std::vector<std::string>{"paper-random", "dense-overlap", "rooms", "corridors",
                                             "mixed"}));
  EXPECT_EQ(suite_size("paper-random"), 100u);
  EXPECT_EQ(suite_size("dense-overlap"), 60u);
  EXPECT_EQ(suite_size("rooms"), 60u);
  EXPECT_EQ(suite_size("corridors"), 40u);
  EXPECT_EQ(suite_size("mixed"), 60u);
  EXPECT_THROW(suite_size("no-such-suite"), InvalidInput);
  EXPECT_THROW(suite_map("rooms", 60), InvalidInput);
}

TEST(Suites, EveryMapIsValidAndNamedOnce) {
  const std::vector<SuiteMap> maps = all_suite_maps();
  EXPECT_GE(maps.size(), 300u);
  std::set<std::string> names;
  std::set<std::uint64_t> seeds;
  for (const SuiteMap& m : maps) {
    SCOPED_TRACE(m.name);
    EXPECT_TRUE(names.insert(m.name).second) << "duplicate name";
    EXPECT_TRUE(seeds.insert(m.seed).second) << "duplicate seed";
    EXPECT_EQ(m.problem.name, m.name);
    EXPECT_EQ(m.name.rfind(m.suite + "-", 0), 0u);
    EXPECT_FALSE(m.description.empty());
    EXPECT_FALSE(m.problem.obstacles.empty());
    ASSERT_TRUE(m.problem.bounds.has_value());
    EXPECT_NO_THROW(validate(m.problem, PlannerParameters{}));
    EXPECT_NO_THROW(validate(m.problem, PlannerParameters::paper_mode()));
  }
}

TEST(Suites, SameSeedGivesTheSameMap) {
  for (const std::string& suite : suite_names()) {
    const std::vector<SuiteMap> first = suite_maps(suite);
    for (std::size_t i = 0; i < first.size(); i += 7) {
      SCOPED_TRACE(first[i].name);
      EXPECT_TRUE(same_map(first[i], suite_map(suite, i)));
    }
    // Different seeds give different maps.
    EXPECT_FALSE(same_map(first[0], first[1]));
  }
}

// Pinned bits of a few maps: the generators use only SplitMix64 draws and arithmetic for
// these values, so they must be the same everywhere. A change here changes every figure
// recorded with the suites (docs/auto-mode.md), so it must be deliberate.
TEST(Suites, PinnedMapsAreUnchanged) {
  struct Pin {
    const char* suite;
    std::size_t index;
    std::size_t obstacles;
    Vec2d start, goal, last_center;
  };
  const Pin pins[] = {
      {"paper-random", 0, 10, {0, 0}, {1, 1}, {0x1.09f6c1f3f94a8p-1, 0x1.c2ecad8df4c18p-1}},
      {"dense-overlap",
       1,
       36,
       {0x1.e55a06c415006p-2, 0x1.f7bc0e36f2fd4p-3},
       {0x1.fe8f99cf8580dp-1, 0x1.ad44fa4519605p-1},
       {0x1.a3103ecab5a6dp-1, 0x1.995183756426p-6}},
      {"rooms",
       0,
       17,
       {0x1.7d2505b185e8ap+3, 0x1.49ae5691b9597p+2},
       {0x1.6080a459570ap+2, 0x1.2bb91759336d6p+4},
       {0x1.00bd1e4b3a2f7p+3, 0x1.8d219d230e2cp+1}},
      {"corridors",
       0,
       38,
       {0x1.e5369f093accap-1, 0x1.648941a009173p+3},
       {0x1.9ae7903d47539p+3, 0x1.52c6e23747a4bp+1},
       {0x1.b93afa2ddb005p+2, 0x1.ec75062924ae1p+3}},
      {"mixed",
       0,
       31,
       {0x1.1fdb1255666f8p+0, 0x1.61228a62e7b4ep+1},
       {0x1.28aba8d08756ep+2, 0x1.349a1d843a64p+3},
       {0x1.786978fe5c616p+1, 0x1.c20199cc55604p+2}},
  };
  for (const Pin& pin : pins) {
    const SuiteMap m = suite_map(pin.suite, pin.index);
    SCOPED_TRACE(m.name);
    const Problem& p = m.problem;
    ASSERT_EQ(p.obstacles.size(), pin.obstacles);
    EXPECT_EQ(p.start.x, pin.start.x);
    EXPECT_EQ(p.start.y, pin.start.y);
    EXPECT_EQ(p.goal.x, pin.goal.x);
    EXPECT_EQ(p.goal.y, pin.goal.y);
    EXPECT_EQ(p.obstacles.back().center.x, pin.last_center.x);
    EXPECT_EQ(p.obstacles.back().center.y, pin.last_center.y);
  }
  std::size_t total = 0;
  for (const SuiteMap& m : all_suite_maps()) total += m.problem.obstacles.size();
  EXPECT_EQ(total, 18046u);
}

TEST(Suites, PaperRandomFollowsThePapersProtocol) {
  const std::vector<SuiteMap> maps = suite_maps("paper-random");
  EXPECT_EQ(maps.front().problem.obstacles.size(), 10u);
  EXPECT_EQ(maps.back().problem.obstacles.size(), 200u);
  for (const SuiteMap& m : maps) {
    EXPECT_EQ(m.problem.start.x, 0);
    EXPECT_EQ(m.problem.start.y, 0);
    EXPECT_EQ(m.problem.goal.x, 1);
    EXPECT_EQ(m.problem.goal.y, 1);
    EXPECT_EQ(m.problem.robot_radius, 0);
    for (const Obstacle& o : m.problem.obstacles) {
      EXPECT_EQ(o.shape, ObstacleShape::circle);
      EXPECT_GE(o.radius, 0.002);
      EXPECT_LE(o.radius, 0.05);
    }
  }
}

TEST(Suites, DenseOverlapRadiiAndCounts) {
  for (const SuiteMap& m : suite_maps("dense-overlap")) {
    EXPECT_GE(m.problem.obstacles.size(), 20u);
    EXPECT_LE(m.problem.obstacles.size(), 120u);
    for (const Obstacle& o : m.problem.obstacles) {
      EXPECT_GE(o.radius, 0.01);
      EXPECT_LE(o.radius, 0.08);
    }
  }
}

TEST(Suites, RoomsHaveFarApartEndpointsAndMixedShapes) {
  for (const SuiteMap& m : suite_maps("rooms")) {
    SCOPED_TRACE(m.name);
    const Problem& p = m.problem;
    EXPECT_EQ(p.robot_radius, 0.25);
    EXPECT_GE(std::hypot(p.goal.x - p.start.x, p.goal.y - p.start.y), kRoomsMinStartGoalDistance);
    EXPECT_EQ(p.bounds->max.x - p.bounds->min.x, 20);
    // Four outer walls, two to four inner wall pieces, then furniture.
    EXPECT_GE(p.obstacles.size(), 4u + 2u + 5u);
    for (const Vec2d q : {p.start, p.goal})
      for (const Obstacle& o : p.obstacles)
        EXPECT_EQ(independent::segment_margin(q, q, o, p.robot_radius).verdict,
                  independent::Verdict::clear);
  }
}

TEST(Suites, CorridorsHaveMazesAndSerpentines) {
  int mazes = 0, serpentines = 0;
  for (const SuiteMap& m : suite_maps("corridors")) {
    EXPECT_EQ(m.problem.robot_radius, 0.25);
    mazes += m.description.rfind("maze", 0) == 0;
    serpentines += m.description.rfind("serpentine", 0) == 0;
  }
  EXPECT_EQ(mazes, 20);
  EXPECT_EQ(serpentines, 20);
}

TEST(Suites, MixedHasRectanglesAndCircles) {
  std::size_t rectangles = 0, circles = 0;
  for (const SuiteMap& m : suite_maps("mixed"))
    for (const Obstacle& o : m.problem.obstacles)
      (o.shape == ObstacleShape::rectangle ? rectangles : circles) += 1;
  EXPECT_GT(rectangles, 300u);
  EXPECT_GT(circles, 300u);
}

// The reference decides every sampled map, and a path it finds passes the independent
// verifier.
TEST(Suites, ReferenceDecidesASample) {
  for (const std::string& suite : suite_names()) {
    for (std::size_t i = 0; i < suite_size(suite); i += suite_size(suite) / 4) {
      const SuiteMap m = suite_map(suite, i);
      SCOPED_TRACE(m.name);
      const ShortestPath r = shortest_path(m.problem);
      if (!r.exists) {
        EXPECT_TRUE(std::isinf(r.length));
        continue;
      }
      const double straight =
          std::hypot(m.problem.goal.x - m.problem.start.x, m.problem.goal.y - m.problem.start.y);
      EXPECT_GE(r.length, straight * (1 - 1e-12));
      EXPECT_TRUE(independent::independently_valid(m.problem, r.polyline));
    }
  }
}

// The corridor and room generators build connected free space (doorways kept clear,
// perfect mazes): the reference must find a path on the sampled ones.
TEST(Suites, StructuredMapsAreSolvableOnASample) {
  for (const char* suite : {"rooms", "corridors"}) {
    for (std::size_t i = 0; i < 8; ++i) {
      const SuiteMap m = suite_map(suite, i);
      SCOPED_TRACE(m.name + " " + m.description);
      EXPECT_TRUE(shortest_path(m.problem).exists);
    }
  }
}

// Plans map m with the default parameters and checks the answer against the reference:
// no_path_exists when it has no path; otherwise, when the plan succeeds, a verified
// path no shorter than the optimum (and at most `max_ratio` times it when > 0). A
// failed plan on a solvable map is a test failure with `require_success`. "Verified":
// by the independent verifier (tests/independent/), not check_path(). Returns false
// only for a solvable map that was not solved.
bool check_answer(const SuiteMap& m, bool require_success, double max_ratio = 0) {
  SCOPED_TRACE(m.name + " (" + m.description + ")");
  const ShortestPath reference = shortest_path(m.problem);
  PlanOptions options;
  options.time_limit_s = 60;  // sanitizer builds are slow; the bench measures the 1 s budget
  const PlanResult r = plan(m.problem, PlannerParameters{}, options);
  if (!reference.exists) {
    EXPECT_EQ(r.reason, PlanReason::no_path_exists) << r.detail;
    return true;
  }
  EXPECT_NE(r.reason, PlanReason::no_path_exists);
  if (!r.success()) {
    EXPECT_FALSE(require_success) << to_string(r.reason) << ": " << r.detail;
    return false;
  }
  EXPECT_TRUE(independent::independently_valid(m.problem, r.path));
  EXPECT_GE(path_length(r.path), reference.length * (1 - 1e-9));
  if (max_ratio > 0) {
    EXPECT_LE(path_length(r.path), reference.length * max_ratio);
  }
  return true;
}

// Map `index` of `suite` must be answered right and, when solvable, solved.
void expect_right_answer(const std::string& suite, std::size_t index, double max_ratio = 0) {
  check_answer(suite_map(suite, index), true, max_ratio);
}

// The slowest and the unsolvable maps of the circle suites, which auto mode answers.
TEST(SuiteRegressions, HardCircleMaps) {
  expect_right_answer("paper-random", 51);   // unsolvable: the goal corner is closed off
  expect_right_answer("paper-random", 99);   // 200 circles, the slowest success
  expect_right_answer("paper-random", 89);   // 181 circles
  expect_right_answer("dense-overlap", 4);   // unsolvable
  expect_right_answer("dense-overlap", 27);  // unsolvable, random endpoints
}

// Maps that failed with earlier versions of auto mode and pass now.
TEST(SuiteRegressions, FormerFailures) {
  expect_right_answer("rooms", 1);       // doorway far from the straight line
  expect_right_answer("rooms", 7);       // was max_steps: a curve wandering off its leg
  expect_right_answer("rooms", 10);      // was step_size_too_small: route point by a wall's centre
  expect_right_answer("corridors", 1);   // turned serpentine
  expect_right_answer("corridors", 10);  // maze 4x5, corridor 1.04 m
  expect_right_answer("corridors", 36);  // maze 7x7
  expect_right_answer("mixed", 9);       // was collision
  expect_right_answer("mixed", 17);      // was collision
  expect_right_answer("dense-overlap", 0);  // was step_size_too_small
  expect_right_answer("rooms", 2);          // was step_size_too_small at a doorway
  expect_right_answer("mixed", 8);          // was step_size_too_small: no route with clearance
  expect_right_answer("mixed", 14, 1.25);   // was 3.04 times the optimum: a wide detour
  expect_right_answer("mixed", 22, 1.25);   // was 2.33 times the optimum
  expect_right_answer("mixed", 29);         // was step_size_too_small: models closing a gap
}

// Every map of every suite: a verified path on each solvable one, no_path_exists on
// each other (the bench's success table, as a test).
TEST(SuiteRegressions, EveryMapOfEverySuite) {
  for (const std::string& suite : suite_names())
    for (std::size_t i = 0; i < suite_size(suite); ++i) expect_right_answer(suite, i);
}

// Held-out maps (variant 1: the same generators, other seeds; nothing was tuned on
// them): never a wrong answer, and at most 2 of the solvable ones unsolved (1 in 320
// at the time of writing: mixed-036-v1, whose shortest path runs through a 0.5 mm gap).
TEST(SuiteRegressions, HeldOutMapsHaveNoWrongAnswers) {
  std::size_t unsolved = 0;
  for (const std::string& suite : suite_names())
    for (std::size_t i = 0; i < suite_size(suite); ++i)
      unsolved += !check_answer(suite_map(suite, i, 1), false);
  EXPECT_LE(unsolved, 2u);
}

}  // namespace
}  // namespace homotopath
