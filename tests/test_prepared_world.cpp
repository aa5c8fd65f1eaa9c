// PreparedWorld: a map checked and modelled once, planned on many times. Its plans are
// those of plan() bit for bit; the map's errors come at construction, a query's at plan().
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "homotopath/planner.hpp"
#include "homotopath/suites.hpp"

namespace homotopath {
namespace {

void expect_same_plan(const PlanResult& a, const PlanResult& b, const std::string& what) {
  EXPECT_EQ(a.success(), b.success()) << what;
  EXPECT_EQ(a.reason, b.reason) << what;
  EXPECT_EQ(a.stats.steps, b.stats.steps) << what;
  EXPECT_EQ(a.stats.newton_iterations, b.stats.newton_iterations) << what;
  EXPECT_EQ(a.legs, b.legs) << what;
  ASSERT_EQ(a.path.size(), b.path.size()) << what;
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x) << what << " point " << i;
    EXPECT_EQ(a.path[i].y, b.path[i].y) << what << " point " << i;
  }
  EXPECT_EQ(a.lambda, b.lambda) << what;
  ASSERT_EQ(a.model.size(), b.model.size()) << what;
  for (std::size_t i = 0; i < a.model.size(); ++i) {
    EXPECT_EQ(a.model[i].alpha, b.model[i].alpha) << what;
    EXPECT_EQ(a.model[i].beta, b.model[i].beta) << what;
    EXPECT_EQ(a.model[i].radius, b.model[i].radius) << what;
  }
}

PlanOptions generous() {
  PlanOptions o;
  o.time_limit_s = 60;  // sanitizer builds are slow
  return o;
}

// Every suite's first maps, each planned forwards and backwards on one PreparedWorld.
TEST(PreparedWorld, PlansBitForBitAsPlanDoes) {
  int compared = 0;
  for (const std::string& suite : suite_names()) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Problem p = suite_map(suite, i).problem;
      const PreparedWorld world(p);
      for (const bool backwards : {false, true}) {
        Problem q = p;
        if (backwards) std::swap(q.start, q.goal);
        const std::string what = suite + "-" + std::to_string(i) + (backwards ? " backwards" : "");
        expect_same_plan(world.plan(q.start, q.goal, generous()), plan(q, {}, generous()), what);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 40);
}

TEST(PreparedWorld, PaperModeToo) {
  const Problem p = suite_map("rooms", 1).problem;
  const PlannerParameters paper = PlannerParameters::paper_mode();
  const PreparedWorld world(p, paper);
  EXPECT_EQ(world.parameters().mode, PlannerMode::paper);
  expect_same_plan(world.plan(p.start, p.goal), plan(p, paper), "rooms-001, paper mode");
}

TEST(PreparedWorld, ChecksTheMapOnceAndEachQuery) {
  Problem p = suite_map("rooms", 0).problem;
  Problem bad = p;
  bad.obstacles[1].shape = ObstacleShape::circle;
  bad.obstacles[1].radius = -1;
  try {
    const PreparedWorld world(bad);
    FAIL() << "a negative radius was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "obstacles[1].radius");
  }
  PlannerParameters same_slopes;
  same_slopes.m2 = same_slopes.m1;
  EXPECT_THROW(PreparedWorld(p, same_slopes), InvalidInput);

  // The world's own start and goal are not looked at.
  Problem anywhere = p;
  anywhere.start = anywhere.goal = {1e300, -1e300};
  const PreparedWorld world(anywhere);
  const auto field_of = [&world](Vec2d start, Vec2d goal) -> std::string {
    try {
      world.plan(start, goal);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return "accepted";
  };
  const Obstacle& o = p.obstacles[0];  // an outer wall
  EXPECT_EQ(field_of(o.center, p.goal), "start");
  EXPECT_EQ(field_of(p.start, o.center), "goal");
  EXPECT_EQ(field_of(p.start, {-100, 5}), "goal");  // outside the bounds
  EXPECT_EQ(field_of(p.start, p.start), "goal");
  EXPECT_EQ(field_of({std::nan(""), 1}, p.goal), "start[0]");
  EXPECT_EQ(field_of(p.start, p.goal), "accepted");
}

// One PreparedWorld, two threads planning on it at once (the sanitizer build checks the
// memory; the answers must be those of one thread).
TEST(PreparedWorld, PlansFromSeveralThreadsAtOnce) {
  const Problem p = suite_map("rooms", 2).problem;
  const PreparedWorld world(p);
  const PlanResult forwards = world.plan(p.start, p.goal, generous());
  const PlanResult backwards = world.plan(p.goal, p.start, generous());
  ASSERT_TRUE(forwards.success() && backwards.success());
  std::vector<PlanResult> a(10), b(10);
  std::thread one([&] {
    for (PlanResult& r : a) r = world.plan(p.start, p.goal, generous());
  });
  std::thread two([&] {
    for (PlanResult& r : b) r = world.plan(p.goal, p.start, generous());
  });
  one.join();
  two.join();
  for (const PlanResult& r : a) expect_same_plan(r, forwards, "thread one");
  for (const PlanResult& r : b) expect_same_plan(r, backwards, "thread two");
}

}  // namespace
}  // namespace homotopath
