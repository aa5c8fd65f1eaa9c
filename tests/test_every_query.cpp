// Queries in every direction, and maps at every position and size: the planner's
// answer must not depend on the start-goal line's slope, nor on where the map lies or
// how large it is, and the exact check must be exact (or refuse) at every scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "homotopath/bug2.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "homotopath/suites.hpp"
#include "independent_assertions.hpp"

namespace homotopath {
namespace {

constexpr double kPi = 3.14159265358979323846;

Problem ring_map_with_circle() {
  Problem p;
  p.name = "circle";
  p.bounds = Bounds{{0, 0}, {10, 10}};
  p.obstacles = {Obstacle::circle({5, 5}, 1.5)};
  return p;
}

// Not symmetric under any rotation or mirror: a 30-degree rectangle and a circle.
Problem ring_map_with_rectangle() {
  Problem p;
  p.name = "rectangle";
  p.bounds = Bounds{{0, 0}, {10, 10}};
  p.robot_radius = 0.1;
  p.obstacles = {Obstacle::rectangle({5, 5}, {3, 1.2}, 30), Obstacle::circle({6.2, 3.4}, 0.5)};
  return p;
}

Problem shipped(const std::string& name) {
  return io::read_map_file(std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/" + name).problem;
}

bool free_point(const Problem& p, Vec2d q) {
  if (p.bounds && (q.x <= p.bounds->min.x || q.x >= p.bounds->max.x || q.y <= p.bounds->min.y ||
                   q.y >= p.bounds->max.y))
    return false;
  for (const Obstacle& o : p.obstacles)
    if (point_distance(q, o) - p.robot_radius < 1e-6) return false;
  return true;
}

// The start and goal on a ring about `centre`, at `deg` and opposite.
Problem query(Problem p, Vec2d centre, double reach, double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  p.start = {centre.x + reach * c, centre.y + reach * s};
  p.goal = {centre.x - reach * c, centre.y - reach * s};
  return p;
}

struct SweepMap {
  Problem map;
  Vec2d centre;
  double reach;
};

std::vector<SweepMap> sweep_maps() {
  return {{ring_map_with_circle(), {5, 5}, 4.2},
          {ring_map_with_rectangle(), {5, 5}, 4.0},
          {shipped("indoor-room.json"), {10, 10}, 6.5}};
}

// Every query of a solvable map answered, in auto mode and by Bug2, with a path that
// passes the exact check; an unsolvable one answered no_path_exists.
void expect_answered(const Problem& q, const std::string& what, int& solvable) {
  SCOPED_TRACE(what);
  if (!free_point(q, q.start) || !free_point(q, q.goal)) return;
  const bool exists = shortest_path(q).exists;
  solvable += exists;
  PlanResult r;
  ASSERT_NO_THROW(r = plan(q)) << what;
  if (exists) {
    EXPECT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
    if (r.success()) {
      EXPECT_TRUE(independent::independently_valid(q, r.path));
    }
  } else {
    EXPECT_EQ(r.reason, PlanReason::no_path_exists);
  }
  Bug2Result b;
  ASSERT_NO_THROW(b = bug2(q)) << what;
  if (exists) {
    EXPECT_TRUE(b.success()) << to_string(b.status) << ": " << b.detail;
    if (b.success()) {
      EXPECT_TRUE(independent::independently_valid(q, b.path));
    }
  } else {
    EXPECT_FALSE(b.success());
  }
}

TEST(EveryDirection, AutoModeAndBug2AnswerEveryDirectionFromZeroTo359Degrees) {
  for (const SweepMap& m : sweep_maps()) {
    int solvable = 0;
    for (int deg = 0; deg < 360; ++deg)
      expect_answered(query(m.map, m.centre, m.reach, deg),
                      m.map.name + " at " + std::to_string(deg) + " deg", solvable);
    // The sweep is not vacuous: most directions have free ends and a path.
    EXPECT_GT(solvable, 250) << m.map.name;
    std::cout << "[ sweep    ] " << m.map.name << ": 360 directions, " << solvable
              << " with free ends and a path, each answered by auto mode and Bug2 as checked\n";
  }
}

// A held-out map seen another way: start and goal swapped, mirrored left to right or top
// to bottom, or with the axes swapped (a rectangle's angle follows each).
Problem seen(const Problem& p, int view) {
  const Bounds box = p.bounds ? *p.bounds : Bounds{{0, 0}, {1, 1}};
  const auto point = [&](Vec2d v) -> Vec2d {
    switch (view) {
      case 1: return {box.min.x + box.max.x - v.x, v.y};
      case 2: return {v.x, box.min.y + box.max.y - v.y};
      case 3: return {v.y, v.x};
      default: return v;
    }
  };
  Problem q = p;
  if (view == 0) std::swap(q.start, q.goal);
  q.start = point(q.start);
  q.goal = point(q.goal);
  if (p.bounds) {
    const Vec2d a = point(p.bounds->min), b = point(p.bounds->max);
    q.bounds =
        Bounds{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
  }
  for (Obstacle& o : q.obstacles) {
    o.center = point(o.center);
    if (view == 1 || view == 2) o.angle_deg = -o.angle_deg;
    if (view == 3) o.angle_deg = 90 - o.angle_deg;
  }
  return q;
}

// The solvable views auto mode does not answer: mixed-056-v1 with start and goal swapped
// (a straight leg of its route, which is not split, fails with collision after 4 splits).
const std::string kKnownFailures[] = {"mixed-056-v1 view 0"};

TEST(EveryDirection, HeldOutMapsSwappedMirroredAndTransposedAreAnswered) {
  int queries = 0, solvable = 0, failed = 0;
  for (const std::string& suite : suite_names())
    for (std::size_t i = 0; i < suite_size(suite); ++i) {
      const Problem map = suite_map(suite, i, 1).problem;
      for (int view = 0; view < 4; ++view) {
        const Problem q = seen(map, view);
        ++queries;
        SCOPED_TRACE(map.name + " view " + std::to_string(view));
        const bool exists = shortest_path(q).exists;
        solvable += exists;
        const PlanResult r = plan(q);
        const std::string name = map.name + " view " + std::to_string(view);
        const bool known = std::find(std::begin(kKnownFailures), std::end(kKnownFailures), name) !=
                           std::end(kKnownFailures);
        if (exists) {
          // A known failure must still fail (else the list is out of date), unvalidated.
          EXPECT_EQ(r.success(), !known) << to_string(r.reason) << ": " << r.detail;
          failed += !r.success();
          if (r.success()) {
            EXPECT_TRUE(independent::independently_valid(q, r.path));
          }
        } else {
          EXPECT_EQ(r.reason, PlanReason::no_path_exists);
        }
      }
    }
  EXPECT_GT(solvable, queries / 2);
  std::cout << "[ views    ] " << queries << " queries on held-out maps, " << solvable
            << " solvable, " << solvable - failed << " answered with a valid path\n";
}

TEST(EveryDirection, ExactDiagonalsAndAxesAreAnswered) {
  // Slope -1 (the paper's L1 through the goal for m1 = 1 in paper mode), +1 and the axes,
  // with coordinates that make the slopes exact.
  const std::vector<std::pair<Vec2d, Vec2d>> queries = {
      {{1, 9}, {9, 1}}, {{9, 1}, {1, 9}}, {{1, 1}, {9, 9}}, {{9, 9}, {1, 1}},
      {{1, 5}, {9, 5}}, {{9, 5}, {1, 5}}, {{5, 1}, {5, 9}}, {{5, 9}, {5, 1}}};
  for (const Problem& map : {ring_map_with_circle(), ring_map_with_rectangle()}) {
    int solvable = 0;
    for (const auto& [start, goal] : queries) {
      Problem q = map;
      q.start = start;
      q.goal = goal;
      expect_answered(q, map.name, solvable);
    }
    EXPECT_EQ(solvable, static_cast<int>(queries.size())) << map.name;
  }
}

TEST(EveryDirection, PaperModeStillRefusesAStartOnL1) {
  // Eq. 30 divides by zero there: the rule stays, for paper mode only.
  Problem q = ring_map_with_circle();
  q.start = {1, 9};
  q.goal = {9, 1};
  try {
    plan(q, PlannerParameters::paper_mode());
    FAIL() << "a start on L1 was accepted in paper mode";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "planner.m1");
  }
  EXPECT_NO_THROW(validate(q, PlannerParameters{}));
}

// ---- translation and scale -------------------------------------------------------

Problem transformed(const Problem& p, double scale, Vec2d shift) {
  const auto point = [&](Vec2d v) { return Vec2d{v.x * scale + shift.x, v.y * scale + shift.y}; };
  Problem q = p;
  q.start = point(p.start);
  q.goal = point(p.goal);
  q.robot_radius = p.robot_radius * scale;
  if (p.bounds) q.bounds = Bounds{point(p.bounds->min), point(p.bounds->max)};
  for (Obstacle& o : q.obstacles) {
    o.center = point(o.center);
    o.radius *= scale;
    o.size = o.size * scale;
  }
  return q;
}

std::vector<Problem> invariance_queries() {
  std::vector<Problem> out;
  for (const SweepMap& m : sweep_maps())
    for (int deg : {0, 45, 100, 135, 200, 290}) {
      Problem q = query(m.map, m.centre, m.reach, deg);
      if (free_point(q, q.start) && free_point(q, q.goal)) out.push_back(q);
    }
  Problem room = shipped("indoor-room.json");
  out.push_back(room);
  Problem unsolvable = ring_map_with_circle();  // the goal walled in by four rectangles
  unsolvable.obstacles.push_back(Obstacle::rectangle({8, 6.5}, {3, 0.4}));
  unsolvable.obstacles.push_back(Obstacle::rectangle({8, 9.5}, {3, 0.4}));
  unsolvable.obstacles.push_back(Obstacle::rectangle({6.5, 8}, {0.4, 3}));
  unsolvable.obstacles.push_back(Obstacle::rectangle({9.5, 8}, {0.4, 3}));
  unsolvable.start = {1, 1};
  unsolvable.goal = {8, 8};
  out.push_back(unsolvable);
  return out;
}

std::string verdict(const Problem& q, const PlannerParameters& k) {
  const PlanResult r = plan(q, k);
  if (r.success() && !independent::verify_path(q, r.path).valid()) return "false success";
  return to_string(r.reason);
}

void expect_same_verdicts(double scale, Vec2d shift) {
  const std::string what = "scale " + std::to_string(scale) + ", shift (" +
                           std::to_string(shift.x) + ", " + std::to_string(shift.y) + ")";
  SCOPED_TRACE(what);
  for (const Problem& q : invariance_queries()) {
    const std::string expected = verdict(q, {});
    EXPECT_EQ(verdict(transformed(q, scale, shift), {}), expected) << q.name;
  }
}

TEST(EveryPosition, TranslatedMapsGetTheSameVerdicts) {
  for (double t : {1e3, 1e6, 2e7, 3e7, 3e8, 1e9, 1e10, 1e12, -1e9, -1e12}) {
    expect_same_verdicts(1, {t, t});
    expect_same_verdicts(1, {t, -t / 3});
  }
}

TEST(EveryScale, ScaledMapsGetTheSameVerdicts) {
  for (double s : {1e-12, 1e-9, 1e-6, 1e-3, 0.37, 3.3, 1e3, 1e6, 1e9, 1e12})
    expect_same_verdicts(s, {0, 0});
}

TEST(EveryScale, ExtremeScalesGetTheSameVerdicts) {
  for (double s : {1e-170, 1e-100, 1e-60, 1e80, 1e150, 1e200}) expect_same_verdicts(s, {0, 0});
  expect_same_verdicts(1e100, {3e105, -2e104});
}

TEST(EveryScale, PaperModeVerdictsDoNotDependOnPositionOrScale) {
  const Problem room = shipped("indoor-room.json");
  const PlannerParameters paper = PlannerParameters::paper_mode();
  const std::string expected = verdict(room, paper);
  EXPECT_EQ(expected, "goal_reached");
  for (double s : {1e-150, 1e-12, 1e12, 1e200})
    EXPECT_EQ(verdict(transformed(room, s, {0, 0}), paper), expected) << s;
  for (double t : {3e7, 1e12, -1e9})
    EXPECT_EQ(verdict(transformed(room, 1, {t, t}), paper), expected) << t;
}

TEST(EveryPosition, AMapThirtyMillionUnitsFromTheOriginIsPlanned) {
  Problem p;
  p.start = {30000000, 30000000};
  p.goal = {30000001, 30000001};
  p.obstacles = {Obstacle::circle({30000000.5, 30000000.5}, 0.1)};
  const PlanResult r = plan(p);
  EXPECT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
  EXPECT_TRUE(independent::independently_valid(p, r.path));
}

// ---- the exact check at large coordinates ------------------------------------------

TEST(ExactCheckAtEveryScale, ASegmentThroughAHugeCircleCollides) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1e154, 1e154};
  p.obstacles = {Obstacle::circle({5e153, 5e153}, 1e153)};
  const PathCheck c = check_path(p, {p.start, p.goal});
  EXPECT_FALSE(c.ok);
  EXPECT_FALSE(c.collision_free);
  EXPECT_DOUBLE_EQ(c.min_clearance, -1e153);
  EXPECT_FALSE(path_is_clear(p, {p.start, p.goal}));
}

TEST(ExactCheckAtEveryScale, ThePaperModeCurveThroughACircleAt1e160IsNoSuccess) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1e160, 1e160};
  p.obstacles = {Obstacle::circle({5e159, 5e159}, 1e157, 1e-12)};
  const PlanResult r = plan(p, PlannerParameters::paper_mode());
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.reason, PlanReason::collision);
  EXPECT_TRUE(std::isfinite(r.length));
  EXPECT_LT(r.min_clearance, 0);
  // Auto mode goes round it.
  const PlanResult a = plan(p);
  EXPECT_TRUE(a.success()) << to_string(a.reason) << ": " << a.detail;
  EXPECT_TRUE(independent::independently_valid(p, a.path));
  EXPECT_LT(a.length / 1.4142135623730951e160, 1.01);
}

TEST(ExactCheckAtEveryScale, ClearancesAreScaledExactly) {
  // The same geometry at 2^-500, 1 and 2^500: the clearance scales with it, exactly.
  for (int e : {-500, 0, 500}) {
    const double s = std::ldexp(1.0, e);
    Problem p;
    p.start = {0, 0};
    p.goal = {4 * s, 0};
    p.obstacles = {Obstacle::circle({2 * s, 1.5 * s}, s),
                   Obstacle::rectangle({2 * s, -3 * s}, {2 * s, 2 * s}, 30)};
    const PathCheck c = check_path(p, {p.start, p.goal});
    EXPECT_TRUE(c.ok) << e;
    EXPECT_EQ(c.min_clearance, 0.5 * s) << e;
  }
}

TEST(ExactCheckAtEveryScale, AVertexBeyondTheSupportedRangeFailsUnchecked) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  const PathCheck c = check_path(p, {{0, 0}, {1e305, 0}, {1, 1}});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.message.find("vertex 1"), std::string::npos) << c.message;
  EXPECT_FALSE(path_is_clear(p, {{0, 0}, {1e305, 0}, {1, 1}}));
  // A NaN clearance is no clearance.
  EXPECT_FALSE(check_path(p, {{0, 0}, {std::nan(""), 0}, {1, 1}}).ok);
}

TEST(SupportedRange, ValuesBeyondItAreRefusedNamingTheField) {
  const auto field_of = [](const Problem& p) -> std::string {
    try {
      validate(p, {});
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return "(none)";
  };
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.obstacles = {Obstacle::circle({0.5, 0.2}, 0.1)};
  EXPECT_EQ(field_of(p), "(none)");
  Problem bad = p;
  bad.obstacles[0].center.x = 2e300;
  EXPECT_EQ(field_of(bad), "obstacles[0].center[0]");
  bad = p;
  bad.bounds = Bounds{{0, 0}, {1, 1}};
  bad.obstacles[0].radius = 1e-160;
  EXPECT_EQ(field_of(bad), "obstacles[0].radius");
  // Without bounds the map is the obstacle alone; the start and goal make it too large.
  bad.bounds.reset();
  EXPECT_EQ(field_of(bad), "start");
  bad = p;
  bad.goal = {1e301, 0};
  EXPECT_EQ(field_of(bad), "goal[0]");
  bad = p;
  bad.goal = {1e-155, 0};
  bad.obstacles[0] = Obstacle::circle({0.5, 0.2}, 0.1);
  EXPECT_EQ(field_of(bad), "goal");
  bad = p;
  bad.robot_radius = 1e-200;
  EXPECT_EQ(field_of(bad), "robot_radius");
  // A map at 1e-170 is in range: its start is not "inside an obstacle".
  EXPECT_EQ(field_of(transformed(p, 1e-170, {0, 0})), "(none)");
  EXPECT_EQ(field_of(transformed(p, 1e200, {0, 0})), "(none)");
}

TEST(EveryScale, APreparedWorldPlansAsPlanDoesAtEveryScale) {
  const Problem room = shipped("indoor-room.json");
  for (double s : {1e-150, 1e-12, 1.0, 1e12, 1e200}) {
    const Problem q = transformed(room, s, {0, 0});
    const PreparedWorld world(q);
    const PlanResult a = world.plan(q.start, q.goal), b = plan(q);
    ASSERT_EQ(a.path.size(), b.path.size()) << s;
    for (std::size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_EQ(a.path[i].x, b.path[i].x) << s << " at " << i;
      EXPECT_EQ(a.path[i].y, b.path[i].y) << s << " at " << i;
    }
    EXPECT_TRUE(a.success()) << s;
  }
}

}  // namespace
}  // namespace homotopath

namespace homotopath {
namespace {

TEST(SupportedRange, AWallThinnerThanThePlannersResolutionIsRefused) {
  // A box of walls round the goal: at 1e-9 of the map's size the route search would
  // step through them; at 2e-7 it sees them and answers no_path_exists.
  const auto walled = [](double thickness) {
    Problem p;
    p.start = {0.1, 0.1};
    p.goal = {0.8, 0.8};
    p.bounds = Bounds{{0, 0}, {1, 1}};
    p.obstacles = {Obstacle::rectangle({0.8, 0.7}, {0.2, thickness}),
                   Obstacle::rectangle({0.8, 0.9}, {0.2, thickness}),
                   Obstacle::rectangle({0.7, 0.8}, {thickness, 0.2}),
                   Obstacle::rectangle({0.9, 0.8}, {thickness, 0.2})};
    return p;
  };
  try {
    plan(walled(1e-9));
    FAIL() << "a wall of 1e-9 was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "obstacles[0].size[1]");
  }
  EXPECT_EQ(plan(walled(2e-7)).reason, PlanReason::no_path_exists);
  // The robot's radius thickens a thin wall: accepted.
  Problem robot = walled(1e-9);
  robot.robot_radius = 0.001;
  EXPECT_EQ(plan(robot).reason, PlanReason::no_path_exists);
}

TEST(SupportedRange, AutoModeRefusesTheSlopeMinusOne) {
  Problem p = ring_map_with_circle();
  p.start = {1, 5};
  p.goal = {9, 5};
  PlannerParameters k;
  k.m1 = -1;
  try {
    plan(p, k);
    FAIL() << "m1 = -1 was accepted in auto mode";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "planner.m1");
  }
}

}  // namespace
}  // namespace homotopath

namespace homotopath {
namespace {

TEST(SupportedRange, AHugeTimeLimitMeansNoneForBug2) {
  Problem p = ring_map_with_circle();
  p.start = {1, 5};
  p.goal = {9, 5};
  Bug2Options options;
  options.time_limit_s = 1e10;  // beyond steady_clock's range: no overflow, no limit
  EXPECT_TRUE(bug2(p, options).success());
}

}  // namespace
}  // namespace homotopath

namespace homotopath {
namespace {

TEST(EveryScale, Bug2AnswersAtEveryPositionAndSize) {
  // Bug2 walks in the map's frame too: at 1e12 from the origin its hit point landed on
  // the circle (clearance 0), and at 1e250 its distances overflowed (check_failed).
  for (const double scale : {1e-150, 1e-12, 1.0, 1e12, 1e150, 1e250})
    for (const double shift : {0.0, 3e7, 1e12}) {  // in map sizes of 10
      Problem p = ring_map_with_circle();
      p.start = {1, 5};
      p.goal = {9, 5};
      const Problem q = transformed(p, scale, {shift * scale, shift * scale});
      const Bug2Result r = bug2(q);
      EXPECT_TRUE(r.success()) << scale << " " << shift << ": " << r.detail;
      if (r.success()) {
        EXPECT_TRUE(independent::independently_valid(q, r.path)) << scale << " " << shift;
      }
    }
}

}  // namespace
}  // namespace homotopath
