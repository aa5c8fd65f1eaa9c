// The worked example of Section VII-A, checked against every value in the table
// of docs/method.md, § 11 (the paper's misprints corrected). The paper prints truncated digits, so
// a value matches when it is within one unit of its last printed digit; values printed with six or
// more digits are thereby checked to five significant digits.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "homotopath/obstacle_store.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/sphere_tracker.hpp"

namespace homotopath {
namespace {

// One unit of the last digit of a decimal literal such as "0.005118".
double last_digit_unit(const std::string& printed) {
  const std::size_t dot = printed.find('.');
  const std::size_t decimals = dot == std::string::npos ? 0 : printed.size() - dot - 1;
  return std::pow(10.0, -static_cast<double>(decimals));
}

#define EXPECT_PRINTED(value, printed)                                        \
  EXPECT_NEAR((value), std::stod(printed), last_digit_unit(printed) * 1.0001) \
      << "printed value " << (printed)

class WorkedExample : public ::testing::Test {
 protected:
  ObstacleField<double> three_circles() {
    ObstacleField<double> f = store_.field();
    f.add_circle(0.2, 0.2, 0.1, +0.001);
    f.add_circle(0.5, 0.5, 0.1, -0.001);
    f.add_circle(0.8, 0.8, 0.1, +0.001);
    return f;
  }
  ObstacleStore<double> store_{3, 0};
  ObstacleField<double> field_ = three_circles();  // before system_: Q needs the circles
  HomotopySystem<double> system_{field_, {0, 0}, {1, 1}, 4, 1};
};

TEST_F(WorkedExample, QAndStartValues) {
  EXPECT_PRINTED(system_.q(), "0.0130323");
  // The text's "W0 = 0.1" is a misprint: W(0, 0) = Q by symmetry.
  EXPECT_NEAR(field_.evaluate(0, 0).w, system_.q(), 1e-15);
  EXPECT_DOUBLE_EQ(system_.f1_start(), 5);
  EXPECT_DOUBLE_EQ(system_.f2_start(), 2);
  EXPECT_DOUBLE_EQ(system_.sg(), -1);  // m1 > m2
}

TEST_F(WorkedExample, JacobianAtStart) {
  const HomotopyValue<double> v = system_.evaluate({0, 0, 0});
  EXPECT_DOUBLE_EQ(v.h1, 0);
  EXPECT_NEAR(v.h2, 0, 1e-15);
  EXPECT_DOUBLE_EQ(v.dh1.x, -4);
  EXPECT_DOUBLE_EQ(v.dh1.y, -1);
  EXPECT_DOUBLE_EQ(v.dh1.lambda, 5);
  EXPECT_PRINTED(v.dh2.x, "-0.9215");
  EXPECT_PRINTED(v.dh2.y, "-0.9215");
  EXPECT_DOUBLE_EQ(v.dh2.lambda, 2);
}

TEST_F(WorkedExample, TangentAtStart) {
  const Point3<double> t =
      EulerPredictor<double>::tangent(system_.evaluate({0, 0, 0}), system_.sg());
  EXPECT_PRINTED(t.lambda, "2.76462");  // mu1, eq. 46
  EXPECT_PRINTED(t.x, "2.60770");       // eq. 47
  EXPECT_PRINTED(t.y, "3.39229");
  const Point3<double> u = t * (1 / norm(t));
  EXPECT_PRINTED(u.x, "0.511895");  // eq. 49
  EXPECT_PRINTED(u.y, "0.665913");
  EXPECT_PRINTED(u.lambda, "0.542699");
}

TEST_F(WorkedExample, FirstTwoSteps) {
  SphereTracker<double> tracker(system_, TrackerOptions<double>{});
  StepRecord<double> s1, s2;
  ASSERT_EQ(tracker.step(&s1), TrackStatus::tracking);
  EXPECT_EQ(s1.centre.x, 0);
  EXPECT_EQ(s1.centre.y, 0);
  EXPECT_EQ(s1.centre.lambda, 0);
  EXPECT_DOUBLE_EQ(s1.radius, 0.01);
  EXPECT_PRINTED(s1.predictor.x, "0.005118");  // eq. 50
  EXPECT_PRINTED(s1.predictor.y, "0.006659");
  EXPECT_PRINTED(s1.predictor.lambda, "0.005426");
  ASSERT_TRUE(s1.accepted);
  EXPECT_FALSE(s1.reversal);
  EXPECT_PRINTED(s1.point.x, "0.005079");  // O2
  EXPECT_PRINTED(s1.point.y, "0.006707");
  EXPECT_PRINTED(s1.point.lambda, "0.005404");

  // mu2 (eq. 52; eq. 51 misprints it), r2 (eq. 54), the shifted centre (eq. 55),
  // the unit tangent at O2 (eq. 56) and the second predictor (eq. 57).
  EXPECT_PRINTED(tracker.state().mu, "2.739132");
  ASSERT_EQ(tracker.step(&s2), TrackStatus::tracking);
  EXPECT_PRINTED(s2.mu, "2.739132");
  EXPECT_PRINTED(s2.radius, "0.013644");
  EXPECT_PRINTED(s2.centre.x, "0.00693");
  EXPECT_PRINTED(s2.centre.y, "0.00915");
  EXPECT_PRINTED(s2.centre.lambda, "0.00737");
  const Point3<double> u2 = (s2.predictor - s2.centre) * (1 / s2.radius);
  EXPECT_PRINTED(u2.x, "0.503719");
  EXPECT_PRINTED(u2.y, "0.675781");
  EXPECT_PRINTED(u2.lambda, "0.538131");
  EXPECT_PRINTED(s2.predictor.x, "0.013803");
  EXPECT_PRINTED(s2.predictor.y, "0.018373");
  EXPECT_PRINTED(s2.predictor.lambda, "0.014717");
}

TEST_F(WorkedExample, ShiftedCentreKeepsThePreviousPointOnTheSphere) {
  // Eq. 38 moves the centre so that sphere 2 passes through O1 = A, up to the
  // corrector's accuracy: |S| < err puts O2 within err / (2 r) of sphere 1.
  const TrackerOptions<double> options;
  SphereTracker<double> tracker(system_, options);
  tracker.step();
  const TrackerState<double>& s = tracker.state();
  EXPECT_NEAR(norm(s.centre - system_.start_point()), s.radius,
              options.tolerance / (2 * options.r0));
}

Problem worked_example_problem() {
  Problem p;
  p.name = "paper-three-circles";
  p.start = {0, 0};
  p.goal = {1, 1};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  p.obstacles = {Obstacle::circle({0.2, 0.2}, 0.1, 0.001),
                 Obstacle::circle({0.5, 0.5}, 0.1, -0.001),
                 Obstacle::circle({0.8, 0.8}, 0.1, 0.001)};
  return p;
}

PlannerParameters worked_example_parameters() {
  PlannerParameters k = PlannerParameters::paper_mode();
  k.m1 = 4;
  k.m2 = 1;
  return k;
}

// The side of the diagonal on which the path passes an obstacle centred on it:
// +1 above (y > x), -1 below, from the path vertex nearest to the centre.
int side_of_diagonal(const std::vector<Vec2d>& path, Vec2d centre) {
  double best = 1e300;
  int side = 0;
  for (const Vec2d& q : path) {
    const double d = std::hypot(q.x - centre.x, q.y - centre.y);
    if (d < best) best = d, side = q.y > q.x ? 1 : -1;
  }
  return side;
}

TEST(WorkedExamplePlan, ReachesTheGoalAboveBelowAbove) {
  const PlanResult r = plan(worked_example_problem(), worked_example_parameters());
  ASSERT_TRUE(r.success()) << r.detail;
  EXPECT_EQ(r.reason, PlanReason::goal_reached);
  EXPECT_EQ(r.path.front().x, 0);
  EXPECT_EQ(r.path.front().y, 0);
  EXPECT_EQ(r.path.back().x, 1);
  EXPECT_EQ(r.path.back().y, 1);
  EXPECT_GT(r.min_clearance, 0);
  // Fig. 15: above the first and third circle, below the second.
  EXPECT_EQ(side_of_diagonal(r.path, {0.2, 0.2}), 1);
  EXPECT_EQ(side_of_diagonal(r.path, {0.5, 0.5}), -1);
  EXPECT_EQ(side_of_diagonal(r.path, {0.8, 0.8}), 1);
  EXPECT_EQ(r.path.size(), r.lambda.size());
  EXPECT_DOUBLE_EQ(r.lambda.front(), 0);
  EXPECT_DOUBLE_EQ(r.lambda.back(), 1);
}

TEST(WorkedExamplePlan, TraceRowsMatchTheTable) {
  std::vector<StepRecord<double>> trace;
  PlanOptions o;
  o.on_step = [&](const StepRecord<double>& s) { trace.push_back(s); };
  const PlanResult r = plan(worked_example_problem(), worked_example_parameters(), o);
  ASSERT_TRUE(r.success());
  ASSERT_EQ(static_cast<long>(trace.size()), r.stats.steps);
  EXPECT_EQ(trace[0].step, 1);
  EXPECT_PRINTED(trace[0].predictor.x, "0.005118");
  EXPECT_PRINTED(trace[0].point.y, "0.006707");
  EXPECT_PRINTED(trace[1].radius, "0.013644");
  EXPECT_PRINTED(trace[1].centre.y, "0.00915");
  EXPECT_PRINTED(trace[1].predictor.lambda, "0.014717");
  EXPECT_EQ(trace.back().point.x, 1);
  EXPECT_EQ(trace.back().point.lambda, 1);
}

TEST(WorkedExamplePlan, FixedRadiusAlsoReachesTheGoal) {
  PlannerParameters k = worked_example_parameters();
  k.variable_radius = false;
  const PlanResult fixed = plan(worked_example_problem(), k);
  const PlanResult variable = plan(worked_example_problem(), worked_example_parameters());
  ASSERT_TRUE(fixed.success()) << fixed.detail;
  // The variable radius only grows (eq. 37 keeps r in [r0, delta r0]): fewer steps.
  EXPECT_LT(variable.stats.steps, fixed.stats.steps);
}

}  // namespace
}  // namespace homotopath
