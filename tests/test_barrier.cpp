// Every no_path_exists comes with a barrier, and the barrier is checked here by code of
// its own (long double, its own rotation and distances): each pair of consecutive
// links overlaps at its witness, and the closed curve through the witnesses crosses
// the segment from start to goal an odd number of times.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "homotopath/barrier.hpp"
#include "homotopath/generators.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/suites.hpp"

namespace homotopath {
namespace {

using Real = long double;
struct P {
  Real x, y;
};

const Real kPiL = 3.141592653589793238462643383279502884L;

// Signed distance from q to the true (uninflated) obstacle, negative inside.
Real signed_distance(const Obstacle& o, P q) {
  const Real dx = q.x - o.center.x, dy = q.y - o.center.y;
  if (o.shape == ObstacleShape::circle) return std::hypot(dx, dy) - o.radius;
  const Real a = o.angle_deg * kPiL / 180;
  // The width lies along (cos a, sin a): counter-clockwise rotation.
  const Real u = dx * std::cos(a) + dy * std::sin(a), v = -dx * std::sin(a) + dy * std::cos(a);
  const Real ox = std::fabs(u) - o.size.x / 2, oy = std::fabs(v) - o.size.y / 2;
  const Real out = std::hypot(std::max(ox, Real(0)), std::max(oy, Real(0)));
  return out + std::min(std::max(ox, oy), Real(0));
}

bool strictly_inside(const Problem& p, const BarrierLink& l, P w) {
  if (l.obstacle >= 0)
    return signed_distance(p.obstacles[static_cast<std::size_t>(l.obstacle)], w) < p.robot_radius;
  const Bounds& b = *p.bounds;
  switch (l.side) {
    case BoundsSide::left: return w.x < b.min.x;
    case BoundsSide::bottom: return w.y < b.min.y;
    case BoundsSide::right: return w.x > b.max.x;
    case BoundsSide::top: return w.y > b.max.y;
    case BoundsSide::none: break;
  }
  return false;
}

int side_number(BoundsSide s) {
  return s == BoundsSide::left ? 0 : s == BoundsSide::bottom ? 1 : s == BoundsSide::right ? 2 : 3;
}

Real orientation(P a, P b, P c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Proper crossing of [p, q] with [s, g], a point on the line counting as its left.
int crosses(P p, P q, P s, P g) {
  const bool lp = orientation(s, g, p) >= 0, lq = orientation(s, g, q) >= 0;
  if (lp == lq) return 0;
  // Where the line s-g meets [p, q]: between s and g?
  const Real os = orientation(p, q, s), og = orientation(p, q, g);
  return (os > 0) != (og > 0) ? 1 : 0;
}

// The independent verdict: "" when the barrier is a valid certificate, else why not.
std::string barrier_fault(const Problem& p, const Barrier& barrier) {
  if (barrier.size() < 2) return "fewer than two links";
  const std::size_t n = barrier.size();
  const P s{p.start.x, p.start.y}, g{p.goal.x, p.goal.y};
  int parity = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const BarrierLink &l = barrier[i], &next = barrier[(i + 1) % n];
    if (l.obstacle < 0 && !p.bounds) return "a side of bounds the map has not";
    if (l.obstacle >= static_cast<long>(p.obstacles.size())) return "no such obstacle";
    const P w{l.witness.x, l.witness.y};
    if (l.obstacle < 0 && next.obstacle < 0) {
      // Two sides: they must be neighbours, which meet outside the bounds' corner.
      if ((side_number(l.side) - side_number(next.side) + 4) % 2 != 1)
        return "opposite sides linked";
      continue;
    }
    if (!strictly_inside(p, l, w) || !strictly_inside(p, next, w))
      return "link " + std::to_string(i) + " does not overlap the next at its witness";
    // The curve turns at each obstacle's centre: [previous witness, centre, witness].
    if (l.obstacle >= 0) {
      const Obstacle& o = p.obstacles[static_cast<std::size_t>(l.obstacle)];
      const BarrierLink& before = barrier[(i + n - 1) % n];
      const P c{o.center.x, o.center.y}, prev{before.witness.x, before.witness.y};
      parity += crosses(prev, c, s, g) + crosses(c, w, s, g);
    }
  }
  // A link that is an obstacle between a side and a side is covered above; the pieces
  // outside the bounds never meet the segment from start to goal, which lies inside.
  if (parity % 2 != 1) return "the curve does not separate start from goal";
  return "";
}

Problem walled_goal() {
  Problem p;
  p.start = {1, 1};
  p.goal = {7, 7};
  p.bounds = Bounds{{0, 0}, {10, 10}};
  // Eight circles round the goal, each overlapping the next.
  for (int k = 0; k < 8; ++k) {
    const Real a = k * kPiL / 4;
    p.obstacles.push_back(Obstacle::circle(
        {7 + 2 * static_cast<double>(std::cos(a)), 7 + 2 * static_cast<double>(std::sin(a))}, 0.9));
  }
  return p;
}

TEST(Barrier, ARingOfCirclesRoundTheGoalIsTheBarrier) {
  const Problem p = walled_goal();
  const PlanResult r = plan(p);
  ASSERT_EQ(r.reason, PlanReason::no_path_exists);
  EXPECT_EQ(barrier_fault(p, r.barrier), "");
  EXPECT_EQ(r.barrier.size(), 8u);
}

TEST(Barrier, AWallAcrossTheRoomUsesTheBounds) {
  Problem p;
  p.start = {1, 1};
  p.goal = {9, 9};
  p.bounds = Bounds{{0, 0}, {10, 10}};
  p.obstacles = {Obstacle::rectangle({5, 5}, {16, 0.5}, -45), Obstacle::circle({1.5, 8.5}, 1.2)};
  const PlanResult r = plan(p);
  ASSERT_EQ(r.reason, PlanReason::no_path_exists);
  EXPECT_EQ(barrier_fault(p, r.barrier), "");
  bool uses_bounds = false;
  for (const BarrierLink& l : r.barrier) uses_bounds |= l.obstacle < 0;
  EXPECT_TRUE(uses_bounds);
}

TEST(Barrier, BareRectanglesThatOnlyTouchFormNoLink) {
  // Two walls meeting corner to corner leave a point-wide gap; the barrier finder must
  // not link them, and no certificate is made up.
  Problem p;
  p.start = {1, 1};
  p.goal = {9, 9};
  p.bounds = Bounds{{0, 0}, {10, 10}};
  p.obstacles = {Obstacle::rectangle({2.5, 7.5}, {5, 1}), Obstacle::rectangle({7.5, 6.5}, {5, 1})};
  EXPECT_TRUE(find_barrier(p).empty());
}

TEST(Barrier, TheCheckerRejectsABrokenBarrier) {
  // The independent check can fail: a barrier with a link removed, or a wrong witness.
  const Problem p = walled_goal();
  Barrier b = plan(p).barrier;
  ASSERT_EQ(barrier_fault(p, b), "");
  Barrier missing = b;
  missing.erase(missing.begin() + 3);
  EXPECT_NE(barrier_fault(p, missing), "");
  Barrier moved = b;
  moved[2].witness = {0.5, 9.5};
  EXPECT_NE(barrier_fault(p, moved), "");
}

TEST(Barrier, EveryUnsolvableSuiteMapHasAValidBarrier) {
  int unsolvable = 0;
  for (const SuiteMap& m : all_suite_maps()) {
    const PlanResult r = plan(m.problem);
    if (r.reason != PlanReason::no_path_exists) continue;
    ++unsolvable;
    EXPECT_EQ(barrier_fault(m.problem, r.barrier), "") << m.name;
  }
  EXPECT_GT(unsolvable, 10);  // the suites hold unsolvable maps: not vacuous
}

TEST(Barrier, HeldOutUnsolvableMapsHaveValidBarriers) {
  int unsolvable = 0;
  for (const std::string& suite : suite_names())
    for (std::size_t i = 0; i < suite_size(suite); ++i)
      for (std::uint64_t variant : {1, 2, 3}) {
        const SuiteMap m = suite_map(suite, i, variant);
        const PlanResult r = plan(m.problem);
        if (r.reason != PlanReason::no_path_exists) continue;
        ++unsolvable;
        EXPECT_EQ(barrier_fault(m.problem, r.barrier), "") << m.name;
      }
  EXPECT_GT(unsolvable, 10);
}

// On a large map the barrier is looked for before the route search, whose proof that no
// path exists would build its whole graph (this map: 1.4 s; one of 10^5 circles: 17 s):
// the walled-off map is answered within the default budget, with a valid certificate.
TEST(Barrier, ALargeWalledOffMapIsAnsweredBeforeTheRouteSearch) {
  const Problem p = random_circles(RandomCirclesOptions::at_density_of_200(10000, 2));
  ASSERT_GT(p.obstacles.size(), kLargeMapObstacles);
  const PlanResult r = plan(p);
  ASSERT_EQ(r.reason, PlanReason::no_path_exists) << r.detail;
  EXPECT_EQ(barrier_fault(p, r.barrier), "");
  bool searched_a_route = false;
  for (const PhaseTime& phase : r.stats.phases) searched_a_route |= phase.phase == "route search";
  EXPECT_FALSE(searched_a_route);
  // The same map with a path: the barrier search finds none and the plan goes on.
  const Problem open = random_circles(RandomCirclesOptions::at_density_of_200(10000, 1));
  const PlanResult solved = plan(open);
  EXPECT_TRUE(solved.success()) << solved.detail;
}

TEST(Barrier, IsWrittenInTheResultFileAndReadBack) {
  Problem p = walled_goal();
  p.obstacles.push_back(Obstacle::rectangle({5, 1.5}, {0.5, 3.2}, 0));  // from the bottom side
  p.obstacles.push_back(Obstacle::rectangle({5, 4.2}, {0.5, 3}, 0));
  const PlanResult r = plan(p);
  ASSERT_EQ(r.reason, PlanReason::no_path_exists);
  const std::string json = io::result_to_json(r);
  EXPECT_NE(json.find("\"barrier\""), std::string::npos);
  const std::string path = testing::TempDir() + "barrier-result.json";
  std::ofstream(path) << json;
  const PlanResult back = io::read_result_file(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.barrier.size(), r.barrier.size());
  for (std::size_t i = 0; i < r.barrier.size(); ++i) {
    EXPECT_EQ(back.barrier[i].obstacle, r.barrier[i].obstacle);
    EXPECT_EQ(back.barrier[i].side, r.barrier[i].side);
    EXPECT_EQ(back.barrier[i].witness.x, r.barrier[i].witness.x);
    EXPECT_EQ(back.barrier[i].witness.y, r.barrier[i].witness.y);
  }
  EXPECT_EQ(barrier_fault(p, back.barrier), "");
}

TEST(Barrier, SidesOfTheBoundsAreWrittenByName) {
  Problem p;
  p.start = {1, 1};
  p.goal = {9, 9};
  p.bounds = Bounds{{0, 0}, {10, 10}};
  p.obstacles = {Obstacle::rectangle({5, 5}, {16, 0.5}, -45)};
  const PlanResult r = plan(p);
  ASSERT_EQ(r.reason, PlanReason::no_path_exists);
  EXPECT_EQ(barrier_fault(p, r.barrier), "");
  const std::string json = io::result_to_json(r);
  EXPECT_NE(json.find("\"bounds\": \""), std::string::npos) << json;
}

TEST(Barrier, TranslatedAndScaledMapsGetAValidBarrierInWorldUnits) {
  for (const double scale : {1e-9, 1.0, 1e9})
    for (const double shift : {0.0, 3e7}) {
      Problem p = walled_goal();
      // A shift of 3e7 map sizes: the map stays representable at every scale.
      const auto at = [&](Vec2d v) { return Vec2d{(v.x + shift) * scale, (v.y + shift) * scale}; };
      p.start = at(p.start);
      p.goal = at(p.goal);
      p.bounds = Bounds{at(p.bounds->min), at(p.bounds->max)};
      for (Obstacle& o : p.obstacles) {
        o.center = at(o.center);
        o.radius *= scale;
      }
      const PlanResult r = plan(p);
      ASSERT_EQ(r.reason, PlanReason::no_path_exists) << scale << " " << shift;
      EXPECT_EQ(barrier_fault(p, r.barrier), "") << scale << " " << shift;
    }
}

}  // namespace
}  // namespace homotopath
