// PlanOptions::time_limit_s binds every phase of a plan: validation, the obstacle models,
// the route search, widening, tracking and the exact check. Each test makes one phase
// outlast a small budget on a map built for it and checks the reason, the phase the
// detail names, and that the plan returned soon after the budget (a generous bound: these
// test the budget, not speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "homotopath/generators.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/shortest_path.hpp"
#include "planner/auto_mode/route_clearance.hpp"
#include "planner/deadline.hpp"

namespace homotopath {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Random circles at the density of maps/random-circles-200.json: radii in [0.002, 0.05]
// scaled by sqrt(200 / count).
Problem circles(int count, std::uint64_t seed = 1) {
  return random_circles(RandomCirclesOptions::at_density_of_200(count, seed));
}

// Random rotated rectangles, small and sparse (their models cost more than their checks).
Problem rectangles(int count) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.robot_radius = 1e-5;
  SplitMix64 rng(7);
  const double s = std::sqrt(200.0 / count);
  while (static_cast<int>(p.obstacles.size()) < count) {
    const Vec2d c{rng.uniform(0.05, 0.95), rng.uniform(0.05, 0.95)};
    p.obstacles.push_back(Obstacle::rectangle(
        c, {rng.uniform(0.002, 0.01) * s, rng.uniform(0.001, 0.004) * s}, rng.uniform(0, 180)));
  }
  return p;
}

bool names_phase(const PlanResult& r, const std::string& phase) {
  return r.detail.find("ran out in the " + phase + " phase") != std::string::npos;
}

TEST(TimeLimit, ValidationPhase) {
  const Problem p = circles(20000);
  PlanOptions o;
  o.time_limit_s = 1e-9;  // over before validation ends
  const auto t = Clock::now();
  const PlanResult r = plan(p, {}, o);
  EXPECT_LT(seconds_since(t), 0.5);
  EXPECT_EQ(r.reason, PlanReason::time_limit);
  EXPECT_TRUE(names_phase(r, "validation")) << r.detail;
  EXPECT_FALSE(r.success());
  ASSERT_FALSE(r.stats.phases.empty());
  EXPECT_EQ(r.stats.phases.front().phase, "validation");
}

TEST(TimeLimit, ModelPhase) {
  // The models of rotated rectangles (a Newton solve each, then their protrusion) cost
  // far more than their validation: a budget of a few validations ends in the models.
  const Problem p = rectangles(200000);
  double validation_s = 1e300;
  for (int i = 0; i < 3; ++i) {
    const auto t = Clock::now();
    validate(p, {});
    validation_s = std::min(validation_s, seconds_since(t));
  }
  PlanOptions o;
  o.time_limit_s = 3 * validation_s + 0.002;
  const auto t = Clock::now();
  const PlanResult r = plan(p, {}, o);
  EXPECT_LT(seconds_since(t), o.time_limit_s + 0.5);
  EXPECT_EQ(r.reason, PlanReason::time_limit);
  EXPECT_TRUE(names_phase(r, "model")) << r.detail << " (budget " << o.time_limit_s << " s)";
}

TEST(TimeLimit, BarrierPhase) {
  // 10^5 circles: validation and models take a few milliseconds, the barrier search,
  // which comes first on a large map, about 90.
  const Problem p = circles(100000);
  PlanOptions o;
  o.time_limit_s = 0.05;
  const auto t = Clock::now();
  const PlanResult r = plan(p, {}, o);
  EXPECT_LT(seconds_since(t), 0.5);
  EXPECT_EQ(r.reason, PlanReason::time_limit);
  EXPECT_TRUE(names_phase(r, "barrier")) << r.detail;
}

TEST(TimeLimit, RouteSearchPhase) {
  // 30000 circles: the shortest route's search takes seconds (weight 1; the default
  // large-map weight finds one in about 0.1 s), validation and models milliseconds.
  const Problem p = circles(30000);
  PlannerParameters k;
  k.large_map_route_weight = 1;
  PlanOptions o;
  o.time_limit_s = 0.1;
  const auto t = Clock::now();
  const PlanResult r = plan(p, k, o);
  EXPECT_LT(seconds_since(t), 0.6);
  EXPECT_EQ(r.reason, PlanReason::time_limit);
  EXPECT_TRUE(names_phase(r, "route search")) << r.detail;
}

TEST(TimeLimit, ShortestPathStopsAtItsDeadline) {
  const Problem p = circles(100000);
  ShortestPathOptions o;
  o.deadline = Clock::now() + std::chrono::milliseconds(20);
  const auto t = Clock::now();
  const ShortestPath sp = shortest_path(p, o);
  EXPECT_LT(seconds_since(t), 0.5);
  EXPECT_TRUE(sp.timed_out);
  EXPECT_FALSE(sp.exists);
}

TEST(TimeLimit, WideningStopsAtItsDeadline) {
  // A long route among many circles, widened towards a large target (every point
  // looks at thousands of circles): a deadline already passed leaves it as it was.
  const Problem p = circles(5000);
  const ShortestPath sp = shortest_path(p);
  ASSERT_TRUE(sp.exists);
  const auto t = Clock::now();
  const std::vector<Vec2d> kept =
      widen_route(p, sp.polyline, 0.3, detail::Deadline(Clock::now(), 1e-9));
  const double kept_s = seconds_since(t);
  const auto t_full = Clock::now();
  const std::vector<Vec2d> widened = widen_route(p, sp.polyline, 0.3);
  const double full_s = seconds_since(t_full);
  ASSERT_EQ(kept.size(), sp.polyline.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].x, sp.polyline[i].x);
    EXPECT_EQ(kept[i].y, sp.polyline[i].y);
  }
  std::size_t moved = 0;  // without the deadline the points move
  for (std::size_t i = 0; i < widened.size(); ++i)
    moved += widened[i].x != sp.polyline[i].x || widened[i].y != sp.polyline[i].y;
  EXPECT_GT(moved, 0u);
  EXPECT_LT(kept_s, 0.5 * full_s + 0.005);
}

TEST(TimeLimit, AutoTrackingPhase) {
  // Each traced step takes 5 ms (the step callback sleeps): tracking outlasts 0.1 s.
  const Problem p = circles(200, 74);
  PlanOptions o;
  o.time_limit_s = 0.1;
  o.on_step = [](const StepRecord<double>&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  };
  const auto t = Clock::now();
  const PlanResult r = plan(p, {}, o);
  EXPECT_LT(seconds_since(t), 0.6);
  EXPECT_EQ(r.reason, PlanReason::time_limit);
  EXPECT_TRUE(names_phase(r, "tracking")) << r.detail;
}

TEST(TimeLimit, PaperTrackingPhase) {
  // Paper mode evaluates every obstacle at every step: 100000 tiny circles of tiny
  // repulsion away from the diagonal make each step of the near-straight curve long
  // (a fixed radius of 0.002: about 700 steps), and the clock is read at every step.
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  SplitMix64 rng(3);
  for (int i = 0; i < 100000; ++i)
    p.obstacles.push_back(
        Obstacle::circle({rng.uniform(0.6, 1), rng.uniform(0, 0.3)}, 1e-4, 1e-12));
  PlannerParameters k = PlannerParameters::paper_mode();
  k.variable_radius = false;
  k.r0 = 0.002;
  PlanOptions o;
  o.time_limit_s = 0.1;
  const auto t = Clock::now();
  const PlanResult r = plan(p, k, o);
  EXPECT_LT(seconds_since(t), 0.6);
  EXPECT_EQ(r.reason, PlanReason::time_limit) << r.detail;
  EXPECT_TRUE(names_phase(r, "tracking")) << r.detail;
  EXPECT_GT(r.stats.steps, 0);
}

TEST(TimeLimit, ExactCheckPhase) {
  // One leg: the route is the straight segment past a circle. The step that reaches the
  // goal (lambda = 1) sleeps past the budget, so the budget is over when the exact
  // check would begin: the path is returned unchecked, not as a success.
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.obstacles = {Obstacle::circle({0.3, 0.7}, 0.1)};
  PlanOptions o;
  o.time_limit_s = 0.05;
  o.on_step = [](const StepRecord<double>& rec) {
    if (rec.accepted && rec.point.lambda >= 1 - 1e-9)
      std::this_thread::sleep_for(std::chrono::milliseconds(80));
  };
  const PlanResult r = plan(p, {}, o);
  EXPECT_EQ(r.reason, PlanReason::time_limit);
  EXPECT_TRUE(names_phase(r, "exact check")) << r.detail;
  EXPECT_FALSE(r.success());
  EXPECT_FALSE(r.path.empty());
  // The same plan with time to spare passes the check.
  o.time_limit_s = 5;
  EXPECT_TRUE(plan(p, {}, o).success());
}

TEST(TimeLimit, HugeLimitMeansNone) {
  // 1e10 s in steady_clock ticks overflows 64 bits: such a budget is no budget.
  const detail::Deadline d(Clock::now(), 1e10);
  EXPECT_FALSE(d.limited());
  EXPECT_FALSE(d.passed());
  EXPECT_FALSE(detail::Deadline(Clock::now(), detail::Deadline::kLongestLimitS).limited());
  EXPECT_TRUE(detail::Deadline(Clock::now(), 1).limited());
  PlanOptions o;
  o.time_limit_s = 1e10;
  const PlanResult r = plan(circles(200, 74), {}, o);
  EXPECT_TRUE(r.success()) << to_string(r.reason) << ": " << r.detail;
}

TEST(TimeLimit, PhasesAddUpToThePlan) {
  const PlanResult r = plan(circles(1000), {}, {});
  ASSERT_TRUE(r.success()) << r.detail;
  double sum = 0;
  std::vector<std::string> names;
  for (const PhaseTime& t : r.stats.phases) {
    EXPECT_GE(t.ms, 0);
    sum += t.ms;
    names.push_back(t.phase);
  }
  // Auto mode's tracking is its legs, failed legs (when a leg failed) and blends.
  std::vector<std::string> expected{"validation", "model", "route search", "widening"};
  for (const std::string& phase : names)
    if (phase == "legs" || phase == "failed legs") expected.push_back(phase);
  expected.insert(expected.end(), {"blends", "exact check"});
  EXPECT_EQ(names, expected);
  EXPECT_NE(std::find(names.begin(), names.end(), "legs"), names.end());
  EXPECT_LE(sum, r.stats.time_ms * (1 + 1e-9));
  EXPECT_GE(sum, 0.8 * r.stats.time_ms);
}

}  // namespace
}  // namespace homotopath

namespace homotopath {
namespace {

// PlanOptions::should_stop ends a plan as the budget does, in the phase it is asked in:
// the route search of a large map, and paper mode's tracking.
TEST(ShouldStop, EndsThePlanInThePhaseItIsAskedIn) {
  Problem room;
  room.start = {0.02, 0.02};
  room.goal = {0.98, 0.98};
  room.bounds = Bounds{{0, 0}, {1, 1}};
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j)
      if ((i + j) % 3 == 0)
        room.obstacles.push_back(Obstacle::circle({0.05 + i * 0.015, 0.05 + j * 0.015}, 0.004));
  int asked = 0;
  PlanOptions options;
  options.time_limit_s = 0;  // no clock budget: only the predicate
  options.should_stop = [&asked] { return ++asked > 3; };
  const PlanResult r = plan(room, {}, options);
  EXPECT_EQ(r.reason, PlanReason::time_limit) << r.detail;
  EXPECT_GT(asked, 3);
  EXPECT_FALSE(r.success());
  // Never true: the plan is the plan without it, bit for bit.
  PlanOptions never;
  never.time_limit_s = 0;
  never.should_stop = [] { return false; };
  const PlanResult a = plan(room, {}, never), b = plan(room, {}, PlanOptions{});
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  // Paper mode: asked while tracking.
  Problem corridor;
  corridor.start = {0, 0};
  corridor.goal = {1, 1};
  corridor.obstacles = {Obstacle::circle({0.5, 0.5}, 0.1, 1e-3)};
  // True once tracking has taken a step (on_step): the stop must come from tracking.
  long tracked = 0;
  PlanOptions paper_options;
  paper_options.time_limit_s = 0;
  paper_options.on_step = [&tracked](const StepRecord<double>&) { ++tracked; };
  paper_options.should_stop = [&tracked] { return tracked > 20; };
  const PlanResult p = plan(corridor, PlannerParameters::paper_mode(), paper_options);
  EXPECT_EQ(p.reason, PlanReason::time_limit) << p.detail;
  EXPECT_NE(p.detail.find("tracking"), std::string::npos) << p.detail;
  EXPECT_LT(p.stats.steps, 40);  // stopped within a poll stride of the 20th step
}

}  // namespace
}  // namespace homotopath
